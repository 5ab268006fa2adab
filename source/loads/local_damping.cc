#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/loads/local_damping.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <algorithm>
#include <cmath>

namespace dcmpm
{
  namespace Loads
  {
    template <int dim>
    void
    LocalDamping<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Damping coefficient",
                        "0.05",
                        Patterns::Double(),
                        "Cundall's alpha in [0, 1): the damping force is "
                        "alpha times the node's unbalanced force.");
    }



    template <int dim>
    void
    LocalDamping<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      alpha = prm.get_double("Damping coefficient");
      DCMPM_CHECK_INPUT(alpha >= 0 && alpha < 1,
                        "Local damping/Damping coefficient must lie in "
                        "[0, 1), not "
                          << alpha << ".");
    }



    template <int dim>
    void
    LocalDamping<dim>::initialize(StepPlugins::StepState<dim> &state,
                                  const bool)
    {
      DCMPM_CHECK_INPUT(state.parameters.simulation.mechanics,
                        "Local damping needs Simulation/Mechanics = true.");
    }



    template <int dim>
    std::string
    LocalDamping<dim>::description() const
    {
      return "local damping alpha = " + std::to_string(alpha);
    }



    template <int dim>
    void
    LocalDamping<dim>::after_lagrangian_velocities(
      StepPlugins::StepState<dim> &state)
    {
      NodeFields<dim>   &f       = state.nodes;
      const unsigned int n_owned = state.grid.n_owned_nodes();
      double             work    = 0;
      for (unsigned int i = 0; i < f.mass.size(); ++i)
        {
          if (f.mass[i] <= 0)
            continue;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double u_n    = f.velocity[i][d];
              const double u_L    = f.lagrangian_velocity[i][d];
              const double change = u_L - u_n;
              const double mid    = 0.5 * (u_n + u_L);
              if (mid == 0)
                continue;
              // alpha |F| dt / m against the motion; a velocity of the
              // motion's sign is stopped, not reversed.
              double u_damped =
                u_L - std::copysign(alpha * std::abs(change), mid);
              if ((mid > 0 && u_L >= 0 && u_damped < 0) ||
                  (mid < 0 && u_L <= 0 && u_damped > 0))
                u_damped = 0;
              f.lagrangian_velocity[i][d] = u_damped;
              if (i < n_owned)
                work += 0.5 * f.mass[i] * (u_damped - u_L) * (u_n + u_damped);
            }
        }
      state.external_work += Utilities::MPI::sum(work, state.communicator);
    }



    template class LocalDamping<1>;
    template class LocalDamping<2>;
    template class LocalDamping<3>;

    DCMPM_REGISTER_STEP_PLUGIN(
      LocalDamping,
      "Local damping",
      "Cundall's local non-viscous damping, for runs that must reach "
      "equilibrium (doc/loads.md).")
  } // namespace Loads
} // namespace dcmpm
