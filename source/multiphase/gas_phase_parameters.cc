#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/multiphase/gas_phase.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <limits>
#include <sstream>

// The gas phase's entries of 'subsection Gas' and its description; the
// coupled step is in gas_phase.cc.

namespace dcmpm
{
  namespace Multiphase
  {
    namespace
    {
      // "a, b, c" -> a Tensor; one value stands for every component.
      template <int dim>
      Tensor<1, dim>
      parse_vector(const std::string &text, const std::string &entry)
      {
        const std::vector<double> values = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(text, ','));
        DCMPM_CHECK_INPUT(values.size() == 1 || values.size() >= dim,
                          "Gas/" << entry << " needs 1 or " << dim
                                 << " components, not '" << text << "'.");
        Tensor<1, dim> result;
        for (unsigned int d = 0; d < dim; ++d)
          result[d] =
            values.size() == 1 ? (d == 0 ? values[0] : 0.0) : values[d];
        return result;
      }

      // Whether @p text is one number (then in @p value).
      bool
      is_number(const std::string &text, double &value)
      {
        const std::string trimmed = dealii::Utilities::trim(text);
        std::size_t       end     = 0;
        try
          {
            value = std::stod(trimmed, &end);
          }
        catch (...)
          {
            return false;
          }
        return end == trimmed.size() && std::isfinite(value);
      }

      // Whether @p text is a list of numbers separated by ','.
      bool
      is_number_list(const std::string &text)
      {
        double value = 0;
        for (const std::string &item :
             dealii::Utilities::split_string_list(text, ','))
          if (!is_number(item, value))
            return false;
        return true;
      }
    } // namespace



