// Checkpoints of a contact run: the block sliding on the rigid plane of
// prm/contact_inclined_block.prm (Coulomb friction, a rigid field), 40
// steps with a checkpoint every 10. A run resumed from the checkpoint of
// step 20 ends in exactly the state of the uninterrupted one (particles,
// energies, the rigid body's reaction force of the last step): the
// velocity fields are rebuilt from the particles every step, so the
// particles and the body-to-field map are the whole state.

#include <dcmpm/simulator/simulator.h>

#include "../checkpoint_runs.h"
#include "../tests.h"

using namespace dcmpm;


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::string file = SOURCE_DIR "/../../prm/contact_inclined_block.prm";
  const std::vector<std::string> settings = {
    "Simulation/Maximum number of steps=40",
    "Output/Progress=false",
    "Output/Write particles=false",
    "Output/Write grid=false",
    "Checkpoint/Interval (steps)=10"};
  const auto runs =
    checkpoint_runs::run_and_resume<2>(file, settings, "contact");
  const Simulator<2> &reference = *runs.reference;
  Simulator<2>       &resumed   = *runs.resumed;
  deallog << "resumed at step 20: "
          << yes_no(resumed.is_resumed() && resumed.get_step() == 20)
          << std::endl;
  resumed.run();
  const double state =
    checkpoint_runs::particle_difference(reference.get_particles(),
                                         resumed.get_particles());
  const double energy =
    std::abs(reference.get_energies().total() - resumed.get_energies().total());
  const auto rigid_force = [](const Simulator<2> &simulator) {
    return Tensor<1, 2>({simulator.history_value("rigid_force_x"),
                         simulator.history_value("rigid_force_y")});
  };
  const double force = (rigid_force(reference) - rigid_force(resumed)).norm();
  std::cout << "particle difference " << state << ", energy difference "
            << energy << ", force difference " << force << ", force "
            << rigid_force(reference) << std::endl;
  deallog << "the resumed run ends in the same state (exactly): "
          << yes_no(resumed.get_step() == 40 && state == 0 && energy == 0 &&
                    force == 0 && rigid_force(reference).norm() > 0)
          << std::endl;
}
