// The stress update orders of 'Algorithm/Stress update' against the
// paper's USL: MUSL (Sulsky, Zhou and Schreyer 1995: after G2P the
// particles' momenta are mapped to the nodes again and the stress update
// reads those velocities) and USF (Bardenhagen 2002: the stresses are
// updated right after P2G from u_i = p_i / m_i, and the step's internal
// force comes from the new stresses); with the DCA both read the
// velocities weighted by C (eq. 29). For each:
//  - the paper's Example 2 bar (prm/vibrating_bar_1d.prm, its small-mass
//    node at x = 0.5125) at dt = 3.0e-8 with the DCA: stable for 20 us, the
//    last particle's period within 1 % of 4 L / c and its amplitude within
//    3 % of the wave-equation solution, as with USL; the tip displacements
//    differ from USL's (the option acts) by less than 2 % of the amplitude
//    with MUSL, 6 % with USF: USF's first force already reads the stress
//    of the initial velocity, USL's the zero initial stress, and these
//    first-order start-ups offset the oscillation's centre by about
//    omega dt / 2 of the amplitude each (omega dt = 0.021 here), in
//    opposite directions (measured: USL's peaks +5.88e-5 / -5.74e-5 cm,
//    USF's +5.73e-5 / -5.88e-5 on the bar without a small node); the
//    periods between like zero crossings agree to 0.02 %;
//  - the same bar without the DCA at the same step, where USL is unstable
//    (tests/unit/bar_without_dca): stable with MUSL and USF, the period
//    within 1 % and the amplitude within 3 %: the velocities the stress
//    update reads are weighted averages of particle velocities, bounded
//    at the small node, and G2P's increment there, S_l (u_l^L - u_l^n), is
//    bounded because S_l is as small as m_l;
//  - CB-Geo's hydrostatic column damped to rest: the settlement of every
//    particle within 0.5 % of rho g H^2 / 2E and the cell-centre stress
//    within 1 % of rho g H (the order changes nothing at rest);
//  - momentum: a free elastic disk spinning and drifting, 300 steps: the
//    linear momentum stays m v0 to 1e-12 of it (the orders touch the
//    stresses only).
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "../bar_wave.h"
#include "../hydrostatic_column.h"
#include "../spinning_disk.h"
#include "../tests.h"

using namespace dcmpm;

namespace
{
  bar::Record
  bar_run(const std::string &order, bool &reached_end)
  {
    Simulator<1>      simulator(Parameters::read_file(
      SOURCE_DIR "/../../prm/vibrating_bar_1d.prm",
      {"Algorithm/Stress update=" + order, "Output/Progress=false"}));
    const bar::Record record = bar::run_and_record(simulator, 80);
    reached_end              = simulator.get_time() >= 2e-5;
    return record;
  }
  void
  check(const std::string &order, const bar::Record &usl, const bool usl_end)
  {
    const std::string name       = order == "musl" ? "MUSL" : "USF";
    bool              end        = false;
    const bar::Record with_dca   = bar_run(order, end);
    double            difference = 0;
    for (unsigned int k = 0;
         k < std::min(usl.displacements.size(), with_dca.displacements.size());
         ++k)
      difference =
        std::max(difference,
                 std::abs(usl.displacements[k] - with_dca.displacements[k]));
    difference /= bar::amplitude();
    std::cout << "bar, " << name << ": period " << with_dca.measured_period()
              << ", amplitude " << with_dca.measured_amplitude()
              << "; USL: period " << usl.measured_period() << ", amplitude "
              << usl.measured_amplitude() << "; largest tip difference "
              << difference << " of the amplitude" << std::endl;
    const auto matches = [](const bar::Record &r) {
      return std::abs(r.measured_period() / bar::period() - 1) < 0.01 &&
             std::abs(r.measured_amplitude() / bar::amplitude() - 1) < 0.03;
    };
    deallog << "bar with the DCA, " << name
            << ": stable to 20 us, period within 1 %, amplitude within 3 %: "
            << yes_no(end && matches(with_dca)) << std::endl;
    const double tolerance = order == "musl" ? 0.02 : 0.06;
    deallog << name << "'s tip differs from USL's, by less than "
            << (order == "musl" ? "2" : "6") << " % of the amplitude: "
            << yes_no(usl_end && difference > 0 && difference < tolerance)
            << std::endl;

    // Without the DCA: USL is unstable at this step (tests/unit/
    // bar_without_dca).
    bool              none_end = false;
    const bar::Record none     = [&]() {
      Simulator<1> simulator(
        Parameters::read_file(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm",
                              {"Algorithm/Stress update=" + order,
                               "Algorithm/Small mass algorithm=none",
                               "Output/Progress=false"}));
      const bar::Record record = bar::run_and_record(simulator, 80);
      none_end                 = simulator.get_time() >= 2e-5;
      return record;
    }();
    std::cout << "bar without the DCA, " << name << ": period "
              << none.measured_period() << ", amplitude "
              << none.measured_amplitude() << std::endl;
    deallog << "bar without the DCA, " << name
            << ": stable to 20 us at dt = 3.0e-8, period within 1 %, "
               "amplitude within 3 %: "
            << yes_no(none_end && matches(none)) << std::endl;

    const hydrostatic_column::Errors column =
      hydrostatic_column::run({"Algorithm/Stress update=" + order});
    std::cout << "hydrostatic column, " << name << ": settlement "
              << column.settlement << ", cell-centre stress "
              << column.cell_centre_stress << std::endl;
    deallog << "hydrostatic column, " << name
            << ": settlement within 0.5 %, cell-centre stress within 1 %: "
            << yes_no(column.settlement < 0.005 &&
                      column.cell_centre_stress < 0.01)
            << std::endl;

    Simulator<2> simulator(
      spinning_disk::parameters({"Simulation/CFL number=0.2",
                                 "Simulation/Maximum number of steps=300",
                                 "Algorithm/Stress update=" + order}));
    const auto        &energies = simulator.get_energies();
    const Tensor<1, 2> p0       = energies.momentum;
    double             error    = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        error = std::max(error, (energies.momentum - p0).norm() / p0.norm());
      }
    std::cout << "disk, " << name << ": momentum error " << error << " after "
              << simulator.get_step() << " steps" << std::endl;
    deallog << "free disk, " << name << ": linear momentum to 1e-12: "
            << yes_no(error < 1e-12 && simulator.get_step() == 300)
            << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  bool              usl_end = false;
  const bar::Record usl     = bar_run("usl", usl_end);
  for (const std::string order : {"musl", "usf"})
    check(order, usl, usl_end);
}
