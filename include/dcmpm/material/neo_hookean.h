#ifndef dcmpm_material_neo_hookean_h
#define dcmpm_material_neo_hookean_h

#include <dcmpm/material/interface.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace dcmpm
{
  namespace Material
  {
    using namespace dealii;

    /**
     * `set Material = neo-Hookean`: compressible neo-Hookean
     * hyperelasticity from the deformation gradient F the particles carry,
     *   sigma = mu / J (b - I) + lambda ln(J) / J I,   b = F F^T, J = det F,
     * with the stored energy per reference volume
     *   W = mu / 2 (tr b - 3) - mu ln J + lambda / 2 (ln J)^2.
     * The stress is a function of F alone, so large rotations and strains
     * are exact; the strain energy is v_p^0 W(F_p). 2D is plane strain
     * (F_zz = 1), axisymmetric runs keep the hoop stretch F_thetatheta in
     * the particle field hoop_stretch, 1D is uniaxial strain. Entries
     * (subsection `Neo-Hookean`): Young's modulus and Poisson's ratio, which
     * give mu and lambda as in linear elasticity (the small-strain limit).
     */
    template <int dim>
    class NeoHookean : public ParticleWaveSpeeds<dim, NeoHookean<dim>>
    {
    public:
      /// rho^0.
      double density = 1;
      /// mu.
      double shear_modulus = 1;
      /// lambda.
      double lambda = 0;

      static void
      declare_parameters(ParameterHandler &prm);

      void
      parse_parameters(ParameterHandler  &prm,
                       const double       reference_density,
                       const std::string &section) override;

      void
      declare_particle_fields(ParticleStore<dim> &particles) override;

      double
      update_stresses(const StressUpdateData<dim> &data,
                      const unsigned int           body,
                      ParticleStore<dim>          &particles) const override;

      /// The Cauchy stress of the 3D deformation gradient @p F.
      SymmetricTensor<2, 3>
      stress(const Tensor<2, 3> &F) const
      {
        const double                J = determinant(F);
        const SymmetricTensor<2, 3> b =
          symmetrize(Tensor<2, 3>(F * transpose(F)));
        return (shear_modulus / J) * (b - unit_symmetric_tensor<3>()) +
               (lambda * std::log(J) / J) * unit_symmetric_tensor<3>();
      }

      /// The stored energy per unit reference volume W(F).
      double
      energy_density(const Tensor<2, 3> &F) const
      {
        const double log_J = std::log(determinant(F));
        return 0.5 * shear_modulus * (trace(F * transpose(F)) - 3) -
               shear_modulus * log_J + 0.5 * lambda * log_J * log_J;
      }

    private:
      friend class ParticleWaveSpeeds<dim, NeoHookean<dim>>;

      /// The dilatational wave speed bound of particle @p p (from its F).
      double
      particle_wave_speed(const ParticleStore<dim> &particles,
                          const unsigned int        p) const;

      unsigned int hoop_stretch_field = 0;
    };
  } // namespace Material
} // namespace dcmpm

#endif
