// The stability monitor against a run that an instability ruins by
// collapse instead of growth: the paper's Example 3
// (prm/paper_example_3_rod.prm) at 1.5 km/s on cells of 1 mm (half the
// case's resolution, for the test's time), at the CFL-0.5 step:
//  - without the DCA the small nodes at the plate's back face and on the
//    axis ruin the stress update: the monitor stops the run before 55 us
//    by a fall of the energy balance, not by growth ("total energy fell",
//    with the strain energy in the message), the strain energy U then far
//    below -K_0 / 2 (U of a body measured from its stress-free state is
//    not negative). With the growth check alone ('Energy loss tolerance =
//    0') the same run reaches 70 us with K + U + W_p - W = -3.8e3 J and U =
//    -2.1e4 J against K_0 = 1.9e4 J (doc/example_3.md): garbage that
//    finished;
//  - with the DCA it reaches 55 us under the default monitor, its balance
//    within -0.2 K_0 (contact and lumped mass dissipate) and U > -0.01 K_0.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct Outcome
  {
    bool        stopped = false;
    std::string message;
    double      time = 0, kinetic_0 = 0, total_0 = 0;
    double      total = 0, strain = 0;
  };

  Outcome
  run(const std::string &algorithm, const std::string &loss_tolerance)
  {
    Simulator<2> simulator(Parameters::read_file(
      SOURCE_DIR "/../../prm/paper_example_3_rod.prm",
      {"Simulation/End time=55e-6",
       "Mesh/Subdivisions=30, 110",
       "Body 0/Initial velocity=0; -1500",
       "Algorithm/Small mass algorithm=" + algorithm,
       "Stability monitor/Energy loss tolerance=" + loss_tolerance,
       "Output/Write particles=false",
       "Output/Write grid=false",
       "Output/Write particle table=false",
       "Output/Progress=false"}));
    Outcome      outcome;
    outcome.kinetic_0 = simulator.get_energies().kinetic;
    outcome.total_0   = simulator.get_energies().total();
    try
      {
        while (!simulator.finished())
          simulator.advance();
      }
    catch (const InstabilityError &error)
      {
        outcome.stopped = true;
        outcome.message = error.what();
      }
    outcome.time   = simulator.get_time();
    outcome.total  = simulator.get_energies().total();
    outcome.strain = simulator.get_energies().strain;
    std::cout << algorithm << ", loss tolerance " << loss_tolerance << ": "
              << (outcome.stopped ? "stopped" : "finished")
              << " at t = " << outcome.time << ", K_0 = " << outcome.kinetic_0
              << ", K + U + W_p - W = " << outcome.total
              << ", U = " << outcome.strain << ' ' << outcome.message
              << std::endl;
    return outcome;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Outcome checked = run("none", "1");
  deallog << "without the DCA, the default monitor stops it before 55 us: "
          << yes_no(checked.stopped && checked.time < 55e-6) << std::endl;
  deallog << "  by a fall of the balance, naming the strain energy: "
          << yes_no(
               checked.message.find("total energy fell") != std::string::npos &&
               checked.message.find("the strain energy") != std::string::npos)
          << std::endl;
  deallog << "  with U below -K_0 / 2: "
          << yes_no(checked.strain < -0.5 * checked.kinetic_0) << std::endl;

  const Outcome dca = run("distribution coefficients", "1");
  deallog << "with the DCA it reaches 55 us: "
          << yes_no(!dca.stopped && dca.time >= 55e-6 * (1 - 1e-12))
          << std::endl;
  deallog << "  balance within -0.2 K_0, U above -0.01 K_0: "
          << yes_no(dca.total - dca.total_0 > -0.2 * dca.kinetic_0 &&
                    dca.strain > -0.01 * dca.kinetic_0)
          << std::endl;
}
