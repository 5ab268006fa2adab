#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/dca/node_time_steps.h>
#include <dcmpm/dca/small_node_criterion.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/transfer/node_fields.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/patterns.h>

#include <sstream>

namespace dcmpm
{
  namespace
  {
    /// 'auto' or a number in [0, 1]: ParameterHandler rejects anything
    /// else with its own message naming the entry.
    class AutoOrFraction : public Patterns::PatternBase
    {
    public:
      bool
      match(const std::string &text) const override
      {
        return text == "auto" || fraction.match(text);
      }

      std::string
      description(const OutputStyle style = Machine) const override
      {
        const std::string number = fraction.description(style);
        if (style == Machine)
          return "[auto or " + number.substr(1);
        return "'auto', or " + number;
      }

      std::unique_ptr<PatternBase>
      clone() const override
      {
        return std::make_unique<AutoOrFraction>();
      }

    private:
      const Patterns::Double fraction{0, 1};
    };
  } // namespace



  SmallNodeCriterion::SmallNodeCriterion(const AlgorithmParameters &algorithm)
    : enabled(algorithm.small_mass_algorithm ==
              SmallMassAlgorithm::distribution_coefficients)
    , automatic_threshold(algorithm.automatic_small_mass_threshold)
    , alpha(algorithm.small_mass_threshold)
  {}



  void
  SmallNodeCriterion::visit_entries(ParameterVisitor    &v,
                                    AlgorithmParameters &algorithm)
  {
    v.selection(
      "Small mass algorithm",
      algorithm.small_mass_algorithm,
      {{"none", SmallMassAlgorithm::none},
       {"distribution coefficients",
        SmallMassAlgorithm::distribution_coefficients}},
      "'distribution coefficients' moves the internal force of small-mass "
      "nodes to their neighbours in proportion to sqrt(mass) (the paper's "
      "eqs. 18 and 41) and weights the velocities used for the stress "
      "update the same way (eq. 29). 'none' is the original MPM.");
    std::string threshold =
      algorithm.automatic_small_mass_threshold ?
        std::string("auto") :
        Patterns::Tools::to_string(algorithm.small_mass_threshold);
    v.entry(
      "Small mass threshold",
      threshold,
      AutoOrFraction(),
      "Which nodes the small-mass algorithm treats. 'auto': node l is "
      "small when its own stable step dt_l = 2 sqrt(m_l / K_l) is below "
      "the step taken, K_l = sum_p m_p c_p^2 |g_l(x_p)| sum_j |g_j(x_p)| "
      "(g the shape function gradients, with S/r in axisymmetric runs; c_p "
      "the dilatational wave speed) bounding the stiffness the particles "
      "give the node, so every node the step would make unstable is "
      "treated wherever the particles sit (doc/algorithm.md, 'The "
      "automatic threshold'). A number alpha in [0, 1]: the paper's "
      "fixed test, node l is small when m_l < alpha * max_{j in N(l)} "
      "m_j, N(l) the nodes sharing a cell with l (the paper uses 0.04).");
    if (!v.declaring())
      {
        algorithm.automatic_small_mass_threshold = (threshold == "auto");
        if (!algorithm.automatic_small_mass_threshold)
          algorithm.small_mass_threshold = std::stod(threshold);
      }
  }



  template <int dim>
  std::unique_ptr<NodeTimeSteps<dim>>
  SmallNodeCriterion::make_node_time_steps(NodeFields<dim> &field) const
  {
    return automatic_threshold ? std::make_unique<NodeTimeSteps<dim>>(field) :
                                 nullptr;
  }



  SmallNodeTest
  SmallNodeCriterion::test(const std::vector<double> *step_ratio) const
  {
    Assert((step_ratio != nullptr) == automatic_threshold, ExcInternalError());
    return automatic_threshold ? SmallNodeTest(*step_ratio) :
                                 SmallNodeTest(alpha);
  }



  template <int dim>
  SmallNodeTest
  SmallNodeCriterion::classify(const BackgroundGrid<dim> &grid,
                               const std::vector<double> &mass,
                               const std::vector<char>   &touched,
                               const std::vector<double> *step_ratio,
                               DistributionCoefficients  &dca) const
  {
    const SmallNodeTest small = test(step_ratio);
    dca.compute(mass,
                touched,
                grid.adjacency_offsets,
                grid.adjacency_indices,
                small,
                enabled,
                grid.n_owned_nodes());
    // The ghost nodes' flags: the owners' mass ratios (the time step test
    // needs none: the ghosts' sums are complete after the P2G exchange).
    if (Utilities::MPI::n_mpi_processes(grid.get_communicator()) > 1)
      {
        grid.update_ghosts(dca.mass_ratios().data(), 1);
        dca.set_ghost_ratios(mass, small, grid.n_owned_nodes());
      }
    return small;
  }



  std::string
  SmallNodeCriterion::description() const
  {
    if (!enabled)
      return "no small-mass algorithm";
    std::ostringstream text;
    text << "distribution coefficients (";
    if (automatic_threshold)
      text << "small nodes: own stable step below dt";
    else
      text << "alpha = " << alpha;
    text << ")";
    return text.str();
  }



  std::string
  SmallNodeCriterion::instability_advice() const
  {
    if (!enabled)
      return "Set 'Small mass algorithm = distribution coefficients' or use a "
             "smaller time step.";
    if (automatic_threshold)
      return "Use a smaller time step.";
    return "Use a smaller time step, or set 'Small mass threshold = auto' so "
           "that every node this step makes unstable is treated.";
  }



#define DCMPM_INSTANTIATE(dim)                                       \
  template std::unique_ptr<NodeTimeSteps<dim>>                       \
  SmallNodeCriterion::make_node_time_steps(NodeFields<dim> &) const; \
  template SmallNodeTest SmallNodeCriterion::classify(               \
    const BackgroundGrid<dim> &,                                     \
    const std::vector<double> &,                                     \
    const std::vector<char> &,                                       \
    const std::vector<double> *,                                     \
    DistributionCoefficients &) const;
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
