#ifndef dcmpm_transfer_node_stiffness_h
#define dcmpm_transfer_node_stiffness_h

#include <deal.II/base/tensor.h>

#include <cmath>

namespace dcmpm
{
  /**
   * The part of particle p of the node stiffness bound K_l of a planar run
   * (no hoop term), from which NodeTimeSteps finds the stable step of each
   * node (doc/algorithm.md, "Node time steps"): with @p m_c2 = m_p c_p^2
   * and the particle's real-space shape gradients @p dN at its cell's
   * nodes @p cell_nodes, stiffness[l] += m_c2 |g_l| sum_j |g_j|. Used by
   * NodeTimeSteps::add_particle_stiffness() and, fused into P2G, by
   * Transfer::particles_to_grid(); in a header of its own so that the
   * transfer needs nothing else of the node time steps.
   */
  template <int dim, typename CellNodes>
  inline void
  add_planar_particle_stiffness(const dealii::Tensor<1, dim> *dN,
                                const CellNodes              &cell_nodes,
                                const double                  m_c2,
                                double                       *stiffness)
  {
    constexpr unsigned int n_v = 1u << dim;
    // the norms in a loop of their own: the compiler vectorizes the
    // square roots, which are the cost
    double norm[n_v];
    for (unsigned int v = 0; v < n_v; ++v)
      norm[v] = dN[v].norm_square();
    for (unsigned int v = 0; v < n_v; ++v)
      norm[v] = std::sqrt(norm[v]);
    double sum = 0;
    for (unsigned int v = 0; v < n_v; ++v)
      sum += norm[v];
    const double weight = m_c2 * sum;
    for (unsigned int v = 0; v < n_v; ++v)
      stiffness[cell_nodes[v]] += weight * norm[v];
  }
} // namespace dcmpm

#endif
