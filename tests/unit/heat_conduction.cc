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
//    (rho c), to 1e-12;
//  - conservation as above with the carried gradient ('Temperature
//    gradient = updated') and with a full anisotropic conductivity tensor;
//  - on a distorted 2D mesh the linear profile T = x between x = 0 and
//    x = 1 held at 0 and 1 stays exact (1e-12) with the linear fit of the
//    node temperatures (the default), and not with the lumped projection
//    (off by more than 1e-3): the lumped value is biased by the offset of
//    the particles' centroid from the node;
//  - with the conductivity tensor diag(0.8, 0.2) the mode sin(pi x)
//    sin(pi y) on the unit square held at 0 decays at the rate pi^2 (k_xx
//    + k_yy) / (rho c), within 1 % RMS at t = 0.02; a non-symmetric tensor
//    is refused.

#include <dcmpm/heat/heat_conduction.h>
#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>
#include <regex>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // The run's heat conduction: a step plugin of the simulator.
  template <int dim>
  const HeatConduction<dim> &
  heat_of(const Simulator<dim> &simulator)
  {
    for (const auto &plugin : simulator.get_step_plugins())
      if (const auto *heat =
            dynamic_cast<const HeatConduction<dim> *>(plugin.get()))
        return *heat;
    throw std::runtime_error("no heat conduction in this run");
  }

  template <int dim>
  std::string
  ball_case(const std::string &algorithm,
            const bool         mechanics,
            const std::string &extra_heat      = "",
            const std::string &extra_body_heat = "")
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
subsection Simulation
  set Mechanics = )" +
           (mechanics ? "true" : "false") + R"(
end
subsection Heat conduction
  set Enabled = true
)" + extra_heat +
           R"(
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
)" + extra_body_heat +
           R"(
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
  check_conservation(const std::string &algorithm,
                     const bool         mechanics,
                     const std::string &variant         = "",
                     const std::string &extra_heat      = "",
                     const std::string &extra_body_heat = "")
  {
    Simulator<dim> simulator(Parameters::read_string(
      ball_case<dim>(algorithm, mechanics, extra_heat, extra_body_heat)));
    const double   initial =
      heat_of(simulator).total_heat(simulator.get_particles());
    double       largest = 0;
    unsigned int n_small = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        largest =
          std::max(largest,
                   std::abs(simulator.history_value("total_heat") - initial) /
                     initial);
        n_small =
          std::max(n_small,
                   heat_of(simulator).get_coefficients().n_small_nodes());
      }
    std::cout << dim << "D, " << algorithm << variant
              << (mechanics ? ", with mechanics" : "") << ": "
              << simulator.get_step() << " steps, largest heat change "
              << largest << ", most small heat-capacity nodes " << n_small
              << std::endl;
    deallog << dim << "D, " << algorithm << variant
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
  check_conservation<2>("distribution coefficients",
                        false,
                        ", carried gradient",
                        "  set Temperature gradient = updated\n");
  check_conservation<3>("none",
                        true,
                        ", carried gradient",
                        "  set Temperature gradient = updated\n");
  check_conservation<2>("distribution coefficients",
                        false,
                        ", anisotropic",
                        "",
                        "    set Conductivity tensor = 0.5, 0.2, 0.2, 0.1\n");
  check_conservation<3>("distribution coefficients",
                        false,
                        ", anisotropic",
                        "",
                        "    set Conductivity tensor = 0.5, 0.2, 0, 0.2, 0.3, "
                        "0.1, 0, 0.1, 0.4\n");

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
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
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

  // The linear profile on a distorted mesh: the linear fit against the
  // lumped projection.
  for (const std::string projection : {"linear", "lumped"})
    {
      const std::string text = R"(
set Dimension = 2
subsection Simulation
  set End time = 100
  set Time step mode = cfl
  set CFL number = 0.9
  set Maximum number of steps = 100
end
subsection Mesh
  set Subdivisions = 8
  set Random distortion = 0.25
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Fixed temperature = 0: 0, 1: 1
  set Temperature projection = )" +
                               projection +
                               R"(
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
      Simulator<2> simulator(Parameters::read_string(text));
      while (!simulator.finished())
        simulator.advance();
      const auto &particles = simulator.get_particles();
      const auto &T =
        particles.template field<double>(particles.field_index("temperature"));
      double largest = 0;
      for (unsigned int p = 0; p < particles.size(); ++p)
        largest = std::max(largest, std::abs(T[p] - particles.position[p][0]));
      std::cout << "distorted mesh, " << projection
                << " projection: largest error of the linear profile "
                << largest << " after " << simulator.get_step() << " steps"
                << std::endl;
      if (projection == "linear")
        deallog << "2D distorted mesh, linear fit: the linear profile exact "
                   "to 1e-12 after 100 steps: "
                << yes_no(largest < 1e-12 && simulator.get_step() == 100)
                << std::endl;
      else
        deallog << "2D distorted mesh, lumped projection: the linear profile "
                   "moves off by more than 1e-3: "
                << yes_no(largest > 1e-3) << std::endl;
    }

  // An anisotropic conductivity: the decay of sin(pi x) sin(pi y).
  {
    const std::string text = R"(
set Dimension = 2
subsection Simulation
  set End time = 0.02
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Mesh
  set Subdivisions = 24
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Fixed temperature = 0: 0, 1: 0, 2: 0, 3: 0
end
subsection Body 0
  set Density = 2
  subsection Heat
    set Conductivity tensor = 0.8, 0, 0, 0.2
    set Specific heat = 0.2
    set Initial temperature = sin(pi * x) * sin(pi * y)
  end
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
    Simulator<2>      simulator(Parameters::read_string(text));
    while (!simulator.finished())
      simulator.advance();
    const double t = simulator.get_time();
    // rho c = 0.4: the rate pi^2 (0.8 + 0.2) / 0.4.
    const double decay =
      std::exp(-numbers::PI * numbers::PI * (0.8 + 0.2) / 0.4 * t);
    const auto &particles = simulator.get_particles();
    const auto &T =
      particles.template field<double>(particles.field_index("temperature"));
    double error = 0, norm = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const Point<2> &x = particles.position[p];
        const double    exact =
          decay * std::sin(numbers::PI * x[0]) * std::sin(numbers::PI * x[1]);
        error += (T[p] - exact) * (T[p] - exact);
        norm += exact * exact;
      }
    std::cout << "anisotropic decay: relative RMS error "
              << std::sqrt(error / norm) << " at t = " << t << ", factor "
              << decay << std::endl;
    deallog << "conductivity diag(0.8, 0.2): sin(pi x) sin(pi y) decays at "
               "pi^2 (k_xx + k_yy) / (rho c) within 1 %: "
            << yes_no(std::sqrt(error / norm) < 0.01) << std::endl;
    try
      {
        Simulator<2> refused(Parameters::read_string(
          std::regex_replace(text,
                             std::regex("0.8, 0, 0, 0.2"),
                             "0.8, 0.1, 0, 0.2")));
        deallog << "a non-symmetric tensor is refused: no" << std::endl;
      }
    catch (const std::exception &error)
      {
        std::cout << error.what() << std::endl;
        deallog << "a non-symmetric tensor is refused: "
                << yes_no(std::string(error.what()).find("symmetric") !=
                          std::string::npos)
                << std::endl;
      }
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
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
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
        heat_of(simulator).total_heat(simulator.get_particles());
      while (!simulator.finished())
        simulator.advance();
      const double t        = simulator.get_time();
      const double gained   = simulator.history_value("total_heat") - initial;
      const double supplied = simulator.history_value("heat_supplied");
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
