#ifndef dcmpm_material_h
#define dcmpm_material_h

#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace dcmpm
{
  using namespace dealii;

  /**
   * Linear elasticity in rate form with the Jaumann rate of the Cauchy
   * stress:
   *   d sigma / dt = C : D + W sigma - sigma W,
   * D = sym(L), W = skew(L), L the velocity gradient. The spin terms rotate
   * the stress with the material, so a rigid rotation creates no stress.
   * 2D is plane strain; in 1D the stress is E times the strain rate (a bar).
   *
   * A plain struct with inline members: the stress update runs once per
   * particle per step and must not cost a virtual call.
   */
  template <int dim>
  struct LinearElastic
  {
    /// Material density rho^0.
    double density = 1;
    /// Young's modulus.
    double youngs_modulus = 1;
    /// Poisson's ratio.
    double poisson_ratio = 0;

    /// Lame's first parameter.
    double
    lambda() const
    {
      return youngs_modulus * poisson_ratio /
             ((1 + poisson_ratio) * (1 - 2 * poisson_ratio));
    }

    /// Shear modulus.
    double
    mu() const
    {
      return youngs_modulus / (2 * (1 + poisson_ratio));
    }

    /// The modulus of a plane dilatational wave (E in 1D).
    double
    p_wave_modulus() const
    {
      return (dim == 1 ? youngs_modulus : lambda() + 2 * mu());
    }

    /// The dilatational wave speed, which sets the explicit time step.
    double
    wave_speed() const
    {
      return std::sqrt(p_wave_modulus() / density);
    }

    /**
     * Advance @p stress over @p dt with the velocity gradient @p L. Returns
     * the stress power per unit volume times dt, sigma_mid : D dt with the
     * mid-step stress, for the strain energy (eq. 31).
     *
     * In an axisymmetric (r, z) run @p hoop_stress points to the particle's
     * sigma_thetatheta and @p hoop_rate is the hoop strain rate u_r / r: it
     * enters the volumetric rate of the in-plane stress, and the hoop stress
     * and its power are advanced too; the spin lies in the r-z plane, so it
     * does not rotate the hoop stress. With the defaults the run is planar.
     */
    double
    update_stress(SymmetricTensor<2, dim> &stress,
                  const Tensor<2, dim>    &L,
                  const double             dt,
                  double                  *hoop_stress = nullptr,
                  const double             hoop_rate   = 0) const
    {
      const SymmetricTensor<2, dim> D          = symmetrize(L);
      const SymmetricTensor<2, dim> old_stress = stress;
      if (dim == 1)
        {
          Assert(hoop_stress == nullptr,
                 ExcMessage("Axisymmetric runs are 2D."));
          stress += (dt * youngs_modulus) * D;
          return 0.5 * ((old_stress + stress) * D) * dt;
        }
      const Tensor<2, dim> W = 0.5 * (L - transpose(L));
      const Tensor<2, dim> sigma(old_stress);
      // W sigma - sigma W is symmetric for symmetric sigma; symmetrize()
      // only removes round-off.
      const SymmetricTensor<2, dim> rotation =
        symmetrize(Tensor<2, dim>(W * sigma - sigma * W));
      const double volumetric_rate = trace(D) + hoop_rate;
      stress +=
        dt * (lambda() * volumetric_rate * unit_symmetric_tensor<dim>() +
              2 * mu() * D + rotation);
      double power = 0.5 * ((old_stress + stress) * D) * dt;
      if (hoop_stress != nullptr)
        {
          const double old_hoop = *hoop_stress;
          *hoop_stress +=
            dt * (lambda() * volumetric_rate + 2 * mu() * hoop_rate);
          power += 0.5 * (old_hoop + *hoop_stress) * hoop_rate * dt;
        }
      return power;
    }
  };
} // namespace dcmpm

#endif
