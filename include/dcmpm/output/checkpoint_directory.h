#ifndef dcmpm_output_checkpoint_directory_h
#define dcmpm_output_checkpoint_directory_h

#include <map>
#include <string>
#include <vector>

namespace dcmpm
{
  /**
   * The checkpoint directory and its files (what of the simulator goes
   * into it: Simulator::write_checkpoint() and Simulator::load_checkpoint()
   * in source/simulator/simulator_checkpoint.cc).
   *
   * A checkpoint is a directory that holds
   *  - `mesh`, `mesh.info`, `mesh_variable.data`: p4est's save of the mesh
   *    (parallel::distributed::Triangulation::save()) with the vertices and
   *    the particles of every cell attached, so that a run saved on N
   *    processes continues on M; for a serial mesh (one process, or 1D)
   *    `mesh` holds one record per cell instead, which M processes read by
   *    CellId (BackgroundGrid::load());
   *  - `state.bin`: the time loop's state (time, step, work, cumulative
   *    dissipation, monitor, output series, ...) as a Boost binary archive;
   *  - `parameters.prm`: every parameter of the run;
   *  - `manifest.txt`, written last: the format, dimension, number of
   *    processes, step, time and input directory, and the size and CRC-32
   *    of every other file, so that a damaged checkpoint is recognised
   *    before anything is read from it.
   *
   * It is written as OUTPUT/checkpoint-new; only when that is complete does
   * OUTPUT/checkpoint become OUTPUT/checkpoint-previous and checkpoint-new
   * become OUTPUT/checkpoint. A run stopped at any moment, even while
   * writing, leaves at least one complete checkpoint.
   */
  namespace checkpoint
  {
    /// OUTPUT/checkpoint: the newest complete checkpoint.
    std::string
    latest_directory(const std::string &output_directory);

    /// OUTPUT/checkpoint-previous: the one before it.
    std::string
    previous_directory(const std::string &output_directory);

    /// OUTPUT/checkpoint-new: the one being written.
    std::string
    new_directory(const std::string &output_directory);

    /**
     * The checkpoint directory that `dcmpm --resume ARGUMENT` means:
     * ARGUMENT itself if it holds a manifest, else ARGUMENT/checkpoint (an
     * output directory). Absolute.
     */
    std::string
    locate(const std::string &argument);

    /**
     * Check @p directory against its manifest: every file there, with the
     * recorded size and CRC-32. Returns an empty string for an intact
     * checkpoint, else a one-line message that names the damage and, if
     * there is one, the previous checkpoint to resume from instead. With
     * @p only, the CRC and size of that file alone are checked (the
     * manifest still has to be complete and list every file).
     */
    std::string
    verify(const std::string &directory, const std::string &only = "");

    /// The key-value lines of the manifest of @p directory (not the files).
    std::map<std::string, std::string>
    read_manifest(const std::string &directory);

    /**
     * Finish the checkpoint in new_directory(@p output_directory): write
     * its manifest with the entries of @p info, flush every file to disk
     * and rotate the directories as described above. Called on one
     * process. Returns an error message, empty on success.
     */
    std::string
    commit(const std::string                        &output_directory,
           const std::map<std::string, std::string> &info);

    /**
     * While an object of this class lives, SIGINT and SIGTERM only set a
     * flag (received()) that the time loop polls after each step; a second
     * signal ends the process at once, and so does a watchdog (SIGALRM)
     * @p grace_period seconds after the first unless acknowledge() was
     * called by then (0: no watchdog). Exit code 128 + the signal number
     * either way. The previous handlers come back when it is destroyed.
     */
    class SignalHandlers
    {
    public:
      explicit SignalHandlers(const unsigned int grace_period = 0);
      ~SignalHandlers();
      SignalHandlers(const SignalHandlers &) = delete;
      SignalHandlers &
      operator=(const SignalHandlers &) = delete;

      /// The first signal received, 0 if none.
      static int
      received();

      /// The time loop has seen the signal and is writing its checkpoint:
      /// stop the watchdog.
      static void
      acknowledge();
    };

    /// "SIGINT", "SIGTERM" or "signal N".
    std::string
    signal_name(const int signal_number);

    /// The lines of subsection @p name (not nested) of the ShortPRM text
    /// @p prm: what a resumed run compares with the saved parameters.
    std::vector<std::string>
    subsection_lines(const std::string &prm, const std::string &name);
  } // namespace checkpoint
} // namespace dcmpm

#endif
