#ifndef dcmpm_contact_velocity_correction_h
#define dcmpm_contact_velocity_correction_h

#include <dcmpm/contact/interface.h>

#include <deal.II/base/tensor.h>

#include <vector>

namespace dcmpm
{
  namespace FieldInteraction
  {
    /**
     * The velocity correction of Bardenhagen et al. (2000, 2001)
     * (`Contact/Normal contact = velocity correction`, doc/contact.md). At
     * a node where two fields have mass it acts on u^n and on u^L: the
     * centre of mass velocity u_cm = sum_k m_k u_k / sum_k m_k; field k
     * approaches when (u_k - u_cm) . n_k > 0, with n_k the outward normal
     * of field k from the mass gradient of the heavier field, n_1 = -n_2,
     * so that the two corrections are equal and opposite; the normal part
     * of u_k - u_cm is removed, the tangential one reduced by at most mu
     * times the normal one (Coulomb, `Contact/Model = friction`), nothing
     * changes while the fields separate. A rigid field plays the part of an
     * infinite mass: u_cm = v(t); the momentum it takes from the others is
     * the reaction force of history.csv. Three fields or more at a node
     * stick.
     *
     * The penalty law (Penalty) derives from it: its normal forces replace
     * the normal correction, its friction and the triple junctions are
     * those here.
     */
    template <int dim>
    class VelocityCorrection : public Interface<dim>
    {
    public:
      void
      initialize(const Parameters    &parameters,
                 VelocityFields<dim> &fields,
                 NodeFields<dim>     &total) override;

      /// The mass gradients sum_p m_p grad S_i(x_p) (the normals) and
      /// moments sum_p m_p x_p S_i(x_p) (the separation test) per field;
      /// in the same pass the volumes of volume_field, if declared.
      void
      add_particle_sums(VelocityFields<dim>              &fields,
                        const BackgroundGrid<dim>        &grid,
                        const Transfer<dim>              &transfer,
                        const ParticleStore<dim>         &particles,
                        const std::vector<double>        &wave_speed,
                        const std::vector<unsigned char> &constrained) override;

      void
      correct_velocities(VelocityFields<dim>           &fields,
                         const BoundaryConditions<dim> &boundary_conditions,
                         const double                   time) override;

      double
      correct_lagrangian_velocities(
        VelocityFields<dim>           &fields,
        const BoundaryConditions<dim> &boundary_conditions,
        const double                   time,
        const double                   dt) override;

      /// The nodes where a correction acted ("contact").
      void
      write_output_fields(NodeFields<dim> &total) const override;

      /// n_contact_nodes, rigid_force_x, ..., contact_energy.
      std::vector<std::string>
      history_columns() const override;

      std::vector<double>
      history_values(const MPI_Comm communicator) const override;

    protected:
      /// Whether the penalty forces keep the fields apart (Penalty).
      bool penalty        = false;
      bool friction_model = false;
      /// Coulomb coefficient mu (0 without friction).
      double friction = 0;
      /// 'Contact distance' in cell sizes, and in lengths (0: no test).
      double               contact_distance = 0;
      double               separation_limit = 0;
      VelocityFields<dim> *fields           = nullptr;
      /// Per field: the indices of its node fields "mass_gradient",
      /// "mass_moment" and "corrected_velocity".
      std::vector<unsigned int> gradient_field, moment_field, corrected_field;
      /// Per field: the index of its node field "volume", sum_p v_p
      /// S_i(x_p) (declared by Penalty; empty: none).
      std::vector<unsigned int> volume_field;
      /// The output field "contact" in the total.
      unsigned int output_contact = 0;
      /// Per node: the penalty force p_i A_i of this step (0: none), along
      /// the normal penalty_normal[i] of the first field present (Penalty).
      std::vector<double>         penalty_force;
      std::vector<Tensor<1, dim>> penalty_normal;
      /// The penalty force on the deformable fields at nodes with a rigid
      /// field (owned nodes), and the penalty's energy (Penalty).
      Tensor<1, dim> penalty_reaction;
      double         penalty_energy = 0;
      /// The force of the rigid fields on the others in the last step.
      Tensor<1, dim> reaction;
      /// The momentum the rigid fields gave the others in the correction
      /// of u^n (this step, owned nodes).
      Tensor<1, dim> impulse;
      /// Nodes where a correction acted this step, and their number
      /// (owned nodes).
      std::vector<char> contact_flags;
      unsigned int      n_contact = 0;
      /// Owned nodes, set by add_particle_sums().
      unsigned int n_owned = 0;
      /// BoundaryConditions::constrained_components() of this step (bit d:
      /// velocity component d held), for the normals.
      const std::vector<unsigned char> *constrained = nullptr;

      /**
       * The normal n_k of field @p k against field @p other at node @p i
       * (out of field k), from the mass gradient of the heavier of the two
       * or of the rigid field @p rigid (numbers::invalid_unsigned_int:
       * none); zero where that gradient vanishes.
       */
      Tensor<1, dim>
      normal_of(const unsigned int i,
                const unsigned int k,
                const unsigned int other,
                const unsigned int rigid) const;

      /**
       * The contact correction of the velocities that @p velocity_of picks
       * (u^n or u^L, @p lagrangian) of every field at every node with two
       * or more fields; returns the momentum the rigid fields gave the
       * others. With the penalty only the tangential (friction, of u^L over
       * @p dt) and the triple-junction parts.
       */
      template <typename Select>
      Tensor<1, dim>
      correct(const Select      &velocity_of,
              std::vector<char> &corrected,
              const bool         lagrangian,
              const double       dt) const;
    };
  } // namespace FieldInteraction
} // namespace dcmpm

#endif
