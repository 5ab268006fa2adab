// An example step plugin for dcmpm, built as a plugin library
// (doc/user_guide.md, "Plugins of your own"): mass-proportional viscous
// damping of the node velocities, u^L <- (1 - c dt) u^L after the node
// solve, with the work it takes out added to the external work, so that
// K + U - W still balances. `subsection Viscous damping` with
// `set Enabled = true` switches it on. A body moving freely at velocity
// v_0 then keeps v_0 (1 - c dt)^n after n steps: the ctest of the
// plugins checks exactly that.
#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/simulator/step_plugin.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <string>

namespace ExamplePlugins
{
  using namespace dealii;

  template <int dim>
  class ViscousDamping : public dcmpm::StepPlugins::Interface<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Damping rate",
                        "0",
                        Patterns::Double(0),
                        "c in 1/s: the node velocities lose the fraction "
                        "c dt per step (c dt < 1).");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      rate = prm.get_double("Damping rate");
    }

    void
    initialize(dcmpm::StepPlugins::StepState<dim> &state, const bool) override
    {
      DCMPM_CHECK_INPUT(state.parameters.simulation.mechanics,
                        "Viscous damping needs Simulation/Mechanics = true.");
    }

    std::string
    description() const override
    {
      return "viscous damping c = " + std::to_string(rate) + " 1/s";
    }

    // Stage 3 of the step: u^n and u^L are the mechanics' final node
    // velocities; the simulator applies the velocity conditions again
    // afterwards.
    void
    after_lagrangian_velocities(
      dcmpm::StepPlugins::StepState<dim> &state) override
    {
      const double factor = 1 - rate * state.dt;
      DCMPM_CHECK_INPUT(factor > 0,
                        "Viscous damping: Damping rate times the time step "
                          << rate * state.dt << " must stay below 1.");
      dcmpm::NodeFields<dim> &nodes   = state.nodes;
      double                  work    = 0;
      const unsigned int      n_owned = state.grid.n_owned_nodes();
      for (unsigned int i = 0; i < nodes.mass.size(); ++i)
        if (nodes.mass[i] > 0)
          {
            const Tensor<1, dim> before = nodes.lagrangian_velocity[i];
            nodes.lagrangian_velocity[i] *= factor;
            // The damping force's work over the step, with the step's
            // mean velocity, as the kinetic energy it removes.
            if (i < n_owned)
              work += 0.5 * nodes.mass[i] *
                      (nodes.lagrangian_velocity[i] - before) *
                      (nodes.velocity[i] + nodes.lagrangian_velocity[i]);
          }
      state.external_work += Utilities::MPI::sum(work, state.communicator);
    }

  private:
    double rate = 0;
  };

  DCMPM_REGISTER_STEP_PLUGIN(ViscousDamping,
                             "Viscous damping",
                             "Mass-proportional damping of the node "
                             "velocities (an example plugin).")
} // namespace ExamplePlugins
