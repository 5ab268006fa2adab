// Heat conduction against closed-form solutions:
//  - 1D: a bar on [0, 1] at T = 0, its end x = 0 held at T = 1 from t = 0
//    (the far end insulated, 4e-8 of the solution reaches it): T = erfc(x /
//    (2 sqrt(alpha t))), alpha = k / (rho c), to t = 1/64 (penetration
//    depth 2 sqrt(alpha t) = 0.25). The mass-weighted RMS error over the
//    particles at 16, 32 and 64 cells falls at least at first order, and
//    the rate is printed; the same with every shape function: gimp and
//    cpdi, whose domains tile the cells here (2 particles per cell, no
//    deformation), give the linear functions' errors exactly; the
//    B-splines, whose wider supports smooth the steep front, start from
//    larger errors (1.3 % and 1.7 % of the wall jump at 16 cells,
//    quadratic and cubic), converge at above first order only from 32 to
//    64 cells, and are below 1 % there;
//  - 2D: the unit square filled with particles at T = 1, its four edges
//    held at 0: T = sum_{m, n odd} 16 / (pi^2 m n) sin(m pi x) sin(n pi y)
//    exp(-alpha pi^2 (m^2 + n^2) t). The RMS error over the particles
//    relative to the RMS of the solution is below 1 % at the three times
//    where the centre has cooled to about 0.8, 0.5 and 0.2 on a Cartesian
//    mesh of 32 x 32 cells, and on a distorted mesh (interior vertices moved
//    by up to 0.2 of a cell) at 32 x 32, with the node temperatures from
//    the linear fit (the default 'Temperature projection = linear'); there
//    the error falls at second order from 16 to 32 cells at the first
//    time (rate > 1.8). With the lumped projection the distorted mesh
//    gives an error of first order (about 4 % at 32 cells): the lumped
//    value is off by the gradient times the offset of the particles'
//    centroid from the node (doc/heat_conduction.md).

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // k / (rho c) = 0.4 / (2 * 0.2) = 1
  const std::string material = R"(
  set Density = 2
  subsection Heat
    set Conductivity = 0.4
    set Specific heat = 0.2
    set Initial temperature = )";

  const std::string output = R"(
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";


  template <int dim>
  double
  rms_error(const Simulator<dim>                            &simulator,
            const std::function<double(const Point<dim> &)> &exact,
            const bool                                       relative)
  {
    const auto &particles = simulator.get_particles();
    const auto &T =
      particles.template field<double>(particles.field_index("temperature"));
    double error = 0, norm = 0, mass = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double e = exact(particles.position[p]);
        error += particles.mass[p] * (T[p] - e) * (T[p] - e);
        norm += particles.mass[p] * e * e;
        mass += particles.mass[p];
      }
    return relative ? std::sqrt(error / norm) : std::sqrt(error / mass);
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  // 1D erfc, with each shape function.
  const double end_time    = 1.0 / 64;
  const auto   erfc_errors = [&](const std::string &functions) {
    std::vector<double> errors;
    for (const unsigned int cells : {16u, 32u, 64u})
      {
        const std::string text = R"(
set Dimension = 1
subsection Simulation
  set End time = )" + std::to_string(end_time) +
                                 R"(
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Mesh
  set Subdivisions = )" + std::to_string(cells) +
                                 R"(
