// Load balancing by particle count on the test's processes (2): a block
// starts at the lower end of a 10 x 40 mesh of [0, 1] x [0, 4], where
// p4est's partition by cells (bands of rows) gives it to one process, and
// moves up to the other end. With
// 'Load balancing interval = 20' the mesh is repartitioned with cell
// weights from the particle counts before every 21st step (the run ends
// one step after the last repartition): then the per-process particle
// counts differ by less than 20 %, where without balancing one process
// holds most of them; the physics is unchanged (the history and the final
// particles equal the serial run's).

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();

  const std::string text      = R"(
set Dimension = 2
subsection Simulation
  set End time = 2.01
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
  set Box upper corner = 0.8, 1.45
  set Density = 1
  set Initial velocity = 0; 1.2
  subsection Linear elastic
    set Young's modulus = 10
    set Poisson's ratio = 0.25
  end
end
)";
  const auto        imbalance = [](const Run &r) {
    const auto [low, high] =
      std::minmax_element(r.per_process.begin(), r.per_process.end());
    return double(*high - *low) / *high;
  };
  const Parameters balanced = Parameters::read_string(
    text + "subsection Parallel\n  set Load balancing interval = 20\nend\n");
  const Parameters fixed = Parameters::read_string(
    text + "subsection Parallel\n  set Load balancing interval = 0\nend\n");
  const Run serial       = run<2>(balanced, MPI_COMM_SELF);
  const Run with_balance = run<2>(balanced, MPI_COMM_WORLD);
  const Run without      = run<2>(fixed, MPI_COMM_WORLD);
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::cout << "imbalance with " << imbalance(with_balance) << " without "
              << imbalance(without) << " history "
              << history_difference(serial, with_balance) << std::endl;
  deallog << "balanced: per-process particle counts differ by < 20 %: "
          << yes_no(imbalance(with_balance) < 0.2) << std::endl;
  deallog << "unbalanced: they differ by more than 50 %: "
          << yes_no(imbalance(without) > 0.5) << std::endl;
  deallog << "balanced: history and final particles equal the serial run: "
          << yes_no(history_difference(serial, with_balance) < 1e-10 &&
                    particle_difference(serial, with_balance, 1.0) < 1e-12)
          << std::endl;
}
