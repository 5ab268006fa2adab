// Checkpoints of a run with the gas phase: the paper's Example 2 with 1 %
// air (prm/vibrating_bar_1d_air.prm), 200 steps with a checkpoint every 50.
// A run resumed from the checkpoint of step 100 ends in exactly the state
// of the uninterrupted one: the particles, the energies and the gas's
// history columns (mass, momentum, kinetic energy, pressure extremes,
// largest pressure change) and every node's gas state are equal, so
// gas.bin restores the gas's node state bit for bit.

#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/simulator/simulator.h>

#include "../checkpoint_runs.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::string file = SOURCE_DIR "/../../prm/vibrating_bar_1d_air.prm";
  const std::vector<std::string> settings = {
    "Simulation/Maximum number of steps=200",
    "Output/Progress=false",
    "Output/Write particles=false",
    "Output/Write grid=false",
    "Checkpoint/Interval (steps)=50"};
  const auto runs = checkpoint_runs::run_and_resume<1>(file, settings, "gas");
  const Simulator<1> &reference = *runs.reference;
  Simulator<1>       &resumed   = *runs.resumed;
  deallog << "resumed at step 100: "
          << yes_no(resumed.is_resumed() && resumed.get_step() == 100)
          << std::endl;
  resumed.run();

  const auto &a = reference.get_particles(), &b = resumed.get_particles();
  bool        particles_equal = a.size() == b.size();
  for (unsigned int p = 0; particles_equal && p < a.size(); ++p)
    particles_equal = a.position[p] == b.position[p] &&
                      a.velocity[p] == b.velocity[p] &&
                      a.stress[p] == b.stress[p];
  const auto *gas_a = dynamic_cast<const Multiphase::GasPhase<1> *>(
    reference.get_step_plugins().at(0).get());
  const auto *gas_b = dynamic_cast<const Multiphase::GasPhase<1> *>(
    resumed.get_step_plugins().at(0).get());
  const bool gas_equal =
    gas_a->density() == gas_b->density() &&
    gas_a->material_density() == gas_b->material_density() &&
    gas_a->velocity() == gas_b->velocity();
  const bool history_equal = reference.get_step_record().plugin_values ==
                             resumed.get_step_record().plugin_values;
  std::cout << "largest pressure change at the end "
            << reference.get_step_record().plugin_values.back() << ", energies "
            << reference.get_energies().total() << " "
            << resumed.get_energies().total() << std::endl;
  deallog << "the resumed run ends in the same state (exactly): particles "
          << yes_no(resumed.get_step() == 200 && particles_equal)
          << ", energies "
          << yes_no(reference.get_energies().total() ==
                    resumed.get_energies().total())
          << ", gas nodes " << yes_no(gas_equal) << ", gas history "
          << yes_no(history_equal) << std::endl;
  deallog << "the gas is not at rest (the test can fail): "
          << yes_no(reference.get_step_record().plugin_values.back() > 0)
          << std::endl;
}
