#ifndef dcmpm_multiphase_advection_h
#define dcmpm_multiphase_advection_h

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>

#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <map>
#include <vector>

namespace dcmpm
{
  namespace Multiphase
  {
    /**
     * The transport operators of the continuity step (the paper's section
     * 6.2) on the nodes' control volumes. The node velocities give the face
     * velocities u_f = (u_i + u_j) / 2 (a node's own velocity on its
     * boundary faces); a face carries the upwind node's value (donor
     * cell):
     *
     *   divergence(q, u)_i = (1 / V_i) sum over the faces of i of
     *                        q_upwind (u_f . A_out),
     *   velocity_divergence(u)_i = (1 / V_i) sum of u_f . A_out.
     *
     * On a boundary face with inflow (u_f . A_out < 0) the value comes from
     * @p inflow for its boundary id, or is the node's own (zero gradient)
     * where the id is absent. @p q and @p u must be current on the ghost
     * nodes too (BackgroundGrid::update_ghosts()). Both operators are sums
     * over the locally
     * owned cells' faces, added over processes (results on every local
     * node).
     *
     * The macroscopic densities advance with rho_k* = rho_k - dt
     * divergence(rho_k, u_k) (eq. 42) and the interim material densities
     * with rho_k^0* = rho_k^0 - dt divergence(rho_k^0, u_k) (eq. 43
     * without B_k, alpha_k = 1: u . grad rho^0 = div(rho^0 u) - rho^0
     * div u, as the paper computes it). The advection term of eq. 45,
     * u_m . grad(sum theta) dt, is formed as
     * dt (divergence(sum theta, u_m) - sum theta velocity_divergence(u_m))
     * with the same faces: where every phase moves with one velocity the
     * advected volume fractions then meet eq. 45 exactly and the common
     * pressure change is zero (tests/unit/multiphase_transport), so a
     * mixture in uniform translation (the paper's Example 1) keeps its
     * pressure.
     */
    template <int dim>
    void
    divergence(const BackgroundGrid<dim>                  &grid,
               const DualMesh<dim>                        &dual,
               const std::vector<double>                  &q,
               const std::vector<Tensor<1, dim>>          &u,
               const std::map<types::boundary_id, double> &inflow,
               std::vector<double>                        &result);

    /// velocity_divergence(u) of divergence()'s documentation.
    template <int dim>
    void
    velocity_divergence(const BackgroundGrid<dim>         &grid,
                        const DualMesh<dim>               &dual,
                        const std::vector<Tensor<1, dim>> &u,
                        std::vector<double>               &result);
  } // namespace Multiphase
} // namespace dcmpm

#endif
