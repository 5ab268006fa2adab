#ifndef dcmpm_dca_distribution_coefficients_h
#define dcmpm_dca_distribution_coefficients_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace dcmpm
{
  using namespace dealii;

  /**
   * Which nodes are small: the paper's mass ratio test m_l < alpha
   * max_{j in N(l)} m_j, or ('Small mass threshold = auto') a node's own
   * stable step dt_l (NodeTimeSteps) against the step dt taken: small when
   * dt_l < dt.
   */
  struct SmallNodeTest
  {
    /// The mass ratio test with threshold @p alpha.
    SmallNodeTest(const double alpha = 0.04)
      : alpha(alpha)
    {}

    /**
     * The time step test: node l is small when @p step_ratio[l] = dt /
     * dt_l > 1, dt_l the node's own stable step (NodeTimeSteps).
     */
    explicit SmallNodeTest(const std::vector<double> &step_ratio)
      : step_ratio(&step_ratio)
    {}

    /// Whether node @p l with mass @p mass, @p largest the largest mass of
    /// {l} U N(l), is small (for a massless node: whether it is next to
    /// the material).
    bool
    is_small(const unsigned int l,
             const double       mass,
             const double       largest) const
    {
      if (step_ratio != nullptr)
        return largest > 0 && (!(mass > 0) || (*step_ratio)[l] > 1);
      return mass < alpha * largest;
    }

    /// alpha of the mass ratio test (unused by the time step test).
    double alpha = 0.04;
    /// dt / dt_l per node for the time step test; null for the mass ratio
    /// test.
    const std::vector<double> *step_ratio = nullptr;
  };



  /**
   * The distribution coefficient algorithm (DCA) for small-mass nodes: the
   * paper's section 3 (eq. 18), section 5 (eq. 41) and the weighted velocity
   * of eq. (29).
   *
   * Node l is small when m_l < alpha max_{j in N(l)} m_j, with N(l) the
   * nodes sharing a cell with l (the Q1 sparsity pattern) and alpha the
   * threshold, or by the time step test of SmallNodeTest. For a small node,
   * C_li = sqrt(m_i) / sum_{j in {l} U N(l)} sqrt(m_j) for i in {l} U N(l);
   * every other row is C_li = delta_li. Each row sums to one (eq. 23), which is
   * what keeps momentum exact.
   *
   * Only the rows of small nodes are stored, so applying C costs time in
   * proportion to the number of small nodes, which is few.
   */
  class DistributionCoefficients
  {
  public:
    /**
     * Classify nodes by @p node_mass and @p test and build the rows of the
     * small ones.
     * Only nodes with @p touched set (the nodes of cells holding particles)
     * are looked at: the others have no mass, no force and no particle
     * whose shape functions involve them.
     * @p offsets and @p indices are the node adjacency in compressed rows
     * (each row including the node itself). When @p enabled is false, no
     * row is built (C = I) but the small nodes are still counted, so runs
     * without the DCA report how many nodes it would have treated.
     *
     * Only nodes l < @p n_classified are classified and get rows: in a
     * parallel run the locally owned ones, whose adjacency rows are
     * complete; the ghost nodes' ratios come from their owners through
     * mass_ratios() and set_ghost_ratios().
     */
    void
    compute(const std::vector<double>       &node_mass,
            const std::vector<char>         &touched,
            const std::vector<unsigned int> &offsets,
            const std::vector<unsigned int> &indices,
            const SmallNodeTest             &test,
            const bool                       enabled,
            const unsigned int n_classified = numbers::invalid_unsigned_int);

    /// The mass ratios of all nodes (for the exchange with other processes).
    std::vector<double> &
    mass_ratios()
    {
      return ratio;
    }

    /**
     * After the owners' ratios have been copied into mass_ratios(): flag the
     * ghost nodes l >= @p n_classified that are small (the time step test
     * needs no ratio: the ghosts' masses and stiffness bounds are complete
     * after the P2G exchange).
     */
    void
    set_ghost_ratios(const std::vector<double> &node_mass,
                     const SmallNodeTest       &test,
                     const unsigned int         n_classified);

    /**
     * Replace the internal forces f by f_i = sum_l C_li f_l (eq. 18: the
     * transpose of C acts on forces).
     */
    template <typename Value>
    void
    distribute_forces(std::vector<Value> &force) const;

    /**
     * The same in a parallel run: each process moves the values of the
     * small nodes it owns, and @p add_up (the grid's sum over processes)
     * adds what was moved onto nodes other processes share.
     */
    template <typename Value, typename AddUp>
    void
    distribute_forces(std::vector<Value> &force, const AddUp &add_up) const
    {
      std::vector<Value> change = force;
      distribute_forces(change);
      for (unsigned int i = 0; i < force.size(); ++i)
        change[i] -= force[i];
      add_up(change);
      for (unsigned int i = 0; i < force.size(); ++i)
        force[i] += change[i];
    }

    /**
     * The DC-weighted velocities of eq. (29): u_hat_l = sum_i C_li u_i. They
     * enter only the velocity gradient of the stress update.
     */
    template <typename Value>
    void
    weight_velocities(const std::vector<Value> &velocity,
                      std::vector<Value>       &weighted) const;

    /// Nodes found small (whether or not the DCA is enabled).
    unsigned int
    n_small_nodes() const
    {
      return small_nodes.size();
    }

    /// The nodes below the threshold.
    const std::vector<unsigned int> &
    get_small_nodes() const
    {
      return small_nodes;
    }

    /// Whether node @p i is below the threshold.
    bool
    is_small(const unsigned int i) const
    {
      return i < small_flag.size() && small_flag[i];
    }

    /// m_l / max_{j in {l} U N(l)} m_j for node @p l (1 when massless).
    double
    mass_ratio(const unsigned int l) const
    {
      return ratio[l];
    }

    /// The smallest mass ratio over all nodes with mass.
    double
    smallest_mass_ratio() const
    {
      return smallest_ratio;
    }

    /// The coefficient C_li (for tests and diagnostics; not fast).
    double
    coefficient(const unsigned int l, const unsigned int i) const;

  private:
    /// Nodes found small.
    std::vector<unsigned int> small_nodes;
    /// Nodes with a row of C other than delta: the small nodes and the
    /// massless nodes next to the material, when the DCA is enabled.
    std::vector<unsigned int> treated_nodes;
    std::vector<bool>         small_flag;
    std::vector<double>       ratio;
    double                    smallest_ratio = 1;
    // Row k of C belongs to treated_nodes[k]: entries row_offsets[k] ...
    std::vector<unsigned int> row_offsets;
    std::vector<unsigned int> row_nodes;
    std::vector<double>       row_values;
  };
} // namespace dcmpm

#endif
