#ifndef dcmpm_tests_h
#define dcmpm_tests_h

// The project-local part of deal.II's test harness: the test writes what it
// checked to deallog, which goes to the file "output" that the harness
// compares with NAME.output. Measured values go to std::cout (kept in the
// test directory's "stdout" only), so that the expected output holds facts
// from physics or the paper, never a pasted run.

#include <deal.II/base/logstream.h>
#include <deal.II/base/mpi.h>

#include <fstream>
#include <iomanip>
#include <string>

std::ofstream deallogfile;

inline void
initlog()
{
  deallogfile.open("output");
  dealii::deallog.attach(deallogfile, /*print_job_id=*/false);
  dealii::deallog.depth_console(0);
  dealii::deallog << std::setprecision(8);
}

/// For tests run under mpirun: only process 0 writes "output".
inline void
mpi_initlog()
{
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    initlog();
}

/// "yes" or "no", for verdict lines.
inline const char *
yes_no(const bool condition)
{
  return condition ? "yes" : "no";
}

#endif
