// Multiphase::phase_fractions: a material-point phase's volume fraction,
// macroscopic and material density at the nodes (the paper's eqs. 13-16).
//  - A 2D box of 8 x 8 cells filled with 2 x 2 points per cell at the
//    reference positions 1/4 and 3/4 (v_p = h^2 / 4, rho = 2000): theta =
//    1 and rho^0 = rho = 2000 at every node, boundary nodes included (the
//    Q1 shape functions at those points sum, per node, to V_i / v_p);
//  - the same points split into two bodies (x < 1/2 and x > 1/2), the
//    phase of body 1 only: theta = 1 right of x = 1/2 + h, 0 left of
//    x = 1/2 - h, 1/2 on the nodes at x = 1/2; rho^0 = 2000 wherever the
//    phase has volume;
//  - mass: sum_i V_i rho_i equals the phase's particle mass (round-off).

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/multiphase/volume_fractions.h>
#include <dcmpm/particles/particle_store.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;
using dealii::deallog;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  MeshParameters mesh;
  mesh.lower_corner.assign(2, 0.0);
  mesh.upper_corner.assign(2, 1.0);
  mesh.subdivisions.assign(2, 8);
  const BackgroundGrid<2>       grid(mesh, ".", MPI_COMM_WORLD);
  const Multiphase::DualMesh<2> dual(grid);
  const double                  h = 1.0 / 8, rho = 2000;

  ParticleStore<2> particles;
  double           mass_of_body_1 = 0;
  for (unsigned int c = 0; c < grid.n_cells(); ++c)
    for (const double a : {0.25, 0.75})
      for (const double b : {0.25, 0.75})
        {
          const Point<2>     xi(a, b);
          const Point<2>     x    = grid.map_to_real(c, xi);
          const unsigned int body = (x[0] < 0.5 ? 0 : 1);
          particles
            .add(x, xi, c, Tensor<1, 2>(), rho * h * h / 4, h * h / 4, body);
          if (body == 1)
            mass_of_body_1 += rho * h * h / 4;
        }
  particles.sort_by_cell(grid.n_cells());

  const Multiphase::PhaseFractions all =
    Multiphase::phase_fractions(grid, dual, particles, {true, true});
  double worst = 0;
  for (unsigned int i = 0; i < grid.n_nodes(); ++i)
    worst = std::max({worst,
                      std::abs(all.volume_fraction[i] - 1),
                      std::abs(all.material_density[i] / rho - 1),
                      std::abs(all.density[i] / rho - 1)});
  std::cout << "filled box: largest deviation " << worst << std::endl;
  deallog << "filled box: theta = 1, rho^0 = rho = 2000 at every node: "
          << yes_no(worst < 1e-13) << std::endl;

  const Multiphase::PhaseFractions right =
    Multiphase::phase_fractions(grid, dual, particles, {false, true});
  bool   profile = true;
  double mass    = 0;
  for (unsigned int i = 0; i < grid.n_nodes(); ++i)
    {
      const double x     = grid.node_position(i)[0],
                   theta = right.volume_fraction[i];
      if (x > 0.5 + h / 2)
        profile = profile && std::abs(theta - 1) < 1e-13;
      else if (x < 0.5 - h / 2)
        profile = profile && theta == 0 && right.material_density[i] == 0;
      else
        profile = profile && std::abs(theta - 0.5) < 1e-13;
      if (theta > 0)
        profile =
          profile && std::abs(right.material_density[i] / rho - 1) < 1e-13;
      mass += dual.volume(i) * right.density[i];
    }
  deallog << "one body's phase: theta 1, 1/2 at its edge, 0 beyond; rho^0 = "
             "2000 where it has volume: "
          << yes_no(profile) << std::endl;
  std::cout << "mass " << mass << " against " << mass_of_body_1 << std::endl;
  deallog << "sum V_i rho_i = the phase's particle mass (1e-14): "
          << yes_no(std::abs(mass - mass_of_body_1) < 1e-14 * mass_of_body_1)
          << std::endl;
}
