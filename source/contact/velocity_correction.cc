#include <dcmpm/base/parameters.h>
#include <dcmpm/boundaries/boundary_conditions.h>
#include <dcmpm/contact/velocity_correction.h>
#include <dcmpm/fields/velocity_fields.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>

namespace dcmpm
{
  namespace FieldInteraction
  {
    template <int dim>
    void
    VelocityCorrection<dim>::initialize(const Parameters    &parameters,
                                        VelocityFields<dim> &fields,
                                        NodeFields<dim>     &total)
    {
      this->fields   = &fields;
      friction_model = parameters.contact.model == ContactModel::friction;
      friction = friction_model ? parameters.contact.friction_coefficient : 0.0;
      contact_distance = parameters.contact.contact_distance;
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        {
          NodeFields<dim> &f = fields.field(k);
          // Beyond the core fields: the mass gradient sum_p m_p grad S_i
          // (the normals), the moment below, and the corrected u^n (the
          // positions move with it; the particle velocity increment is
          // taken from the uncorrected one, so that each particle receives
          // the whole contact impulse of its field).
          gradient_field.push_back(f.template declare_field<Tensor<1, dim>>(
            "mass_gradient",
            NodeFieldFlags::particle_sum));
          // sum_p m_p x_p S_i: the field's particle centroid about node i,
          // for the separation test.
          moment_field.push_back(f.template declare_field<Tensor<1, dim>>(
            "mass_moment",
            NodeFieldFlags::particle_sum));
          corrected_field.push_back(
            f.template declare_field<Tensor<1, dim>>("corrected_velocity",
                                                     NodeFieldFlags::none));
          fields.set_corrected_velocity(k,
                                        &f.template field<Tensor<1, dim>>(
                                          corrected_field[k]));
        }
      output_contact =
        total.template declare_field<char>("contact",
                                           NodeFieldFlags::output,
                                           "contact");
    }



    template <int dim>
    void
    VelocityCorrection<dim>::add_particle_sums(
      VelocityFields<dim>       &fields,
      const BackgroundGrid<dim> &grid,
      const Transfer<dim>       &transfer,
      const ParticleStore<dim>  &particles,
      const std::vector<double> &,
      const std::vector<unsigned char> &constrained_components)
    {
      n_owned     = grid.n_owned_nodes();
      constrained = &constrained_components;
      if (contact_distance > 0)
        separation_limit = contact_distance * grid.minimum_cell_size();
      const unsigned int n_v = transfer.n_nodes_per_particle();
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        {
          NodeFields<dim>             &f = fields.field(k);
          std::vector<Tensor<1, dim>> &gradient =
            f.template field<Tensor<1, dim>>(gradient_field[k]);
          std::vector<Tensor<1, dim>> &moment =
            f.template field<Tensor<1, dim>>(moment_field[k]);
          // The penalty's volumes, in the same pass over the cached shape
          // values.
          double *const volume =
            volume_field.empty() ?
              nullptr :
              f.template field<double>(volume_field[k]).data();
          for (const unsigned int p : *fields.particles_of_field(k))
            {
              const unsigned int   *cell_nodes = transfer.particle_nodes(p);
              const double         *N          = transfer.shape_values(p);
              const Tensor<1, dim> *dN         = transfer.shape_gradients(p);
              const double          m          = particles.mass[p];
              const Tensor<1, dim>  mx         = m * particles.position[p];
              for (unsigned int v = 0; v < n_v; ++v)
                {
                  gradient[cell_nodes[v]] += m * dN[v];
                  moment[cell_nodes[v]] += N[v] * mx;
                }
              if (volume != nullptr)
                for (unsigned int v = 0; v < n_v; ++v)
                  volume[cell_nodes[v]] += N[v] * particles.volume[p];
            }
        }
    }



    template <int dim>
    Tensor<1, dim>
    VelocityCorrection<dim>::normal_of(const unsigned int i,
                                       const unsigned int k,
                                       const unsigned int other,
                                       const unsigned int rigid) const
    {
      // The normal from the mass gradient of the heavier field at the node
      // (a rigid one if present): g_i = sum_p m_p grad S_i(x_p) points from
      // the particles towards node i, out of the body, and is best
      // resolved where the body has more mass. The difference of the two
      // gradients would tilt the normal at the edge of a body lying on the
      // face of another (its own gradient points sideways there) and brake
      // a block sliding on a plane. n_k = -n_other exactly.
      const double       m_k   = fields->field(k).mass[i];
      const double       m_o   = fields->field(other).mass[i];
      const unsigned int heavy = rigid != numbers::invalid_unsigned_int ?
                                   rigid :
                                 m_k > m_o || (m_k == m_o && k < other) ? k :
                                                                          other;
      Tensor<1, dim>     g     = (heavy == k ? 1.0 : -1.0) *
                         fields->field(heavy).template field<Tensor<1, dim>>(
                           gradient_field[heavy])[i];
      // On a symmetry axis or slip wall along a coordinate direction the
      // gradient's component across it comes from the missing mirror half
      // of the support: drop it (on the axis of an axisymmetric run it
      // would tilt the normal by 45 degrees and let a rod pass into a
      // plate).
      if (constrained != nullptr && i < constrained->size())
        for (unsigned int d = 0; d < dim; ++d)
          if ((*constrained)[i] & (1u << d))
            g[d] = 0;
      const double g_norm = g.norm();
      if (!(g_norm > 0))
        return Tensor<1, dim>();
      return g / g_norm;
    }



