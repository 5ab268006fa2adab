#ifndef dcmpm_contact_interface_h
#define dcmpm_contact_interface_h

#include <dcmpm/plugins/registry.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  struct Parameters;
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class BoundaryConditions;
  template <int dim>
  class NodeFields;
  template <int dim>
  class ParticleStore;
  template <int dim>
  class Transfer;
  template <int dim>
  class VelocityFields;

  /**
   * Contact laws: what happens where two velocity fields meet at a node
   * (doc/contact.md). A law is a class derived from
   * FieldInteraction::Interface in its own files, registered with
   * DCMPM_REGISTER_CONTACT_LAW under the name `Contact/Normal contact`
   * selects; a run with `Contact/Model = frictionless | friction` has a
   * velocity field per body or group (VelocityFields) and one law, which
   * the simulator calls at the stages below and knows nothing else of.
   */
  namespace FieldInteraction
  {
    /**
     * The stages of Simulator::advance() a law joins, in the order they
     * come; the fields' own P2G, DCA, solves and G2P run between them.
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /**
       * Read what the law needs of @p parameters (subsection Contact),
       * declare its node fields in each of @p fields and its output fields
       * in @p total (the simulator's NodeFields), and register the
       * corrected u^n of each field with
       * VelocityFields::set_corrected_velocity() if it corrects u^n.
       * Throws InputError for a value the law cannot use.
       */
      virtual void
      initialize(const Parameters    &parameters,
                 VelocityFields<dim> &fields,
                 NodeFields<dim>     &total) = 0;

      /// Whether add_particle_sums() needs the bodies' wave speeds.
      virtual bool
      needs_wave_speeds() const;

      /**
       * Step 1, after every field's P2G (the sums of nodes shared with
       * other processes not yet added up): the law's own particle sums per
       * field. @p wave_speed per body if needs_wave_speeds(); @p
       * constrained as BoundaryConditions::constrained_components().
       */
      virtual void
      add_particle_sums(VelocityFields<dim>              &fields,
                        const BackgroundGrid<dim>        &grid,
                        const Transfer<dim>              &transfer,
                        const ParticleStore<dim>         &particles,
                        const std::vector<double>        &wave_speed,
                        const std::vector<unsigned char> &constrained);

      /// Step 2, before each field's DCA: forces added to the fields'
      /// internal forces (the DCA then distributes them).
      virtual void
      add_forces(VelocityFields<dim> &fields);

      /**
       * Step 3, after every field's u^n (velocity conditions applied, rigid
       * fields at v(@p time)): the correction of u^n.
       */
      virtual void
      correct_velocities(VelocityFields<dim>           &fields,
                         const BoundaryConditions<dim> &boundary_conditions,
                         const double                   time) = 0;

      /**
       * Step 4, after every field's u^L: the correction of u^L; returns the
       * work the rigid fields did on the others in this step (this
       * process's nodes), which joins the external work.
       */
      virtual double
      correct_lagrangian_velocities(
        VelocityFields<dim>           &fields,
        const BoundaryConditions<dim> &boundary_conditions,
        const double                   time,
        const double                   dt) = 0;

      /// Step 4, after the total's velocities: the law's output fields in
      /// @p total.
      virtual void
      write_output_fields(NodeFields<dim> &total) const;

      /// Names of the columns the law adds to history.csv.
      virtual std::vector<std::string>
      history_columns() const;

      /// Their values after the last step (sums over the processes of
      /// @p communicator: a collective call).
      virtual std::vector<double>
      history_values(const MPI_Comm communicator) const;
    };

    /// The registry of contact laws (`Contact/Normal contact` names one).
    using Registry = Plugins::Registry<Interface>;

    /// The law of @p parameters, initialized, or null with
    /// `Contact/Model = none` (one field: nothing meets).
    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const Parameters    &parameters,
           VelocityFields<dim> &fields,
           NodeFields<dim>     &total);
  } // namespace FieldInteraction
} // namespace dcmpm

namespace dcmpm
{
  // One registry, in source/contact/interface.cc.
  extern template class Plugins::Registry<FieldInteraction::Interface>;
} // namespace dcmpm

/**
 * Register contact law @p Class (a template over dim) under the name @p name
 * of `Contact/Normal contact`, with the description @p text, in its .cc file.
 */
#define DCMPM_REGISTER_CONTACT_LAW(Class, name, text) \
  DCMPM_REGISTER_PLUGIN(::dcmpm::FieldInteraction::Interface, Class, name, text)

#endif
