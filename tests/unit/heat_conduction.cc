// Heat conduction on the particles (HeatConduction), short checks:
//  - total heat sum_p m_p c T_p is conserved to 1e-12 relative with
//    insulated boundaries, with and without the distribution coefficients,
//    in 1D, 2D and 3D (a disk / ball off the grid, so that its edge nodes
//    have small heat capacities, with a non-uniform initial temperature),
//    conduction only; in 2D also with the mechanics on (a spinning disk);
//    because the shape functions sum to one and each row of C sums to one,
//    sum_i q_i = 0 (doc/heat_conduction.md);
//  - with 'Fixed temperature' 0 and 1 at the ends of a 1D bar that starts
//    on the linear profile T = x, the profile stays exact (1e-12) for 200
//    steps, and so does the total heat;
//  - the conduction limit rho c h^2 / (2 dim k) sets the CFL step;
//  - a 1D bar, insulated but for a heat flux q into its end x = 0, gains
//    exactly q t (the flux loads sum to q; heat_supplied books it), and a
//    uniform source s in an insulated bar heats every particle by s t /
//    (rho c), to 1e-12.

#include <dcmpm/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  template <int dim>
  std::string
  ball_case(const std::string &algorithm, const bool mechanics)
  {
    const std::string lo = dim == 1 ? "0" : dim == 2 ? "0, 0" : "0, 0, 0";
    const std::string hi = dim == 1 ? "1" : dim == 2 ? "1, 1" : "1, 1, 1";
    const std::string c  = dim == 1 ? "0.513" :
                           dim == 2 ? "0.513, 0.494" :
                                      "0.513, 0.494, 0.507";
    const std::string u  = dim == 1 ? "0" :
                           dim == 2 ? "-(y - 0.494); x - 0.513" :
                                      "-(y - 0.494); x - 0.513; 0";
    return "set Dimension = " + std::to_string(dim) + R"(
subsection Simulation
  set End time = 1
  set Time step mode = cfl
  set CFL number = 0.5
  set Maximum number of steps = )" +
           std::string(dim == 3 ? "20" : "100") + R"(
end
subsection Mesh
  set Box lower corner = )" +
           lo + "\n  set Box upper corner = " + hi + R"(
  set Subdivisions = )" +
           std::string(dim == 3 ? "8" : "16") + R"(
end
subsection Algorithm
  set Small mass algorithm = )" +
           algorithm + R"(
end
subsection Heat conduction
  set Enabled = true
  set Mechanics = )" +
           (mechanics ? "true" : "false") + R"(
