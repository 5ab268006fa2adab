// The paper's Example 2 (the main example prm/vibrating_bar_1d.prm) at t = 0:
// the node at x = 0.5 has mass 0.01863675 and the node at x = 0.5125 has
// mass 7.425e-5 (per unit area). By hand: m_p = 0.99 * 2.0 * 0.00625 =
// 0.012375; node 0.5 sees the particles at 0.487575, 0.493825, 0.500075 with
// S = 0.006, 0.506, 0.994 (sum 1.506); node 0.5125 sees only the last one
// with S = 0.006.

#include <dcmpm/simulator/simulator.h>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Parameters parameters =
    Parameters::read_file(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm");
  Simulator<1> simulator(parameters);
  // The node fields of the first step are those of the initial positions.
  simulator.advance();

  const auto &grid  = simulator.get_grid();
  const auto &nodes = simulator.get_nodes();
  double      total = 0;
  for (unsigned int i = 0; i < grid.n_nodes(); ++i)
    {
      total += nodes.mass[i];
      const double x = grid.node_position(i)[0];
      if (std::abs(x - 0.5) < 1e-12 || std::abs(x - 0.5125) < 1e-12 ||
          std::abs(x - 0.525) < 1e-12)
        deallog << "node at x = " << x << ": mass " << nodes.mass[i]
                << ", small: "
                << yes_no(simulator.get_coefficients().is_small(i))
                << std::endl;
    }
  // 81 particles of mass 0.012375.
  deallog << "total node mass " << total
          << " (81 * 0.012375 = " << 81 * 0.012375 << ")" << std::endl;
}
