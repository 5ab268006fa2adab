// The shape functions whose supports reach beyond the particle's cell on 2
// MPI processes equal the serial run: the spinning disk of
// tests/checkpoint/rotating_disk.prm on its mesh unmapped (a uniform box
// of 20 x 20 cells: GIMP and the B-splines need one), the DCA on, load
// balancing every 10 steps (particles migrate, the node numbering and the
// lattice's local node numbers change), 150 steps, with uGIMP, quadratic
// and cubic B-splines, and with CPDI and CPDI2 (its corners migrate with
// their particles) on the mapped (curvilinear) mesh of the .prm, whose
// domain corners are found in the ghost cells: a
// particle next to the partition boundary has
// nodes in the neighbouring process's cells, whose sums the P2G exchange
// adds. Histories (energies, momenta, small nodes) to 1e-12 relative, the
// final particle states to 1e-12.

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();
  for (const std::string functions :
       {"gimp", "quadratic b-spline", "cubic b-spline", "cpdi", "cpdi2"})
    {
      std::vector<std::string> settings = {
        "Algorithm/Shape functions=" + functions,
        "Simulation/Maximum number of steps=150",
        "Checkpoint/Interval (steps)=0",
        "Output/Write particles=false",
        "Output/Write grid=false",
        "Output/Write particle table=false"};
      // The lattice functions need the box; CPDI runs on the mapped mesh.
      if (functions.find("cpdi") == std::string::npos)
        settings.push_back("Mesh/Transformation=x; y");
      const Parameters parameters =
        Parameters::read_file(SOURCE_DIR "/../checkpoint/rotating_disk.prm",
                              settings);
      const Run    serial   = run<2>(parameters, MPI_COMM_SELF);
      const Run    parallel = run<2>(parameters, MPI_COMM_WORLD);
      const double history  = history_difference(serial, parallel, 2);
      const double state    = particle_difference(serial, parallel, 1.0);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << functions << ": history difference " << history
                  << ", particle difference " << state << ", per process "
                  << parallel.per_process[0] << " "
                  << parallel.per_process.back() << std::endl;
      deallog << functions << ": history equals the serial run (1e-12): "
              << yes_no(history < 1e-12) << std::endl;
      deallog << functions << ": final particles equal the serial run (1e-12): "
              << yes_no(state < 1e-12) << std::endl;
    }
}