end
subsection Body 0
  set Region = sphere
  set Center = )" +
           c + R"(
  set Radius = 0.3
  set Density = 2
  set Initial velocity = )" +
           u + R"(
  subsection Linear elastic
    set Young's modulus = 1
    set Poisson's ratio = 0.3
  end
  subsection Heat
    set Conductivity = 0.3
    set Specific heat = 1.5
    set Initial temperature = 1 + 4 * x * x + (x > 0.6 ? 2 : 0)
  end
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
  }


  template <int dim>
  void
  check_conservation(const std::string &algorithm, const bool mechanics)
  {
    Simulator<dim> simulator(
      Parameters::read_string(ball_case<dim>(algorithm, mechanics)));
    const double initial =
      simulator.get_heat_conduction()->total_heat(simulator.get_particles());
    double       largest = 0;
    unsigned int n_small = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        largest =
          std::max(largest,
                   std::abs(simulator.get_step_record().total_heat - initial) /
                     initial);
        n_small = std::max(
          n_small,
          simulator.get_heat_conduction()->get_coefficients().n_small_nodes());
      }
    std::cout << dim << "D, " << algorithm
              << (mechanics ? ", with mechanics" : "") << ": "
              << simulator.get_step() << " steps, largest heat change "
              << largest << ", most small heat-capacity nodes " << n_small
              << std::endl;
    deallog << dim << "D, " << algorithm
            << (mechanics ? ", with mechanics" : ", conduction only")
            << ": total heat to 1e-12: " << yes_no(largest < 1e-12)
            << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  for (const std::string algorithm : {"distribution coefficients", "none"})
    {
      check_conservation<1>(algorithm, false);
      check_conservation<2>(algorithm, false);
      check_conservation<3>(algorithm, false);
    }
  check_conservation<2>("distribution coefficients", true);

  // The steady linear profile between two fixed temperatures.
  {
    const std::string text = R"(
set Dimension = 1
subsection Simulation
  set End time = 100
  set Time step mode = cfl
  set CFL number = 0.9
  set Maximum number of steps = 200
end
subsection Mesh
  set Subdivisions = 8
end
subsection Heat conduction
  set Enabled = true
  set Mechanics = false
  set Fixed temperature = 0: 0, 1: 1
end
subsection Body 0
  set Density = 2
  subsection Heat
    set Conductivity = 0.5
    set Specific heat = 3
    set Initial temperature = x
  end
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
    Simulator<1>      simulator(Parameters::read_string(text));
    const double      h = 1.0 / 8, limit = 2 * 3 * h * h / (2 * 0.5);
    while (!simulator.finished())
      simulator.advance();
    const auto &particles = simulator.get_particles();
    const auto &T =
      particles.template field<double>(particles.field_index("temperature"));
    double largest = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      largest = std::max(largest, std::abs(T[p] - particles.position[p][0]));
    std::cout << "steady profile: largest error " << largest << " after "
              << simulator.get_step() << " steps, dt "
              << simulator.get_time_step() << ", limit " << limit << std::endl;
    deallog << "1D steady linear profile exact to 1e-12 after 200 steps: "
            << yes_no(largest < 1e-12 && simulator.get_step() == 200)
            << std::endl;
    deallog << "the CFL step is 0.9 rho c h^2 / (2 k): "
            << yes_no(std::abs(simulator.get_time_step() / (0.9 * limit) - 1) <
                      1e-12)
            << std::endl;
  }

  // A flux into one end, and a uniform source.
  for (const bool flux : {true, false})
    {
      const std::string text = std::string(R"(
set Dimension = 1
subsection Simulation
  set End time = 0.5
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Mesh
  set Subdivisions = 8
end
subsection Heat conduction
  set Enabled = true
  set Mechanics = false
  set Heat flux = )") + (flux ? "0: 3" : "") +
                               R"(
end
subsection Body 0
  set Density = 2
  subsection Heat
    set Conductivity = 0.5
    set Specific heat = 3
    set Initial temperature = )" +
                               (flux ? "1 + x" : "1") + R"(
    set Heat source = )" + (flux ? "0" : "1.5") +
                               R"(
  end
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
      Simulator<1> simulator(Parameters::read_string(text));
      const double initial =
        simulator.get_heat_conduction()->total_heat(simulator.get_particles());
      while (!simulator.finished())
        simulator.advance();
      const double t        = simulator.get_time();
      const double gained   = simulator.get_step_record().total_heat - initial;
      const double supplied = simulator.get_step_record().heat_supplied;
      if (flux)
        {
          std::cout << "flux: gained " << gained << ", q t = " << 3 * t
                    << ", supplied " << supplied << std::endl;
          deallog << "flux 3 into x = 0: the bar gains 3 t and heat_supplied "
                     "books it (1e-12): "
                  << yes_no(std::abs(gained - 3 * t) < 1e-12 * 3 * t &&
                            std::abs(supplied - 3 * t) < 1e-12 * 3 * t)
                  << std::endl;
        }
      else
        {
          const auto &particles = simulator.get_particles();
          const auto &T         = particles.template field<double>(
            particles.field_index("temperature"));
          double largest = 0;
          for (unsigned int p = 0; p < particles.size(); ++p)
            largest =
              std::max(largest, std::abs(T[p] - (1 + 1.5 * t / (2 * 3))));
          std::cout << "source: largest deviation " << largest << std::endl;
          deallog << "uniform source 1.5: every particle heated by s t / "
                     "(rho c) (1e-12): "
                  << yes_no(largest < 1e-12 &&
                            std::abs(supplied - 1.5 * t) < 1e-12 * 1.5 * t)
                  << std::endl;
        }
    }
}
