#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/hardening.h>
#include <dcmpm/material/interface.h>

#include <deal.II/base/parameter_handler.h>

namespace dcmpm
{
  namespace Material
  {
    void
    Hardening::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Anything;
      prm.declare_entry(
        "Hardening law",
        "linear",
        dealii::Patterns::Selection("linear|power law|johnson cook"),
        "The flow stress sigma_y: 'linear' sigma_0 + H eps_p; 'power law' "
        "sigma_0 + K eps_p^n; 'johnson cook' (A + B eps_p^n)(1 + C ln "
        "epsdot*)(1 - T*^m), its constants in subsection Johnson-Cook.");
      prm.declare_entry("Yield stress",
                        "",
                        Anything(),
                        "sigma_0 (Pa, > 0) of the linear and power laws; "
                        "required with them.");
      prm.declare_entry("Hardening modulus",
                        "0",
                        dealii::Patterns::Double(),
                        "H (Pa, >= 0) of the linear law, the slope of the "
                        "flow stress against the plastic strain (0: perfect "
                        "plasticity). For a tangent modulus E_t of the "
                        "uniaxial stress-strain curve H = E E_t / (E - E_t).");
      prm.declare_entry("Hardening coefficient",
                        "",
                        Anything(),
                        "K (Pa, >= 0) of the power law; required with it.");
      prm.declare_entry("Hardening exponent",
                        "",
                        Anything(),
                        "n (>= 0) of the power law; required with it.");
      prm.enter_subsection("Johnson-Cook");
      {
        prm.declare_entry("A", "", Anything(), "Yield stress A, Pa (> 0).");
        prm.declare_entry("B", "", Anything(), "Hardening modulus B, Pa.");
        prm.declare_entry("n", "", Anything(), "Hardening exponent n (>= 0).");
        prm.declare_entry("C",
                          "0",
                          dealii::Patterns::Double(0),
                          "Strain-rate coefficient C.");
        prm.declare_entry("m",
                          "1",
                          dealii::Patterns::Double(),
                          "Thermal softening exponent m (> 0).");
        prm.declare_entry("Reference strain rate",
                          "1",
                          dealii::Patterns::Double(),
                          "epsdot_0, 1/s (> 0); below it the rate term is 1.");
        prm.declare_entry("Reference temperature",
                          "293",
                          dealii::Patterns::Double(),
                          "T_r, K: T* = (T - T_r) / (T_m - T_r).");
        prm.declare_entry("Melting temperature",
                          "",
                          Anything(),
                          "T_m, K (> T_r): no strength at or above it.");
      }
      prm.leave_subsection();
    }



    void
    Hardening::parse_parameters(dealii::ParameterHandler &prm,
                                const std::string        &section)
    {
      const std::string name = prm.get("Hardening law");
      const std::string why  = "with 'Hardening law = " + name + "'";
      if (name == "johnson cook")
        {
          law                  = Law::johnson_cook;
          const std::string jc = section + "/Johnson-Cook";
          prm.enter_subsection("Johnson-Cook");
          try
            {
              yield_stress          = get_required_double(prm, "A", jc, why);
              hardening_modulus     = get_required_double(prm, "B", jc, why);
              exponent              = get_required_double(prm, "n", jc, why);
              rate_coefficient      = prm.get_double("C");
              thermal_exponent      = prm.get_double("m");
              reference_strain_rate = prm.get_double("Reference strain rate");
              reference_temperature = prm.get_double("Reference temperature");
              melting_temperature =
                get_required_double(prm, "Melting temperature", jc, why);
            }
          catch (...)
            {
              prm.leave_subsection();
              throw;
            }
          prm.leave_subsection();
          DCMPM_CHECK_INPUT(yield_stress > 0,
                            jc << "/A (the yield stress) must be positive, not "
                               << yield_stress << ".");
          DCMPM_CHECK_INPUT(hardening_modulus >= 0,
                            jc << "/B must not be negative, not "
                               << hardening_modulus << ".");
          DCMPM_CHECK_INPUT(exponent >= 0,
                            jc << "/n must not be negative, not " << exponent
                               << ".");
          DCMPM_CHECK_INPUT(thermal_exponent > 0,
                            jc << "/m must be positive, not "
                               << thermal_exponent << ".");
          DCMPM_CHECK_INPUT(reference_strain_rate > 0,
                            jc << "/Reference strain rate must be positive, "
                                  "not "
                               << reference_strain_rate << ".");
          DCMPM_CHECK_INPUT(melting_temperature > reference_temperature,
                            jc << "/Melting temperature ("
                               << melting_temperature
                               << ") must exceed the Reference temperature ("
                               << reference_temperature << ").");
          return;
        }
      yield_stress = get_required_double(prm, "Yield stress", section, why);
      DCMPM_CHECK_INPUT(yield_stress > 0,
                        section << "/Yield stress must be positive, not "
                                << yield_stress << ".");
      if (name == "linear")
        {
          law               = Law::linear;
          hardening_modulus = prm.get_double("Hardening modulus");
          DCMPM_CHECK_INPUT(hardening_modulus >= 0,
                            section
                              << "/Hardening modulus must not be negative "
                                 "(softening is not supported), not "
                              << hardening_modulus << ".");
          return;
        }
      law = Law::power_law;
      hardening_modulus =
        get_required_double(prm, "Hardening coefficient", section, why);
      exponent = get_required_double(prm, "Hardening exponent", section, why);
      DCMPM_CHECK_INPUT(hardening_modulus >= 0,
                        section << "/Hardening coefficient must not be "
                                   "negative, not "
                                << hardening_modulus << ".");
      DCMPM_CHECK_INPUT(exponent >= 0,
                        section << "/Hardening exponent must not be negative, "
                                   "not "
                                << exponent << ".");
    }
  } // namespace Material
} // namespace dcmpm
