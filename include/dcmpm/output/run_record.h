#ifndef dcmpm_output_run_record_h
#define dcmpm_output_run_record_h

#include <dcmpm/base/parameters.h>

#include <string>
#include <utility>
#include <vector>

#include <mpi.h>

namespace dcmpm
{
  /**
   * What an output directory records about the runs that wrote it, so that
   * a result can be traced to its input and its build and repeated:
   *  - `parameters.prm`: every entry with the value used, defaults included
   *    (ParameterHandler's ShortPRM, `Input directory` as an absolute
   *    path); `dcmpm parameters.prm --set 'Output/Directory=...'` repeats
   *    the run;
   *  - `run.json`: one record per start of the run (a run resumed from a
   *    checkpoint adds one): the command line, the working directory,
   *    dcmpm's version and git revision, deal.II's version, the number of
   *    MPI processes, the host, the plugin libraries loaded, the start and
   *    end times (local time, ISO 8601), how the run ended (`running`
   *    while it runs, `finished`, or the error that stopped it) with the
   *    last step, time and wall time.
   * Only process 0 writes; both files are rewritten whole (written to a
   * temporary name and renamed), so that a reader never sees half a file.
   */
  class RunRecord
  {
  public:
    /**
     * Write parameters.prm and add a `running` record to run.json (the
     * records of earlier starts are kept when @p resumed, else replaced).
     */
    RunRecord(const Parameters &parameters,
              const MPI_Comm    communicator,
              const bool        resumed);

    /**
     * Complete this start's record: @p status ("finished", or the error's
     * message), the step and time reached, the wall time of this start.
     */
    void
    finish(const std::string &status,
           const unsigned int step,
           const double       time,
           const double       wall_time);

  private:
    /// Rewrite run.json with the current record as its last one.
    void
    write() const;

    /// One record: (key, value) pairs in the order written.
    using Record = std::vector<std::pair<std::string, std::string>>;

    const std::string directory;
    const bool        root;
    /// The records of earlier starts, kept from run.json when resuming.
    std::vector<Record> earlier;
    /// This start's record.
    Record current;
  };

  /// "dcmpm VERSION (git REVISION), deal.II VERSION": `dcmpm --version`.
  std::string
  version_text();
} // namespace dcmpm

#endif
