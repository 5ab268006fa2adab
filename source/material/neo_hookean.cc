#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/neo_hookean.h>
#include <dcmpm/material/stress_update.h>

#include <deal.II/base/parameter_handler.h>

namespace dcmpm
{
  namespace Material
  {
    namespace
    {
      /// F of a particle in 3D: the in-plane block and the out-of-plane
      /// stretch (hoop stretch, or 1 in plane strain and uniaxial strain).
      template <int dim>
      Tensor<2, 3>
      embed(const Tensor<2, dim> &F, const double out_of_plane)
      {
        Tensor<2, 3> F3;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            F3[i][j] = F[i][j];
        for (unsigned int d = dim; d < 3; ++d)
          F3[d][d] = (d == 2 && dim == 2 ? out_of_plane : 1.0);
        return F3;
      }
    } // namespace



    template <int dim>
    void
    NeoHookean<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Young's modulus",
                        "",
                        Patterns::Anything(),
                        "Young's modulus E (> 0) of the small-strain limit. "
                        "Required.");
      prm.declare_entry("Poisson's ratio",
                        "",
                        Patterns::Anything(),
                        "Poisson's ratio nu, in [0, 0.5). Required.");
    }



    template <int dim>
    void
    NeoHookean<dim>::parse_parameters(ParameterHandler  &prm,
                                      const double       reference_density,
                                      const std::string &section)
    {
      const auto [E, nu] = get_elastic_constants(prm, section);
      density            = reference_density;
      shear_modulus      = E / (2 * (1 + nu));
      lambda             = E * nu / ((1 + nu) * (1 - 2 * nu));
    }



    template <int dim>
    void
    NeoHookean<dim>::declare_particle_fields(ParticleStore<dim> &particles)
    {
      hoop_stretch_field =
        particles.template declare_field<double>("hoop_stretch",
                                                 FieldKind::scalar,
                                                 FieldFlags::persistent |
                                                   FieldFlags::table,
                                                 1.0);
    }



    template <int dim>
    double
    NeoHookean<dim>::particle_wave_speed(const ParticleStore<dim> &particles,
                                         const unsigned int        p) const
    {
      // The dilatational modulus of the spatial tangent, lambda (1 - 2 ln J)
      // + 2 mu, with mu scaled by the largest principal stretch squared for
      // the stiffening of b: an upper bound on rho c^2 J.
      const double hoop =
        particles.template field<double>(hoop_stretch_field)[p];
      const Tensor<2, 3> F =
        embed<dim>(particles.deformation_gradient[p], hoop);
      const SymmetricTensor<2, 3> b =
        symmetrize(Tensor<2, 3>(F * transpose(F)));
      const double largest = eigenvalues(b)[0];
      const double log_J   = std::log(determinant(F));
      const double modulus = lambda * std::abs(1 - 2 * log_J) +
                             2 * shear_modulus * std::max(1.0, largest);
      return std::sqrt(modulus / density);
    }



    template <int dim>
    double
    NeoHookean<dim>::update_stresses(const StressUpdateData<dim> &data,
                                     const unsigned int           body,
                                     ParticleStore<dim> &particles) const
    {
      const double                   dt          = data.dt;
      SymmetricTensor<2, dim> *const stress      = particles.stress.data();
      double *const                  hoop_stress = particles.hoop_stress.data();
      double *const                  hoop =
        particles.template field<double>(hoop_stretch_field).data();
      const Tensor<2, dim> *const F = particles.deformation_gradient.data();
      const double *const         volume       = particles.volume.data();
      const double *const         mass         = particles.mass.data();
      const bool                  axisymmetric = data.axisymmetric;
      return for_each_particle(
        data,
        body,
        particles,
        [&](const unsigned int    p,
            const Tensor<2, dim> &L,
            const double          hoop_rate) {
          // F_{n+1} = (I + dt L) F_n, as for_each_particle() sets it next.
          const Tensor<2, dim> F_new =
            (unit_symmetric_tensor<dim>() + dt * L) * F[p];
          const double old_hoop = hoop[p];
          if (axisymmetric)
            hoop[p] *= 1 + dt * hoop_rate;
          const Tensor<2, 3>          F3_old = embed<dim>(F[p], old_hoop);
          const Tensor<2, 3>          F3     = embed<dim>(F_new, hoop[p]);
          const SymmetricTensor<2, 3> sigma  = this->stress(F3);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = i; j < dim; ++j)
              stress[p][i][j] = sigma[i][j];
          if (axisymmetric)
            hoop_stress[p] = sigma[2][2];
          // The stored energy is v^0 W(F): return its change per unit of
          // the old volume (for_each_particle() multiplies by it).
          const double reference_volume = mass[p] / density;
          return reference_volume *
                 (energy_density(F3) - energy_density(F3_old)) / volume[p];
        });
    }



    template class ParticleWaveSpeeds<1, NeoHookean<1>>;
    template class ParticleWaveSpeeds<2, NeoHookean<2>>;
    template class ParticleWaveSpeeds<3, NeoHookean<3>>;
    template class NeoHookean<1>;
    template class NeoHookean<2>;
    template class NeoHookean<3>;

    DCMPM_REGISTER_MATERIAL_MODEL(
      NeoHookean,
      "neo-Hookean",
      "Compressible neo-Hookean hyperelasticity from the deformation "
      "gradient (plane strain in 2D, uniaxial strain in 1D).")
  } // namespace Material
} // namespace dcmpm