    template <int dim>
    void
    GasPhase<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.declare_entry("Ratio of specific heats",
                        "1.4",
                        Patterns::Double(1.0),
                        "gamma of the ideal gas (1.4 for air).");
      prm.declare_entry("Density",
                        "",
                        Patterns::Anything(),
                        "The gas's initial material density rho_g^0 "
                        "(required; air at one atmosphere and 20 C: "
                        "1.204 kg/m^3 = 1.204e-3 g/cm^3): a number, or a "
                        "function of x, y, z (deal.II FunctionParser "
                        "syntax, e.g. 'x < 0.5 ? 1 : 0.125'), positive "
                        "everywhere. It fills what the material points "
                        "leave of each node's control volume: theta_g = 1 - "
                        "theta_s.");
      prm.declare_entry("Pressure",
                        "",
                        Patterns::Anything(),
                        "The initial pressure P_0 (required; one "
                        "atmosphere: 101325 Pa = 1.01325e6 dyn/cm^2): a "
                        "number or a function of x, y, z, positive "
                        "everywhere. The gas has no energy equation: it "
                        "stays on the isentrope P = P_0 (rho_g^0 / "
                        "Density)^gamma, so Pressure / Density^gamma must be "
                        "the same everywhere (write a varying pressure as "
                        "P_ref * (density / rho_ref)^gamma). The material "
                        "points start at sigma = -P I, in equilibrium with "
                        "it.");
      prm.declare_entry("Initial velocity",
                        "0",
                        Patterns::Anything(),
                        "The gas's initial velocity: dim numbers separated "
                        "by ',', or dim functions of x, y, z separated by "
                        "';'.");
      prm.declare_entry("Constants",
                        "",
                        Patterns::Anything(),
                        "Constants for the expressions of this subsection, "
                        "as 'name=value, name=value'.");
      prm.declare_entry(
        "Boundary types",
        "",
        Patterns::Map(Patterns::Integer(0, 255),
                      Patterns::Selection("wall|inflow|pressure outlet")),
        "The gas's condition per boundary id, e.g. '0: inflow, 1: pressure "
        "outlet'; ids not listed are walls (no flow through, slip). "
        "inflow: the gas enters with 'Inflow density' and 'Inflow "
        "velocity' (the boundary nodes keep that velocity); pressure "
        "outlet: the pressure outside is 'Outlet pressure'.");
      prm.declare_entry("Inflow density",
                        "",
                        Patterns::Anything(),
                        "Material density of the gas that flows in (empty: "
                        "'Density').");
      prm.declare_entry("Inflow velocity",
                        "0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Velocity of the gas that flows in.");
      prm.declare_entry("Outlet pressure",
                        "",
                        Patterns::Anything(),
                        "Pressure outside a pressure outlet (empty: "
                        "'Pressure').");
      prm.declare_entry("Drag coefficient",
                        "0",
                        Patterns::Double(0),
                        "kappa of the phase interaction force per unit "
                        "volume kappa (u_g - u_s) on the solid (minus it on "
                        "the gas), solved pointwise and implicitly (the "
                        "paper's eq. 48); 0: no drag.");
      prm.declare_entry("Courant number",
                        "0.5",
                        Patterns::Double(0),
                        "With 'Time step mode = cfl': the step is also at "
                        "most this times the gas's own limit min_i V_i / "
                        "sum_faces |A| (|u . n| + c).");
    }



    template <int dim>
    void
    GasPhase<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      gamma         = prm.get_double("Ratio of specific heats");
      density_text  = dealii::Utilities::trim(prm.get("Density"));
      pressure_text = dealii::Utilities::trim(prm.get("Pressure"));
      velocity_text = dealii::Utilities::trim(prm.get("Initial velocity"));
      const std::string constants = prm.get("Constants");
      for (const auto &[entry, text] :
           {std::make_pair("Density", density_text),
            std::make_pair("Pressure", pressure_text)})
        DCMPM_CHECK_INPUT(!text.empty(),
                          "Gas/" << entry
                                 << " must be given (it has no default).");
      density_function.reset();
      pressure_function.reset();
      velocity_function.reset();
      if (is_number(density_text, initial_density) &&
          is_number(pressure_text, initial_pressure))
        {
          DCMPM_CHECK_INPUT(initial_density > 0,
                            "Gas/Density must be positive, not "
                              << initial_density << ".");
          DCMPM_CHECK_INPUT(initial_pressure > 0,
                            "Gas/Pressure must be positive, not "
                              << initial_pressure << ".");
        }
      else
        {
          // (A number is a constant function; the reference point is set
          // from the nodes' values in set_initial_state().)
          density_function  = parse_expression<dim>(density_text,
                                                   constants,
                                                   1,
                                                   false,
                                                   "Gas/Density");
          pressure_function = parse_expression<dim>(pressure_text,
                                                    constants,
                                                    1,
                                                    false,
                                                    "Gas/Pressure");
          initial_density   = 0;
          initial_pressure  = 0;
        }
      if (is_number_list(velocity_text))
        initial_velocity = parse_vector<dim>(velocity_text, "Initial velocity");
      else
        velocity_function = parse_expression<dim>(velocity_text,
                                                  constants,
                                                  dim,
                                                  false,
                                                  "Gas/Initial velocity");
      inflow_velocity =
        parse_vector<dim>(prm.get("Inflow velocity"), "Inflow velocity");
      const bool uniform = (density_function == nullptr);
      const bool no_inflow_density =
        dealii::Utilities::trim(prm.get("Inflow density")).empty();
      const bool no_outlet_pressure =
        dealii::Utilities::trim(prm.get("Outlet pressure")).empty();
      inflow_density =
        no_inflow_density ?
          initial_density :
          Material::get_required_double(prm, "Inflow density", "Gas", "");
      outlet_pressure =
        no_outlet_pressure ?
          initial_pressure :
          Material::get_required_double(prm, "Outlet pressure", "Gas", "");
      drag_coefficient = prm.get_double("Drag coefficient");
      courant_number   = prm.get_double("Courant number");
      boundary_types.clear();
      for (const std::string &pair :
           dealii::Utilities::split_string_list(prm.get("Boundary types"), ','))
        {
          const std::vector<std::string> key_value =
            dealii::Utilities::split_string_list(pair, ':');
          const auto id = static_cast<types::boundary_id>(
            dealii::Utilities::string_to_int(key_value[0]));
          boundary_types[id] =
            key_value[1] == "inflow"          ? BoundaryType::inflow :
            key_value[1] == "pressure outlet" ? BoundaryType::pressure_outlet :
                                                BoundaryType::wall;
        }
      for (const auto &[id, type] : boundary_types)
        {
          DCMPM_CHECK_INPUT(uniform || type != BoundaryType::inflow ||
                              !no_inflow_density,
                            "Gas/Inflow density must be given for the inflow "
                            "at boundary "
                              << id
                              << ": Gas/Density is a function of position.");
          DCMPM_CHECK_INPUT(uniform || type != BoundaryType::pressure_outlet ||
                              !no_outlet_pressure,
                            "Gas/Outlet pressure must be given for the outlet "
                            "at boundary "
                              << id
                              << ": Gas/Pressure is a function of position.");
        }
      // (Unset with a function of position: not used, as checked above.)
      DCMPM_CHECK_INPUT(
        ((no_inflow_density && !uniform) || inflow_density > 0) &&
          ((no_outlet_pressure && !uniform) || outlet_pressure > 0),
        "Gas/Inflow density and Outlet pressure must be "
        "positive.");
    }



    template <int dim>
    std::string
    GasPhase<dim>::description() const
    {
      std::ostringstream text;
      text << "a gas phase (gamma = " << gamma;
      if (density_function == nullptr)
        text << ", rho_0 = " << initial_density
             << ", P_0 = " << initial_pressure;
      else
        text << ", rho_0 = '" << density_text << "', P_0 = '" << pressure_text
             << "'";
      if (velocity_function != nullptr)
        text << ", u_0 = '" << velocity_text << "'";
      if (drag_coefficient > 0)
        text << ", drag " << drag_coefficient;
      text << ")";
      return text.str();
    }



    // Only the members defined here: the class is instantiated in
    // gas_phase.cc.
#define DCMPM_INSTANTIATE(dim)                                                 \
  template void GasPhase<dim>::declare_parameters(dealii::ParameterHandler &); \
  template void GasPhase<dim>::parse_parameters(dealii::ParameterHandler &);   \
  template std::string GasPhase<dim>::description() const;
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace Multiphase
} // namespace dcmpm