    template <int dim>
    void
    VelocityCorrection<dim>::correct_velocities(
      VelocityFields<dim>           &fields,
      const BoundaryConditions<dim> &boundary_conditions,
      const double)
    {
      const unsigned int n_nodes = fields.field(0).mass.size();
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        fields.field(k).template field<Tensor<1, dim>>(corrected_field[k]) =
          fields.field(k).velocity;
      std::vector<char> corrected(n_nodes, 0);
      impulse = correct(
        [&](const unsigned int k) -> std::vector<Tensor<1, dim>> & {
          return fields.field(k).template field<Tensor<1, dim>>(
            corrected_field[k]);
        },
        corrected,
        false,
        0.0);
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        if (!fields.is_rigid(k))
          boundary_conditions.apply(
            fields.field(k).template field<Tensor<1, dim>>(corrected_field[k]));
      contact_flags = std::move(corrected);
    }



    template <int dim>
    double
    VelocityCorrection<dim>::correct_lagrangian_velocities(
      VelocityFields<dim>           &fields,
      const BoundaryConditions<dim> &boundary_conditions,
      const double                   time,
      const double                   dt)
    {
      const Tensor<1, dim> impulse_n = impulse;
      const Tensor<1, dim> impulse_L = correct(
        [&](const unsigned int k) -> std::vector<Tensor<1, dim>> & {
          return fields.field(k).lagrangian_velocity;
        },
        contact_flags,
        true,
        dt);
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        if (!fields.is_rigid(k))
          boundary_conditions.apply(fields.field(k).lagrangian_velocity);

      // The work of the rigid fields on the others: each impulse at the
      // rigid velocity it was given with.
      double work = 0;
      reaction    = (impulse_n + impulse_L) / dt + penalty_reaction;
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        if (fields.is_rigid(k))
          {
            // Only the first rigid field at a node acts (see correct());
            // with one rigid field the split below is exact. The penalty
            // force acts over the step, at the mean rigid velocity.
            work += impulse_n * fields.rigid_value(k, time) +
                    impulse_L * fields.rigid_value(k, time + dt) +
                    (0.5 * dt) * penalty_reaction *
                      (fields.rigid_value(k, time) +
                       fields.rigid_value(k, time + dt));
            break;
          }
      n_contact = 0;
      for (unsigned int i = 0; i < n_owned && i < contact_flags.size(); ++i)
        if (contact_flags[i])
          ++n_contact;
      return work;
    }



    template <int dim>
    void
    VelocityCorrection<dim>::write_output_fields(NodeFields<dim> &total) const
    {
      total.template field<char>(output_contact) = contact_flags;
    }



    template <int dim>
    std::vector<std::string>
    VelocityCorrection<dim>::history_columns() const
    {
      std::vector<std::string> columns{"n_contact_nodes"};
      const char              *axes = "xyz";
      for (unsigned int d = 0; d < dim; ++d)
        columns.push_back(std::string("rigid_force_") + axes[d]);
      columns.emplace_back("contact_energy");
      return columns;
    }



    template <int dim>
    std::vector<double>
    VelocityCorrection<dim>::history_values(const MPI_Comm communicator) const
    {
      std::vector<double> values{
        static_cast<double>(Utilities::MPI::sum(n_contact, communicator))};
      const Tensor<1, dim> force = Utilities::MPI::sum(reaction, communicator);
      for (unsigned int d = 0; d < dim; ++d)
        values.push_back(force[d]);
      values.push_back(Utilities::MPI::sum(penalty_energy, communicator));
      return values;
    }



