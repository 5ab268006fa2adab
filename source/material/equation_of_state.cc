#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/equation_of_state.h>
#include <dcmpm/material/interface.h>

#include <deal.II/base/parameter_handler.h>

namespace dcmpm
{
  namespace Material
  {
    void
    EquationOfState::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Equation of state",
        "linear",
        dealii::Patterns::Selection("linear|mie-gruneisen"),
        "The pressure: 'linear' dp = -K tr(D) dt with the bulk modulus K of "
        "Young's modulus and Poisson's ratio; 'mie-gruneisen' with a linear "
        "Us-up Hugoniot, its constants in subsection Mie-Gruneisen (rho_0 is "
        "the body's Density).");
      prm.enter_subsection("Mie-Gruneisen");
      {
        prm.declare_entry("Sound speed",
                          "",
                          dealii::Patterns::Anything(),
                          "c_0 (m/s, > 0) of U_s = c_0 + s u_p.");
        prm.declare_entry("Hugoniot slope",
                          "",
                          dealii::Patterns::Anything(),
                          "s (> 0) of U_s = c_0 + s u_p.");
        prm.declare_entry("Gruneisen parameter",
                          "",
                          dealii::Patterns::Anything(),
                          "Gamma_0 (>= 0), with Gamma rho = Gamma_0 rho_0.");
      }
      prm.leave_subsection();
    }



    void
    EquationOfState::parse_parameters(dealii::ParameterHandler &prm,
                                      const std::string        &section)
    {
      if (prm.get("Equation of state") == "linear")
        {
          type = Type::linear;
          return;
        }
      type                  = Type::mie_gruneisen;
      const std::string mg  = section + "/Mie-Gruneisen";
      const std::string why = "with 'Equation of state = mie-gruneisen'";
      prm.enter_subsection("Mie-Gruneisen");
      try
        {
          sound_speed    = get_required_double(prm, "Sound speed", mg, why);
          hugoniot_slope = get_required_double(prm, "Hugoniot slope", mg, why);
          gruneisen_parameter =
            get_required_double(prm, "Gruneisen parameter", mg, why);
        }
      catch (...)
        {
          prm.leave_subsection();
          throw;
        }
      prm.leave_subsection();
      DCMPM_CHECK_INPUT(sound_speed > 0,
                        mg << "/Sound speed must be positive, not "
                           << sound_speed << ".");
      DCMPM_CHECK_INPUT(hugoniot_slope > 0,
                        mg << "/Hugoniot slope must be positive, not "
                           << hugoniot_slope << ".");
      DCMPM_CHECK_INPUT(gruneisen_parameter >= 0,
                        mg << "/Gruneisen parameter must not be negative, not "
                           << gruneisen_parameter << ".");
    }
  } // namespace Material
} // namespace dcmpm
