// The nodes' own stable steps of 'Small mass threshold = auto'
// (NodeTimeSteps): dt_l = 2 sqrt(m_l / K_l), K_l = sum_p m_p c^2 |g_l|
// sum_j |g_j|.
//  - A body filling the mesh with 2 particles per cell and direction (at
//    h/4 and 3h/4): every node with mass, interior, face or corner, has
//    dt_l = 2 h / (c G), G = h sum_v |grad S_v| at a lattice point, a sum of
//    closed-form Q1 gradients evaluated here (1D: G = 2, dt_l = h / c, the
//    exact critical step of the lumped 1D lattice).
//  - 1D, the last particle a distance delta past the node x_l: only it
//    touches that node, m_l = m_p delta / h and K_l = 2 m_p c^2 / h^2, so
//    dt_l = (h / c) sqrt(2 delta / h), the sqrt(delta) of the paper's
//    section 5.
//  - 'auto' and 'none' classify the same nodes (the DCA off still counts
//    them) and a fixed alpha leaves the field out.

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  constexpr double modulus = 2.0e3, density = 5.0;

  template <int dim>
  std::string
  lattice_case(const std::string &threshold)
  {
    const std::string corner_lo = dim == 1 ? "0" :
                                  dim == 2 ? "0, 0" :
                                             "0, 0, 0";
    const std::string corner_hi = dim == 1 ? "1" :
                                  dim == 2 ? "1, 1" :
                                             "1, 1, 1";
    return "set Dimension = " + std::to_string(dim) + R"(
subsection Simulation
  set End time = 1
  set Time step mode = fixed
  set Time step = 1e-3
  set Maximum number of steps = 1
end
subsection Mesh
  set Box lower corner = )" +
           corner_lo + R"(
  set Box upper corner = )" +
           corner_hi + R"(
  set Subdivisions = 4
end
subsection Algorithm
  set Small mass threshold = )" +
           threshold + R"(
end
subsection Body 0
  set Region = box
  set Box lower corner = )" +
           corner_lo + R"(
  set Box upper corner = )" +
           corner_hi + R"(
  set Particles per cell per direction = 2
  set Density = 5
  subsection Linear elastic
    set Young's modulus = 2e3
    set Poisson's ratio = 0
  end
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
  }


  /// h sum_v |grad S_v| at the lattice point (h/4, ..., h/4) of a cell.
  double
  lattice_gradient_sum(const unsigned int dim)
  {
    double sum = 0;
    for (unsigned int v = 0; v < (1u << dim); ++v)
      {
        // Along each axis the 1D factor is 3/4 (near vertex) or 1/4, its
        // derivative +-1.
        double square = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            double product = 1;
            for (unsigned int e = 0; e < dim; ++e)
              if (e != d)
                product *= ((v >> e) & 1) ? 0.25 : 0.75;
            square += product * product;
          }
        sum += std::sqrt(square);
      }
    return sum;
  }


  template <int dim>
  std::vector<double>
  node_steps(const Parameters &parameters, unsigned int &n_small)
  {
    Simulator<dim> simulator(parameters);
    simulator.advance();
    const auto &nodes = simulator.get_nodes();
    const auto &ratio =
      nodes.template field<double>(nodes.field_index("time_step_ratio"));
    std::vector<double> steps;
    for (unsigned int i = 0; i < ratio.size(); ++i)
      if (nodes.mass[i] > 0)
        steps.push_back(simulator.get_time_step() / ratio[i]);
    n_small = simulator.get_step_record().n_small_nodes;
    return steps;
  }


  template <int dim>
  void
  check_lattice()
  {
    const double h = 0.25;
    // Poisson's ratio 0: lambda + 2 mu = E in every dimension.
    const double c        = std::sqrt(modulus / density);
    const double expected = 2 * h / (c * lattice_gradient_sum(dim));
    unsigned int n_small  = 0;
    const auto   steps =
      node_steps<dim>(Parameters::read_string(lattice_case<dim>("auto"),
                                              "lattice"),
                      n_small);
    double largest_error = 0;
    for (const double s : steps)
      largest_error = std::max(largest_error, std::abs(s / expected - 1));
    std::cout << dim << "D lattice: dt_l = " << expected << " = "
              << expected * c / h << " h/c, largest relative error "
              << largest_error << " over " << steps.size() << " nodes"
              << std::endl;
    deallog << dim << "D lattice: every node has dt_l = 2 h / (c G) to 1e-12: "
            << yes_no(steps.size() == std::pow(5, dim) && largest_error < 1e-12)
            << std::endl;
    if (dim == 1)
      deallog << "1D lattice: dt_l = h / c: "
              << yes_no(std::abs(expected * c / h - 1) < 1e-14) << std::endl;
    deallog << dim << "D lattice at dt = 1e-3 < dt_l: no small node: "
            << yes_no(n_small == 0) << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  check_lattice<1>();
  check_lattice<2>();
  check_lattice<3>();

  // 1D: five particles at spacing h / 2 from delta, the last delta
  // past x = 0.5; the node x = 0.75 is touched by the last particle only.
  const double h = 0.25, c = std::sqrt(modulus / density);
  for (const double delta_over_h : {1e-3, 0.02, 0.1})
    {
      const std::string file = "bar_" + std::to_string(delta_over_h) + ".txt";
      {
        std::ofstream out(file);
        out << std::setprecision(17);
        for (unsigned int n = 0; n <= 4; ++n)
          out << (delta_over_h + n / 2.0) * h << '\n';
      }
      std::string       text = lattice_case<1>("auto");
      const std::string box  = "  set Region = box\n";
      text.replace(text.find(box),
                   box.size(),
                   "  set Region = file\n  set Particle file = " +
                     std::filesystem::current_path().string() + "/" + file +
                     "\n  set Particle volume = 0.125\n");
      unsigned int n_small = 0;
      const auto   steps =
        node_steps<1>(Parameters::read_string(text, "bar"), n_small);
      const double smallest = *std::min_element(steps.begin(), steps.end());
      const double expected = h / c * std::sqrt(2 * delta_over_h);
      std::cout << "1D, delta = " << delta_over_h << " h: smallest dt_l "
                << smallest << ", expected " << expected << std::endl;
      deallog << "1D, delta = " << delta_over_h
              << " h: smallest dt_l = (h/c) sqrt(2 delta / h) to 1e-12: "
              << yes_no(std::abs(smallest / expected - 1) < 1e-12) << std::endl;
    }

  // At dt = 1.2 h / c every node of the 1D lattice is past its own step:
  // 'auto' flags all 5, with the DCA on or off; alpha = 0.04 none.
  for (const std::string algorithm : {"distribution coefficients", "none"})
    {
      std::string text = lattice_case<1>("auto");
      text.replace(text.find("1e-3"), 4, std::to_string(1.2 * h / c));
      text.replace(text.find("subsection Algorithm\n") +
                     std::string("subsection Algorithm\n").size(),
                   0,
                   "  set Small mass algorithm = " + algorithm + "\n");
      unsigned int n_small = 0;
      node_steps<1>(Parameters::read_string(text, "lattice"), n_small);
      deallog << "1D lattice at dt = 1.2 h/c, " << algorithm
              << ": all 5 nodes small: " << yes_no(n_small == 5) << std::endl;
    }
  {
    Simulator<1> simulator(
      Parameters::read_string(lattice_case<1>("0.04"), "lattice"));
    deallog << "alpha = 0.04: no time_step_ratio node field: "
            << yes_no(simulator.get_nodes().field_index("time_step_ratio") ==
                      numbers::invalid_unsigned_int)
            << std::endl;
  }
}
