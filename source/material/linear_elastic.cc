#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/material/linear_elastic.h>
#include <dcmpm/material/stress_update.h>

#include <deal.II/base/parameter_handler.h>

#include <tuple>

namespace dcmpm
{
  namespace Material
  {
    template <int dim>
    void
    LinearElastic<dim>::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Young's modulus",
                        "1",
                        Patterns::Double(),
                        "Young's modulus E (> 0). With 'Density' it sets the "
                        "dilatational wave speed sqrt((lambda + 2 mu) / rho) "
                        "(sqrt(E / rho) in 1D) and so the CFL step.");
      prm.declare_entry("Poisson's ratio",
                        "0",
                        Patterns::Double(),
                        "Poisson's ratio nu, in [0, 0.5). 2D is plane "
                        "strain.");
    }



    template <int dim>
    void
    LinearElastic<dim>::parse_parameters(ParameterHandler  &prm,
                                         const double       reference_density,
                                         const std::string &section)
    {
      density = reference_density;
      std::tie(youngs_modulus, poisson_ratio) =
        get_elastic_constants(prm, section);
    }



    template <int dim>
    double
    LinearElastic<dim>::max_signal_speed(const ParticleStore<dim> &particles,
                                         const unsigned int        body) const
    {
      const double c = wave_speed();
      return max_signal_speed_of(particles, body, [c](const unsigned int) {
        return c;
      });
    }



    template <int dim>
    double
    LinearElastic<dim>::max_wave_speed(const ParticleStore<dim> &particles,
                                       const unsigned int        body) const
    {
      const double c = wave_speed();
      return max_signal_speed_of(
        particles,
        body,
        [c](const unsigned int) { return c; },
        false);
    }



    template <int dim>
    double
    LinearElastic<dim>::update_stresses(const StressUpdateData<dim> &data,
                                        const unsigned int           body,
                                        ParticleStore<dim> &particles) const
    {
      const double                   dt          = data.dt;
      SymmetricTensor<2, dim> *const stress      = particles.stress.data();
      double *const                  hoop_stress = particles.hoop_stress.data();
      // once per call, not per particle
      const double first  = (dim == 1 ? youngs_modulus : lambda());
      const double two_mu = (dim == 1 ? 0.0 : 2 * shear_modulus());
      if (data.axisymmetric)
        return for_each_particle(data,
                                 body,
                                 particles,
                                 [&](const unsigned int    p,
                                     const Tensor<2, dim> &L,
                                     const double          hoop_rate) {
                                   return advance_stress(stress[p],
                                                         L,
                                                         dt,
                                                         first,
                                                         two_mu,
                                                         &hoop_stress[p],
                                                         hoop_rate);
                                 });
      return for_each_particle(
        data,
        body,
        particles,
        [&](const unsigned int p, const Tensor<2, dim> &L, const double) {
          return advance_stress(stress[p], L, dt, first, two_mu);
        });
    }



    template class LinearElastic<1>;
    template class LinearElastic<2>;
    template class LinearElastic<3>;

    DCMPM_REGISTER_MATERIAL_MODEL(
      LinearElastic,
      "linear elastic",
      "Linear elasticity with the Jaumann stress rate (plane strain in 2D, "
      "a bar in 1D).")

    namespace
    {
      // The moduli were once entries of a body; a file that still sets
      // them there is told where they went.
      const bool moved_moduli = []() {
        for (const std::string entry : {"Young's modulus", "Poisson's ratio"})
          ParameterExtensions::add_moved_entry(
            entry,
            "'" + entry +
              "' of a body moved into its material's subsection: write "
              "'set Material = linear elastic' and 'subsection Linear "
              "elastic / set " +
              entry + " = ... / end' inside 'subsection Body n'.");
        return true;
      }();
    } // namespace
  }   // namespace Material
} // namespace dcmpm
