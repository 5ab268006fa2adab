#include <dcmpm/base/exceptions.h>
#include <dcmpm/multiphase/pressure_equilibrium.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dcmpm
{
  namespace Multiphase
  {
    double
    PhaseAtNode::material_density_at(const double dp) const
    {
      if (kind == Kind::solid)
        return material_density * (1 + dp / modulus);
      return material_density *
             std::pow((pressure + dp) / pressure, 1 / modulus);
    }



    double
    PhaseAtNode::material_density_derivative(const double dp) const
    {
      if (kind == Kind::solid)
        return material_density / modulus;
      return material_density / (modulus * pressure) *
             std::pow((pressure + dp) / pressure, 1 / modulus - 1);
    }



    double
    common_pressure_change(const std::vector<PhaseAtNode> &phases,
                           const double                    target,
                           const double                    tolerance)
    {
      DCMPM_CHECK_INPUT(!phases.empty() && target > 0,
                        "The common pressure change needs at least one "
                        "phase and a positive target sum of volume "
                        "fractions (got "
                          << phases.size() << " phases, target " << target
                          << ").");
      // The admissible range of dP: every material density positive.
      double lower = -std::numeric_limits<double>::max();
      for (const PhaseAtNode &phase : phases)
        lower =
          std::max(lower,
                   phase.kind == PhaseAtNode::Kind::solid ? -phase.modulus :
                                                            -phase.pressure);
      const auto g = [&](const double dp, double &derivative) {
        double sum = 0;
        derivative = 0;
        for (const PhaseAtNode &phase : phases)
          {
            const double rho0 = phase.material_density_at(dp);
            sum += phase.density / rho0;
            derivative -= phase.density / (rho0 * rho0) *
                          phase.material_density_derivative(dp);
          }
        return sum - target;
      };

      // g is convex as well as falling (each rho_k / rho_k^0 is), so
      // Newton's iterates approach the root from below once they are
      // below it, and the first one is below it if dP = 0 is above; an
      // iterate outside the admissible range is replaced by the midpoint
      // between the range's end and the last iterate.
      double dp = 0, derivative = 0;
      double value = g(dp, derivative);
      for (unsigned int iteration = 0; iteration < 100; ++iteration)
        {
          if (std::abs(value) <= tolerance * target)
            return dp;
          double next = dp - value / derivative;
          if (!(next > lower))
            next = 0.5 * (lower + dp);
          dp    = next;
          value = g(dp, derivative);
        }
      std::ostringstream message;
      message << "The common pressure change of " << phases.size()
              << " phases did not converge (target sum of volume fractions "
              << target << ", last dP " << dp << ", residual " << value << ").";
      throw InstabilityError(message.str());
    }
  } // namespace Multiphase
} // namespace dcmpm
