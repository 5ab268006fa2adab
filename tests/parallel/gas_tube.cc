// The Eulerian gas (Multiphase::GasDynamics) on 2 processes equals the
// serial run: Sod's shock tube along the diagonal of a 2D box (24 x 24
// cells, walls, 60 steps of a fixed size; orders 1 and 2), run on
// MPI_COMM_SELF on every process and on MPI_COMM_WORLD; compared: the
// totals (mass, momentum, energy) and the state of every node, found by
// its position.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/multiphase/gas_dynamics.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  using Gas = Multiphase::GasDynamics<2>;

  struct Result
  {
    std::array<double, 4>                       totals;
    std::map<std::pair<long, long>, Gas::State> nodes; // owned nodes
  };

  Result
  run(const MPI_Comm communicator, const unsigned int order)
  {
    MeshParameters mesh;
    mesh.lower_corner.assign(2, 0.0);
    mesh.upper_corner.assign(2, 1.0);
    mesh.subdivisions.assign(2, 24);
    const BackgroundGrid<2>       grid(mesh, ".", communicator);
    const Multiphase::DualMesh<2> dual(grid);
    Gas                           gas(grid, dual, 1.4, {}, order);
    gas.set_state([](const Point<2> &x) {
      Gas::State w;
      w.density  = (x[0] + x[1] < 1 ? 1.0 : 0.125);
      w.pressure = (x[0] + x[1] < 1 ? 1.0 : 0.1);
      return w;
    });
    for (unsigned int step = 0; step < 60; ++step)
      gas.advance(2e-3);
    Result result;
    result.totals = gas.totals();
    for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
      {
        const Point<2> x = grid.node_position(i);
        result.nodes[{std::lround(x[0] * 24), std::lround(x[1] * 24)}] =
          gas.state(i);
      }
    return result;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();

  for (const unsigned int order : {1u, 2u})
    {
      const Result serial   = run(MPI_COMM_SELF, order);
      const Result parallel = run(MPI_COMM_WORLD, order);

      double totals = 0;
      for (unsigned int k = 0; k < 4; ++k)
        totals = std::max(totals,
                          std::abs(serial.totals[k] - parallel.totals[k]) /
                            std::max(1.0, std::abs(serial.totals[k])));
      double       nodes   = 0;
      unsigned int n_found = 0;
      for (const auto &[key, w] : parallel.nodes)
        {
          const auto found = serial.nodes.find(key);
          if (found == serial.nodes.end())
            continue;
          ++n_found;
          nodes = std::max({nodes,
                            std::abs(w.density - found->second.density),
                            (w.velocity - found->second.velocity).norm(),
                            std::abs(w.pressure - found->second.pressure)});
        }
      totals  = Utilities::MPI::max(totals, MPI_COMM_WORLD);
      nodes   = Utilities::MPI::max(nodes, MPI_COMM_WORLD);
      n_found = Utilities::MPI::sum(n_found, MPI_COMM_WORLD);
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "order " << order << ": totals differ by " << totals
                  << ", nodes by " << nodes << std::endl;
      deallog << "order " << order
              << ": every node owned once: " << yes_no(n_found == 25 * 25)
              << std::endl;
      deallog
        << "order " << order
        << ": totals and every node's state equal the serial run (1e-13): "
        << yes_no(totals < 1e-13 && nodes < 1e-13) << std::endl;
    }
}
