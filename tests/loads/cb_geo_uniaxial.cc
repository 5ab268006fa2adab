// CB-Geo's two uniaxial benchmarks (cb-geo/mpm-benchmarks 2d/uniaxial_stress
// and 2d/uniaxial_traction, rebuilt in prm/benchmarks/), against the closed
// forms they are made for:
//  - a prescribed velocity (one cell, the top driven down at v = 0.01 m/s,
//    the bottom held in y): after every step, every particle has
//    sigma_yy = -E v t / H and sigma_xx = 0 (1e-10 of E v t / H: the
//    strain rate is uniform and exact); at t = 0.1 s sigma_yy = -1 Pa; the
//    reaction of a step is the internal force at the platen's nodes,
//    sigma_yy V / H with the stress and the particles' volume V of the
//    step's start (1e-10; V is the area times the compressed height, so
//    the force exceeds sigma times the width by the strain, 1e-3); the
//    platen's work W equals the energy it puts in, U + K, to 1e-3 (the
//    trapezoid of the reactions against that of the stresses, apart from
//    the volume change within a step);
//  - a particle traction (the bar pulled by 1 Pa on its outermost
//    particles, ramped over 0.5 s): the total force is T(t) times the two
//    particles' areas, 0.05 m each (1e-12); averaged over the 0.5 s of full
//    load, sigma_xx is T = 1 Pa in the two cells between the held end and
//    the loaded particles and 3/4 T in the last cell (its outer node carries
//    S_i(x_p) = 3/4 of the load), within 1 %; sigma_yy = 0 there (1e-3 T);
//    the energy balance K + U - W closes to 1 % of W.
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  void
  prescribed_velocity()
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/uniaxial_stress_2d.prm",
                            {"Output/Write particles=false",
                             "Output/Write grid=false",
                             "Output/Write particle table=false",
                             "Output/Progress=false"}));
    const double E = 1000, v = 0.01, H = 1;
    double       stress_error = 0, reaction_error = 0;
    // The stress and the particles' volume at the start of the next step.
    double sigma_start = 0, volume_start = 0;
    for (const double V : simulator.get_particles().volume)
      volume_start += V;
    while (!simulator.finished())
      {
        simulator.advance();
        const ParticleStore<2> &particles = simulator.get_particles();
        const double            t         = simulator.get_time();
        const double            exact     = -E * v * t / H;
        for (const auto &s : particles.stress)
          stress_error = std::max({stress_error,
                                   std::abs(s[1][1] - exact) / std::abs(exact),
                                   std::abs(s[0][0]) / std::abs(exact)});
        // The internal force at the top nodes is sum_p V_p sigma_p dS/dy
        // = sigma V / H: the platen holds it (a constant speed needs no
        // force of its own).
        const double R = simulator.history_value("reaction_force_y");
        reaction_error =
          std::max(reaction_error,
                   std::abs(R - sigma_start * volume_start / H) / (E * v * t));
        sigma_start  = particles.stress[0][1][1];
        volume_start = 0;
        for (const double V : particles.volume)
          volume_start += V;
      }
    const auto  &energies = simulator.get_energies();
    const double U = energies.strain, K = energies.kinetic;
    const double W         = energies.external_work;
    const double sigma_end = simulator.get_particles().stress[0][1][1];
    std::cout << "prescribed velocity: sigma_yy at " << simulator.get_time()
              << " s = " << sigma_end << " Pa; largest stress error "
              << stress_error << ", reaction error " << reaction_error
              << "; U = " << U << ", K = " << K << ", W = " << W << ", steps "
              << simulator.get_step() << std::endl;
    deallog << "prescribed velocity: sigma_yy = -E v t / H, sigma_xx = 0 "
               "after every step (1e-10): "
            << yes_no(stress_error < 1e-10) << std::endl;
    deallog << "sigma_yy = -1 Pa at t = 0.1 s: "
            << yes_no(std::abs(sigma_end + 1) < 1e-10) << std::endl;
    deallog << "reaction = sigma_yy V / H of the step's start (1e-10): "
            << yes_no(reaction_error < 1e-10) << std::endl;
    deallog << "platen work W = U + K (1e-3: the volume change within a "
               "step): "
            << yes_no(std::abs(U + K - W) < 1e-3 * (U + K)) << std::endl;
  }



  void
  particle_traction()
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/uniaxial_traction_2d.prm",
                            {"Output/Write particles=false",
                             "Output/Write grid=false",
                             "Output/Write particle table=false",
                             "Output/Progress=false"}));
    const ParticleStore<2> &particles = simulator.get_particles();
    std::vector<double> mean_xx(particles.size()), mean_yy(particles.size());
    unsigned int        n_averaged  = 0;
    double              force_error = 0, largest_swing = 0;
    while (!simulator.finished())
      {
        const double t0 = simulator.get_time();
        simulator.advance();
        // The force of the step: T at its start time on two areas of 0.05.
        const double T = std::min(t0 / 0.5, 1.0);
        force_error =
          std::max(force_error,
                   std::abs(simulator.history_value("traction_force_x") -
                            T * 2 * 0.05));
        if (t0 >= 0.5)
          {
            ++n_averaged;
            for (unsigned int p = 0; p < particles.size(); ++p)
              {
                mean_xx[particles.id[p]] += particles.stress[p][0][0];
                mean_yy[particles.id[p]] += particles.stress[p][1][1];
                largest_swing =
                  std::max(largest_swing,
                           std::abs(
                             particles.stress[p][0][0] -
                             (particles.position[p][0] < 0.2 ? 1 : 0.75)));
              }
          }
      }
    double error_bar = 0, error_end = 0, largest_yy = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double sxx = mean_xx[particles.id[p]] / n_averaged;
        const double syy = mean_yy[particles.id[p]] / n_averaged;
        largest_yy       = std::max(largest_yy, std::abs(syy));
        if (particles.position[p][0] < 0.2)
          error_bar = std::max(error_bar, std::abs(sxx - 1));
        else
          error_end = std::max(error_end, std::abs(sxx - 0.75) / 0.75);
      }
    const auto  &energies = simulator.get_energies();
    const double W        = energies.external_work;
    std::cout << "particle traction: mean sigma_xx error " << error_bar
              << " (cells 1-2), " << error_end
              << " (last cell), largest swing about it " << largest_swing
              << ", largest mean |sigma_yy| " << largest_yy << "; force error "
              << force_error << "; K + U - W = " << energies.total()
              << ", W = " << W << std::endl;
    deallog << "particle traction: the force is T(t) times the two areas "
               "(1e-12): "
            << yes_no(force_error < 1e-12) << std::endl;
    deallog << "mean sigma_xx = T in the bar, 3/4 T in the last cell (1 %): "
            << yes_no(error_bar < 0.01 && error_end < 0.01) << std::endl;
    deallog << "mean sigma_yy = 0 (1e-3 T): " << yes_no(largest_yy < 1e-3)
            << std::endl;
    deallog << "energy balance K + U - W within 1 % of W: "
            << yes_no(W > 0 && std::abs(energies.total()) < 0.01 * W)
            << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  prescribed_velocity();
  particle_traction();
}
