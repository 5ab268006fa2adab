// The continuity step's transport operators (Multiphase::divergence,
// velocity_divergence) and the common pressure change of eq. 45
// (Multiphase::common_pressure_change) on the paper's Example 1 set-up,
// one step:
//  - [0, 1] cm, 10 cells; four solid points at 0.425, 0.475, 0.525, 0.575
//    cm (rho^0 = 2 g/cm^3, theta = 0.5 in their cells, so v_p = 0.025 cm
//    per point), K = 10 GPa; air (rho^0 = 1.2 kg/m^3, gamma = 1.4) fills
//    the rest, theta_air = 1 - theta_solid of the points 0.3 cells to the
//    left (so sum theta is not 1, as after a step); both at 10 m/s
//    and one atmosphere; inflow of air on the left; dt = 8.92e-8 s;
//  - the macroscopic densities advanced with eq. 42, the material
//    densities with eq. 43, the target of eq. 45 with the same faces:
//    dP = 0 at every node (to 1e-12 of an atmosphere): a mixture in
//    uniform translation keeps its pressure;
//  - the same target with u . grad(sum theta) from centred differences
//    instead: dP away from 0 at the solid's edges (the pairing is what
//    keeps the pressure; this is what the test would see if it broke);
//  - on a randomly distorted 2D mesh a constant carried by a uniform
//    velocity has zero divergence (1e-12 of |u| / h): the faces close.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/advection.h>
#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/multiphase/pressure_equilibrium.h>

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

  const double   atmosphere = 101325, dt = 8.92e-8, speed = 10;
  const double   h = 1e-3; // 0.1 cm
  MeshParameters mesh;
  mesh.lower_corner = {0.0};
  mesh.upper_corner = {0.01};
  mesh.subdivisions = {10};
  const BackgroundGrid<1>       grid(mesh, ".", MPI_COMM_WORLD);
  const Multiphase::DualMesh<1> dual(grid);
  const unsigned int            n = grid.n_nodes();

  // theta of the solid at the nodes (eq. 16), hat functions of the 1D
  // mesh; the air's theta is 1 minus the solid's of points 0.3 cells
  // further left: after a step the air's fractions are advected on the
  // mesh while the solid's are rebuilt from its moved points, so their
  // sum is not 1 (the paper: it must not be forced to 1).
  const auto solid_fraction = [&](const double shift) {
    std::vector<double> theta(n, 0.0);
    for (const double x : {0.00425, 0.00475, 0.00525, 0.00575})
      for (unsigned int i = 0; i < n; ++i)
        theta[i] +=
          2.5e-4 *
          std::max(0.0,
                   1 - std::abs(x + shift - grid.node_position(i)[0]) / h) /
          dual.volume(i);
    return theta;
  };
  const std::vector<double> theta_solid = solid_fraction(0);
  const std::vector<double> theta_moved = solid_fraction(-0.3 * h);
  std::vector<double>       theta_air(n), theta_sum(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      theta_air[i] = 1 - theta_moved[i];
      theta_sum[i] = theta_solid[i] + theta_air[i];
    }

  Multiphase::PhaseAtNode solid, air;
  solid.kind              = Multiphase::PhaseAtNode::Kind::solid;
  solid.modulus           = 1e10;
  solid.pressure          = atmosphere;
  air.kind                = Multiphase::PhaseAtNode::Kind::gas;
  air.modulus             = 1.4;
  air.pressure            = atmosphere;
  const double rho0_solid = 2000, rho0_air = 1.2;

  const std::vector<Tensor<1, 1>> u(n, Tensor<1, 1>({speed}));
  std::vector<double>             rho_solid(n), rho_air(n), material_solid(n),
    material_air(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      rho_solid[i]      = theta_solid[i] * rho0_solid;
      rho_air[i]        = theta_air[i] * rho0_air;
      material_solid[i] = rho0_solid;
      material_air[i]   = rho0_air;
    }
  // Inflow on the left (boundary id 0): air at one atmosphere, no solid.
  std::vector<double> div_rs, div_ra, div_ms, div_ma, div_theta, div_u;
  Multiphase::divergence(grid, dual, rho_solid, u, {{0, 0.0}}, div_rs);
  Multiphase::divergence(grid, dual, rho_air, u, {{0, rho0_air}}, div_ra);
  Multiphase::divergence(grid,
                         dual,
                         material_solid,
                         u,
                         {{0, rho0_solid}},
                         div_ms);
  Multiphase::divergence(grid, dual, material_air, u, {{0, rho0_air}}, div_ma);
  Multiphase::divergence(grid, dual, theta_sum, u, {{0, 1.0}}, div_theta);
  Multiphase::velocity_divergence(grid, dual, u, div_u);

  double largest = 0, largest_centred = 0;
  for (unsigned int i = 0; i < n; ++i)
    {
      std::vector<Multiphase::PhaseAtNode> phases;
      solid.density          = rho_solid[i] - dt * div_rs[i];
      solid.material_density = material_solid[i] - dt * div_ms[i];
      air.density            = rho_air[i] - dt * div_ra[i];
      air.material_density   = material_air[i] - dt * div_ma[i];
      if (solid.density > 0)
        phases.push_back(solid);
      phases.push_back(air);
      const double target =
        theta_sum[i] - dt * (div_theta[i] - theta_sum[i] * div_u[i]);
      const double dp = Multiphase::common_pressure_change(phases, target);
      largest         = std::max(largest, std::abs(dp));

      // The centred gradient of sum theta (one-sided at the ends).
      const unsigned int left  = (i == 0 ? 0 : i - 1);
      const unsigned int right = (i + 1 == n ? n - 1 : i + 1);
      const double       gradient =
        (theta_sum[right] - theta_sum[left]) /
        (grid.node_position(right)[0] - grid.node_position(left)[0]);
      const double centred_target = theta_sum[i] - dt * speed * gradient;
      largest_centred =
        std::max(largest_centred,
                 std::abs(
                   Multiphase::common_pressure_change(phases, centred_target)));
    }
  std::cout << "largest |dP| with the paired faces " << largest
            << " Pa, with a centred gradient " << largest_centred << " Pa"
            << std::endl;
  deallog << "uniform translation: dP = 0 at every node (1e-12 atm): "
          << yes_no(largest <= 1e-12 * atmosphere) << std::endl;
  deallog << "with a centred gradient in eq. 45 instead: dP away from 0: "
          << yes_no(largest_centred > 1e-6 * atmosphere) << std::endl;

  {
    MeshParameters distorted;
    distorted.lower_corner.assign(2, 0.0);
    distorted.upper_corner.assign(2, 1.0);
    distorted.subdivisions.assign(2, 12);
    distorted.random_distortion = 0.25;
    const BackgroundGrid<2>         grid2(distorted, ".", MPI_COMM_WORLD);
    const Multiphase::DualMesh<2>   dual2(grid2);
    const std::vector<double>       q(grid2.n_nodes(), 3.0);
    const std::vector<Tensor<1, 2>> v(grid2.n_nodes(),
                                      Tensor<1, 2>({2.0, -1.0}));
    std::vector<double>             div;
    // Every boundary is an inflow of the same value: the constant state.
    Multiphase::divergence(grid2, dual2, q, v, {}, div);
    double worst = 0;
    for (const double d : div)
      worst = std::max(worst, std::abs(d));
    std::cout << "distorted mesh, constant carried uniformly: largest "
                 "divergence "
              << worst << std::endl;
    deallog << "a constant carried uniformly on a distorted mesh: zero "
               "divergence (1e-12 |u| / h): "
            << yes_no(worst < 1e-12 * std::sqrt(5.0) * 12) << std::endl;
  }
}
