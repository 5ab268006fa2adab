// The paper's Example 2 with its 1 % air (prm/vibrating_bar_1d_air.prm):
// the vibrating bar, fixed at x = 0, whose last particle lies 7.4e-5 of a
// cell past a node, its points filling 0.99 of their region, air in the
// rest and beyond the bar, walls at both ends, to t = 20 us:
//  - with the DCA at the paper's step 3.0e-8 s: the run is stable; the
//    bar's node masses are the vacuum run's (the paper: 7.43e-5 g at node
//    42, x = 0.5125 cm, against 0.0186 g at node 41); the tip displacement
//    follows the vacuum run's (prm/vibrating_bar_1d.prm) to 0.5 % of the
//    amplitude (the air's pressure on the bar is 1e-5 of the bar's stress
//    amplitude), its period (between downward zero crossings) is the
//    vacuum run's to 0.5 % and the wave equation's 4 L / c = 9.0015 us to
//    1 %; the gas mass is exact (walls);
//  - without the DCA: 3.0e-9 s stable, 3.2e-9 s unstable (the paper's
//    numbers), and 3.0e-8 s unstable.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/simulator/simulator.h>

#include <array>
#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // The node masses at x = 0.5 and 0.5125 after the first step's P2G.
  std::array<double, 2> masses;

  // The time between the first two downward zero crossings of @p tip
  // (one value per step of @p dt), interpolated linearly.
  double
  period(const std::vector<double> &tip, const double dt)
  {
    std::vector<double> crossings;
    for (unsigned int k = 1; k < tip.size(); ++k)
      if (tip[k - 1] > 0 && tip[k] <= 0)
        crossings.push_back(dt * (k + tip[k - 1] / (tip[k - 1] - tip[k])));
    return crossings.size() >= 2 ? crossings[1] - crossings[0] : 0.0;
  }

  // The tip displacement at every step; empty if the run went unstable.
  std::vector<double>
  run(const std::string              &file,
      const std::vector<std::string> &overrides,
      const bool                      check_mass = false)
  {
    std::vector<std::string> all = {"Output/Progress=false"};
    all.insert(all.end(), overrides.begin(), overrides.end());
    Simulator<1> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/" + file, all));
    std::vector<double> tip;
    double              gas_mass0 = -1, worst_mass = 0;
    try
      {
        while (!simulator.finished())
          {
            simulator.advance();
            tip.push_back(simulator.get_step_record().probe_displacement[0]);
            if (simulator.get_step() == 1)
              for (unsigned int i = 0; i < simulator.get_grid().n_nodes(); ++i)
                for (unsigned int k = 0; k < 2; ++k)
                  if (std::abs(simulator.get_grid().node_position(i)[0] -
                               (0.5 + 0.0125 * k)) < 1e-9)
                    masses[k] = simulator.get_nodes().mass[i];
            if (!simulator.get_step_plugins().empty())
              {
                // The history's gas_mass: sum_i rho_g,i V_i.
                const double mass =
                  simulator.get_step_record().plugin_values.at(0);
                if (gas_mass0 < 0)
                  gas_mass0 = mass;
                worst_mass =
                  std::max(worst_mass, std::abs(mass - gas_mass0) / gas_mass0);
              }
          }
      }
    catch (const InstabilityError &)
      {
        return {};
      }
    if (check_mass)
      {
        std::cout << file << ": largest relative change of the gas mass "
                  << worst_mass << std::endl;
        deallog << "gas mass exact (1e-12): " << yes_no(worst_mass < 1e-12)
                << std::endl;
      }
    return tip;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const std::vector<double>   vacuum        = run("vibrating_bar_1d.prm", {});
  const std::array<double, 2> vacuum_masses = masses;
  const std::vector<double>   air = run("vibrating_bar_1d_air.prm", {}, true);
  const std::array<double, 2> air_masses    = masses;
  const double                period_vacuum = period(vacuum, 3e-8),
               period_air                   = period(air, 3e-8);
  std::cout << "node masses at x = 0.5, 0.5125: vacuum " << vacuum_masses[0]
            << ", " << vacuum_masses[1] << ", air " << air_masses[0] << ", "
            << air_masses[1] << "; period vacuum " << period_vacuum << ", air "
            << period_air << std::endl;
  deallog << "node masses as in vacuum, 7.43e-5 g next to 0.0186 g (0.5 %): "
          << yes_no(air_masses == vacuum_masses &&
                    std::abs(air_masses[1] / 7.43e-5 - 1) < 5e-3 &&
                    std::abs(air_masses[0] / 0.0186 - 1) < 5e-3)
          << std::endl;
  deallog << "period as in vacuum (0.5 %) and 4 L / c = 9.0015 us (1 %): "
          << yes_no(std::abs(period_air / period_vacuum - 1) < 5e-3 &&
                    std::abs(period_air / 9.0015e-6 - 1) < 1e-2)
          << std::endl;
  double amplitude = 0, difference = 0;
  for (unsigned int k = 0; k < vacuum.size() && k < air.size(); ++k)
    {
      amplitude  = std::max(amplitude, std::abs(vacuum[k]));
      difference = std::max(difference, std::abs(air[k] - vacuum[k]));
    }
  std::cout << "tip amplitude in vacuum " << amplitude
            << ", largest difference in air " << difference << std::endl;
  deallog << "with the DCA at 3.0e-8 s in air: stable to 20 us: "
          << yes_no(air.size() == vacuum.size() && !air.empty()) << std::endl;
  deallog << "tip displacement as in vacuum (0.5 % of the amplitude): "
          << yes_no(difference < 5e-3 * amplitude) << std::endl;
  for (const std::string dt : {"3.0e-9", "3.2e-9", "3.0e-8"})
    deallog << "without the DCA at " << dt << " s: "
            << (run("vibrating_bar_1d_air.prm",
                    {"Algorithm/Small mass algorithm=none",
                     "Simulation/Time step=" + dt})
                    .empty() ?
                  "unstable" :
                  "stable")
            << std::endl;
}
