#ifndef dcmpm_app_application_h
#define dcmpm_app_application_h

#include <string>
#include <vector>

namespace dcmpm
{
  /**
   * The dcmpm command line: `dcmpm case.prm`, `dcmpm --print-parameters`,
   * `dcmpm --help`. Errors are printed as one line on stderr; the return
   * value is one of ExitCode. MPI must be initialised by the caller.
   */
  int
  run_application(const std::vector<std::string> &arguments);
} // namespace dcmpm

#endif
