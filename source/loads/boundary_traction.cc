#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/grid/boundary_faces.h>
#include <dcmpm/loads/boundary_ids.h>
#include <dcmpm/loads/boundary_traction.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <algorithm>

namespace dcmpm
{
  namespace Loads
  {
    template <int dim>
    BoundaryTraction<dim>::BoundaryTraction() = default;



    template <int dim>
    BoundaryTraction<dim>::~BoundaryTraction() = default;



    template <int dim>
    void
    BoundaryTraction<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      declare_boundary_ids(prm,
                           "The boundary ids whose faces carry the load, e.g. "
                           "'1'.");
      prm.declare_entry(
        "Traction",
        "0; 0; 0",
        Patterns::Anything(),
        "The traction t (force per area, dim components separated by ';') "
        "in x, y, z and t, e.g. 'min(t / 0.5, 1); 0'.");
      prm.declare_entry("Pressure",
                        "0",
                        Patterns::Anything(),
                        "A pressure p in x, y, z and t, added as the "
                        "traction -p n (n: the face's outward normal).");
      prm.declare_entry("Constants",
                        "",
                        Patterns::Anything(),
                        "Constants for the two expressions, 'name=value, "
                        "...'.");
    }



    template <int dim>
    void
    BoundaryTraction<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      boundary_ids      = read_boundary_ids(prm, "Boundary traction");
      traction          = prm.get("Traction");
      pressure          = prm.get("Pressure");
      constants         = prm.get("Constants");
      traction_function = parse_expression<dim>(traction,
                                                constants,
                                                dim,
                                                true,
                                                "Boundary traction/Traction");
      pressure_function = parse_expression<dim>(pressure,
                                                constants,
                                                1,
                                                true,
                                                "Boundary traction/Pressure");
    }



    template <int dim>
    void
    BoundaryTraction<dim>::declare_fields(StepPlugins::StepState<dim> &state)
    {
      force_field = state.nodes.template declare_field<Tensor<1, dim>>(
        "boundary_load",
        NodeFieldFlags::particle_sum);
    }



    template <int dim>
    void
    BoundaryTraction<dim>::initialize(StepPlugins::StepState<dim> &state,
                                      const bool)
    {
      const Parameters &parameters = state.parameters;
      DCMPM_CHECK_INPUT(parameters.simulation.mechanics,
                        "Boundary traction needs Simulation/Mechanics = "
                        "true.");
      DCMPM_CHECK_INPUT(parameters.contact.model == ContactModel::none,
                        "Boundary traction with Contact/Model (a velocity "
                        "field per body) is not available: the load would "
                        "be shared among the fields at a node by their "
                        "masses.");
      check_boundary_ids(state.grid,
                         parameters,
                         boundary_ids,
                         "Boundary traction");
      axisymmetric = (parameters.simulation.geometry == Geometry::axisymmetric);
      faces        = std::make_unique<BoundaryFaces<dim>>(state.grid, 2);
    }



    template <int dim>
    void
    BoundaryTraction<dim>::after_repartition(StepPlugins::StepState<dim> &state)
    {
      faces = std::make_unique<BoundaryFaces<dim>>(state.grid, 2);
    }



    template <int dim>
    std::string
    BoundaryTraction<dim>::description() const
    {
      const std::string ids = format_boundary_ids(boundary_ids);
      return "boundary traction t = (" + traction + ") - (" + pressure +
             ") n on boundary ids " + ids;
    }



    template <int dim>
    void
    BoundaryTraction<dim>::add_particle_sums(StepPlugins::StepState<dim> &state)
    {
      std::vector<Tensor<1, dim>> &load =
        state.nodes.template field<Tensor<1, dim>>(force_field);
      traction_function->set_time(state.time);
      pressure_function->set_time(state.time);
      Vector<double> t(dim);
      for (const BoundaryFace<dim> &face : faces->faces())
        {
          // Owned cells only: the exchange after P2G adds the processes'
          // parts up.
          if (!face.locally_owned || !contains(boundary_ids, face.boundary_id))
            continue;
          faces->reinit(face);
          const auto &cell_nodes = state.grid.cell_nodes(face.cell);
          for (unsigned int q = 0; q < faces->n_quadrature_points(); ++q)
            {
              const Point<dim> x = faces->quadrature_point(q);
              traction_function->vector_value(x, t);
              Tensor<1, dim> traction_q;
              for (unsigned int d = 0; d < dim; ++d)
                traction_q[d] = t[d];
              traction_q -=
                pressure_function->value(x) * faces->normal_vector(q);
              const double weight =
                faces->JxW(q) * (axisymmetric ? 2 * numbers::PI * x[0] : 1.0);
              for (unsigned int i = 0; i < cell_nodes.size(); ++i)
                load[cell_nodes[i]] +=
                  (faces->shape_value(i, q) * weight) * traction_q;
            }
        }
    }



    template <int dim>
    void
    BoundaryTraction<dim>::after_particles_to_grid(
      StepPlugins::StepState<dim> &state)
    {
      NodeFields<dim>                   &nodes = state.nodes;
      const std::vector<Tensor<1, dim>> &load =
        nodes.template field<Tensor<1, dim>>(force_field);
      const unsigned int n_owned = state.grid.n_owned_nodes();
      Tensor<1, dim>     local;
      for (unsigned int i = 0; i < load.size(); ++i)
        if (nodes.mass[i] > 0)
          {
            nodes.external_force[i] += load[i];
            if (i < n_owned)
              local += load[i];
          }
      total_force = Utilities::MPI::sum(local, state.communicator);
    }



    template <int dim>
    std::vector<std::string>
    BoundaryTraction<dim>::history_columns() const
    {
      std::vector<std::string> columns;
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("boundary_force_") + "xyz"[d]);
      return columns;
    }



    template <int dim>
    std::vector<double>
    BoundaryTraction<dim>::history_values(
      const StepPlugins::StepState<dim> &) const
    {
      return std::vector<double>(total_force.begin_raw(),
                                 total_force.end_raw());
    }



    template class BoundaryTraction<1>;
    template class BoundaryTraction<2>;
    template class BoundaryTraction<3>;

    DCMPM_REGISTER_STEP_PLUGIN(
      BoundaryTraction,
      "Boundary traction",
      "A traction or pressure on faces of the mesh's boundary, integrated "
      "with the Q1 functions (doc/loads.md).")
  } // namespace Loads
} // namespace dcmpm
