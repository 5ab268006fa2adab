// Heat conduction's set-up (the step plugin of heat/heat_conduction.h):
// the entries of subsection "Heat conduction" and of each body's "Heat",
// their checks, and the particle and node fields it declares. The step
// itself is in heat_conduction.cc.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/heat/heat_conduction.h>
#include <dcmpm/heat/temperature_fit.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <deal.II/base/function.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace dcmpm
{
  template <int dim>
  void
  HeatConduction<dim>::declare_parameters(ParameterHandler &prm)
  {
    HeatConductionParameters defaults;
    ParameterVisitor         visitor(prm, ParameterVisitor::Mode::declare);
    defaults.visit(visitor);
  }



  template <int dim>
  void
  HeatConduction<dim>::parse_parameters(ParameterHandler &prm)
  {
    ParameterVisitor visitor(prm, ParameterVisitor::Mode::parse);
    parameters.visit(visitor);
  }



  template <int dim>
  void
  HeatConduction<dim>::declare_fields(StepPlugins::StepState<dim> &state)
  {
    const Parameters &all = state.parameters;
    small_nodes           = &state.small_nodes;
    communicator          = state.communicator;
    axisymmetric          = (all.simulation.geometry == Geometry::axisymmetric);
    mechanics             = all.simulation.mechanics;
    grid                  = &state.grid;
    ParticleStore<dim> &particles = state.particles;
    NodeFields<dim>    &nodes     = state.nodes;
    // One specific heat per body: the heat a material model makes of its
    // dissipation is the heat conduction counts and moves.
    for (unsigned int b = 0; b < state.materials.size(); ++b)
      {
        const double model  = state.materials[b]->specific_heat();
        const double heat_c = all.bodies[b].heat.specific_heat;
        DCMPM_CHECK_INPUT(model == 0 ||
                            std::abs(model - heat_c) <= 1e-12 * model,
                          "Body " << b << "/Heat/Specific heat (" << heat_c
                                  << ") differs from the material "
                                     "model's Specific heat ("
                                  << model << "): give both the same value.");
      }
    for (unsigned int b = 0; b < all.bodies.size(); ++b)
      {
        densities.push_back(all.bodies[b].density);
        const HeatBodyParameters &heat = all.bodies[b].heat;
        DCMPM_CHECK_INPUT(heat.specific_heat > 0,
                          "Body " << b
                                  << "/Heat/Specific heat must be positive "
                                     "with heat conduction on, not "
                                  << heat.specific_heat << ".");
        bodies.push_back(heat);
        specific_heats.push_back(heat.specific_heat);
        // The conductivity: k I, or the tensor given row by row.
        Tensor<2, dim>             K;
        const std::vector<double> &entries = heat.conductivity_tensor;
        isotropic.push_back(entries.empty());
        if (entries.empty())
          K = heat.conductivity * unit_symmetric_tensor<dim>();
        else
          {
            DCMPM_CHECK_INPUT(entries.size() == dim * dim,
                              "Body " << b << "/Heat/Conductivity tensor needs "
                                      << dim * dim
                                      << " numbers (row by row) in " << dim
                                      << "D, not " << entries.size() << ".");
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                K[i][j] = entries[i * dim + j];
            DCMPM_CHECK_INPUT((K - transpose(K)).norm() <= 1e-12 * K.norm(),
                              "Body " << b
                                      << "/Heat/Conductivity tensor must be "
                                         "symmetric.");
          }
        // Positive semi-definite (heat flows down the gradient): every
        // principal minor >= 0 (no eigenvalue solver: deal.II's 2D one
        // asserts on a round-off negative discriminant of k I).
        const double tolerance = 1e-12 * K.norm() * K.norm();
        bool         definite  = true;
        for (unsigned int i = 0; i < dim; ++i)
          {
            definite = definite && K[i][i] >= 0;
            for (unsigned int j = i + 1; j < dim; ++j)
              definite =
                definite && K[i][i] * K[j][j] - K[i][j] * K[j][i] >= -tolerance;
          }
        definite = definite && determinant(K) >= -tolerance * K.norm();
        DCMPM_CHECK_INPUT(definite,
                          "Body " << b
                                  << "/Heat/Conductivity tensor must be "
                                     "positive semi-definite.");
        // The step limit and the auto threshold take a bound on the
        // largest eigenvalue: Gershgorin's (exact for a diagonal tensor).
        double largest = 0;
        for (unsigned int i = 0; i < dim; ++i)
          {
            double row = 0;
            for (unsigned int j = 0; j < dim; ++j)
              row += std::abs(K[i][j]);
            largest = std::max(largest, row);
          }
        max_conductivity.push_back(largest);
        conductivity_tensors.push_back(K);
        // A source that is the number 0 costs nothing per particle.
        bool zero = false;
        try
          {
            std::size_t end = 0;
            zero =
              (std::stod(heat.source, &end) == 0 &&
               heat.source.find_first_not_of(" ", end) == std::string::npos);
          }
        catch (...)
          {}
        if (zero)
          sources.emplace_back();
        else
          {
            sources.push_back(parse_expression<dim>(heat.source,
                                                    heat.constants,
                                                    1,
                                                    true,
                                                    "Body " +
                                                      std::to_string(b) +
                                                      "/Heat/Heat source"));
            has_sources = true;
          }
      }

    // A material model with a temperature (J2 plasticity) declared the
    // field already: conduction carries that one.
    temperature_field = particles.field_index("temperature");
    if (temperature_field == numbers::invalid_unsigned_int)
      temperature_field =
        particles.template declare_field<double>("temperature",
                                                 FieldKind::scalar,
                                                 FieldFlags::persistent |
                                                   FieldFlags::output);

    using namespace NodeFieldFlags;
    capacity_field = nodes.template declare_field<double>("heat_capacity",
                                                          particle_sum | output,
                                                          "node_heat_capacity");
    energy_field =
      nodes.template declare_field<double>("thermal_energy", particle_sum);
    stiffness_field =
      small_nodes->automatic() ?
        nodes.template declare_field<double>("conduction_stiffness",
                                             particle_sum) :
        numbers::invalid_unsigned_int;
    node_temperature_field =
      nodes.template declare_field<double>("node_temperature",
                                           output,
                                           "node_temperature");
    change_field =
      nodes.template declare_field<double>("temperature_change", none);
    flow_field = nodes.template declare_field<double>("heat_flow", none);
    ratio_field =
      nodes.template declare_field<double>("conduction_step_ratio", none);
    if (parameters.temperature_gradient == TemperatureGradient::updated)
      {
        gradient_field = particles.template declare_field<Tensor<1, dim>>(
          "temperature_gradient",
          FieldKind::vector,
          FieldFlags::persistent);
        updated_field =
          nodes.template declare_field<double>("updated_temperature", none);
      }
  }



  // The members defined here: the class is instantiated in
  // heat_conduction.cc.
#define DCMPM_INSTANTIATE(dim)                                               \
  template void HeatConduction<dim>::declare_parameters(ParameterHandler &); \
  template void HeatConduction<dim>::parse_parameters(ParameterHandler &);   \
  template void HeatConduction<dim>::declare_fields(                         \
    StepPlugins::StepState<dim> &);
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE



  namespace
  {
    // Files written for earlier versions name the switch in this
    // subsection.
    const bool mechanics_moved = []() {
      ParameterExtensions::add_moved_entry(
        "Mechanics",
        "'Mechanics' is an entry of subsection 'Simulation'.");
      return true;
    }();
  } // namespace



  namespace
  {
    /// "id: value, ..." into a map (the pattern has checked the form).
    std::map<unsigned int, double>
    parse_boundary_values(const std::string &text)
    {
      std::map<unsigned int, double> values;
      for (const std::string &pair : Utilities::split_string_list(text, ','))
        {
          const std::vector<std::string> key_value =
            Utilities::split_string_list(pair, ':');
          values[Utilities::string_to_int(key_value[0])] =
            Utilities::string_to_double(key_value[1]);
        }
      return values;
    }

    std::string
    format_boundary_values(const std::map<unsigned int, double> &values)
    {
      std::string text;
      for (const auto &[id, value] : values)
        text += (text.empty() ? "" : ", ") + std::to_string(id) + ": " +
                Patterns::Tools::to_string(value);
      return text;
    }
  } // namespace



  void
  HeatConductionParameters::visit(ParameterVisitor &v)
  {
    v.selection(
      "Temperature gradient",
      temperature_gradient,
      {{"projected", TemperatureGradient::projected},
       {"updated", TemperatureGradient::updated}},
      "Where the temperature gradient of the heat flow comes from. "
      "projected: the node temperatures projected from the particles this "
      "step (stable whatever the node heat capacities). updated: carried by "
      "the particles and updated at the end of a step from the C-weighted "
      "updated node temperatures, as the stress is from the updated "
      "velocities: the form in which a node of small heat capacity limits "
      "the step without the small-mass algorithm (doc/heat_conduction.md).");
    v.selection(
      "Temperature projection",
      temperature_projection,
      {{"lumped", TemperatureProjection::lumped},
       {"linear", TemperatureProjection::linear}},
      "How the node temperatures come from the particles. lumped: "
      "sum_p m_p c_p T_p S_i / H_i (as the velocity, eq. 13). linear: the "
      "value at the node of the S_i-weighted linear least-squares fit to "
      "the particles around it, which is exact for linear fields on any "
      "mesh; the lumped value is biased by the gradient times the offset "
      "of the particles' centroid from the node, an error of first order "
      "on distorted meshes (doc/heat_conduction.md).");
    std::string         fixed = format_boundary_values(fixed_temperature);
    std::string         flux  = format_boundary_values(heat_flux);
    const Patterns::Map pattern(Patterns::Integer(0, 255),
                                Patterns::Double(
                                  -Patterns::Double::max_double_value));
    v.entry("Fixed temperature",
            fixed,
            pattern,
            "Temperature per boundary id, e.g. '0: 300, 1: 400': the nodes "
            "of those faces keep it. Ids listed in neither this nor 'Heat "
            "flux' are insulated.");
    v.entry("Heat flux",
            flux,
            pattern,
            "Heat flux into the body per unit area per boundary id, e.g. "
            "'2: 1e4' (power per area; axisymmetric: per area of the "
            "surface of revolution), applied to the nodes of those faces "
            "that carry material.");
    if (v.declaring())
      return;
    fixed_temperature = parse_boundary_values(fixed);
    heat_flux         = parse_boundary_values(flux);
  }



  void
  HeatBodyParameters::visit(ParameterVisitor &v)
  {
    v.entry("Conductivity",
            conductivity,
            Patterns::Double(0),
            "Thermal conductivity k (power / (length temperature)); 0: the "
            "body does not conduct.");
    v.entry("Conductivity tensor",
            conductivity_tensor,
            Patterns::List(Patterns::Double(), 0, 9),
            "Empty: isotropic, k I with the 'Conductivity' above. Else the "
            "anisotropic conductivity tensor, dim x dim numbers row by row "
            "(symmetric, positive semi-definite), e.g. '2, 0, 0, 0.5' in 2D; "
            "'Conductivity' is then not used.");
    v.entry("Specific heat",
            specific_heat,
            Patterns::Double(0),
            "Specific heat c (energy / (mass temperature)): the particle's "
            "heat capacity is m_p c. With J2 plasticity give the model's "
            "own 'Specific heat'.");
    v.entry("Initial temperature",
            initial_temperature,
            Patterns::Anything(),
            "The body's initial temperature as a function of x, y, z; "
            "empty: the material model's (J2 plasticity's 'Initial "
            "temperature'), else 0.");
    v.entry("Heat source",
            source,
            Patterns::Anything(),
            "Heat source per unit volume (power / volume) as a function of "
            "x, y, z and t.");
    v.entry("Constants",
            constants,
            Patterns::Anything(),
            "Constants for the heat source and the initial temperature, "
            "as 'q0=1e6, ...'.");
  }
} // namespace dcmpm
