#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/loads/absorbing_boundary.h>
#include <dcmpm/loads/boundary_ids.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/tria.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace dcmpm
{
  namespace Loads
  {
    template <int dim>
    void
    AbsorbingBoundary<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_boundary_ids(prm,
                           "The boundary ids whose faces absorb, e.g. '2'.");
      prm.declare_entry("Density",
                        "0",
                        Patterns::Double(0),
                        "The density rho of the material at the boundary.");
      prm.declare_entry(
        "P-wave speed",
        "0",
        Patterns::Double(0),
        "Its dilatational wave speed c_p: sqrt((lambda + 2 mu) / rho) (in 1D "
        "sqrt(E / rho)).");
      prm.declare_entry("S-wave speed",
                        "0",
                        Patterns::Double(0),
                        "Its shear wave speed c_s = sqrt(mu / rho).");
      prm.declare_entry("Normal coefficient",
                        "1",
                        Patterns::Double(0),
                        "a of the normal dashpot a rho c_p.");
      prm.declare_entry("Tangential coefficient",
                        "1",
                        Patterns::Double(0),
                        "b of the tangential dashpot b rho c_s.");
    }



    template <int dim>
    void
    AbsorbingBoundary<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      boundary_ids      = read_boundary_ids(prm, "Absorbing boundary");
      density           = prm.get_double("Density");
      p_wave_speed      = prm.get_double("P-wave speed");
      s_wave_speed      = prm.get_double("S-wave speed");
      normal_factor     = prm.get_double("Normal coefficient");
      tangential_factor = prm.get_double("Tangential coefficient");
      DCMPM_CHECK_INPUT(density > 0 && p_wave_speed > 0,
                        "Absorbing boundary needs the material's Density and "
                        "P-wave speed (both positive; given "
                          << density << " and " << p_wave_speed << ").");
    }



    template <int dim>
    void
    AbsorbingBoundary<dim>::initialize(StepPlugins::StepState<dim> &state,
                                       const bool)
    {
      const Parameters &parameters = state.parameters;
      DCMPM_CHECK_INPUT(parameters.simulation.mechanics,
                        "Absorbing boundary needs Simulation/Mechanics = "
                        "true.");
      DCMPM_CHECK_INPUT(parameters.algorithm.mass_matrix == "lumped",
                        "Absorbing boundary with 'Algorithm/Mass matrix = "
                          << parameters.algorithm.mass_matrix
                          << "' is not available: the dashpots act on the "
                             "lumped node velocities.");
      DCMPM_CHECK_INPUT(parameters.contact.model == ContactModel::none,
                        "Absorbing boundary with Contact/Model (a velocity "
                        "field per body) is not available.");
      check_boundary_ids(state.grid,
                         parameters,
                         boundary_ids,
                         "Absorbing boundary");
      axisymmetric = (parameters.simulation.geometry == Geometry::axisymmetric);
      find_nodes(state);
    }



    template <int dim>
    void
    AbsorbingBoundary<dim>::find_nodes(const StepPlugins::StepState<dim> &state)
    {
      BoundaryNodes<dim> boundary =
        boundary_nodes(state.grid, boundary_ids, axisymmetric);
      nodes   = std::move(boundary.nodes);
      areas   = std::move(boundary.areas);
      normals = std::move(boundary.normals);
    }



    template <int dim>
    void
    AbsorbingBoundary<dim>::after_repartition(
      StepPlugins::StepState<dim> &state)
    {
      find_nodes(state);
    }



    template <int dim>
    std::string
    AbsorbingBoundary<dim>::description() const
    {
      const std::string ids = format_boundary_ids(boundary_ids);
      return "absorbing boundary (rho c_p = " +
             std::to_string(density * p_wave_speed) + ") on boundary ids " +
             ids;
    }



    template <int dim>
    void
    AbsorbingBoundary<dim>::after_particles_to_grid(
      StepPlugins::StepState<dim> &state)
    {
      NodeFields<dim>   &f       = state.nodes;
      const unsigned int n_owned = state.grid.n_owned_nodes();
      const double       normal  = normal_factor * density * p_wave_speed;
      const double   tangential  = tangential_factor * density * s_wave_speed;
      Tensor<1, dim> local;
      for (unsigned int k = 0; k < nodes.size(); ++k)
        {
          const unsigned int i = nodes[k];
          if (f.mass[i] <= 0)
            continue;
          const Tensor<1, dim> u   = f.momentum[i] / f.mass[i];
          const Tensor<1, dim> n   = normals[k];
          const double         u_n = u * n;
          // A node of small mass: a dashpot stronger than m_i / dt would
          // reverse its velocity within the step (and grow); capped, it
          // stops the velocity instead. Nodes of full cells, with
          // A rho c dt / m = 2 c dt / h, stay below the cap at CFL < 0.5.
          const double         cap = state.dt > 0 ? f.mass[i] / state.dt :
                                                    std::numeric_limits<double>::max();
          const Tensor<1, dim> force =
            -(std::min(areas[k] * normal, cap) * u_n * n +
              std::min(areas[k] * tangential, cap) * (u - u_n * n));
          f.external_force[i] += force;
          if (i < n_owned)
            local += force;
        }
      total_force = Utilities::MPI::sum(local, state.communicator);
    }



    template <int dim>
    std::vector<std::string>
    AbsorbingBoundary<dim>::history_columns() const
    {
      std::vector<std::string> columns;
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("dashpot_force_") + "xyz"[d]);
      return columns;
    }



    template <int dim>
    std::vector<double>
    AbsorbingBoundary<dim>::history_values(
      const StepPlugins::StepState<dim> &) const
    {
      return std::vector<double>(total_force.begin_raw(),
                                 total_force.end_raw());
    }



    template class AbsorbingBoundary<1>;
    template class AbsorbingBoundary<2>;
    template class AbsorbingBoundary<3>;

    DCMPM_REGISTER_STEP_PLUGIN(
      AbsorbingBoundary,
      "Absorbing boundary",
      "Lysmer-Kuhlemeyer viscous dashpots on faces of the mesh's boundary, "
      "which take out waves arriving at them (doc/loads.md).")
  } // namespace Loads
} // namespace dcmpm
