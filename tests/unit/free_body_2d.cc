// A free 2D elastic disk that spins and translates, placed off-centre so
// that small-mass nodes occur along its edge. With lumped and consistent
// mass (with the small-node remedy), the distribution coefficients on and
// off:
//  - total mass is constant to round-off (particle masses never change);
//  - total momentum is constant to 1e-12 relative: no boundary, no body
//    force, and every row of C sums to one (eq. 23), so the internal forces
//    sum to zero (eq. 22); with consistent mass the momentum change is
//    1^T M du = 1^T (dt f) because the row sums of M are the lumped masses,
//    exactly at the default CG tolerance (1e-6) too: the solve shifts its
//    result by the constant that makes sum_i m_i du_i = sum_i dt f_i.
// A box translating rigidly stays stress-free to round-off: a uniform node
// velocity has zero gradient, also after weighting with C.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // Without the DCA the disk's edge nodes (mass ratios down to 1e-6) need a
  // far smaller step: the case runs a shorter time at a tenth of the CFL
  // number there.
  std::string
  disk_case(const std::string &algorithm)
  {
    const bool        dca = (algorithm != "none");
    const std::string end = dca ? "2" : "0.3";
    const std::string cfl = dca ? "0.3" : "0.03";
    return R"(
set Dimension = 2
subsection Simulation
  set End time = )" +
           end + R"(
  set Time step mode = cfl
  set CFL number = )" +
           cfl + R"(
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 20
end
subsection Algorithm
  set Small mass algorithm = )" +
           algorithm + R"(
end
subsection Body 0
  set Region = sphere
  set Center = 0.513, 0.494
  set Radius = 0.2
  set Particles per cell per direction = 2
  set Density = 1000
  set Initial velocity = 0.1 - 2 * (y - 0.494); 0.05 + 2 * (x - 0.513)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
)";
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  for (const std::string mass : {"lumped", "consistent"})
    for (const std::string algorithm : {"distribution coefficients", "none"})
      {
        Simulator<2>       simulator(Parameters::read_string(
          disk_case(algorithm) +
          "subsection Algorithm\n  set Mass matrix = " + mass + "\nend\n"));
        const double       m0         = simulator.get_energies().mass;
        const Tensor<1, 2> p0         = simulator.get_energies().momentum;
        double             mass_error = 0, momentum_error = 0;
        unsigned int       steps_with_small_nodes = 0;
        while (!simulator.finished())
          {
            simulator.advance();
            const auto &e = simulator.get_energies();
            mass_error    = std::max(mass_error, std::abs(e.mass - m0) / m0);
            momentum_error =
              std::max(momentum_error, (e.momentum - p0).norm() / p0.norm());
            if (simulator.get_coefficients().n_small_nodes() > 0)
              ++steps_with_small_nodes;
          }
        std::cout << algorithm << ": steps " << simulator.get_step()
                  << " mass error " << mass_error << " momentum error "
                  << momentum_error << " steps with small nodes "
                  << steps_with_small_nodes << std::endl;
        deallog << "Mass matrix = " << mass
                << ", Small mass algorithm = " << algorithm << std::endl;
        deallog << "reached the end time: " << yes_no(simulator.finished())
                << std::endl;
        deallog << "small-mass nodes occurred: "
                << yes_no(steps_with_small_nodes > 0) << std::endl;
        deallog << "mass constant to 1e-14: " << yes_no(mass_error < 1e-14)
                << std::endl;
        deallog << "momentum constant to 1e-12: "
                << yes_no(momentum_error < 1e-12) << std::endl;
      }

  {
    Parameters parameters =
      Parameters::read_string(disk_case("distribution coefficients"));
    parameters.bodies[0].region           = RegionType::box;
    parameters.bodies[0].box_lower        = {0.21, 0.33};
    parameters.bodies[0].box_upper        = {0.52, 0.61};
    parameters.bodies[0].initial_velocity = "0.15; -0.1";
    Simulator<2> simulator(parameters);
    double       largest_stress = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        for (const auto &s : simulator.get_particles().stress)
          largest_stress = std::max(largest_stress, s.norm());
      }
    std::cout << "translation: largest stress " << largest_stress << std::endl;
    deallog << "rigid translation: largest |stress| / E below 1e-12: "
            << yes_no(largest_stress / 1000 < 1e-12) << std::endl;
  }
}
