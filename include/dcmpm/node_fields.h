#ifndef dcmpm_node_fields_h
#define dcmpm_node_fields_h

#include <deal.II/base/tensor.h>

#include <vector>

namespace dcmpm
{
  using namespace dealii;

  /**
   * The quantities a time step keeps at the mesh nodes, one entry per node
   * (Q1 degree of freedom). A phase of a later multiphase version holds one
   * of these.
   */
  template <int dim>
  struct NodeFields
  {
    /// Lumped node mass m_i (eq. 7).
    std::vector<double> mass;
    /// Node momentum sum_p m_p u_p S_i(x_p) (right side of eq. 13).
    std::vector<Tensor<1, dim>> momentum;
    /// Node velocity u_i^n (eq. 13), after the velocity conditions.
    std::vector<Tensor<1, dim>> velocity;
    /// Internal force f_l = -sum_p v_p sigma_p grad S_l (eq. 5); after
    /// the DCA the distributed force sum_l C_li f_l (eq. 18).
    std::vector<Tensor<1, dim>> internal_force;
    /// External (body) force m_i b(x_i, t); never distributed.
    std::vector<Tensor<1, dim>> external_force;
    /// Lagrangian velocity u_i^L (eq. 9), after the velocity conditions.
    std::vector<Tensor<1, dim>> lagrangian_velocity;
    /// DC-weighted Lagrangian velocity sum_i C_li u_i^L (eq. 29).
    std::vector<Tensor<1, dim>> weighted_velocity;
    /// du = u^L - u^n, for the energy bookkeeping.
    std::vector<Tensor<1, dim>> velocity_change;
    /// 1 for the nodes of cells that hold particles (the only nodes a step
    /// has to look at), 0 elsewhere.
    std::vector<char> touched;

    /// Size every field for @p n_nodes nodes and set it to zero.
    void
    reinit(const unsigned int n_nodes)
    {
      mass.assign(n_nodes, 0.0);
      momentum.assign(n_nodes, Tensor<1, dim>());
      velocity.assign(n_nodes, Tensor<1, dim>());
      internal_force.assign(n_nodes, Tensor<1, dim>());
      external_force.assign(n_nodes, Tensor<1, dim>());
      lagrangian_velocity.assign(n_nodes, Tensor<1, dim>());
      weighted_velocity.assign(n_nodes, Tensor<1, dim>());
      velocity_change.assign(n_nodes, Tensor<1, dim>());
      touched.assign(n_nodes, 0);
    }
  };
} // namespace dcmpm

#endif