end
subsection Algorithm
  set Shape functions = )" + functions +
                                 R"(
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Fixed temperature = 0: 1
end
subsection Body 0)" + material + "0\n  end\nend\n" +
                                 output;
        Simulator<1> simulator(Parameters::read_string(text));
        while (!simulator.finished())
          simulator.advance();
        const double t = simulator.get_time();
        errors.push_back(rms_error<1>(
          simulator,
          [t](const Point<1> &x) {
            return std::erfc(x[0] / (2 * std::sqrt(t)));
          },
          false));
        std::cout << "1D, " << functions << ", " << cells << " cells, "
                  << simulator.get_step() << " steps: RMS error "
                  << errors.back() << std::endl;
      }
    return errors;
  };
  for (const std::string functions :
       {"linear", "gimp", "cpdi", "quadratic b-spline", "cubic b-spline"})
    {
      const std::vector<double> errors = erfc_errors(functions);
      const double              rate_1 = std::log2(errors[0] / errors[1]);
      const double              rate_2 = std::log2(errors[1] / errors[2]);
      std::cout << "1D, " << functions << ": convergence rates " << rate_1
                << ", " << rate_2 << std::endl;
      // The B-splines' wider supports smooth the front (4 cells deep at
      // 16 cells): they converge, from a larger error, and reach the
      // rate only on the finer meshes.
      const bool spline = functions.find("b-spline") != std::string::npos;
      if (spline)
        deallog << "1D erfc, " << functions
                << ": the error falls with every refinement, at above "
                   "first order from 32 to 64 cells: "
                << yes_no(rate_1 > 0 && rate_2 > 1) << std::endl;
      else
        deallog << "1D erfc, " << functions
                << ": the error falls at least at first order: "
                << yes_no(rate_1 > 0.9 && rate_2 > 0.9) << std::endl;
      deallog << "1D erfc, " << functions
              << ": RMS error at 64 cells below 1 % of the wall jump: "
              << yes_no(errors[2] < 0.01) << std::endl;
    }

  // 2D plate
  const auto plate = [](const Point<2> &x, const double t) {
    double T = 0;
    for (unsigned int m = 1; m < 200; m += 2)
      for (unsigned int n = 1; n < 200; n += 2)
        T += 16 / (numbers::PI * numbers::PI * m * n) *
             std::sin(m * numbers::PI * x[0]) *
             std::sin(n * numbers::PI * x[1]) *
             std::exp(-numbers::PI * numbers::PI * (m * m + n * n) * t);
    return T;
  };
  // The centre value is about (16 / pi^2) exp(-2 pi^2 t) for the first
  // mode: 0.8, 0.5, 0.2 at these times.
  const std::vector<double> times = {0.0245, 0.0590, 0.1054};
  // Cartesian 32 x 32 and distorted (interior vertices moved by up to 0.2
  // of a cell) 32 x 32 at the three times, the linear fit; distorted 16 x 16
  // with it and 32 x 32 with the lumped projection at the first.
  struct Case
  {
    std::string cells, distortion, projection;
    bool        all_times;
  };
  std::map<std::string, double> first_time;
  for (const Case &run : std::vector<Case>{{"32", "0", "linear", true},
                                           {"16", "0.2", "linear", false},
                                           {"32", "0.2", "linear", true},
                                           {"32", "0.2", "lumped", false}})
    {
      const std::string &cells = run.cells, &distortion = run.distortion;
      const bool         cartesian = (distortion == "0");
      const std::string text = R"(
set Dimension = 2
subsection Simulation
  set End time = )" + std::string(run.all_times ? "0.1054" : "0.0245") +
                               R"(
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Mesh
  set Subdivisions = )" + cells +
                               R"(
  set Random distortion = )" + distortion +
                               R"(
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Fixed temperature = 0: 0, 1: 0, 2: 0, 3: 0
  set Temperature projection = )" +
                               run.projection +
                               R"(
end
subsection Body 0)" + material +
                               "1\n  end\nend\n" + output;
      Simulator<2> simulator(Parameters::read_string(text));
      bool         all_within = true;
      for (const double t_check : times)
        {
          if (!run.all_times && t_check > times[0])
            break;
          while (simulator.get_time() < t_check * (1 - 1e-12) &&
                 !simulator.finished())
            simulator.advance();
          const double t     = simulator.get_time();
          const double error = rms_error<2>(
            simulator,
            [&](const Point<2> &x) { return plate(x, t); },
            true);
          std::cout << "2D, " << cells << " cells, distortion " << distortion
                    << ", " << run.projection << " projection, t = " << t
                    << ": relative RMS error " << error << std::endl;
          all_within = all_within && error < 0.01;
          if (t_check == times[0])
            first_time[cells + " " + distortion + " " + run.projection] = error;
        }
      if (run.all_times)
        deallog << "2D plate, " << (cartesian ? "Cartesian" : "distorted")
                << " " << cells << " x " << cells
                << ": within 1 % at three times: " << yes_no(all_within)
                << std::endl;
    }
  const double rate =
    std::log2(first_time["16 0.2 linear"] / first_time["32 0.2 linear"]);
  std::cout << "distorted, linear fit: rate " << rate << std::endl;
  deallog << "2D plate, distorted: the error falls at second order from 16 "
             "to 32 cells (rate > 1.8): "
          << yes_no(rate > 1.8) << std::endl;
  deallog << "2D plate, distorted 32 x 32: the lumped projection is off by "
             "more than 2 %, 5x the linear fit's error: "
          << yes_no(first_time["32 0.2 lumped"] > 0.02 &&
                    first_time["32 0.2 lumped"] >
                      5 * first_time["32 0.2 linear"])
          << std::endl;
}
