#ifndef dcmpm_loads_local_damping_h
#define dcmpm_loads_local_damping_h

#include <dcmpm/simulator/step_plugin.h>

#include <string>
#include <vector>

namespace dcmpm
{
  namespace Loads
  {
    /**
     * Cundall's local non-viscous damping (subsection "Local damping"), as
     * CB-Geo and Anura3D use it to bring a body to equilibrium under
     * gravity before the event: at every node, per component, a force
     * -alpha |F_i| sign(v_i) against the motion, F_i the node's unbalanced
     * force (everything that changes its velocity in the step,
     * m_i (u^L_i - u^n_i) / dt after the solve) and v_i its mid-step
     * velocity. Applied to u^L after the solve (a velocity of the motion's
     * sign is stopped, not reversed); its work with the mid-step velocity,
     * negative, joins W. Refused: alpha outside [0, 1).
     */
    template <int dim>
    class LocalDamping : public StepPlugins::Interface<dim>
    {
    public:
      /// The entries of subsection "Local damping".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The checks.
      void
      initialize(StepPlugins::StepState<dim> &state,
                 const bool                   resumed) override;


      std::string
      description() const override;

      /// The damping of u^L and its work.
      void
      after_lagrangian_velocities(StepPlugins::StepState<dim> &state) override;

    private:
      double alpha = 0;
    };
  } // namespace Loads
} // namespace dcmpm

#endif
