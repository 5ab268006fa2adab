#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/material/johnson_cook_damage.h>

#include <deal.II/base/parameter_handler.h>

namespace dcmpm
{
  namespace Material
  {
    void
    JohnsonCookDamage::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Damage model",
                        "none",
                        dealii::Patterns::Selection("none|johnson cook"),
                        "'johnson cook': damage D from the strain to fracture "
                        "eps_f = [D1 + D2 exp(D3 sigma*)][1 + D4 ln "
                        "epsdot*][1 + D5 T*], its constants in subsection "
                        "Johnson-Cook damage; a particle at D = 1 carries no "
                        "deviatoric stress and no tension.");
      prm.enter_subsection("Johnson-Cook damage");
      {
        for (const char *name : {"D1", "D2", "D3", "D4", "D5"})
          prm.declare_entry(name,
                            "",
                            dealii::Patterns::Anything(),
                            std::string("Johnson-Cook damage constant ") +
                              name + ".");
        prm.declare_entry("Reference strain rate",
                          "1",
                          dealii::Patterns::Double(),
                          "epsdot_0, 1/s (> 0), of the rate term.");
      }
      prm.leave_subsection();
    }



    void
    JohnsonCookDamage::parse_parameters(dealii::ParameterHandler &prm,
                                        const std::string        &section)
    {
      enabled = (prm.get("Damage model") == "johnson cook");
      if (!enabled)
        return;
      const std::string jc  = section + "/Johnson-Cook damage";
      const std::string why = "with 'Damage model = johnson cook'";
      prm.enter_subsection("Johnson-Cook damage");
      try
        {
          d1                    = get_required_double(prm, "D1", jc, why);
          d2                    = get_required_double(prm, "D2", jc, why);
          d3                    = get_required_double(prm, "D3", jc, why);
          d4                    = get_required_double(prm, "D4", jc, why);
          d5                    = get_required_double(prm, "D5", jc, why);
          reference_strain_rate = prm.get_double("Reference strain rate");
        }
      catch (...)
        {
          prm.leave_subsection();
          throw;
        }
      prm.leave_subsection();
      DCMPM_CHECK_INPUT(reference_strain_rate > 0,
                        jc << "/Reference strain rate must be positive, not "
                           << reference_strain_rate << ".");
    }
  } // namespace Material
} // namespace dcmpm
