// An example material model for dcmpm, built as a plugin library
// (doc/user_guide.md, "Plugins of your own"): Hooke's law in rate form,
//   d sigma / dt = lambda tr(D) I + 2 mu D,   D = sym(L),
// without the spin terms of dcmpm's `linear elastic` (so for small
// rotations only). `set Material = hookean` in a body's subsection selects
// it; its entries are in the subsection `Hookean` of that body.
#include <dcmpm/base/exceptions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/material/stress_update.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

#include <cmath>

namespace ExamplePlugins
{
  using namespace dealii;

  template <int dim>
  class Hookean : public dcmpm::Material::Interface<dim>
  {
  public:
    // The entries of the subsection `Hookean` (the registry calls this for
    // every body: a model's subsection exists whichever model a body uses).
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Young's modulus",
                        "1",
                        Patterns::Double(0),
                        "E (> 0).");
      prm.declare_entry("Poisson's ratio",
                        "0",
                        Patterns::Double(-1, 0.5),
                        "nu in (-1, 0.5); 2D is plane strain.");
    }

    void
    parse_parameters(ParameterHandler  &prm,
                     const double       reference_density,
                     const std::string &section) override
    {
      density         = reference_density;
      const double E  = prm.get_double("Young's modulus");
      const double nu = prm.get_double("Poisson's ratio");
      DCMPM_CHECK_INPUT(E > 0,
                        section << "/Young's modulus must be positive, not "
                                << E << ".");
      // A bar in 1D: the stress is E times the strain.
      lambda = (dim == 1) ? E : E * nu / ((1 + nu) * (1 - 2 * nu));
      two_mu = (dim == 1) ? 0 : E / (1 + nu);
    }

    double
    max_signal_speed(const dcmpm::ParticleStore<dim> &particles,
                     const unsigned int               body) const override
    {
      const double c = std::sqrt((lambda + two_mu) / density);
      return dcmpm::Material::max_signal_speed_of(particles,
                                                  body,
                                                  [c](const unsigned int) {
                                                    return c;
                                                  });
    }

    // One virtual call per body and step; the particle loop is
    // for_each_particle(), which hands each particle's velocity gradient
    // to the lambda and sums what it returns: the stress power times dt
    // (with the mid-step stress, for the strain energy).
    double
    update_stresses(const dcmpm::Material::StressUpdateData<dim> &data,
                    const unsigned int                            body,
                    dcmpm::ParticleStore<dim> &particles) const override
    {
      DCMPM_CHECK_INPUT(!data.axisymmetric,
                        "The hookean material has no hoop stress: it runs "
                        "in planar geometry only.");
      const double dt = data.dt;
      return dcmpm::Material::for_each_particle(
        data,
        body,
        particles,
        [&](const unsigned int p, const Tensor<2, dim> &L, const double) {
          const SymmetricTensor<2, dim> D = symmetrize(L);
          const SymmetricTensor<2, dim> change =
            dt *
            (lambda * trace(D) * unit_symmetric_tensor<dim>() + two_mu * D);
          SymmetricTensor<2, dim> &stress = particles.stress[p];
          const double             power  = (stress + 0.5 * change) * D * dt;
          stress += change;
          return power;
        });
    }

  private:
    double density = 1;
    double lambda  = 0;
    double two_mu  = 0;
  };

  DCMPM_REGISTER_MATERIAL_MODEL(Hookean,
                                "hookean",
                                "Hooke's law in rate form without the spin "
                                "terms (an example plugin).")
} // namespace ExamplePlugins
