#ifndef dcmpm_tests_checkpoint_runs_h
#define dcmpm_tests_checkpoint_runs_h
// What the checkpoint tests share: a run with checkpoints, the same run
// resumed from one of its checkpoints, and the difference of their
// particles.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace checkpoint_runs
{
  using namespace dcmpm;

  /// The largest difference of position, velocity and stress between two
  /// runs' particles (1e300 if their numbers differ).
  template <int dim>
  double
  particle_difference(const ParticleStore<dim> &a, const ParticleStore<dim> &b)
  {
    if (a.size() != b.size())
      return 1e300;
    double largest = 0;
    for (unsigned int p = 0; p < a.size(); ++p)
      largest = std::max({largest,
                          a.position[p].distance(b.position[p]),
                          (a.velocity[p] - b.velocity[p]).norm(),
                          (a.stress[p] - b.stress[p]).norm()});
    return largest;
  }

  /// A run to its end and the same run resumed (not yet run).
  template <int dim>
  struct ReferenceAndResumed
  {
    std::unique_ptr<Simulator<dim>> reference, resumed;
  };

  /**
   * Run @p file with @p settings (which must write checkpoints) into
   * results-@p name, then set up the same run resumed from its
   * checkpoint-previous in a copy, results-resumed (the resumed run writes
   * into the directory of its checkpoint). The caller checks where it
   * resumed and runs it.
   */
  template <int dim>
  ReferenceAndResumed<dim>
  run_and_resume(const std::string              &file,
                 const std::vector<std::string> &settings,
                 const std::string              &name)
  {
    namespace fs                   = std::filesystem;
    const std::string directory    = fs::absolute("results-" + name).string();
    std::vector<std::string> first = settings;
    first.push_back("Output/Directory=" + directory);
    first.push_back("Output/Overwrite=true");
    ReferenceAndResumed<dim> runs;
    runs.reference =
      std::make_unique<Simulator<dim>>(Parameters::read_file(file, first));
    runs.reference->run();

    fs::remove_all("results-resumed");
    fs::copy(directory, "results-resumed", fs::copy_options::recursive);
    std::vector<std::string> resume = first;
    resume.push_back("Output/Directory=" +
                     fs::absolute("results-resumed").string());
    resume.push_back(
      "Checkpoint/Resume from=" +
      fs::absolute("results-resumed/checkpoint-previous").string());
    runs.resumed =
      std::make_unique<Simulator<dim>>(Parameters::read_file(file, resume));
    return runs;
  }
} // namespace checkpoint_runs

#endif
