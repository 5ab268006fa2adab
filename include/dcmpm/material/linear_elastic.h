#ifndef dcmpm_material_linear_elastic_h
#define dcmpm_material_linear_elastic_h

#include <dcmpm/material/interface.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace dcmpm
{
  namespace Material
  {
    using namespace dealii;

    /**
     * `set Material = linear elastic`: linear elasticity in rate form with
     * the Jaumann rate of the Cauchy stress,
     *   d sigma / dt = C : D + W sigma - sigma W,
     * D = sym(L), W = skew(L), L the velocity gradient. The spin terms
     * rotate the stress with the material, so a rigid rotation creates no
     * stress. 2D is plane strain; in 1D the stress is E times the strain
     * rate (a bar). Entries (subsection `Linear elastic`): Young's modulus
     * E > 0 and Poisson's ratio nu in [0, 0.5).
     */
    template <int dim>
    class LinearElastic : public Interface<dim>
    {
    public:
      /// Material density rho^0.
      double density = 1;
      /// Young's modulus E.
      double youngs_modulus = 1;
      /// Poisson's ratio nu.
      double poisson_ratio = 0;

      static void
      declare_parameters(ParameterHandler &prm);

      void
      parse_parameters(ParameterHandler  &prm,
                       const double       reference_density,
                       const std::string &section) override;

      double
      max_signal_speed(const ParticleStore<dim> &particles,
                       const unsigned int        body) const override;

      double
      max_wave_speed(const ParticleStore<dim> &particles,
                     const unsigned int        body) const override;

      double
      update_stresses(const StressUpdateData<dim> &data,
                      const unsigned int           body,
                      ParticleStore<dim>          &particles) const override;

      /// Lame's first parameter lambda.
      double
      lambda() const
      {
        return youngs_modulus * poisson_ratio /
               ((1 + poisson_ratio) * (1 - 2 * poisson_ratio));
      }

      /// The shear modulus (Lame's second parameter).
      double
      shear_modulus() const
      {
        return youngs_modulus / (2 * (1 + poisson_ratio));
      }

      /// The modulus of a plane dilatational wave (E in 1D).
      double
      p_wave_modulus() const
      {
        return (dim == 1 ? youngs_modulus : lambda() + 2 * shear_modulus());
      }

      /// The dilatational wave speed, which sets the explicit time step.
      double
      wave_speed() const
      {
        return std::sqrt(p_wave_modulus() / density);
      }

      /**
       * Advance @p stress over @p dt with the velocity gradient @p L.
       * Returns the stress power per unit volume times dt, sigma_mid : D dt
       * with the mid-step stress, for the strain energy (eq. 31).
       *
       * In an axisymmetric (r, z) run @p hoop_stress points to the
       * particle's sigma_thetatheta and @p hoop_rate is the hoop strain rate
       * u_r / r: it enters the volumetric rate of the in-plane stress, and
       * the hoop stress and its power are advanced too; the spin lies in
       * the r-z plane, so it does not rotate the hoop stress. With the
       * defaults the run is planar.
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
                2 * shear_modulus() * D + rotation);
        double power = 0.5 * ((old_stress + stress) * D) * dt;
        if (hoop_stress != nullptr)
          {
            const double old_hoop = *hoop_stress;
            *hoop_stress += dt * (lambda() * volumetric_rate +
                                  2 * shear_modulus() * hoop_rate);
            power += 0.5 * (old_hoop + *hoop_stress) * hoop_rate * dt;
          }
        return power;
      }
    };
  } // namespace Material
} // namespace dcmpm

#endif