    template <int dim>
    template <typename Select>
    Tensor<1, dim>
    VelocityCorrection<dim>::correct(const Select      &velocity_of,
                                     std::vector<char> &corrected,
                                     const bool         lagrangian,
                                     const double       dt) const
    {
      const VelocityFields<dim> &f        = *fields;
      const unsigned int         n_fields = f.n_fields();
      Tensor<1, dim>             rigid_impulse;
      const unsigned int         n_nodes = f.field(0).mass.size();
      std::vector<unsigned int>  present;
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          present.clear();
          unsigned int rigid = numbers::invalid_unsigned_int;
          for (unsigned int k = 0; k < n_fields; ++k)
            if (f.field(k).mass[i] > 0)
              {
                present.push_back(k);
                if (f.is_rigid(k) && rigid == numbers::invalid_unsigned_int)
                  rigid = k;
              }
          if (present.size() < 2)
            continue;

          // The centre-of-mass velocity, or a rigid field's (an infinite
          // mass; with two rigid fields at a node, the first one's).
          Tensor<1, dim> u_cm;
          if (rigid != numbers::invalid_unsigned_int)
            u_cm = velocity_of(rigid)[i];
          else
            {
              double mass = 0;
              for (const unsigned int k : present)
                {
                  u_cm += f.field(k).mass[i] * velocity_of(k)[i];
                  mass += f.field(k).mass[i];
                }
              u_cm /= mass;
            }
          // Three fields or more at one node: no pair normal exists that
          // keeps every correction equal and opposite, so they all stick
          // (momentum stays exact; the node is one cell of a triple
          // junction).
          const bool stick = present.size() > 2;
          // The penalty pushes the fields apart through their forces; only
          // its friction acts here, on u^L, limited by mu times the normal
          // impulse of the step.
          if (penalty && !stick &&
              (penalty_force[i] <= 0 || !lagrangian || !friction_model))
            {
              if (penalty_force[i] > 0)
                corrected[i] = 1;
              continue;
            }
          for (const unsigned int k : present)
            {
              if (f.is_rigid(k))
                continue;
              const double         m_k = f.field(k).mass[i];
              Tensor<1, dim>      &u   = velocity_of(k)[i];
              const Tensor<1, dim> du  = u - u_cm;
              Tensor<1, dim>       change;
              if (stick)
                change = -du;
              else if (penalty)
                {
                  const Tensor<1, dim> n =
                    (k == present[0] ? 1.0 : -1.0) * penalty_normal[i];
                  const Tensor<1, dim> tangential = du - (du * n) * n;
                  const double         d_t        = tangential.norm();
                  // m_k |t_k| is the same for both fields (u_cm is their
                  // centre of mass), so the two changes are equal and
                  // opposite.
                  if (d_t > 0)
                    change = -std::min(1.0,
                                       friction * penalty_force[i] * dt /
                                         (m_k * d_t)) *
                             tangential;
                }
              else
                {
                  const unsigned int other =
                    (present[0] == k ? present[1] : present[0]);
                  const Tensor<1, dim> n = normal_of(i, k, other, rigid);
                  if (!(n.norm_square() > 0))
                    continue;
                  // Separated: the two particle centroids about the node
                  // are farther apart along n than touching bodies' would
                  // be (about 2/3 to 3/4 of a cell; 'Contact distance'), so
                  // the bodies only share the node's support.
                  if (separation_limit > 0)
                    {
                      const auto &moment_k =
                        f.field(k).template field<Tensor<1, dim>>(
                          moment_field[k])[i];
                      const auto &moment_o =
                        f.field(other).template field<Tensor<1, dim>>(
                          moment_field[other])[i];
                      const double separation =
                        (moment_o / f.field(other).mass[i] - moment_k / m_k) *
                        n;
                      if (separation > separation_limit)
                        continue;
                    }
                  const double d_n = du * n;
                  // Separating (or at rest relative to the other field):
                  // free.
                  if (d_n <= 0)
                    continue;
                  change = -d_n * n;
                  if (friction_model)
                    {
                      const Tensor<1, dim> tangential = du - d_n * n;
                      const double         d_t        = tangential.norm();
                      if (d_t > 0)
                        change -=
                          std::min(1.0, friction * d_n / d_t) * tangential;
                    }
                }
              u += change;
              corrected[i] = 1;
              if (rigid != numbers::invalid_unsigned_int && i < n_owned)
                rigid_impulse += m_k * change;
            }
        }
      return rigid_impulse;
    }



    template class VelocityCorrection<1>;
    template class VelocityCorrection<2>;
    template class VelocityCorrection<3>;

    DCMPM_REGISTER_CONTACT_LAW(
      VelocityCorrection,
      "velocity correction",
      "the normal velocity with which two fields approach is removed "
      "(Bardenhagen et al. 2001): no interpenetration, but perfectly "
      "plastic at the nodes it acts on, so colliding elastic bodies lose "
      "energy every step they touch")
  } // namespace FieldInteraction
} // namespace dcmpm
