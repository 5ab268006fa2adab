// Checkpoints in process: a 2D run of 40 steps with 'Interval (steps) = 10'
// leaves OUTPUT/checkpoint (step 30: none is written at the end) and
// OUTPUT/checkpoint-previous (step 20), no checkpoint-new, each with the
// files of checkpoint.h in its manifest and intact. A simulator built with
// 'Resume from' the previous one starts at step 20 and, run to the end,
// gives exactly the particles and energies of the uninterrupted run (the
// same arithmetic serially). Then the newest checkpoint is damaged four
// ways (one byte changed, a file cut short, a file removed, the manifest
// cut short); checkpoint::verify() names each damage and the intact
// previous checkpoint, and a simulator refuses it with InputError. The
// same exact resume with consistent mass (the CG starting values are in the
// checkpoint too), and in 3D (20 steps, resumed from step 10). Resuming
// with other Mesh parameters is refused. A tiny wall-clock interval writes
// a checkpoint after every step.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/output/checkpoint_directory.h>
#include <dcmpm/simulator/simulator.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../checkpoint_runs.h"
#include "../tests.h"

using namespace dcmpm;
namespace fs = std::filesystem;

namespace
{
  const std::string text = R"(
set Dimension = 2
subsection Simulation
  set End time = 0.4
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 8
end
subsection Body 0
  set Region = sphere
  set Center = 0.52, 0.49
  set Radius = 0.25
  set Density = 1000
  set Initial velocity = 0.1 - 2 * (y - 0.49); 2 * (x - 0.52)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Output
  set Directory = results-checkpoint
  set Overwrite = true
  set Progress = false
end
subsection Checkpoint
  set Interval (steps) = 10
end
)";

  std::string
  step_of(const std::string &directory)
  {
    return checkpoint::read_manifest(directory).at("step");
  }

  // The largest difference of positions, velocities and stresses.
  using checkpoint_runs::particle_difference;

  // Resume from step 20 of results-checkpoint@p suffix (in a copy, since
  // the resumed run writes there) and compare the end with @p reference.
  void
  check_resume(const std::string  &label,
               const Simulator<2> &reference,
               const std::string  &settings,
               const std::string  &suffix = "")
  {
    fs::remove_all("results-resumed");
    fs::copy("results-checkpoint" + suffix,
             "results-resumed",
             fs::copy_options::recursive);
    Simulator<2> resumed(
      Parameters::read_string(text + settings +
                              "subsection Checkpoint\n  set Resume from = "
                              "results-resumed/checkpoint-previous\nend\n"));
    deallog << label << ": resumed at step 20: "
            << yes_no(resumed.is_resumed() && resumed.get_step() == 20)
            << std::endl;
    resumed.run();
    const double state =
      particle_difference(reference.get_particles(), resumed.get_particles());
    const double energy = std::abs(reference.get_energies().total() -
                                   resumed.get_energies().total());
    std::cout << label << ": particle difference " << state
              << ", energy difference " << energy << std::endl;
    deallog << label << ": resumed run ends in the same state (exactly): "
            << yes_no(resumed.get_step() == 40 && state == 0 && energy == 0)
            << std::endl;
  }

  // Apply @p damage to a copy of the newest checkpoint, check what
  // verify() says and that a simulator refuses it.
  template <typename Damage>
  void
  check_damage(const std::string &label,
               const std::string &expected,
               const Damage      &damage)
  {
    const std::string copy = "results-checkpoint/checkpoint";
    fs::remove_all("damaged");
    fs::create_directory("damaged");
    fs::copy(copy, "damaged/checkpoint");
    fs::copy("results-checkpoint/checkpoint-previous",
             "damaged/checkpoint-previous");
    damage("damaged/checkpoint");
    const std::string message = checkpoint::verify(
      fs::absolute("damaged/checkpoint").lexically_normal().string());
    std::cout << label << ": " << message << std::endl;
    bool refused = false;
    try
      {
        Simulator<2> simulator(Parameters::read_string(
          text + "subsection Checkpoint\n  set Resume from = "
                 "damaged/checkpoint\nend\n"));
      }
    catch (const InputError &)
      {
        refused = true;
      }
    deallog << label << ": named (" << expected
            << "): " << yes_no(message.find(expected) != std::string::npos)
            << ", previous one offered: "
            << yes_no(message.find("the previous one is intact") !=
                      std::string::npos)
            << ", refused: " << yes_no(refused) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<2> uninterrupted(Parameters::read_string(text));
  uninterrupted.run();
  const std::string latest   = "results-checkpoint/checkpoint";
  const std::string previous = "results-checkpoint/checkpoint-previous";
  deallog << "checkpoint at step 30: " << yes_no(step_of(latest) == "30")
          << ", previous at step 20: " << yes_no(step_of(previous) == "20")
          << ", no checkpoint-new left: "
          << yes_no(!fs::exists("results-checkpoint/checkpoint-new"))
          << std::endl;
  // A serial run saves its mesh as one record per cell (file mesh), not
  // with p4est's save (mesh.info, mesh_variable.data).
  bool all_files = true;
  for (const char *file :
       {"mesh", "state.bin", "parameters.prm", "manifest.txt"})
    all_files = all_files && fs::exists(latest + "/" + file);
  deallog << "files present: " << yes_no(all_files)
          << ", p4est's files absent: "
          << yes_no(!fs::exists(latest + "/mesh.info") &&
                    !fs::exists(latest + "/mesh_variable.data"))
          << ", both intact: "
          << yes_no(checkpoint::verify(latest).empty() &&
                    checkpoint::verify(previous).empty())
          << std::endl;
  deallog << "--resume of the output directory means its checkpoint: "
          << yes_no(checkpoint::locate("results-checkpoint/") ==
                    fs::absolute(latest).lexically_normal().string())
          << std::endl;

  {
    // A wall-clock interval of 6e-5 s: a checkpoint after every step but
    // the last.
    Simulator<2> timed(Parameters::read_string(
      text + "subsection Output\n  set Directory = results-timed\nend\n"
             "subsection Checkpoint\n  set Interval (steps) = 0\n"
             "  set Interval (minutes) = 1e-6\nend\n"));
    timed.run();
    deallog << "wall-clock interval: checkpoints of steps 39 and 38: "
            << yes_no(step_of("results-timed/checkpoint") == "39" &&
                      step_of("results-timed/checkpoint-previous") == "38")
            << std::endl;
  }

  check_resume("lumped mass", uninterrupted, "");
  {
    // Another mesh is refused before p4est is asked to load the saved one.
    std::string message;
    try
      {
        Simulator<2> simulator(Parameters::read_string(
          text + "subsection Mesh\n  set Subdivisions = 9\nend\n"
                 "subsection Checkpoint\n  set Resume from = "
                 "results-checkpoint/checkpoint\nend\n"));
      }
    catch (const InputError &e)
      {
        message = e.what();
      }
    std::cout << "other mesh: " << message << std::endl;
    deallog << "resuming with another mesh refused: "
            << yes_no(message.find("change subsection Mesh") !=
                      std::string::npos)
            << std::endl;
  }
  {
    // The CG starting values travel in the checkpoint too.
    const std::string consistent =
      "subsection Algorithm\n  set Mass matrix = consistent\nend\n"
      "subsection Output\n  set Directory = results-consistent\nend\n";
    Simulator<2> reference(Parameters::read_string(text + consistent));
    reference.run();
    fs::remove_all("results-checkpoint-consistent");
    fs::rename("results-consistent", "results-checkpoint-consistent");
    check_resume("consistent mass", reference, consistent, "-consistent");
  }

  {
    // 3D: p4est's 3D forest (p8est) and 8 vertices per cell.
    const std::string text_3d = R"(
set Dimension = 3
subsection Simulation
  set End time = 0.2
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0, 0
  set Box upper corner = 1, 1, 1
  set Subdivisions = 4
  set Global refinements = 1
end
subsection Body 0
  set Region = sphere
  set Center = 0.52, 0.49, 0.51
  set Radius = 0.25
  set Density = 1000
  set Initial velocity = -2 * (y - 0.49); 2 * (x - 0.52); 0.1
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Output
  set Directory = results-3d
  set Overwrite = true
  set Progress = false
end
subsection Checkpoint
  set Interval (steps) = 5
end
)";
    Simulator<3>      reference(Parameters::read_string(text_3d));
    reference.run();
    fs::remove_all("results-3d-resumed");
    fs::copy("results-3d", "results-3d-resumed", fs::copy_options::recursive);
    Simulator<3>       resumed(Parameters::read_string(
      text_3d + "subsection Checkpoint\n  set Resume from = "
                      "results-3d-resumed/checkpoint-previous\nend\n"));
    const unsigned int start = resumed.get_step();
    resumed.run();
    const double state =
      particle_difference(reference.get_particles(), resumed.get_particles());
    std::cout << "3D: resumed at step " << start << ", particle difference "
              << state << std::endl;
    deallog << "3D: resumed at step 10 ends in the same state (exactly): "
            << yes_no(start == 10 && resumed.get_step() == 20 && state == 0)
            << std::endl;
  }

  check_damage("one byte changed",
               "CRC-32 of state.bin",
               [](const fs::path &d) {
                 std::fstream file(d / "state.bin",
                                   std::ios::in | std::ios::out |
                                     std::ios::binary);
                 file.seekg(20);
                 const char c = file.get();
                 file.seekp(20);
                 file.put(static_cast<char>(c ^ 1));
               });
  check_damage("file cut short", "mesh has", [](const fs::path &d) {
    fs::resize_file(d / "mesh", fs::file_size(d / "mesh") / 2);
  });
  check_damage("file removed",
               "lacks its file parameters.prm",
               [](const fs::path &d) { fs::remove(d / "parameters.prm"); });
  check_damage("manifest cut short",
               "truncated manifest.txt",
               [](const fs::path &d) {
                 fs::resize_file(d / "manifest.txt",
                                 fs::file_size(d / "manifest.txt") - 4);
               });
}
