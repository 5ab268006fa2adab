// The velocity transfers on 2 MPI processes equal the serial run: the
// spinning disk of tests/checkpoint/rotating_disk.prm (a mapped mesh, the
// DCA on, load balancing every 10 steps, so particles and their fields
// migrate) with FLIP blended with PIC (FLIP fraction 0.9) and with APIC
// (the affine velocity C_p, a persistent particle field, moves with its
// particles), and with the stress update orders MUSL (the remapped
// momenta summed over the processes) and USF (P2G's internal force
// replaced by the new stresses', the change summed over the processes),
// 150 steps. Histories (energies, momenta, small nodes) to
// 1e-12 relative, the final particle states to 1e-12.

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();
  const std::vector<std::pair<std::string, std::string>> cases = {
    {"FLIP fraction 0.9", "Algorithm/FLIP fraction=0.9"},
    {"APIC", "Algorithm/Velocity transfer=apic"},
    {"MUSL", "Algorithm/Stress update=musl"},
    {"USF", "Algorithm/Stress update=usf"}};
  for (const auto &[name, setting] : cases)
    {
      const Parameters parameters =
        Parameters::read_file(SOURCE_DIR "/../checkpoint/rotating_disk.prm",
                              {setting,
                               "Simulation/Maximum number of steps=150",
                               "Checkpoint/Interval (steps)=0",
                               "Output/Write particles=false",
                               "Output/Write grid=false",
                               "Output/Write particle table=false"});
      const Run    serial   = run<2>(parameters, MPI_COMM_SELF);
      const Run    parallel = run<2>(parameters, MPI_COMM_WORLD);
      const double history  = history_difference(serial, parallel, 2);
      const double state    = particle_difference(serial, parallel, 1.0);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << name << ": history difference " << history
                  << ", particle difference " << state << ", per process "
                  << parallel.per_process[0] << " "
                  << parallel.per_process.back() << std::endl;
      deallog << name << ": history equals the serial run (1e-12): "
              << yes_no(history < 1e-12) << std::endl;
      deallog << name << ": final particles equal the serial run (1e-12): "
              << yes_no(state < 1e-12) << std::endl;
    }
}
