#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/boundaries/boundary_conditions.h>
#include <dcmpm/contact/contact.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/patterns.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace dcmpm
{
  template <int dim>
  Contact<dim>::Contact(const Parameters         &parameters,
                        const SmallNodeCriterion &small_nodes,
                        NodeFields<dim>          &nodes)
    : model(parameters.contact.model)
    , normal(parameters.contact.normal)
    , penalty_factor(parameters.contact.penalty_factor)
    , axisymmetric(parameters.simulation.geometry == Geometry::axisymmetric)
    , contact_distance(parameters.contact.contact_distance)
    , friction(parameters.contact.model == ContactModel::friction ?
                 parameters.contact.friction_coefficient :
                 0.0)
  {
    Assert(model != ContactModel::none, ExcInternalError());
    DCMPM_CHECK_INPUT(parameters.algorithm.mass_matrix == "lumped",
                      "Contact/Model = "
                        << (model == ContactModel::friction ? "friction" :
                                                              "frictionless")
                        << " needs 'Algorithm/Mass matrix = lumped': the "
                           "contact correction acts node by node.");
    DCMPM_CHECK_INPUT(normal != ContactNormal::penalty || penalty_factor > 0,
                      "Contact/Penalty factor = "
                        << penalty_factor
                        << " must be positive: it scales the pressure that "
                           "keeps the bodies apart.");
    DCMPM_CHECK_INPUT(normal != ContactNormal::penalty || contact_distance == 0,
                      "Contact/Contact distance is a test of the velocity "
                      "correction; 'Normal contact = penalty' detects contact "
                      "by the volume overlap: set it to 0.");
    for (const auto &body : parameters.bodies)
      body_density.push_back(body.density);
    // Bodies with the same group name share a field; an empty name is a
    // field of its own. Fields are numbered in the order of the bodies.
    std::map<std::string, unsigned int> group_field;
    std::vector<int>                    rigid_of_field;
    for (unsigned int b = 0; b < parameters.bodies.size(); ++b)
      {
        const ContactBodyParameters &c = parameters.bodies[b].contact;
        unsigned int                 k = fields.size();
        if (!c.group.empty())
          {
            const auto found = group_field.find(c.group);
            if (found != group_field.end())
              k = found->second;
            else
              group_field[c.group] = k;
          }
        field_of_body_.push_back(k);
        if (k == fields.size())
          {
            fields.push_back(std::make_unique<NodeFields<dim>>());
            rigid_of_field.push_back(c.rigid ? 1 : 0);
            rigid_velocity.push_back(
              c.rigid ? parse_expression<dim>(c.velocity,
                                              parameters.bodies[b].constants,
                                              dim,
                                              true,
                                              "Body " + std::to_string(b) +
                                                "/Contact/Velocity") :
                        nullptr);
          }
        else
          DCMPM_CHECK_INPUT(rigid_of_field[k] == (c.rigid ? 1 : 0),
                            "Body "
                              << b << " is in contact group '" << c.group
                              << "' with a body that is "
                              << (c.rigid ? "not " : "")
                              << "rigid: a group is rigid or not as a whole.");
      }
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        // Beyond the core fields: the mass gradient sum_p m_p grad S_i (the
        // normals), the moment below, and the corrected u^n (the positions
        // move with it; the particle velocity increment is taken from the
        // uncorrected one, so that each particle receives the whole
        // contact impulse of its field).
        gradient_field.push_back(
          fields[k]->template declare_field<Tensor<1, dim>>(
            "mass_gradient",
            NodeFieldFlags::particle_sum));
        // sum_p m_p x_p S_i: the field's particle centroid about node i,
        // for the separation test.
        moment_field.push_back(
          fields[k]->template declare_field<Tensor<1, dim>>(
            "mass_moment",
            NodeFieldFlags::particle_sum));
        corrected_field.push_back(
          fields[k]->template declare_field<Tensor<1, dim>>(
            "corrected_velocity",
            NodeFieldFlags::none));
        // sum_p v_p S_i(x_p): the field's volume at the node (penalty).
        if (normal == ContactNormal::penalty)
          volume_field.push_back(fields[k]->template declare_field<double>(
            "volume",
            NodeFieldFlags::particle_sum));
        node_time_steps.push_back(
          is_rigid(k) ? nullptr : small_nodes.make_node_time_steps(*fields[k]));
        output_mass.push_back(nodes.template declare_field<double>(
          "field_" + std::to_string(k) + "_mass",
          NodeFieldFlags::output,
          "field_" + std::to_string(k) + "_mass"));
        output_velocity.push_back(nodes.template declare_field<Tensor<1, dim>>(
          "field_" + std::to_string(k) + "_velocity",
          NodeFieldFlags::output,
          "field_" + std::to_string(k) + "_velocity"));
      }
    coefficients_.resize(fields.size());
    particle_lists.resize(fields.size());
    field_modulus.resize(fields.size(), 0.0);
    output_contact = nodes.template declare_field<char>("contact",
                                                        NodeFieldFlags::output,
                                                        "contact");
  }



  template <int dim>
  Contact<dim>::~Contact() = default;



  template <int dim>
  Tensor<1, dim>
  Contact<dim>::rigid_value(const unsigned int k, const double time) const
  {
    Function<dim, double> &v = *rigid_velocity[k];
    v.set_time(time);
    Tensor<1, dim> value;
    for (unsigned int d = 0; d < dim; ++d)
      value[d] = v.value(Point<dim>(), d);
    return value;
  }



  template <int dim>
  void
  Contact<dim>::initialize_particles(ParticleStore<dim> &particles) const
  {
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const unsigned int k = field_of_body_[particles.body[p]];
        if (is_rigid(k))
          particles.velocity[p] = rigid_value(k, 0.0);
      }
  }



  template <int dim>
  void
  Contact<dim>::map_particles_to_grid(
    const BackgroundGrid<dim>        &grid,
    const Transfer<dim>              &transfer,
    const ParticleStore<dim>         &particles,
    const std::vector<double>        &wave_speed,
    const std::vector<unsigned char> &constrained_components)
  {
    n_owned     = grid.n_owned_nodes();
    constrained = &constrained_components;
    if (contact_distance > 0)
      separation_limit = contact_distance * grid.minimum_cell_size();
    for (auto &list : particle_lists)
      list.clear();
    for (unsigned int p = 0; p < particles.size(); ++p)
      particle_lists[field_of_body_[particles.body[p]]].push_back(p);

    constexpr unsigned int n_v = Transfer<dim>::nodes_per_cell;
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        NodeFields<dim> &f = *fields[k];
        f.reinit(grid.n_nodes());
        transfer.particles_to_grid(grid, particles, f, &particle_lists[k]);
        std::vector<Tensor<1, dim>> &gradient =
          f.template field<Tensor<1, dim>>(gradient_field[k]);
        std::vector<Tensor<1, dim>> &moment =
          f.template field<Tensor<1, dim>>(moment_field[k]);
        // sum_p v_p S_i(x_p), the field's volume at the node (penalty only),
        // in the same pass over the cached shape values.
        double *const volume =
          normal == ContactNormal::penalty ?
            f.template field<double>(volume_field[k]).data() :
            nullptr;
        for (const unsigned int p : particle_lists[k])
          {
            const auto   &cell_nodes = grid.cell_nodes(particles.cell[p]);
            const double *N          = transfer.shape_values(p);
            const Tensor<1, dim> *dN = transfer.shape_gradients(p);
            const double          m  = particles.mass[p];
            const Tensor<1, dim>  mx = m * particles.position[p];
            for (unsigned int v = 0; v < n_v; ++v)
              {
                gradient[cell_nodes[v]] += m * dN[v];
                moment[cell_nodes[v]] += N[v] * mx;
              }
            if (volume != nullptr)
              for (unsigned int v = 0; v < n_v; ++v)
                volume[cell_nodes[v]] += N[v] * particles.volume[p];
          }
        if (normal == ContactNormal::penalty)
          {
            // The modulus rho c^2 of the field's stiffest body, with the
            // current wave speeds.
            Assert(wave_speed.size() == body_density.size(),
                   ExcInternalError());
            field_modulus[k] = 0;
            for (unsigned int b = 0; b < body_density.size(); ++b)
              if (field_of_body_[b] == k)
                field_modulus[k] =
                  std::max(field_modulus[k],
                           body_density[b] * wave_speed[b] * wave_speed[b]);
          }
        if (node_time_steps[k])
          node_time_steps[k]->add_particle_stiffness(grid,
                                                     transfer,
                                                     particles,
                                                     wave_speed,
                                                     constrained_components,
                                                     f,
                                                     &particle_lists[k]);
      }
    // Every step: the mesh can change by a repartition, and the cost is a
    // pass over the cells.
    if (normal == ContactNormal::penalty)
      node_volume = grid.node_volumes(axisymmetric);
  }



  template <int dim>
  Tensor<1, dim>
  Contact<dim>::normal_of(const unsigned int i,
                          const unsigned int k,
                          const unsigned int other,
                          const unsigned int rigid) const
  {
    // The normal from the mass gradient of the heavier field at the node
    // (a rigid one if present): g_i = sum_p m_p grad S_i(x_p) points from
    // the particles towards node i, out of the body, and is best resolved
    // where the body has more mass. The difference of the two gradients
    // would tilt the normal at the edge of a body lying on the face of
    // another (its own gradient points sideways there) and brake a block
    // sliding on a plane. n_k = -n_other exactly.
    const unsigned int heavy =
      rigid != numbers::invalid_unsigned_int ? rigid :
      fields[k]->mass[i] > fields[other]->mass[i] ||
          (fields[k]->mass[i] == fields[other]->mass[i] && k < other) ?
                                               k :
                                               other;
    Tensor<1, dim> g =
      (heavy == k ? 1.0 : -1.0) *
      fields[heavy]->template field<Tensor<1, dim>>(gradient_field[heavy])[i];
    // On a symmetry axis or slip wall along a coordinate direction the
    // gradient's component across it comes from the missing mirror half
    // of the support: drop it (on the axis of an axisymmetric run it would
    // tilt the normal by 45 degrees and let a rod pass into a plate).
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
  Contact<dim>::compute_node_velocities(
    const BoundaryConditions<dim> &boundary_conditions,
    const double                   time,
    const NodeFields<dim>         &nodes)
  {
    const unsigned int n_nodes = nodes.mass.size();
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        NodeFields<dim> &f = *fields[k];
        if (is_rigid(k))
          {
            const Tensor<1, dim> v = rigid_value(k, time);
            for (unsigned int i = 0; i < n_nodes; ++i)
              if (f.mass[i] > 0)
                f.velocity[i] = v;
          }
        else
          {
            for (unsigned int i = 0; i < n_nodes; ++i)
              if (f.mass[i] > 0)
                {
                  f.velocity[i] = f.momentum[i] / f.mass[i];
                  // m_ik b(x_i): the field's share of the total m_i b.
                  f.external_force[i] =
                    (f.mass[i] / nodes.mass[i]) * nodes.external_force[i];
                }
            boundary_conditions.apply(f.velocity);
          }
        f.template field<Tensor<1, dim>>(corrected_field[k]) = f.velocity;
      }
    std::vector<char> corrected(n_nodes, 0);
    impulse = correct(
      [this](const unsigned int k) -> std::vector<Tensor<1, dim>> & {
        return fields[k]->template field<Tensor<1, dim>>(corrected_field[k]);
      },
      corrected,
      false,
      0.0);
    for (unsigned int k = 0; k < fields.size(); ++k)
      if (!is_rigid(k))
        boundary_conditions.apply(
          fields[k]->template field<Tensor<1, dim>>(corrected_field[k]));
    contact_flags = std::move(corrected);
  }



  template <int dim>
  double
  Contact<dim>::update_lagrangian_velocities(
    const BoundaryConditions<dim> &boundary_conditions,
    const double                   time,
    const double                   dt,
    NodeFields<dim>               &nodes)
  {
    const unsigned int n_nodes = nodes.mass.size();
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        NodeFields<dim>                   &f = *fields[k];
        const std::vector<Tensor<1, dim>> &u =
          f.template field<Tensor<1, dim>>(corrected_field[k]);
        if (is_rigid(k))
          {
            const Tensor<1, dim> v = rigid_value(k, time + dt);
            for (unsigned int i = 0; i < n_nodes; ++i)
              if (f.mass[i] > 0)
                f.lagrangian_velocity[i] = v;
          }
        else
          {
            for (unsigned int i = 0; i < n_nodes; ++i)
              if (f.mass[i] > 0)
                f.lagrangian_velocity[i] =
                  u[i] + (dt / f.mass[i]) *
                           (f.internal_force[i] + f.external_force[i]);
            boundary_conditions.apply(f.lagrangian_velocity);
          }
      }
    const Tensor<1, dim> impulse_n = impulse;
    const Tensor<1, dim> impulse_L = correct(
      [this](const unsigned int k) -> std::vector<Tensor<1, dim>> & {
        return fields[k]->lagrangian_velocity;
      },
      contact_flags,
      true,
      dt);
    for (unsigned int k = 0; k < fields.size(); ++k)
      if (!is_rigid(k))
        boundary_conditions.apply(fields[k]->lagrangian_velocity);

    // The work of the rigid fields on the others: each impulse at the
    // rigid velocity it was given with.
    double work = 0;
    reaction    = (impulse_n + impulse_L) / dt + penalty_reaction;
    for (unsigned int k = 0; k < fields.size(); ++k)
      if (is_rigid(k))
        {
          // Only the first rigid field at a node acts (see correct()); with
          // one rigid field the split below is exact. The penalty force
          // acts over the step, at the mean rigid velocity.
          work += impulse_n * rigid_value(k, time) +
                  impulse_L * rigid_value(k, time + dt) +
                  (0.5 * dt) * penalty_reaction *
                    (rigid_value(k, time) + rigid_value(k, time + dt));
          break;
        }

    // The total field: mass-weighted velocities (heat conduction, output,
    // the energy bookkeeping of a single field), and the output fields.
    n_contact = 0;
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        Tensor<1, dim> momentum_n, momentum_L;
        for (unsigned int k = 0; k < fields.size(); ++k)
          {
            const NodeFields<dim> &f = *fields[k];
            momentum_n += f.mass[i] * f.velocity[i];
            momentum_L += f.mass[i] * f.lagrangian_velocity[i];
          }
        if (nodes.mass[i] > 0)
          {
            nodes.velocity[i]            = momentum_n / nodes.mass[i];
            nodes.lagrangian_velocity[i] = momentum_L / nodes.mass[i];
          }
        if (contact_flags[i] && i < n_owned)
          ++n_contact;
      }
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        nodes.template field<double>(output_mass[k]) = fields[k]->mass;
        nodes.template field<Tensor<1, dim>>(output_velocity[k]) =
          fields[k]->lagrangian_velocity;
      }
    nodes.template field<char>(output_contact) = contact_flags;
    return work;
  }



  template <int dim>
  template <typename Select>
  Tensor<1, dim>
  Contact<dim>::correct(const Select      &velocity_of,
                        std::vector<char> &corrected,
                        const bool         lagrangian,
                        const double       dt) const
  {
    const bool                penalty = (normal == ContactNormal::penalty);
    Tensor<1, dim>            rigid_impulse;
    const unsigned int        n_nodes = fields.front()->mass.size();
    std::vector<unsigned int> present;
    for (unsigned int i = 0; i < n_nodes; ++i)
      {
        present.clear();
        unsigned int rigid = numbers::invalid_unsigned_int;
        for (unsigned int k = 0; k < fields.size(); ++k)
          if (fields[k]->mass[i] > 0)
            {
              present.push_back(k);
              if (is_rigid(k) && rigid == numbers::invalid_unsigned_int)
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
                u_cm += fields[k]->mass[i] * velocity_of(k)[i];
                mass += fields[k]->mass[i];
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
            (penalty_force[i] <= 0 || !lagrangian ||
             model != ContactModel::friction))
          {
            if (penalty_force[i] > 0)
              corrected[i] = 1;
            continue;
          }
        for (const unsigned int k : present)
          {
            if (is_rigid(k))
              continue;
            Tensor<1, dim>      &u  = velocity_of(k)[i];
            const Tensor<1, dim> du = u - u_cm;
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
                                       (fields[k]->mass[i] * d_t)) *
                           tangential;
              }
            else
              {
                const unsigned int other =
                  (present[0] == k ? present[1] : present[0]);
                const Tensor<1, dim> n = normal_of(i, k, other, rigid);
                if (!(n.norm_square() > 0))
                  continue;
                // Separated: the two particle centroids about the node are
                // farther apart along n than touching bodies' would be
                // (about 2/3 to 3/4 of a cell; 'Contact distance'), so the
                // bodies only share the node's support.
                if (separation_limit > 0)
                  {
                    const auto &moment_k =
                      fields[k]->template field<Tensor<1, dim>>(
                        moment_field[k])[i];
                    const auto &moment_o =
                      fields[other]->template field<Tensor<1, dim>>(
                        moment_field[other])[i];
                    const double separation =
                      (moment_o / fields[other]->mass[i] -
                       moment_k / fields[k]->mass[i]) *
                      n;
                    if (separation > separation_limit)
                      continue;
                  }
                const double d_n = du * n;
                // Separating (or at rest relative to the other field): free.
                if (d_n <= 0)
                  continue;
                change = -d_n * n;
                if (model == ContactModel::friction)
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
              rigid_impulse += fields[k]->mass[i] * change;
          }
      }
    return rigid_impulse;
  }



  template <int dim>
  typename Transfer<dim>::KineticSums
  Contact<dim>::grid_to_particles(const BackgroundGrid<dim> &grid,
                                  const Transfer<dim>       &transfer,
                                  const double               time,
                                  const double               dt,
                                  ParticleStore<dim>        &particles) const
  {
    typename Transfer<dim>::KineticSums sums;
    for (unsigned int k = 0; k < fields.size(); ++k)
      {
        if (is_rigid(k))
          {
            // Rigid motion exactly, not through the mesh.
            const Tensor<1, dim> v0 = rigid_value(k, time);
            const Tensor<1, dim> v1 = rigid_value(k, time + dt);
            for (const unsigned int p : particle_lists[k])
              {
                const Tensor<1, dim> du = v1 - particles.velocity[p];
                sums.change_squared += particles.mass[p] * du.norm_square();
                sums.old_times_new +=
                  particles.mass[p] * (particles.velocity[p] * v1);
                particles.velocity[p] = v1;
                particles.position[p] += (0.5 * dt) * (v0 + v1);
              }
            continue;
          }
        // The whole change of the step, the contact impulses on u^n and
        // u^L included (each field's particles carry exactly the field's
        // momentum); the positions move with the corrected u^n.
        const NodeFields<dim> &f = *fields[k];
        const auto             field_sums =
          transfer.grid_to_particles(grid,
                                     f,
                                     dt,
                                     particles,
                                     &particle_lists[k],
                                     &f.template field<Tensor<1, dim>>(
                                       corrected_field[k]));
        sums.change_squared += field_sums.change_squared;
        sums.old_times_new += field_sums.old_times_new;
      }
    return sums;
  }



  template <int dim>
  double
  Contact<dim>::energy_norm_of_change(const BackgroundGrid<dim> &grid) const
  {
    double sum = 0;
    for (const auto &f : fields)
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        sum += f->mass[i] *
               (f->lagrangian_velocity[i] - f->velocity[i]).norm_square();
    return Utilities::MPI::sum(sum, grid.get_communicator());
  }



  void
  ContactParameters::visit(ParameterVisitor &v)
  {
    v.selection(
      "Model",
      model,
      {{"none", ContactModel::none},
       {"frictionless", ContactModel::frictionless},
       {"friction", ContactModel::friction}},
      "'none': one velocity field for all bodies, so that bodies that share "
      "nodes move together (they stick). 'frictionless' and 'friction': a "
      "velocity field per body (or per 'Body n/Contact/Group'); where two "
      "fields meet, the approaching normal velocity is removed "
      "(Bardenhagen et al. 2001), the tangential one is free "
      "('frictionless') or limited by Coulomb friction, and the fields "
      "separate freely. Needs the lumped mass matrix. See doc/contact.md.");
    v.entry("Contact distance",
            contact_distance,
            Patterns::Double(),
            "0 (the default): every node where two fields have mass is a "
            "contact node, so bodies meet up to about a cell apart. A value "
            "d > 0: two fields at a node are in contact only when their "
            "particle centroids about the node (weighted by the shape "
            "function) lie closer along the normal than d cell sizes (the "
            "smallest cell of the mesh); touching bodies give 0.67 to 0.76, "
            "so d = 0.8 lets bodies touch instead of meeting a cell apart "
            "(a separation test as in NairnMPM's contact). It costs energy "
            "where nodes enter and leave contact (doc/contact.md).");
    v.selection(
      "Normal contact",
      normal,
      {{"velocity correction", ContactNormal::velocity_correction},
       {"penalty", ContactNormal::penalty}},
      "How two fields that meet at a node are kept apart. 'velocity "
      "correction': the normal velocity with which they approach is "
      "removed (Bardenhagen et al. 2001): no interpenetration, but "
      "perfectly plastic at the nodes it acts on, so colliding elastic "
      "bodies lose energy every step they touch. 'penalty': where the "
      "fields' volumes at a node overlap, (V_k + V_j) / V_i - 1 = o > 0, a "
      "pressure K o pushes them apart, added to the forces before the DCA; "
      "elastic (its work is returned when they separate), with an overlap "
      "of about stress / K. K = 'Penalty factor' times the larger rho c^2 "
      "of the two bodies. Friction is limited by mu times its impulse. See "
      "doc/contact.md.");
    v.entry("Penalty factor",
            penalty_factor,
            Patterns::Double(),
            "'Normal contact = penalty': the penalty modulus K in units of "
            "the stiffer body's rho c^2 (c its fastest wave speed, updated "
            "every step). 1 keeps the step of the CFL condition stable at "
            "nodes of full mass (the DCA treats the light ones); larger "
            "values let the bodies overlap less and need a smaller step.");
    v.entry("Friction coefficient",
            friction_coefficient,
            Patterns::Double(0),
            "Coulomb coefficient mu of Model = friction: the tangential "
            "velocity change at a contact node is at most mu times the "
            "normal one.");
  }



  void
  ContactBodyParameters::visit(ParameterVisitor &v)
  {
    v.entry("Group",
            group,
            Patterns::Anything(),
            "With a contact model: empty gives the body a velocity field of "
            "its own; bodies with the same name share one field (they stick "
            "to each other and touch the others through contact).");
    v.entry("Rigid",
            rigid,
            "A rigid body (an anvil, a die, a wall): its particles move with "
            "the prescribed Velocity, whatever the forces; their stress is "
            "not updated. Needs a contact model. The force it exerts on the "
            "other bodies is written to history.csv (rigid_force_x, ...).");
    v.entry("Velocity",
            velocity,
            Patterns::Anything(),
            "Velocity of a rigid body, dim components separated by ';', as "
            "functions of t (deal.II FunctionParser syntax, the body's "
            "Constants). Extra components are ignored.");
  }



  template class Contact<1>;
  template class Contact<2>;
  template class Contact<3>;
} // namespace dcmpm
