// A body translating across the whole domain, through every partition
// boundary, on the test's processes (3): a 2D block moving at (0.1, 1) for
// 2.9 time units up a 10 x 40 mesh of [0, 1] x [0, 4] (29 cells). p4est
// orders the coarse cells row by row, so the partitions are bands across
// the mesh: the block starts in the first process's band and ends in the
// last one's. Load balancing is off, so the partitions stay fixed. The
// particle count is the same at every step (nothing lost or duplicated)
// and the final positions and velocities equal the serial run's (1e-12).

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();

  const Parameters parameters = Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set End time = 2.9
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 4
  set Subdivisions = 10, 40
end
subsection Body 0
  set Region = box
  set Box lower corner = 0.2, 0.05
  set Box upper corner = 0.6, 0.85
  set Density = 1
  set Initial velocity = 0.1; 1
  subsection Linear elastic
    set Young's modulus = 10
    set Poisson's ratio = 0.25
  end
end
subsection Parallel
  set Load balancing interval = 0
end
)");
  const Run        serial     = run<2>(parameters, MPI_COMM_SELF);
  const Run        parallel   = run<2>(parameters, MPI_COMM_WORLD);
  const double     state      = particle_difference(serial, parallel, 1.0);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "particles " << serial.particles.size() << " difference "
              << state << " history " << history_difference(serial, parallel)
              << std::endl;
  deallog << "particle count constant at every step: "
          << yes_no(parallel.count_constant &&
                    parallel.particles.size() == serial.particles.size())
          << std::endl;
  deallog << "final positions and velocities equal the serial run (1e-12): "
          << yes_no(state < 1e-12) << std::endl;
  deallog << "histories equal the serial run (1e-10): "
          << yes_no(history_difference(serial, parallel) < 1e-10) << std::endl;
}
