#ifndef dcmpm_dca_small_node_criterion_h
#define dcmpm_dca_small_node_criterion_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>

#include <memory>
#include <string>
#include <vector>

namespace dcmpm
{
  class ParameterVisitor;
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class NodeFields;
  template <int dim>
  class NodeTimeSteps;

  /**
   * Which nodes the small-mass algorithm treats, as `Algorithm/Small mass
   * algorithm` and `Small mass threshold` choose it: 'auto' (a node is
   * small when its own stable step is below the step taken, NodeTimeSteps)
   * or the paper's mass ratio alpha. Built once by the simulator and used
   * by every velocity field (the single field, each contact field) and by
   * heat conduction (on the node heat capacities), so that the choice is
   * made in one place; its two entries are declared and read here
   * (declare_entries()), next to the DCA.
   */
  class SmallNodeCriterion
  {
  public:
    explicit SmallNodeCriterion(const AlgorithmParameters &algorithm);

    /**
     * Declare or read `Small mass algorithm` and `Small mass threshold`
     * of subsection Algorithm into @p algorithm (called by
     * AlgorithmParameters::visit()).
     */
    static void
    visit_entries(ParameterVisitor &visitor, AlgorithmParameters &algorithm);

    /// 'Small mass threshold = auto': small nodes by their own steps.
    bool
    automatic() const
    {
      return automatic_threshold;
    }

    /// Whether the DCA acts ('Small mass algorithm = distribution
    /// coefficients'); otherwise the small nodes are only counted.
    bool
    distributes() const
    {
      return enabled;
    }

    /**
     * The node time steps of a velocity field whose nodes are @p field
     * (their stiffness sums declared on it) for automatic(); null for the
     * mass ratio test.
     */
    template <int dim>
    std::unique_ptr<NodeTimeSteps<dim>>
    make_node_time_steps(NodeFields<dim> &field) const;

    /**
     * The test for one field: with automatic(), node l is small when
     * @p step_ratio[l] = dt / dt_l > 1 (@p step_ratio must then be given
     * and outlive the test); otherwise the mass ratio test with alpha.
     */
    SmallNodeTest
    test(const std::vector<double> *step_ratio) const;

    /**
     * Classify the nodes of one field by @p mass (node masses or heat
     * capacities) and the test of @p step_ratio, and build @p dca's rows
     * (eqs. 18, 41) for the nodes this process owns; on several processes
     * also the ghost nodes' flags (a collective call). Returns the test.
     */
    template <int dim>
    SmallNodeTest
    classify(const BackgroundGrid<dim> &grid,
             const std::vector<double> &mass,
             const std::vector<char>   &touched,
             const std::vector<double> *step_ratio,
             DistributionCoefficients  &dca) const;

    /// The start-of-run line's words for the choice.
    std::string
    description() const;

    /// What the stability monitor advises when a step grows the energy.
    std::string
    instability_advice() const;

  private:
    bool   enabled;
    bool   automatic_threshold;
    double alpha;
  };
} // namespace dcmpm

#endif
