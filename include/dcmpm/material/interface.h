#ifndef dcmpm_material_interface_h
#define dcmpm_material_interface_h

#include <dcmpm/plugins/registry.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace dcmpm
{
  struct Parameters;
  template <int dim>
  class ParticleStore;

  /**
   * Material models: the constitutive law of a body, chosen by name with
   * `set Material = <name>` in its subsection `Body n`, with the model's own
   * entries in the subsection of that name (first letter upper case) inside
   * `Body n`. doc/architecture.md walks through adding a model.
   */
  namespace Material
  {
    template <int dim>
    struct StressUpdateData;

    /**
     * What the time loop asks of a material model. One object per body;
     * every call covers all particles of that body, so the virtual call is
     * paid once per body and step and the particle loop is compiled inside
     * the model's own file (see stress_update.h).
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /**
       * Read the model's entries. @p prm has entered the model's subsection
       * of `Body n`; @p reference_density is the body's rho^0 (its
       * `Density`). Throws InputError for a value out of range, naming
       * @p section (e.g. "Body 0/Linear elastic").
       */
      virtual void
      parse_parameters(dealii::ParameterHandler &prm,
                       const double              reference_density,
                       const std::string        &section) = 0;

      /**
       * Register the per-particle state this model keeps (plastic strain,
       * temperature, ...) with ParticleStore::declare_field(): the store
       * then carries it through sorting, migration, load balancing,
       * checkpoints and output. Called once, before particles are created;
       * several bodies of one model share the fields. The default keeps no
       * state beyond the stress.
       */
      virtual void
      declare_particle_fields(ParticleStore<dim> &particles);

      /**
       * Set the initial state of the fields this model declared for the
       * particles of @p body (e.g. the body's initial temperature), once
       * they exist; not called when a run resumes from a checkpoint. The
       * default leaves the fields' initial values.
       */
      virtual void
      initialize_particles(ParticleStore<dim> &particles,
                           const unsigned int  body) const;

      /**
       * The largest signal speed max_p (c_p + |u_p|) over the particles of
       * @p body (0 if it has none), c_p the particle's current dilatational
       * wave speed: it sets the CFL step h_min / max (c_p + |u_p|).
       */
      virtual double
      max_signal_speed(const ParticleStore<dim> &particles,
                       const unsigned int        body) const = 0;

      /**
       * The largest dilatational wave speed max_p c_p over the particles of
       * @p body (0 if it has none): with the particle masses it bounds the
       * stiffness of the nodes ('Small mass threshold = auto'). The default
       * returns max_signal_speed(), an upper bound.
       */
      virtual double
      max_wave_speed(const ParticleStore<dim> &particles,
                     const unsigned int        body) const;

      /**
       * The modulus dp / (dV / V) of the mean pressure p = -tr(sigma) / dim
       * under an isotropic volume change, for the pressure equilibrium with
       * a gas phase (Multiphase::GasPhase); 0 (the default): the model
       * does not give one, and a gas phase refuses it. Only models whose
       * stress follows from the rate of deformation give one: the gas
       * phase starts their particles at sigma = -P_0 I and later corrects
       * their volumetric rate.
       */
      virtual double
      bulk_modulus() const
      {
        return 0;
      }

      /**
       * The specific heat with which the model turns the energy it
       * dissipates into its particles' temperature (J2 plasticity's
       * adiabatic heating); 0 where the model heats nothing. With heat
       * conduction on the simulator requires the body's Heat/Specific heat
       * to equal it, so that the heat a model puts in is the heat that
       * conduction then counts.
       */
      virtual double
      specific_heat() const
      {
        return 0;
      }

      /**
       * Advance the stress of every particle of @p body over the step from
       * the DC-weighted velocity gradient (the paper's eqs. 28-29), together
       * with the kinematic updates every model shares (volume, F): see
       * for_each_particle() in stress_update.h. Returns the change of the
       * energy the particles store, added to each particle's strain_energy
       * and so to the history's strain energy U: for an elastic model the
       * stress work sum_p v_p sigma_mid : D dt of the step; a model that
       * dissipates counts the dissipated part in the particle field named
       * plastic_work_field_name instead.
       */
      virtual double
      update_stresses(const StressUpdateData<dim> &data,
                      const unsigned int           body,
                      ParticleStore<dim>          &particles) const = 0;
    };


    /**
     * The name of the particle field of the energy a model dissipates
     * (plastic work, J): EnergyBalance reports its sum apart from the
     * stored strain energy, so that K + U_elastic + W_plastic - W_external
     * is the conserved sum.
     */
    inline constexpr const char *plastic_work_field_name = "plastic_work";

    /**
     * The value of entry @p entry, a number that has no default: the empty
     * default means "not given". Throws InputError naming
     * @p section/@p entry, with @p why (e.g. "with 'Hardening law =
     * johnson cook'"), when it is empty or not a number.
     */
    double
    get_required_double(dealii::ParameterHandler &prm,
                        const std::string        &entry,
                        const std::string        &section,
                        const std::string        &why = "");

    /**
     * Young's modulus E and Poisson's ratio nu from the entries of those
     * names (get_required_double()), checked: E > 0, nu in [0, 0.5). The
     * errors name @p section.
     */
    std::pair<double, double>
    get_elastic_constants(dealii::ParameterHandler &prm,
                          const std::string        &section);

    /// The registry of material models (`set Material = name`).
    using Registry = Plugins::Registry<Interface>;

    /// The subsection of model @p name inside `Body n`: the name with its
    /// first letter in upper case ("linear elastic" -> "Linear elastic").
    std::string
    subsection_name(const std::string &name);

    /**
     * Declare `Material` and every registered model's subsection; @p prm
     * has entered a `Body n` subsection.
     */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * The model of every body, created by name and parsed from
     * Parameters::handler: entry b is the model of `Body b`. Throws
     * InputError for a bad value of a model's entry. The simulator calls
     * it first, before it builds the mesh: a model's entries are read and
     * checked once, and a bad one stops the run before any work.
     */
    template <int dim>
    std::vector<std::unique_ptr<Interface<dim>>>
    create_models(const Parameters &parameters);

    /**
     * The base of a model whose wave speed varies from particle to
     * particle: max_signal_speed() and max_wave_speed() from
     * `Model::particle_wave_speed(particles, p)` (c_p of particle p), the
     * particle loop compiled with it inlined. Derive as `class MyModel :
     * public ParticleWaveSpeeds<dim, MyModel<dim>>`; the members are
     * defined in material/stress_update.h and instantiated in the model's
     * file (`template class ParticleWaveSpeeds<dim, MyModel<dim>>`).
     */
    template <int dim, class Model>
    class ParticleWaveSpeeds : public Interface<dim>
    {
    public:
      double
      max_signal_speed(const ParticleStore<dim> &particles,
                       const unsigned int        body) const override;

      double
      max_wave_speed(const ParticleStore<dim> &particles,
                     const unsigned int        body) const override;
    };
  } // namespace Material
} // namespace dcmpm

namespace dcmpm
{
  // One registry, in source/material/interface.cc.
  extern template class Plugins::Registry<Material::Interface>;
} // namespace dcmpm

/**
 * Register material model @p classname (a class template over dim derived
 * from Material::Interface<dim> with a static
 * `declare_parameters(ParameterHandler &)`) under @p name, in its .cc file.
 */
#define DCMPM_REGISTER_MATERIAL_MODEL(classname, name, description) \
  DCMPM_REGISTER_PLUGIN(::dcmpm::Material::Interface,               \
                        classname,                                  \
                        name,                                       \
                        description)

#endif
