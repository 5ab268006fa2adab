// A free elastic block falling under the body force b = (0.3, -9.81): with
// the update of eqs. (9)-(11) a uniform acceleration is integrated exactly,
//   u(t) = u0 + b t,   x(t) = x0 + u0 t + b t^2 / 2,
// the momentum grows as M b t, the block stays stress-free, and the work of
// the body force equals the gain of kinetic energy (eq. 32), so
// K + U - W stays at its initial value.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Parameters      parameters = Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set End time = 0.2
  set Time step = 0.002
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 10
end
subsection Body force
  set Expression = a; -g
  set Constants = a=0.3, g=9.81
end
subsection Body 0
  set Region = box
  set Box lower corner = 0.33, 0.55
  set Box upper corner = 0.61, 0.87
  set Density = 1000
  set Initial velocity = 0.5; 1.0
  subsection Linear elastic
    set Young's modulus = 1e5
    set Poisson's ratio = 0.25
  end
end
)");
  Simulator<2>          simulator(parameters);
  const auto           &particles = simulator.get_particles();
  const double          mass      = simulator.get_energies().mass;
  const double          e0        = simulator.get_energies().total();
  std::vector<Point<2>> x0(particles.size());
  for (unsigned int p = 0; p < particles.size(); ++p)
    x0[particles.id[p]] = particles.position[p];

  const Tensor<1, 2> b({0.3, -9.81}), u0({0.5, 1.0});
  double             position_error = 0, velocity_error = 0, momentum_error = 0,
         energy_error = 0, largest_stress = 0;
  while (!simulator.finished())
    {
      simulator.advance();
      const double t = simulator.get_time();
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const Point<2> exact = x0[particles.id[p]] + u0 * t + 0.5 * b * t * t;
          position_error =
            std::max(position_error, particles.position[p].distance(exact));
          velocity_error =
            std::max(velocity_error,
                     (particles.velocity[p] - (u0 + b * t)).norm());
          largest_stress = std::max(largest_stress, particles.stress[p].norm());
        }
      momentum_error = std::max(
        momentum_error,
        (simulator.get_energies().momentum - mass * (u0 + b * t)).norm() /
          (mass * (u0 + b * t)).norm());
      energy_error =
        std::max(energy_error,
                 std::abs(simulator.get_energies().total() - e0) / e0);
    }
  std::cout << "position " << position_error << " velocity " << velocity_error
            << " momentum " << momentum_error << " energy " << energy_error
            << " stress " << largest_stress << std::endl;
  deallog << "steps: " << simulator.get_step() << std::endl;
  deallog << "positions x0 + u0 t + b t^2/2 to 1e-12: "
          << yes_no(position_error < 1e-12) << std::endl;
  deallog << "velocities u0 + b t to 1e-12: " << yes_no(velocity_error < 1e-12)
          << std::endl;
  deallog << "momentum M (u0 + b t) to 1e-12: "
          << yes_no(momentum_error < 1e-12) << std::endl;
  deallog << "K + U - W constant to 1e-10: " << yes_no(energy_error < 1e-10)
          << std::endl;
  deallog << "stress-free (|stress| / E below 1e-12): "
          << yes_no(largest_stress / 1e5 < 1e-12) << std::endl;
}
