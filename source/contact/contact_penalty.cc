// The penalty law of contact ('Contact/Normal contact = penalty',
// doc/contact.md): the forces that push two velocity fields apart where
// their volumes overlap at a node. A member of Contact
// (include/dcmpm/contact/contact.h); the fields, the velocity correction and
// the friction that limits both are in contact.cc.

#include <dcmpm/contact/contact.h>

#include <algorithm>

namespace dcmpm
{
  template <int dim>
  void
  Contact<dim>::add_penalty_forces()
  {
    penalty_reaction = Tensor<1, dim>();
    penalty_energy   = 0;
    if (normal != ContactNormal::penalty)
      return;
    const unsigned int n_nodes = fields.front()->mass.size();
    penalty_force.assign(n_nodes, 0.0);
    penalty_normal.assign(n_nodes, Tensor<1, dim>());
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        // Exactly two fields (at a triple junction correct() makes them
        // stick).
        unsigned int present[2], n_present = 0;
        for (unsigned int k = 0; k < fields.size() && n_present < 3; ++k)
          if (fields[k]->mass[i] > 0)
            {
              if (n_present < 2)
                present[n_present] = k;
              ++n_present;
            }
        if (n_present != 2)
          continue;
        const unsigned int k = present[0], j = present[1];
        if (is_rigid(k) && is_rigid(j))
          continue;
        const double v_k =
          fields[k]->template field<double>(volume_field[k])[i];
        const double v_j =
          fields[j]->template field<double>(volume_field[j])[i];
        const double overlap = (v_k + v_j) / node_volume[i] - 1;
        if (!(overlap > 0))
          continue;
        const unsigned int rigid =
          is_rigid(k) ? k : (is_rigid(j) ? j : numbers::invalid_unsigned_int);
        const Tensor<1, dim> n = normal_of(i, k, j, rigid);
        // The contact area: the volume gradients sum_p v_p grad S_i of the
        // fields (their mass gradients over their mean density at the
        // node) are the area vectors of their surfaces in the node's
        // support, int S_i n dA; their mean projected on n.
        const double area =
          0.5 *
          ((v_k / fields[k]->mass[i]) *
             fields[k]->template field<Tensor<1, dim>>(gradient_field[k])[i] -
           (v_j / fields[j]->mass[i]) *
             fields[j]->template field<Tensor<1, dim>>(gradient_field[j])[i]) *
          n;
        if (!(area > 0))
          continue;
        const double modulus =
          penalty_factor * std::max(is_rigid(k) ? 0.0 : field_modulus[k],
                                    is_rigid(j) ? 0.0 : field_modulus[j]);
        const double force = modulus * overlap * area;
        // Equal and opposite: pushes k back along -n_k, j along n_k.
        if (!is_rigid(k))
          fields[k]->internal_force[i] -= force * n;
        if (!is_rigid(j))
          fields[j]->internal_force[i] += force * n;
        penalty_force[i]  = force;
        penalty_normal[i] = n;
        if (i < n_owned)
          {
            penalty_energy +=
              0.5 * modulus * overlap * overlap * node_volume[i];
            if (rigid == j)
              penalty_reaction -= force * n;
            else if (rigid == k)
              penalty_reaction += force * n;
          }
      }
  }



  template void
  Contact<1>::add_penalty_forces();
  template void
  Contact<2>::add_penalty_forces();
  template void
  Contact<3>::add_penalty_forces();
} // namespace dcmpm
