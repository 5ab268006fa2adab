#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/loads/particle_traction.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>

namespace dcmpm
{
  namespace Loads
  {
    template <int dim>
    ParticleTraction<dim>::ParticleTraction() = default;



    template <int dim>
    ParticleTraction<dim>::~ParticleTraction() = default;



    template <int dim>
    void
    ParticleTraction<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Bodies",
                        "0",
                        Patterns::List(Patterns::Integer(0), 1),
                        "The bodies whose surface particles carry the "
                        "traction, e.g. '0, 2'.");
      prm.declare_entry(
        "Surface",
        "1",
        Patterns::Anything(),
        "Which particles of those bodies carry it: those where this "
        "expression in x, y, z is positive at the start, e.g. 'x - 0.25' or "
        "'x > 0.25' (a comparison is 1 or 0). Choose the outermost layer of "
        "particles: a traction on inner particles loads the body inside.");
      prm.declare_entry(
        "Traction",
        "0; 0; 0",
        Patterns::Anything(),
        "The traction t (force per area, dim components separated by ';') "
        "in x, y, z and t, at the particle's current position and the "
        "step's start time, e.g. 'min(t / 0.5, 1); 0' (a ramp to 1 Pa in "
        "0.5 s). A pressure p on a face with outward normal n is t = -p n.");
      prm.declare_entry("Constants",
                        "",
                        Patterns::Anything(),
                        "Constants for the two expressions, 'name=value, "
                        "...'.");
      prm.declare_entry(
        "Area per particle",
        "0",
        Patterns::Double(0),
        "The surface area A_p each particle of the surface carries (a length "
        "per unit thickness in 2D, 1 in 1D). 0: V_p^((dim-1)/dim) of the "
        "particle's volume at the start, the side of a square or cubic "
        "particle domain (an axisymmetric ring: 2 pi r_p times the side of "
        "its cross-section).");
    }



    template <int dim>
    void
    ParticleTraction<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      bodies.clear();
      for (const std::string &b :
           Utilities::split_string_list(prm.get("Bodies")))
        bodies.push_back(Utilities::string_to_int(b));
      surface           = prm.get("Surface");
      traction          = prm.get("Traction");
      constants         = prm.get("Constants");
      area_per_particle = prm.get_double("Area per particle");
      // A malformed expression is refused here, before the mesh is built.
      parse_expression<dim>(surface,
                            constants,
                            1,
                            false,
                            "Particle traction/Surface");
      traction_function = parse_expression<dim>(traction,
                                                constants,
                                                dim,
                                                true,
                                                "Particle traction/Traction");
    }



    template <int dim>
    void
    ParticleTraction<dim>::declare_fields(StepPlugins::StepState<dim> &state)
    {
      area_field =
        state.particles.template declare_field<double>("traction_area",
                                                       FieldKind::scalar,
                                                       FieldFlags::persistent |
                                                         FieldFlags::output);
      force_field = state.nodes.template declare_field<Tensor<1, dim>>(
        "traction_force",
        NodeFieldFlags::particle_sum);
    }



    template <int dim>
    void
    ParticleTraction<dim>::initialize(StepPlugins::StepState<dim> &state,
                                      const bool                   resumed)
    {
      const Parameters &parameters = state.parameters;
      for (const unsigned int b : bodies)
        DCMPM_CHECK_INPUT(b < parameters.bodies.size(),
                          "Particle traction/Bodies: there is no body "
                            << b << " (the run has " << parameters.bodies.size()
                            << ").");
      DCMPM_CHECK_INPUT(parameters.simulation.mechanics,
                        "Particle traction needs Simulation/Mechanics = "
                        "true (a traction moves the material).");
      DCMPM_CHECK_INPUT(parameters.contact.model == ContactModel::none,
                        "Particle traction with Contact/Model (a velocity "
                        "field per body) is not available: the traction "
                        "would be shared among the fields at a node by "
                        "their masses.");
      if (resumed)
        return;

      ParticleStore<dim>  &particles = state.particles;
      std::vector<double> &area = particles.template field<double>(area_field);
      const std::unique_ptr<Function<dim>> selects =
        parse_expression<dim>(surface,
                              constants,
                              1,
                              false,
                              "Particle traction/Surface");
      const bool axisymmetric =
        (parameters.simulation.geometry == Geometry::axisymmetric);
      unsigned int n_surface = 0;
      for (unsigned int p = 0; p < particles.size(); ++p)
        if (std::find(bodies.begin(), bodies.end(), particles.body[p]) !=
              bodies.end() &&
            selects->value(particles.position[p]) > 0)
          {
            ++n_surface;
            if (area_per_particle > 0)
              area[p] = area_per_particle;
            else if (axisymmetric)
              {
                // A ring: V_p = 2 pi r_p a_p with a_p its cross-section.
                const double ring = 2 * numbers::PI * particles.position[p][0];
                area[p] = ring * std::sqrt(particles.volume[p] / ring);
              }
            else
              area[p] = std::pow(particles.volume[p], (dim - 1.0) / dim);
          }
      DCMPM_CHECK_INPUT(Utilities::MPI::sum(n_surface, state.communicator) > 0,
                        "Particle traction: no particle of the bodies listed "
                        "in 'Bodies' lies where 'Surface = "
                          << surface << "' is positive.");
    }



    template <int dim>
    std::string
    ParticleTraction<dim>::description() const
    {
      return "particle traction t = (" + traction + ") on the particles of " +
             "the surface " + surface;
    }



    template <int dim>
    void
    ParticleTraction<dim>::add_particle_sums(StepPlugins::StepState<dim> &state)
    {
      const ParticleStore<dim>  &particles = state.particles;
      const std::vector<double> &area =
        particles.template field<double>(area_field);
      std::vector<Tensor<1, dim>> &force =
        state.nodes.template field<Tensor<1, dim>>(force_field);
      traction_function->set_time(state.time);
      Vector<double> t(dim);
      total_force = Tensor<1, dim>();
      for (unsigned int p = 0; p < particles.size(); ++p)
        if (area[p] > 0)
          {
            traction_function->vector_value(particles.position[p], t);
            Tensor<1, dim> f;
            for (unsigned int d = 0; d < dim; ++d)
              f[d] = t[d] * area[p];
            total_force += f;
            const unsigned int *cell_nodes = state.transfer.particle_nodes(p);
            const double       *N          = state.transfer.shape_values(p);
            for (unsigned int v = 0; v < state.transfer.n_nodes_per_particle();
                 ++v)
              force[cell_nodes[v]] += N[v] * f;
          }
      total_force = Utilities::MPI::sum(total_force, state.communicator);
    }



    template <int dim>
    void
    ParticleTraction<dim>::after_particles_to_grid(
      StepPlugins::StepState<dim> &state)
    {
      const std::vector<Tensor<1, dim>> &force =
        state.nodes.template field<Tensor<1, dim>>(force_field);
      for (unsigned int i = 0; i < force.size(); ++i)
        state.nodes.external_force[i] += force[i];
    }



    template <int dim>
    std::vector<std::string>
    ParticleTraction<dim>::history_columns() const
    {
      std::vector<std::string> columns;
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("traction_force_") + "xyz"[d]);
      return columns;
    }



    template <int dim>
    std::vector<double>
    ParticleTraction<dim>::history_values(
      const StepPlugins::StepState<dim> &) const
    {
      return std::vector<double>(total_force.begin_raw(),
                                 total_force.end_raw());
    }



    template class ParticleTraction<1>;
    template class ParticleTraction<2>;
    template class ParticleTraction<3>;

    DCMPM_REGISTER_STEP_PLUGIN(
      ParticleTraction,
      "Particle traction",
      "A traction t(x, t) (force per area) on the particles of bodies' "
      "surfaces, an external force at the nodes (doc/loads.md).")
  } // namespace Loads
} // namespace dcmpm
