// A Gmsh mesh (tests/data/four_quads.msh: four straight-sided, non-Cartesian
// quadrilaterals, physical tags 1 bottom, 2 right, 3 top, 4 left) read
// through deal.II's GridIn and refined once. The polygon's area by the
// shoelace formula is 4.18; filling the whole mesh with particles gives that
// total volume exactly, since the Jacobian determinant of a bilinear cell is
// linear in the reference coordinates and the sub-cell midpoint rule
// integrates it exactly. A fixed condition on tag 1 fixes the 5 nodes of the
// refined bottom edge.

#include <dcmpm/simulator/simulator.h>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Parameters parameters = Parameters::read_string(
    R"(
set Dimension = 2
subsection Mesh
  set Type = gmsh
  set Gmsh file = four_quads.msh
  set Global refinements = 1
end
subsection Boundary conditions
  set Velocity conditions = 1: fixed, 3: slip
end
subsection Body 0
  set Region = expression
  set Region expression = 1
  set Particles per cell per direction = 3
end
)",
    SOURCE_DIR "/../data");
  Simulator<2> simulator(parameters);
  const auto  &grid   = simulator.get_grid();
  double       volume = 0;
  for (const double v : simulator.get_particles().volume)
    volume += v;
  unsigned int fixed = 0;
  {
    BoundaryParameters only_bottom;
    only_bottom.conditions = {{1, BoundaryType::fixed}};
    fixed = BoundaryConditions<2>(grid, only_bottom).get_fixed_nodes().size();
  }
  deallog << "cells " << grid.n_cells() << ", nodes " << grid.n_nodes()
          << ", all cells Cartesian: " << yes_no(grid.all_cells_cartesian())
          << std::endl;
  deallog << "particles " << simulator.get_particles().size()
          << ", total volume " << volume << " (shoelace area 4.18)"
          << std::endl;
  deallog << "nodes fixed by tag 1: " << fixed << std::endl;
  simulator.advance();
  deallog << "one step runs: " << yes_no(simulator.get_step() == 1)
          << std::endl;
}
