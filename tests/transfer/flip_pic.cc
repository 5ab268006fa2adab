// The G2P velocity update FLIP, PIC, their blend ('Algorithm/FLIP
// fraction' alpha) and APIC ('Velocity transfer = apic') on the elastic disk
// of prm/benchmarks/spinning_disk_2d.prm (radius 8 cells) that spins (omega = 2
// rad/s) and drifts (0.1 m/s in x) in free space for 1 s (about 4800 steps at
// CFL 0.1, the distribution coefficients on: without them the rim's small-mass
// nodes make the run unstable even at CFL 0.05):
//  - one step from the same state: every particle's velocity with alpha =
//    0.7 is 0.7 of FLIP's plus 0.3 of PIC's (1e-13): the update is the
//    documented blend;
//  - the linear momentum stays m v0 with every alpha (1e-12 of it): P2G and
//    G2P conserve it whatever the blend (PIC's particle velocities are
//    grid interpolants of a momentum-conserving grid solution);
//  - the kinetic energy that PIC loses is the grid's filtering of the
//    rotation (the disk's velocity field is linear, but P2G's mass-weighted
//    node velocities are not its node values): K + U falls most with PIC,
//    less with the blend alpha = 0.95, least with FLIP, which keeps it to
//    3 % (measured: 89.1 %, 88.7 %, 1.9 %: at 4800 steps per second the
//    blend's 5 % of PIC per step damps nearly as much as PIC);
//  - the angular momentum about the centre of mass decays with PIC (by
//    more than FLIP's change): the transfer's loss of the rotation;
//  - APIC, PIC with an affine velocity per particle, conserves the
//    momentum (1e-12), keeps K + U to 5 % and the angular momentum to 5 %
//    (measured: 2.2 % and 1.3 %), where PIC loses nearly all of both.
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "../spinning_disk.h"
#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct DiskRun
  {
    std::vector<Tensor<1, 2>> velocity_after_one_step;
    double kinetic_start, kinetic_end, total_start, total_end;
    double momentum_error, angular_start, angular_end;
  };

  double
  angular_momentum(const ParticleStore<2> &particles)
  {
    double   m = 0;
    Point<2> c;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        m += particles.mass[p];
        c += particles.mass[p] * particles.position[p];
      }
    c /= m;
    double L = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const Tensor<1, 2> r = particles.position[p] - c;
        L += particles.mass[p] * (r[0] * particles.velocity[p][1] -
                                  r[1] * particles.velocity[p][0]);
      }
    return L;
  }

  // The disk with FLIP fraction @p alpha, for @p n_steps steps (0: to the
  // end).
  DiskRun
  spin(const double alpha, const unsigned int n_steps = 0)
  {
    // alpha < 0: APIC.
    std::vector<std::string> settings = {
      alpha < 0 ? "Algorithm/Velocity transfer=apic" :
                  "Algorithm/FLIP fraction=" + std::to_string(alpha)};
    if (n_steps > 0)
      settings.emplace_back("Simulation/Maximum number of steps=" +
                            std::to_string(n_steps));
    Simulator<2>            simulator(spinning_disk::parameters(settings));
    const ParticleStore<2> &particles = simulator.get_particles();
    DiskRun                 run;
    const auto             &energies = simulator.get_energies();
    run.kinetic_start                = energies.kinetic;
    run.total_start                  = energies.kinetic + energies.strain;
    run.angular_start                = angular_momentum(particles);
    // The particles' momentum at the start: m v0 up to the lattice's
    // centroid, which is not the disk's centre.
    const Tensor<1, 2> p0 = energies.momentum;
    run.momentum_error    = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        if (simulator.get_step() == 1)
          run.velocity_after_one_step.assign(particles.velocity.begin(),
                                             particles.velocity.end());
        run.momentum_error =
          std::max(run.momentum_error,
                   (energies.momentum - p0).norm() / p0.norm());
      }
    run.kinetic_end = energies.kinetic;
    run.total_end   = energies.kinetic + energies.strain;
    run.angular_end = angular_momentum(particles);
    return run;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const DiskRun flip = spin(1), blend = spin(0.95), pic = spin(0),
                mixed = spin(0.7, 1), apic = spin(-1);

  double blend_error = 0, scale = 0;
  for (unsigned int p = 0; p < flip.velocity_after_one_step.size(); ++p)
    {
      const Tensor<1, 2> expected = 0.7 * flip.velocity_after_one_step[p] +
                                    0.3 * pic.velocity_after_one_step[p];
      blend_error =
        std::max(blend_error,
                 (mixed.velocity_after_one_step[p] - expected).norm());
      scale = std::max(scale, flip.velocity_after_one_step[p].norm());
    }
  blend_error /= scale;

  const auto loss = [](const DiskRun &r) {
    return (r.total_start - r.total_end) / r.total_start;
  };
  for (const auto &[name, r] : {std::make_pair("FLIP", flip),
                                std::make_pair("alpha 0.95", blend),
                                std::make_pair("PIC", pic),
                                std::make_pair("APIC", apic)})
    std::cout << name << ": K + U lost " << loss(r) << ", K lost "
              << (r.kinetic_start - r.kinetic_end) / r.kinetic_start
              << ", angular momentum " << r.angular_start << " -> "
              << r.angular_end << ", largest momentum error "
              << r.momentum_error << std::endl;
  std::cout << "blend of one step against 0.7 FLIP + 0.3 PIC: " << blend_error
            << std::endl;

  deallog << "alpha = 0.7 after one step: 0.7 FLIP + 0.3 PIC (1e-13): "
          << yes_no(blend_error < 1e-13) << std::endl;
  deallog << "momentum m v0 with FLIP, the blend and PIC (1e-12): "
          << yes_no(flip.momentum_error < 1e-12 &&
                    blend.momentum_error < 1e-12 && pic.momentum_error < 1e-12)
          << std::endl;
  deallog << "K + U lost: PIC > alpha 0.95 > FLIP: "
          << yes_no(loss(pic) > loss(blend) && loss(blend) > loss(flip))
          << std::endl;
  deallog << "FLIP keeps K + U (3 %): " << yes_no(std::abs(loss(flip)) < 0.03)
          << std::endl;
  deallog << "PIC's angular momentum decays by more than FLIP's changes: "
          << yes_no(pic.angular_start - pic.angular_end >
                    std::abs(flip.angular_end - flip.angular_start))
          << std::endl;
  deallog << "APIC: momentum (1e-12), K + U and the angular momentum kept "
             "to 5 %: "
          << yes_no(apic.momentum_error < 1e-12 &&
                    std::abs(loss(apic)) < 0.05 &&
                    std::abs(apic.angular_end - apic.angular_start) <
                      0.05 * apic.angular_start)
          << std::endl;
}
