#include <dcmpm/app/application.h>

#include <deal.II/base/mpi.h>

int
main(int argc, char **argv)
{
  // One thread per process: the particle loops are serial and MPI is the
  // way to use more cores.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  return dcmpm::run_application(
    std::vector<std::string>(argv + 1, argv + argc));
}
