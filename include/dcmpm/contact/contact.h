#ifndef dcmpm_contact_contact_h
#define dcmpm_contact_contact_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/dca/node_time_steps.h>
#include <dcmpm/dca/small_node_criterion.h>
#include <dcmpm/transfer/node_fields.h>
#include <dcmpm/transfer/transfer.h>

#include <deal.II/base/tensor.h>

#include <memory>
#include <vector>

namespace dealii
{
  template <int dim, typename Number>
  class Function;
} // namespace dealii

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class BoundaryConditions;
  template <int dim>
  class ParticleStore;

  /**
   * Multi-field contact (subsection "Contact", doc/contact.md): each body,
   * or each group of bodies named by 'Body n/Contact/Group', gets its own
   * velocity field on the mesh, so that bodies can slide, separate and
   * rebound instead of sticking where they share nodes.
   *
   * Per field k a full NodeFields (mass, momentum, internal force, the
   * velocities of the step) and its own DistributionCoefficients: the DCA
   * of eq. (18) per field, with the field's own node masses, before any
   * contact correction. At a node where two fields have mass the correction
   * of Bardenhagen et al. (2000, 2001) acts on u^n and on u^L: the centre
   * of mass velocity u_cm = sum_k m_k u_k / sum_k m_k; field k approaches
   * when (u_k - u_cm) . n_k > 0, with n_k the outward normal of field k from
   * the difference of the mass gradients, n_1 = (g_2 - g_1) / |g_2 - g_1|
   * = -n_2, so that the two corrections are equal and opposite; the normal
   * part of u_k - u_cm is removed, the tangential one reduced by at most
   * mu times the normal one (Coulomb), nothing changes while the fields
   * separate. A rigid field has a prescribed velocity v(t) and plays the
   * part of an infinite mass: u_cm = v(t); the momentum it takes from the
   * others is the reaction force of history.csv.
   *
   * The simulator keeps its one NodeFields `nodes` as the sum over the
   * fields (mass, momentum, force) and their centre-of-mass velocities,
   * which heat conduction, output and the stability monitor read.
   */
  template <int dim>
  class Contact
  {
  public:
    /**
     * The fields of the bodies of @p parameters; declares the output
     * fields (field_k_mass, field_k_velocity, contact) in @p nodes.
     */
    Contact(const Parameters         &parameters,
            const SmallNodeCriterion &small_nodes,
            NodeFields<dim>          &nodes);

    ~Contact();

    /// Number of velocity fields.
    unsigned int
    n_fields() const
    {
      return fields.size();
    }

    /// The velocity field of body @p b.
    unsigned int
    field_of_body(const unsigned int b) const
    {
      return field_of_body_[b];
    }

    /// Whether field @p k has a prescribed velocity.
    bool
    is_rigid(const unsigned int k) const
    {
      return rigid_velocity[k] != nullptr;
    }

    /// The node data of field @p k.
    NodeFields<dim> &
    field(const unsigned int k)
    {
      return *fields[k];
    }

    /// See above.
    const NodeFields<dim> &
    field(const unsigned int k) const
    {
      return *fields[k];
    }

    /// The distribution coefficients of field @p k (empty for rigid ones).
    DistributionCoefficients &
    coefficients(const unsigned int k)
    {
      return coefficients_[k];
    }

    /// The particles of field @p k, in ascending order (this step).
    const std::vector<unsigned int> &
    particles_of_field(const unsigned int k) const
    {
      return particle_lists[k];
    }

    /// The nodes' own stable steps of field @p k ('Small mass threshold =
    /// auto'), else null.
    const NodeTimeSteps<dim> *
    time_steps(const unsigned int k) const
    {
      return node_time_steps[k].get();
    }

    /**
     * P2G per field: the lumped masses, momenta, internal forces and mass
     * gradients sum_p m_p grad S_i(x_p) (for the normals), and with 'auto'
     * the stiffness bounds (@p wave_speed per body). The sums of nodes
     * shared with other processes are not yet added up.
     */
    void
    map_particles_to_grid(
      const BackgroundGrid<dim>        &grid,
      const Transfer<dim>              &transfer,
      const ParticleStore<dim>         &particles,
      const std::vector<double>        &wave_speed,
      const std::vector<unsigned char> &constrained_components);

    /**
     * u^n of every field from its lumped mass, the velocity conditions,
     * rigid fields at v(@p time), the external forces m_ik b from the
     * total field's m_i b (in @p nodes), then the contact correction of
     * u^n.
     */
    void
    compute_node_velocities(const BoundaryConditions<dim> &boundary_conditions,
                            const double                   time,
                            const NodeFields<dim>         &nodes);

    /**
     * u^L = u^n + dt (f + f_ext) / m per field, the velocity conditions,
     * rigid fields at v(@p time + @p dt), the contact correction of u^L;
     * then the total field's mass-weighted velocities and the output
     * fields in @p nodes. Returns the work of the rigid fields on the
     * others in this step.
     */
    double
    update_lagrangian_velocities(
      const BoundaryConditions<dim> &boundary_conditions,
      const double                   time,
      const double                   dt,
      NodeFields<dim>               &nodes);

    /**
     * G2P of eqs. (10, 11), each particle from its own field; rigid
     * particles move with v exactly. Returns the sums of the energy
     * bookkeeping.
     */
    typename Transfer<dim>::KineticSums
    grid_to_particles(const BackgroundGrid<dim> &grid,
                      const Transfer<dim>       &transfer,
                      const double               time,
                      const double               dt,
                      ParticleStore<dim>        &particles) const;

    /// sum_k du_k . M_k du_k over the owned nodes (lumped), summed over the
    /// processes of @p grid.
    double
    energy_norm_of_change(const BackgroundGrid<dim> &grid) const;

    /**
     * The force the rigid fields exerted on the others in the last step
     * (the momentum they gave the other fields, divided by dt; on this
     * process's owned nodes).
     */
    const Tensor<1, dim> &
    reaction_force() const
    {
      return reaction;
    }

    /// Nodes (owned by this process) where the last step corrected a field.
    unsigned int
    n_contact_nodes() const
    {
      return n_contact;
    }

    /// Give the particles of rigid bodies their velocity at t = 0.
    void
    initialize_particles(ParticleStore<dim> &particles) const;

    /// Whether 'Normal contact = penalty' (P2G then needs the bodies' wave
    /// speeds).
    bool
    uses_penalty() const
    {
      return normal == ContactNormal::penalty;
    }

    /**
     * 'Normal contact = penalty': at every node where two fields k, j have
     * mass and their volumes overlap, o_i = (V_ik + V_ij) / V_i - 1 > 0
     * (V_ik = sum_p v_p S_i(x_p) over field k, V_i = int S_i), the pressure
     * p_i = K o_i acts on the contact area A_i of the node: f_ik -= p_i A_i
     * n_k, f_ij += p_i A_i n_k, added to the internal forces before the DCA
     * of each field (which then distributes them like the stress forces).
     * K = 'Penalty factor' times the larger rho c^2 of the two fields;
     * n_k as in the velocity correction; A_i from the fields' volume
     * gradients. The work of these forces is (nearly) the change of the
     * energy sum_i V_i K o_i^2 / 2, so the contact is elastic. Does
     * nothing with the velocity correction.
     */
    void
    add_penalty_forces();

    /**
     * The penalty's energy at the overlaps of the last add_penalty_forces(),
     * sum_i V_i K o_i^2 / 2 over this process's owned nodes (0 without the
     * penalty, and once the bodies have parted): the energy the contact
     * holds, which K + U + W_p - W lacks while the bodies touch (to the
     * approximations of the contact area, doc/contact.md).
     */
    double
    contact_energy() const
    {
      return penalty_energy;
    }

  private:
    const ContactModel  model;
    const ContactNormal normal;
    /// 'Penalty factor'.
    const double penalty_factor;
    const bool   axisymmetric;
    /// Initial density per body (the penalty modulus rho c^2).
    std::vector<double> body_density;
    /// Per field: the largest rho c^2 of its bodies this step (penalty).
    std::vector<double> field_modulus;
    /// Per field: the index of its field "volume" (penalty).
    std::vector<unsigned int> volume_field;
    /// V_i = int S_i (2 pi r S_i axisymmetric), locally relevant nodes.
    std::vector<double> node_volume;
    /// Per node: the penalty force p_i A_i of this step (0: none), along
    /// the normal penalty_normal[i] of the first field present.
    std::vector<double>         penalty_force;
    std::vector<Tensor<1, dim>> penalty_normal;
    /// The penalty force on the deformable fields at nodes with a rigid
    /// field (owned nodes), and contact_energy().
    Tensor<1, dim> penalty_reaction;
    double         penalty_energy = 0;
    /// 'Contact distance' in cell sizes, and in lengths (0: no test).
    const double                                     contact_distance;
    double                                           separation_limit = 0;
    const double                                     friction;
    std::vector<unsigned int>                        field_of_body_;
    std::vector<std::unique_ptr<NodeFields<dim>>>    fields;
    std::vector<DistributionCoefficients>            coefficients_;
    std::vector<std::unique_ptr<NodeTimeSteps<dim>>> node_time_steps;
    /// Per field: v(t), or null for a deformable field.
    std::vector<std::unique_ptr<Function<dim, double>>> rigid_velocity;
    /// Per field: the index of its field "mass_gradient".
    std::vector<unsigned int> gradient_field;
    /// Per field: the index of its field "mass_moment".
    std::vector<unsigned int> moment_field;
    /// Per field: the index of its field "corrected_velocity".
    std::vector<unsigned int>              corrected_field;
    std::vector<std::vector<unsigned int>> particle_lists;
    /// The output fields in the simulator's NodeFields.
    std::vector<unsigned int> output_mass, output_velocity;
    unsigned int              output_contact;
    Tensor<1, dim>            reaction;
    /// The momentum the rigid fields gave the others in the correction of
    /// u^n (this step, owned nodes).
    Tensor<1, dim> impulse;
    /// Nodes where a correction acted this step.
    std::vector<char> contact_flags;
    unsigned int      n_contact = 0;
    /// Owned nodes (for the sums over processes), set by
    /// map_particles_to_grid().
    unsigned int n_owned = 0;
    /// The simulator's BoundaryConditions::constrained_components() of
    /// this step (bit d: velocity component d held), for the normals.
    const std::vector<unsigned char> *constrained = nullptr;

    /**
     * The normal n_k of field @p k against field @p other at node @p i
     * (out of field k), from the mass gradient of the heavier of the two
     * or of the rigid field @p rigid (numbers::invalid_unsigned_int: none);
     * zero where that gradient vanishes.
     */
    Tensor<1, dim>
    normal_of(const unsigned int i,
              const unsigned int k,
              const unsigned int other,
              const unsigned int rigid) const;

    /// The value of field @p k's prescribed velocity at @p time.
    Tensor<1, dim>
    rigid_value(const unsigned int k, const double time) const;

    /**
     * The contact correction of the velocities that @p velocity_of picks
     * (u^n or u^L, @p lagrangian) of every field at every node with two or
     * more fields; returns the momentum the rigid fields gave the others.
     * With the penalty only the tangential (friction, of u^L over @p dt)
     * and the triple-junction parts.
     */
    template <typename Select>
    Tensor<1, dim>
    correct(const Select      &velocity_of,
            std::vector<char> &corrected,
            const bool         lagrangian,
            const double       dt) const;
  };
} // namespace dcmpm

#endif
