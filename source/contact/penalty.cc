#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/contact/penalty.h>
#include <dcmpm/fields/velocity_fields.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>

#include <algorithm>

namespace dcmpm
{
  namespace FieldInteraction
  {
    template <int dim>
    void
    Penalty<dim>::initialize(const Parameters    &parameters,
                             VelocityFields<dim> &fields,
                             NodeFields<dim>     &total)
    {
      penalty_factor = parameters.contact.penalty_factor;
      DCMPM_CHECK_INPUT(penalty_factor > 0,
                        "Contact/Penalty factor = "
                          << penalty_factor
                          << " must be positive: it scales the pressure that "
                             "keeps the bodies apart.");
      DCMPM_CHECK_INPUT(parameters.contact.contact_distance == 0,
                        "Contact/Contact distance is a test of the velocity "
                        "correction; 'Normal contact = penalty' detects "
                        "contact by the volume overlap: set it to 0.");
      VelocityCorrection<dim>::initialize(parameters, fields, total);
      this->penalty = true;
      axisymmetric  = parameters.simulation.geometry == Geometry::axisymmetric;
      for (const auto &body : parameters.bodies)
        body_density.push_back(body.density);
      field_modulus.assign(fields.n_fields(), 0.0);
      // sum_p v_p S_i(x_p): the field's volume at the node.
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        this->volume_field.push_back(
          fields.field(k).template declare_field<double>(
            "volume",
            NodeFieldFlags::particle_sum));
    }



    template <int dim>
    bool
    Penalty<dim>::needs_wave_speeds() const
    {
      return true;
    }



    template <int dim>
    void
    Penalty<dim>::add_particle_sums(
      VelocityFields<dim>              &fields,
      const BackgroundGrid<dim>        &grid,
      const Transfer<dim>              &transfer,
      const ParticleStore<dim>         &particles,
      const std::vector<double>        &wave_speed,
      const std::vector<unsigned char> &constrained)
    {
      VelocityCorrection<dim>::add_particle_sums(fields,
                                                 grid,
                                                 transfer,
                                                 particles,
                                                 wave_speed,
                                                 constrained);
      Assert(wave_speed.size() == body_density.size(), ExcInternalError());
      for (unsigned int k = 0; k < fields.n_fields(); ++k)
        {
          // The modulus rho c^2 of the field's stiffest body, with the
          // current wave speeds.
          field_modulus[k] = 0;
          for (const unsigned int b : fields.bodies_of_field(k))
            field_modulus[k] =
              std::max(field_modulus[k],
                       body_density[b] * wave_speed[b] * wave_speed[b]);
        }
      // Every step: the mesh can change by a repartition, and the cost is
      // a pass over the cells.
      node_volume = grid.node_volumes(axisymmetric);
    }



    template <int dim>
    void
    Penalty<dim>::add_forces(VelocityFields<dim> &fields)
    {
      this->penalty_reaction     = Tensor<1, dim>();
      this->penalty_energy       = 0;
      const unsigned int n_nodes = fields.field(0).mass.size();
      this->penalty_force.assign(n_nodes, 0.0);
      this->penalty_normal.assign(n_nodes, Tensor<1, dim>());
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          // Exactly two fields (at a triple junction correct() makes them
          // stick).
          unsigned int present[2], n_present = 0;
          for (unsigned int k = 0; k < fields.n_fields() && n_present < 3; ++k)
            if (fields.field(k).mass[i] > 0)
              {
                if (n_present < 2)
                  present[n_present] = k;
                ++n_present;
              }
          if (n_present != 2)
            continue;
          const unsigned int k = present[0], j = present[1];
          const bool rigid_k = fields.is_rigid(k), rigid_j = fields.is_rigid(j);
          if (rigid_k && rigid_j)
            continue;
          NodeFields<dim> &f_k = fields.field(k);
          NodeFields<dim> &f_j = fields.field(j);
          const double     v_k =
            f_k.template field<double>(this->volume_field[k])[i];
          const double v_j =
            f_j.template field<double>(this->volume_field[j])[i];
          const double overlap = (v_k + v_j) / node_volume[i] - 1;
          if (!(overlap > 0))
            continue;
          const unsigned int rigid =
            rigid_k ? k : (rigid_j ? j : numbers::invalid_unsigned_int);
          const Tensor<1, dim> n = this->normal_of(i, k, j, rigid);
          // The contact area: the volume gradients sum_p v_p grad S_i of
          // the fields (their mass gradients over their mean density at the
          // node) are the area vectors of their surfaces in the node's
          // support, int S_i n dA; their mean projected on n.
          const double area =
            0.5 *
            ((v_k / f_k.mass[i]) *
               f_k.template field<Tensor<1, dim>>(this->gradient_field[k])[i] -
             (v_j / f_j.mass[i]) *
               f_j.template field<Tensor<1, dim>>(this->gradient_field[j])[i]) *
            n;
          if (!(area > 0))
            continue;
          const double modulus =
            penalty_factor * std::max(rigid_k ? 0.0 : field_modulus[k],
                                      rigid_j ? 0.0 : field_modulus[j]);
          const double force = modulus * overlap * area;
          // Equal and opposite: pushes k back along -n_k, j along n_k.
          if (!rigid_k)
            f_k.internal_force[i] -= force * n;
          if (!rigid_j)
            f_j.internal_force[i] += force * n;
          this->penalty_force[i]  = force;
          this->penalty_normal[i] = n;
          if (i < this->n_owned)
            {
              this->penalty_energy +=
                0.5 * modulus * overlap * overlap * node_volume[i];
              if (rigid == j)
                this->penalty_reaction -= force * n;
              else if (rigid == k)
                this->penalty_reaction += force * n;
            }
        }
    }



    template class Penalty<1>;
    template class Penalty<2>;
    template class Penalty<3>;

    DCMPM_REGISTER_CONTACT_LAW(
      Penalty,
      "penalty",
      "where the fields' volumes at a node overlap, (V_k + V_j) / V_i - 1 = "
      "o > 0, a pressure K o pushes them apart, added to the forces before "
      "the DCA; elastic (its work is returned when they separate), with an "
      "overlap of about stress / K. K = 'Penalty factor' times the larger "
      "rho c^2 of the two bodies. Friction is limited by mu times its "
      "impulse")
  } // namespace FieldInteraction
} // namespace dcmpm
