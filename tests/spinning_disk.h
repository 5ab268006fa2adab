// The spinning, drifting free disk of prm/benchmarks/spinning_disk_2d.prm
// with extra entries and no output files. Shared by the tests that run it
// with a choice of the algorithm.
#ifndef dcmpm_tests_spinning_disk_h
#define dcmpm_tests_spinning_disk_h

#include <dcmpm/base/parameters.h>

#include <string>
#include <vector>

namespace spinning_disk
{
  using namespace dcmpm;

  inline Parameters
  parameters(std::vector<std::string> settings)
  {
    for (const std::string entry : {"Output/Write particles=false",
                                    "Output/Write grid=false",
                                    "Output/Write particle table=false",
                                    "Output/Progress=false"})
      settings.emplace_back(entry);
    return Parameters::read_file(SOURCE_DIR
                                 "/../../prm/benchmarks/spinning_disk_2d.prm",
                                 settings);
  }
} // namespace spinning_disk

#endif
