// APIC's transfers keep the angular momentum to round-off with every shape
// function (Jiang, Schroeder, Selle, Teran and Stomakhin 2015, ACM Trans.
// Graph. 34(4), 51), in 2D and 3D: 300 particles with random masses,
// velocities u_p and affine velocities C_p, in the interior of a box mesh
// (where every function reproduces linear fields; the B-splines' clamped
// edge functions do not), and the particles' angular momentum counted
// with APIC's affine part,
//   L_P = sum_p m_p (x_p x u_p + eps : (C_p D_p)^T),
//   D_p = sum_i S_i (x_i - x_p) (x_i - x_p)^T:
//  - P2G, (m u)_i = sum_p m_p S_i (u_p + C_p (x_i - x_p)): the grid's
//    sum_i x_i x (m u)_i equals L_P, and its momentum sum_p m_p u_p
//    (1e-13 relative);
//  - G2P from random node velocities u_i, u_p = sum_i S_i u_i and C_p =
//    B_p D_p^{-1} (the gradient form sum_i u_i grad S_i^T for the linear
//    functions, the same for them): the new L_P equals sum_i m_i x_i x u_i
//    (1e-13), for which only the partition of unity is needed.
// Measured values go to stdout.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  /// a x b for dim-vectors embedded in 3D.
  template <int dim>
  Tensor<1, 3>
  cross(const Tensor<1, dim> &a, const Tensor<1, dim> &b)
  {
    Tensor<1, 3> a3, b3;
    for (unsigned int d = 0; d < dim; ++d)
      {
        a3[d] = a[d];
        b3[d] = b[d];
      }
    return cross_product_3d(a3, b3);
  }

  /// eps : A^T, (eps : A^T)_a = eps_abc A_cb, for A embedded in 3D: the
  /// angular momentum of an affine velocity field with second moment A.
  template <int dim>
  Tensor<1, 3>
  spin(const Tensor<2, dim> &A)
  {
    Tensor<1, 3> s;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < dim; ++b)
        for (unsigned int c = 0; c < dim; ++c)
          {
            const double e = (a == b || b == c || c == a) ?
                               0.0 :
                               ((b == (a + 1) % 3) ? 1.0 : -1.0);
            s[a] += e * A[c][b];
          }
    return s;
  }

  template <int dim>
  Tensor<1, 3>
  particle_angular_momentum(const BackgroundGrid<dim>         &grid,
                            const Transfer<dim>               &transfer,
                            const ParticleStore<dim>          &particles,
                            const std::vector<Tensor<2, dim>> &affine)
  {
    Tensor<1, 3> L;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const unsigned int *nodes = transfer.particle_nodes(p);
        const double       *S     = transfer.shape_values(p);
        Tensor<2, dim>      D;
        for (unsigned int k = 0; k < transfer.n_nodes_per_particle(); ++k)
          {
            const Tensor<1, dim> r =
              grid.node_position(nodes[k]) - particles.position[p];
            D += S[k] * outer_product(r, r);
          }
        L += particles.mass[p] *
             (cross<dim>(particles.position[p], particles.velocity[p]) +
              spin<dim>(affine[p] * D));
      }
    return L;
  }

  template <int dim>
  void
  check(const std::string &name)
  {
    MeshParameters mesh;
    mesh.lower_corner.assign(dim, 0.0);
    mesh.upper_corner.assign(dim, 1.0);
    mesh.subdivisions.assign(dim, 10);
    const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
    Parameters                parameters;
    parameters.algorithm.shape_functions = name;

    ParticleStore<dim> particles;
    const unsigned int affine_field =
      particles.template declare_field<Tensor<2, dim>>("affine_velocity",
                                                       FieldKind::tensor,
                                                       FieldFlags::persistent);
    std::mt19937                     random(3);
    std::uniform_real_distribution<> unit(0, 1);
    for (unsigned int p = 0; p < 300; ++p)
      {
        Point<dim>     x;
        Tensor<1, dim> u;
        for (unsigned int d = 0; d < dim; ++d)
          {
            x[d] = 0.41 + 0.18 * unit(random);
            u[d] = unit(random) - 0.5;
          }
        unsigned int cell = 0;
        Point<dim>   xi;
        AssertThrow(grid.locate(x, 0, cell, xi), ExcInternalError());
        particles
          .add(x, xi, cell, u, 0.5 + unit(random), std::pow(0.05, dim), 0);
      }
    std::vector<Tensor<2, dim>> &affine =
      particles.template field<Tensor<2, dim>>(affine_field);
    for (Tensor<2, dim> &C : affine)
      for (unsigned int d = 0; d < dim; ++d)
        for (unsigned int e = 0; e < dim; ++e)
          C[d][e] = 4 * (unit(random) - 0.5);

    Transfer<dim> transfer;
    transfer.set_shape_functions(ShapeFunctions::create(grid, parameters));
    transfer.set_affine_field(affine_field);
    transfer.evaluate_shape_functions(grid, particles);
    NodeFields<dim> nodes;
    nodes.reinit(grid.n_nodes());
    transfer.particles_to_grid(grid, particles, nodes);

    const Tensor<1, 3> L_particles =
      particle_angular_momentum(grid, transfer, particles, affine);
    Tensor<1, 3>   L_grid;
    Tensor<1, dim> p_grid, p_particles;
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      {
        L_grid += cross<dim>(grid.node_position(i), nodes.momentum[i]);
        p_grid += nodes.momentum[i];
      }
    for (unsigned int p = 0; p < particles.size(); ++p)
      p_particles += particles.mass[p] * particles.velocity[p];
    const double p2g_angular =
      (L_grid - L_particles).norm() / L_particles.norm();
    const double p2g_momentum =
      (p_grid - p_particles).norm() / p_particles.norm();

    // G2P from random node velocities (dt = 0: the particles stay).
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        nodes.lagrangian_velocity[i][d] = nodes.velocity[i][d] =
          unit(random) - 0.5;
    transfer.grid_to_particles(grid, nodes, 0.0, particles);
    Tensor<1, 3> L_nodes;
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      L_nodes += nodes.mass[i] * cross<dim>(grid.node_position(i),
                                            nodes.lagrangian_velocity[i]);
    const double g2p_angular =
      (particle_angular_momentum(grid, transfer, particles, affine) - L_nodes)
        .norm() /
      L_nodes.norm();

    std::cout << dim << "D " << name << ": P2G angular momentum " << p2g_angular
              << ", momentum " << p2g_momentum << "; G2P angular momentum "
              << g2p_angular << std::endl;
    deallog << dim << "D " << name
            << ": P2G keeps the angular momentum and the momentum, G2P "
               "the angular momentum (1e-13): "
            << yes_no(p2g_angular < 1e-13 && p2g_momentum < 1e-13 &&
                      g2p_angular < 1e-13)
            << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  for (const std::string name :
       {"linear", "gimp", "cpdi", "quadratic b-spline", "cubic b-spline"})
    {
      check<2>(name);
      check<3>(name);
    }
}
