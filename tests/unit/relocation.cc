// Relocation after a move: particles displaced by up to 1.5 cell sizes in a
// Cartesian and a randomly distorted (non-Cartesian) mesh, in 2D and 3D, on
// a fine distorted mesh at and far from the origin, and on a sheared 2D
// mesh (parallelograms: the closed-form inverse of the bilinear map has a
// zero leading coefficient there),
// must land in the cell that deal.II's GridTools::find_active_cell_around_point
// finds, with reference coordinates in [0, 1]^dim that MappingQ1 maps back to
// the particle's position; particles moved out of the domain are reported.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/grid/tria.h>

#include <random>

#include "../tests.h"

using namespace dcmpm;

template <int dim>
void
check(const double       distortion,
      const unsigned int n_cells = (dim == 2 ? 8 : 4),
      const double       offset  = 0,
      const double       shear   = 0)
{
  MeshParameters mesh;
  mesh.lower_corner.assign(dim, offset);
  mesh.upper_corner.assign(dim, offset + 1.0);
  mesh.subdivisions.assign(dim, n_cells);
  mesh.random_distortion = distortion;
  // x -> x + shear y: parallelograms
  if (shear != 0)
    mesh.transformation = "x + " + std::to_string(shear) + " * y; y";
  const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
  const double              h = 1.0 / mesh.subdivisions[0];

  std::mt19937                     random(7);
  std::uniform_real_distribution<> unit(0, 1);
  ParticleStore<dim>               particles;
  const unsigned int               n = 400;
  for (unsigned int k = 0; k < n; ++k)
    {
      const unsigned int c = random() % grid.n_cells();
      Point<dim>         xi;
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = unit(random);
      particles.add(grid.map_to_real(c, xi), xi, c, Tensor<1, dim>(), 1, 1, 0);
    }
  particles.sort_by_cell(grid.n_cells());

  // Move: inside the domain for all but the last five particles (the
  // sheared mesh's x clamped in its unsheared coordinate x - shear y).
  for (unsigned int p = 0; p < n; ++p)
    {
      Point<dim> &x = particles.position[p];
      x[0] -= shear * x[1];
      for (unsigned int d = 0; d < dim; ++d)
        {
          x[d] += 1.5 * h * (2 * unit(random) - 1);
          x[d] = std::min(offset + 0.999, std::max(offset + 0.001, x[d]));
        }
      x[0] += shear * x[1];
    }
  for (unsigned int p = n - 5; p < n; ++p)
    particles.position[p][0] = offset + 1.2 + shear * particles.position[p][1];

  const std::vector<unsigned int> old_cells = particles.cell;
  std::vector<unsigned int>       outside;
  particles.relocate(grid, outside);

  const Triangulation<dim> &tria = grid.get_triangulation();
  MappingQ1<dim>            mapping;
  GridTools::Cache<dim>     cache(tria, mapping);
  std::vector<typename Triangulation<dim>::active_cell_iterator> cells(
    grid.n_cells());
  for (const auto &cell : tria.active_cell_iterators())
    cells[cell->active_cell_index()] = cell;

  unsigned int changed = 0, wrong_cell = 0, bad_reference = 0, bad_map = 0;
  for (unsigned int p = 0; p < n - 5; ++p)
    {
      const unsigned int c = particles.cell[p];
      if (c >= grid.n_cells())
        {
          ++wrong_cell;
          continue;
        }
      const Point<dim> &x  = particles.position[p];
      const Point<dim> &xi = particles.reference_position[p];
      const auto found     = GridTools::find_active_cell_around_point(cache, x);
      if (found.first->active_cell_index() != c)
        ++wrong_cell;
      for (unsigned int d = 0; d < dim; ++d)
        if (xi[d] < 0 || xi[d] > 1)
          ++bad_reference;
      const Point<dim> mapped =
        mapping.transform_unit_to_real_cell(cells[c], xi);
      if (mapped.distance(x) > 1e-12)
        ++bad_map;
      if (c != old_cells[p])
        ++changed;
    }
  deallog << dim << "D, "
          << (shear != 0     ? "sheared" :
              distortion > 0 ? "distorted" :
                               "Cartesian")
          << " mesh of " << n_cells << "^" << dim << " cells at offset "
          << offset
          << ": all cells Cartesian: " << yes_no(grid.all_cells_cartesian())
          << std::endl;
  deallog << "  more than half of the particles changed cell: "
          << yes_no(changed > n / 2) << std::endl;
  deallog << "  particles in the wrong cell: " << wrong_cell << std::endl;
  deallog << "  reference coordinates outside [0,1]: " << bad_reference
          << std::endl;
  deallog << "  MappingQ1 of the reference point differs from x: " << bad_map
          << std::endl;
  deallog << "  particles reported outside the mesh: " << outside.size()
          << std::endl;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  check<2>(0.0);
  check<2>(0.25);
  check<3>(0.0);
  check<3>(0.25);
  // small cells far from the origin: round-off in the Q1 map is far above
  // 1e-14 of the cell size there (a Newton tolerance that was too tight
  // once lost particles inside such meshes)
  check<2>(0.2, 256, 0);
  check<2>(0.2, 256, 100);
  check<2>(0.0, 8, 0, 0.3);
}
