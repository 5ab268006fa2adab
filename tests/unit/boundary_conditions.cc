// Velocity conditions on the unit square, boundary ids 0 (x = 0) fixed,
// 2 (y = 0) slip, 1 (x = 1) slip, 3 (y = 1) free, applied to u = (1, 2):
//  - nodes on x = 0 (including both corners there) get u = 0;
//  - nodes on y = 0 keep u_x = 1 and get u_y = 0;
//  - nodes on x = 1 keep u_y = 2 and get u_x = 0;
//  - the corner (1, 0) is on two slip faces with normals 90 degrees apart:
//    u = 0;
//  - interior nodes and nodes on y = 1 (x in (0,1)) keep (1, 2).
// On a distorted mesh (interior vertices moved, boundary kept) the same
// holds, since deal.II's face normals of the boundary are unchanged.

#include <dcmpm/boundaries/boundary_conditions.h>
#include <dcmpm/grid/background_grid.h>

#include "../tests.h"

using namespace dcmpm;

void
check(const double distortion)
{
  MeshParameters mesh;
  mesh.lower_corner      = {0, 0};
  mesh.upper_corner      = {1, 1};
  mesh.subdivisions      = {5, 4};
  mesh.random_distortion = distortion;
  const BackgroundGrid<2> grid(mesh, ".", MPI_COMM_WORLD);
  BoundaryParameters      boundary;
  boundary.conditions = {{0, BoundaryType::fixed},
                         {2, BoundaryType::slip},
                         {1, BoundaryType::slip},
                         {3, BoundaryType::free}};
  const BoundaryConditions<2> conditions(grid, boundary);

  std::vector<Tensor<1, 2>> u(grid.n_nodes(), Tensor<1, 2>({1.0, 2.0}));
  conditions.apply(u);
  unsigned int wrong = 0;
  for (unsigned int i = 0; i < grid.n_nodes(); ++i)
    {
      const Point<2> &x = grid.node_position(i);
      Tensor<1, 2>    expected({1.0, 2.0});
      if (std::abs(x[1]) < 1e-12)
        expected[1] = 0;
      if (std::abs(x[0] - 1) < 1e-12)
        expected[0] = 0;
      if (std::abs(x[0]) < 1e-12)
        expected = 0;
      if ((u[i] - expected).norm() > 1e-12)
        ++wrong;
    }
  deallog << (distortion > 0 ? "distorted" : "Cartesian")
          << " mesh: fixed nodes " << conditions.get_fixed_nodes().size()
          << ", nodes with a slip condition " << conditions.n_slip_nodes()
          << ", wrong velocities " << wrong << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  check(0);
  check(0.3);
}
