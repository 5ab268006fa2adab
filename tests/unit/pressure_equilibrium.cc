// Multiphase::common_pressure_change, the paper's eq. 45 at one node,
// against closed forms:
//  - one ideal gas (isentropic, gamma = 1.4): rho / (rho0* ((P* + dP) /
//    P*)^(1/gamma)) = target gives dP = P* ((rho / (rho0* target))^gamma
//    - 1), for a small change and for compression to half the volume;
//  - one linear solid (K): dP = K (rho / (rho0* target) - 1);
//  - the paper's Example 1 pair at one atmosphere (a solid of 2 g/cm^3
//    with K = 10 GPa at theta = 0.5, air of 1.2 kg/m^3 at theta = 0.5):
//    the residual of eq. 45 below 1e-14, dP > 0 when the target is below
//    the interim sum (the mixture must be compressed) and < 0 above, and
//    exactly 0 when the interim fractions already meet the target (a
//    mixture at rest keeps its pressure);
//  - a target <= 0 is refused.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/multiphase/pressure_equilibrium.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;
using dealii::deallog;
using Phase = Multiphase::PhaseAtNode;

namespace
{
  double
  residual(const std::vector<Phase> &phases,
           const double              target,
           const double              dp)
  {
    double sum = 0;
    for (const Phase &p : phases)
      sum += p.density / p.material_density_at(dp);
    return std::abs(sum - target) / target;
  }
} // namespace

int
main()
{
  initlog();
  const double atmosphere = 101325;

  Phase air;
  air.kind             = Phase::Kind::gas;
  air.material_density = 1.2;
  air.density          = 0.5 * 1.2;
  air.pressure         = atmosphere;
  air.modulus          = 1.4;

  Phase solid;
  solid.kind             = Phase::Kind::solid;
  solid.material_density = 2000;
  solid.density          = 0.5 * 2000;
  solid.pressure         = atmosphere;
  solid.modulus          = 1e10;

  bool gas_ok = true;
  for (const double target : {0.5 * (1 - 1e-6), 0.25, 0.7})
    {
      const double dp = Multiphase::common_pressure_change({air}, target);
      const double exact =
        atmosphere *
        (std::pow(air.density / (air.material_density * target), air.modulus) -
         1);
      std::cout << "gas, target " << target << ": dP " << dp << ", exact "
                << exact << std::endl;
      gas_ok = gas_ok &&
               std::abs(dp - exact) <= 1e-10 * (atmosphere + std::abs(exact));
    }
  deallog << "one gas: the closed form (small change, half and 1.4 times "
             "the volume): "
          << yes_no(gas_ok) << std::endl;

  bool solid_ok = true;
  for (const double target : {0.5 * (1 - 1e-6), 0.45})
    {
      const double dp = Multiphase::common_pressure_change({solid}, target);
      const double exact =
        solid.modulus * (solid.density / (solid.material_density * target) - 1);
      std::cout << "solid, target " << target << ": dP " << dp << ", exact "
                << exact << std::endl;
      solid_ok = solid_ok && std::abs(dp - exact) <= 1e-10 * std::abs(exact);
    }
  deallog << "one solid: the closed form: " << yes_no(solid_ok) << std::endl;

  const std::vector<Phase> pair = {solid, air};
  const double up   = Multiphase::common_pressure_change(pair, 1 - 1e-6);
  const double down = Multiphase::common_pressure_change(pair, 1 + 1e-6);
  const double rest = Multiphase::common_pressure_change(pair, 1.0);
  std::cout << "pair: dP " << up << " (target 1 - 1e-6), " << down
            << " (1 + 1e-6), " << rest << " (1)" << std::endl;
  deallog << "solid and air: eq. 45 met to 1e-14: "
          << yes_no(residual(pair, 1 - 1e-6, up) < 1e-14 &&
                    residual(pair, 1 + 1e-6, down) < 1e-14)
          << std::endl;
  deallog << "solid and air: compressed for a smaller target, expanded for "
             "a larger, unchanged at rest: "
          << yes_no(up > 0 && down < 0 && rest == 0) << std::endl;
  // With a stiff solid and a soft gas the gas takes the change: dP close
  // to the gas alone compressed from theta 0.5 to 0.5 - 1e-6.
  const double gas_only = atmosphere * (std::pow(0.5 / (0.5 - 1e-6), 1.4) - 1);
  deallog << "solid and air: the gas takes the volume change (dP within 1 % "
             "of the gas alone's): "
          << yes_no(std::abs(up - gas_only) < 0.01 * gas_only) << std::endl;

  bool refused = false;
  try
    {
      Multiphase::common_pressure_change(pair, 0.0);
    }
  catch (const InputError &)
    {
      refused = true;
    }
  deallog << "a target of 0 refused: " << yes_no(refused) << std::endl;
}
