// Two elastic disks colliding (Sulsky, Chen and Schreyer 1994) as in
// prm/two_disks_collision.prm, up to t = 3 (before the disks reach the
// walls):
//  - the total momentum stays zero (1e-10 of one disk's momentum): the
//    internal forces sum to zero, with the DCA too (eq. 23);
//  - the disks touch (their centres come closer than the sum of the radii,
//    0.4), rebound (disk 0's mean velocity turns from +(0.1, 0.1) to
//    negative components) and separate again (centres more than 0.4 apart);
//  - no energy is created: the total energy K + U at t = 3 lies between
//    80 % and 101 % of the initial one (K + U of the leapfrog-like scheme
//    oscillates by O(omega dt) about the conserved staggered energy; the
//    value goes to stdout).

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../body_motion.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<2> simulator(
    Parameters::read_file(SOURCE_DIR "/../../prm/two_disks_collision.prm",
                          {"Simulation/End time=3"}));
  const double e0 = simulator.get_energies().total();
  const double disk_momentum =
    0.5 * simulator.get_energies().mass * 0.1 * std::sqrt(2.0);
  double largest_p = 0;
  double closest   = 1;
  while (!simulator.finished())
    {
      simulator.advance();
      largest_p = std::max(largest_p, simulator.get_energies().momentum.norm());
      if (simulator.get_step() % 10 == 0)
        closest = std::min(
          closest,
          centre_and_velocity(simulator.get_particles(), 0)
            .first.distance(
              centre_and_velocity(simulator.get_particles(), 1).first));
    }
  const auto [x0, u0] = centre_and_velocity(simulator.get_particles(), 0);
  const auto [x1, u1] = centre_and_velocity(simulator.get_particles(), 1);
  const double e3     = simulator.get_energies().total();
  std::cout << "largest |p| / disk momentum " << largest_p / disk_momentum
            << ", closest " << closest << ", u0 " << u0 << ", distance "
            << x0.distance(x1) << ", energy lost " << 1 - e3 / e0 << std::endl;
  deallog << "total momentum stays zero (1e-10): "
          << yes_no(largest_p < 1e-10 * disk_momentum) << std::endl;
  deallog << "the disks touch (centres closer than 0.4): "
          << yes_no(closest < 0.4) << std::endl;
  deallog << "disk 0 rebounds (velocity components negative at t = 3): "
          << yes_no(u0[0] < 0 && u0[1] < 0) << std::endl;
  deallog << "the disks separate (centres farther than 0.4 at t = 3): "
          << yes_no(x0.distance(x1) > 0.4) << std::endl;
  deallog << "no energy is created (1 %), less than 20 % is lost: "
          << yes_no(e3 <= 1.01 * e0 && e3 > 0.8 * e0) << std::endl;
}
