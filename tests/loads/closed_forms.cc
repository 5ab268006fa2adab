// Loads and boundaries against closed forms: CB-Geo's uniaxial benchmarks
// (cb-geo/mpm-benchmarks 2d/uniaxial_stress and 2d/uniaxial_traction,
// rebuilt in prm/benchmarks/) against the closed forms they are made for,
// and an absorbing end against 1D wave theory:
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
//  - the bar pulled by T = 1 Pa in x (ramped over 0.5 s), by a particle
//    traction on its outermost particles and by a boundary traction on the
//    mesh face x = 0.3 (CB-Geo's nodal-force variant): the total force is
//    T(t) times the height, 0.1 m (1e-12); averaged over the 0.5 s of full
//    load, sigma_xx is T in every cell with the face load, and with the
//    particle load T in the two cells between the held end and the loaded
//    particles and 3/4 T in the last cell (its outer node carries
//    S_i(x_p) = 3/4 of the load), within 1 %; sigma_yy = 0 (1e-3 T); the
//    energy balance K + U - W closes to 1 % of W.
//  - a step traction T into a bar (1D) and a pressure on a column in
//    uniaxial strain (2D) with an absorbing end (the dashpots rho c of
//    Lysmer and Kuhlemeyer), at 1.5 L / c: on the half next to the end,
//    where a reflection would have arrived, sigma = T and v = T / (rho c)
//    (2 %), the energy that came back below 2 % of the energy that
//    arrived at the end, the energy balance closes (1 % of K + U); with
//    the end fixed the reflection doubles the stress and stops the
//    material there (5 %) and all the energy comes back (5 %).
//  - a block on a frictional wall of the mesh under gravity at 30 degrees
//    to the wall's normal (CB-Geo's sliding block, the slope in the
//    gravity, ramped up over 0.1 s): with mu = 0.3 it slides with
//    a = g (sin theta - mu cos theta), the rigid block's, within 2 %; with
//    mu = 0.7 > tan theta it stays at rest (its speed below 1 % of free
//    sliding's).
//  - CB-Geo's hydrostatic column with Cundall's local damping: at rest,
//    every particle has settled by rho g (H y - y^2 / 2) / E (0.5 % of the
//    top's, rho g H^2 / 2E) and carries the stress of its cell's centre,
//    -rho g (H - y_c) (1 % of rho g H); undamped, as CB-Geo runs it, the
//    same within 1 % averaged over 20 periods of the column; undamped and
//    started from the geostatic stress sigma_yy = -rho g (H - y) (Initial
//    stress), it stays at rest: its largest speed below 2 % of that of a start
//    without stress, which falls into equilibrium.
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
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



  // The bar pulled by T(t) = min(t / 0.5, 1) Pa in x: by the particle
  // traction on its outermost particles (@p on_particles), where the last
  // cell carries 3/4 T, or on the mesh face x = 0.3, where every cell
  // carries T; @p column: the history column of the applied force.
  void
  pulled_bar(const std::string &file,
             const bool         on_particles,
             const std::string &column)
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/benchmarks/" + file,
                            {"Output/Write particles=false",
                             "Output/Write grid=false",
                             "Output/Write particle table=false",
                             "Output/Progress=false"}));
    const ParticleStore<2> &particles = simulator.get_particles();
    const auto              expected  = [&](const unsigned int p) {
      return on_particles && particles.position[p][0] > 0.2 ? 0.75 : 1.0;
    };
    std::vector<double> mean_xx(particles.size()), mean_yy(particles.size());
    unsigned int        n_averaged  = 0;
    double              force_error = 0, largest_swing = 0;
    while (!simulator.finished())
      {
        const double t0 = simulator.get_time();
        simulator.advance();
        // The force of the step: T at its start time on a height of 0.1
        // (two particle areas of 0.05, or the face).
        const double T = std::min(t0 / 0.5, 1.0);
        force_error =
          std::max(force_error,
                   std::abs(simulator.history_value(column) - T * 0.1));
        if (t0 >= 0.5)
          {
            ++n_averaged;
            for (unsigned int p = 0; p < particles.size(); ++p)
              {
                mean_xx[particles.id[p]] += particles.stress[p][0][0];
                mean_yy[particles.id[p]] += particles.stress[p][1][1];
                largest_swing =
                  std::max(largest_swing,
                           std::abs(particles.stress[p][0][0] - expected(p)));
              }
          }
      }
    double error = 0, largest_yy = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double sxx = mean_xx[particles.id[p]] / n_averaged;
        const double syy = mean_yy[particles.id[p]] / n_averaged;
        largest_yy       = std::max(largest_yy, std::abs(syy));
        error = std::max(error, std::abs(sxx - expected(p)) / expected(p));
      }
    const auto  &energies = simulator.get_energies();
    const double W        = energies.external_work;
    std::cout << file << ": largest error of the mean sigma_xx " << error
              << ", largest swing about it " << largest_swing
              << ", largest mean |sigma_yy| " << largest_yy << "; force error "
              << force_error << "; K + U - W = " << energies.total()
              << ", W = " << W << std::endl;
    deallog << (on_particles ? "particle" : "boundary")
            << " traction: the force is T(t) times the height 0.1 (1e-12): "
            << yes_no(force_error < 1e-12) << std::endl;
    deallog << (on_particles ?
                  "mean sigma_xx = T in the bar, 3/4 T in the last cell "
                  "(1 %): " :
                  "mean sigma_xx = T in every cell (1 %): ")
            << yes_no(error < 0.01) << std::endl;
    deallog << "mean sigma_yy = 0 (1e-3 T): " << yes_no(largest_yy < 1e-3)
            << std::endl;
    deallog << "energy balance K + U - W within 1 % of W: "
            << yes_no(W > 0 && std::abs(energies.total()) < 0.01 * W)
            << std::endl;
  }



  // The step load into the bar (1D) or the column (2D, along y) with an
  // absorbing or (@p fixed: the settings that fix it) a fixed end at 0, at
  // 1.5 L / c: the means of the stress and the velocity along the axis on
  // the half next to that end (behind the reflection, if any), and K + U.
  struct BarState
  {
    double sigma, velocity, energy, balance, work;
  };

  template <int dim>
  BarState
  loaded_bar(const std::string &file, const std::vector<std::string> &fixed)
  {
    std::vector<std::string> settings = {"Output/Write particles=false",
                                         "Output/Write grid=false",
                                         "Output/Write particle table=false",
                                         "Output/Progress=false"};
    settings.insert(settings.end(), fixed.begin(), fixed.end());
    Simulator<dim> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/benchmarks/" + file,
                            settings));
    while (!simulator.finished())
      simulator.advance();
    const ParticleStore<dim> &particles = simulator.get_particles();
    const unsigned int        axis      = dim - 1;
    double                    sigma = 0, velocity = 0, n = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.position[p][axis] < 0.5)
        {
          sigma += particles.stress[p][axis][axis];
          velocity += particles.velocity[p][axis];
          ++n;
        }
    const auto &energies = simulator.get_energies();
    return {sigma / n,
            velocity / n,
            energies.kinetic + energies.strain,
            energies.total(),
            energies.external_work};
  }



  // The bar (1D, pulled by T = 1 Pa, E = 1 MPa) and the column (2D,
  // pressed by 1 Pa, uniaxial strain, M = 1.2 MPa), rho = 1000, L = 1, a
  // width w, run to t = 1.5 L / c: the energy that came back from the end,
  // K + U - T^2 L w / M, against the energy that arrived there,
  // T^2 (c t - L) w / M: none with the dashpots, all with a fixed end.
  template <int dim>
  void
  absorbing_boundary(const std::string              &file,
                     const std::vector<std::string> &fixed_settings,
                     const double                    T,
                     const double                    M,
                     const double                    w,
                     const double                    end_time)
  {
    const double   rho = 1000, L = 1, c = std::sqrt(M / rho);
    const double   v = T / (rho * c), e = T * T * L * w / M;
    const double   arrived       = T * T * (c * end_time - L) * w / M;
    const BarState absorbed      = loaded_bar<dim>(file, {}),
                   fixed         = loaded_bar<dim>(file, fixed_settings);
    const double reflected       = (absorbed.energy - e) / arrived;
    const double fixed_reflected = (fixed.energy - e) / arrived;
    std::cout << file << ": absorbing end: sigma " << absorbed.sigma << ", v "
              << absorbed.velocity << " (1D: " << T << ", " << v
              << "), K + U = " << absorbed.energy << " (T^2 L w / M = " << e
              << "), reflected " << reflected << " of the arrived energy "
              << arrived << ", K + U - W = " << absorbed.balance
              << "; fixed end: sigma " << fixed.sigma << ", v "
              << fixed.velocity << ", K + U = " << fixed.energy
              << ", reflected " << fixed_reflected << std::endl;
    deallog << dim << "D absorbing end: sigma = T and v = T / (rho c) "
            << "behind where the reflection would be (2 %): "
            << yes_no(std::abs(absorbed.sigma - T) < 0.02 * std::abs(T) &&
                      std::abs(absorbed.velocity - v) < 0.02 * std::abs(v))
            << std::endl;
    deallog << "the energy reflected below 2 % of the energy that arrived: "
            << yes_no(std::abs(reflected) < 0.02) << std::endl;
    deallog << "energy balance K + U - W within 1 % of K + U: "
            << yes_no(std::abs(absorbed.balance) < 0.01 * absorbed.energy)
            << std::endl;
    deallog << "fixed end: sigma = 2 T, v = 0 behind the reflection (5 %), "
            << "all the energy reflected (5 %): "
            << yes_no(std::abs(fixed.sigma - 2 * T) < 0.05 * std::abs(T) &&
                      std::abs(fixed.velocity) < 0.05 * std::abs(v) &&
                      std::abs(fixed_reflected - 1) < 0.05)
            << std::endl;
  }



  // The block on the frictional wall with friction coefficient @p mu: the
  // least-squares slope of its mean velocity along the wall from 0.15 s
  // (the gravity ramped up over the first 0.1 s), and the largest |v_x| it
  // reached.
  std::pair<double, double>
  sliding_block(const double mu)
  {
    Simulator<2> simulator(Parameters::read_file(
      SOURCE_DIR "/../../prm/benchmarks/block_on_frictional_wall_2d.prm",
      {"Output/Write particles=false",
       "Output/Write grid=false",
       "Output/Progress=false",
       "Frictional boundary/Friction coefficient=" + std::to_string(mu)}));
    double       n = 0, st = 0, sv = 0, stt = 0, stv = 0, largest = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        const auto  &energies = simulator.get_energies();
        const double t        = simulator.get_time();
        const double v        = energies.momentum[0] / energies.mass;
        largest               = std::max(largest, std::abs(v));
        if (t < 0.15)
          continue;
        n += 1;
        st += t;
        sv += v;
        stt += t * t;
        stv += t * v;
      }
    return {(n * stv - st * sv) / (n * stt - st * st), largest};
  }



  void
  frictional_boundary()
  {
    const double g = 9.81, theta = M_PI / 6, end = 0.5;
    const auto [a_slide, v_slide] = sliding_block(0.3);
    const auto [a_rest, v_rest]   = sliding_block(0.7);
    const double a = g * (std::sin(theta) - 0.3 * std::cos(theta));
    std::cout << "frictional wall: mu = 0.3 a = " << a_slide
              << " m/s^2 (rigid block " << a << "); mu = 0.7: largest |v| "
              << v_rest << " m/s (free sliding would reach "
              << g * std::sin(theta) * end << ")" << std::endl;
    deallog << "frictional wall, mu < tan theta: a = g (sin theta - mu cos "
               "theta) (2 %): "
            << yes_no(std::abs(a_slide - a) < 0.02 * a) << std::endl;
    deallog << "mu > tan theta: at rest (|v| below 1 % of g sin theta t): "
            << yes_no(v_rest < 0.01 * g * std::sin(theta) * end) << std::endl;
  }



  void
  hydrostatic_column()
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/hydrostatic_column_2d.prm",
                            {"Output/Write particles=false",
                             "Output/Write grid=false",
                             "Output/Write particle table=false",
                             "Output/Progress=false"}));
    const double            rho = 1800, g = 9.81, H = 0.1, E = 1e6, h = 0.01;
    const ParticleStore<2> &particles = simulator.get_particles();
    std::vector<double>     start(particles.size());
    for (unsigned int p = 0; p < particles.size(); ++p)
      start[particles.id[p]] = particles.position[p][1];
    while (!simulator.finished())
      simulator.advance();
    const double top              = rho * g * H * H / (2 * E);
    double       settlement_error = 0, stress_error = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double y0 = start[particles.id[p]];
        const double u  = rho * g * (H * y0 - y0 * y0 / 2) / E;
        settlement_error =
          std::max(settlement_error,
                   std::abs(y0 - particles.position[p][1] - u) / top);
        const double centre = (std::floor(y0 / h) + 0.5) * h;
        stress_error        = std::max(stress_error,
                                std::abs(particles.stress[p][1][1] +
                                         rho * g * (H - centre)) /
                                  (rho * g * H));
      }
    const auto &energies = simulator.get_energies();
    std::cout << "hydrostatic column: settlement error " << settlement_error
              << " of rho g H^2 / 2E = " << top << " m; stress error "
              << stress_error << " of rho g H; K = " << energies.kinetic
              << ", U = " << energies.strain << std::endl;
    deallog << "hydrostatic column with damping: the settlement of every "
               "particle rho g (H y - y^2 / 2) / E (0.5 % of the top's): "
            << yes_no(settlement_error < 0.005) << std::endl;
    deallog << "sigma_yy = -rho g (H - y) at the cell centres (1 % of rho g "
               "H): "
            << yes_no(stress_error < 0.01) << std::endl;
  }



  // CB-Geo's run of the hydrostatic column, undamped, from rest without
  // stress: it oscillates about the equilibrium. Averaged over 20 periods
  // of its fundamental mode, 4 H / c = 16.97 ms (the higher modes of a
  // fixed-free column have periods T / 3, T / 5, ...): the settlement and
  // the stress at the cell centres of the damped run.
  void
  hydrostatic_column_undamped()
  {
    const double            rho = 1800, g = 9.81, H = 0.1, E = 1e6, h = 0.01;
    const double            period = 4 * H / std::sqrt(E / rho);
    Simulator<2>            simulator(Parameters::read_file(
      SOURCE_DIR "/../../prm/benchmarks/hydrostatic_column_2d.prm",
      {"Output/Write particles=false",
                  "Output/Write grid=false",
                  "Output/Write particle table=false",
                  "Output/Progress=false",
                  "Local damping/Enabled=false",
                  "Simulation/End time=" + std::to_string(20 * period)}));
    const ParticleStore<2> &particles = simulator.get_particles();
    std::vector<double> start(particles.size()), settlement(particles.size()),
      stress(particles.size());
    for (unsigned int p = 0; p < particles.size(); ++p)
      start[particles.id[p]] = particles.position[p][1];
    double duration = 0;
    while (!simulator.finished())
      {
        const double t0 = simulator.get_time();
        simulator.advance();
        const double dt = simulator.get_time() - t0;
        duration += dt;
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            const unsigned int id = particles.id[p];
            settlement[id] += dt * (start[id] - particles.position[p][1]);
            stress[id] += dt * particles.stress[p][1][1];
          }
      }
    const double top              = rho * g * H * H / (2 * E);
    double       settlement_error = 0, stress_error = 0, top_settlement = 0;
    for (unsigned int id = 0; id < start.size(); ++id)
      {
        const double y0 = start[id];
        const double u  = rho * g * (H * y0 - y0 * y0 / 2) / E;
        top_settlement  = std::max(top_settlement, settlement[id] / duration);
        settlement_error =
          std::max(settlement_error,
                   std::abs(settlement[id] / duration - u) / top);
        const double centre = (std::floor(y0 / h) + 0.5) * h;
        stress_error =
          std::max(stress_error,
                   std::abs(stress[id] / duration + rho * g * (H - centre)) /
                     (rho * g * H));
      }
    std::cout << "hydrostatic column undamped, averaged over " << duration
              << " s: top settlement " << top_settlement << " m (" << top
              << "), settlement error " << settlement_error
              << " of the top's, stress error " << stress_error << " of rho g H"
              << std::endl;
    deallog << "hydrostatic column undamped, time-averaged: the settlement "
               "of every particle (1 % of the top's): "
            << yes_no(settlement_error < 0.01) << std::endl;
    deallog << "sigma_yy at the cell centres (1 % of rho g H): "
            << yes_no(stress_error < 0.01) << std::endl;
  }



  // The hydrostatic column without damping for 0.05 s (three periods),
  // from rest with no stress (it falls into equilibrium) or with the
  // geostatic stress (@p geostatic): the largest particle speed.
  double
  column_speed(const bool geostatic)
  {
    std::vector<std::string> settings = {"Output/Write particles=false",
                                         "Output/Write grid=false",
                                         "Output/Write particle table=false",
                                         "Output/Progress=false",
                                         "Simulation/End time=0.05",
                                         "Local damping/Enabled=false"};
    if (geostatic)
      {
        settings.emplace_back("Initial stress/Enabled=true");
        settings.emplace_back("Stability monitor/Energy loss tolerance=0");
        settings.emplace_back(
          "Initial stress/Stress=0; -1800 * 9.81 * (0.1 - y); 0");
      }
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/hydrostatic_column_2d.prm",
                            settings));
    double largest = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        for (const auto &v : simulator.get_particles().velocity)
          largest = std::max(largest, v.norm());
      }
    return largest;
  }



  void
  initial_stress()
  {
    const double falling = column_speed(false), resting = column_speed(true);
    std::cout << "hydrostatic column undamped: largest speed " << falling
              << " m/s from no stress, " << resting
              << " m/s from the geostatic stress" << std::endl;
    deallog << "initial geostatic stress: the column stays at rest (its "
               "speed below 2 % of the stress-free start's): "
            << yes_no(resting < 0.02 * falling) << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  prescribed_velocity();
  pulled_bar("uniaxial_traction_2d.prm", true, "traction_force_x");
  pulled_bar("uniaxial_traction_boundary_2d.prm", false, "boundary_force_x");
  absorbing_boundary<1>("absorbing_bar_1d.prm",
                        {"Absorbing boundary/Enabled=false",
                         "Boundary conditions/Velocity conditions=0: fixed"},
                        1,
                        1e6,
                        1,
                        0.04743);
  absorbing_boundary<2>("absorbing_column_2d.prm",
                        {"Absorbing boundary/Enabled=false",
                         "Boundary conditions/Velocity conditions=0: slip, "
                         "1: slip, 2: fixed"},
                        -1,
                        1.2e6,
                        0.04,
                        0.0433);
  frictional_boundary();
  hydrostatic_column();
  hydrostatic_column_undamped();
  initial_stress();
}
