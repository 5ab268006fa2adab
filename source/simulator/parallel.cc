#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/shape_functions/interface.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/patterns.h>
#include <deal.II/base/timer.h>

#include <cstring>
#include <map>

namespace dcmpm
{
  template <int dim>
  bool
  Simulator<dim>::migrate_particles()
  {
    // Particles now in a ghost cell go to that cell's owner. A particle
    // cannot get past the ghost layer in one step unless it moved more
    // than a cell: CFL > 1, or a blow-up.
    std::map<unsigned int, std::vector<char>> outgoing;
    std::vector<unsigned int>                 leaving;
    unsigned int                              n_too_far = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const unsigned int c = particles.cell[p];
        if (grid.is_locally_owned(c))
          continue;
        if (grid.owner(c) == numbers::invalid_unsigned_int)
          {
            ++n_too_far;
            continue;
          }
        std::vector<char> &buffer = outgoing[grid.owner(c)];
        const std::string  id     = grid.cell_id(c);
        const unsigned int length = id.size();
        const char        *bytes  = reinterpret_cast<const char *>(&length);
        buffer.insert(buffer.end(), bytes, bytes + sizeof(length));
        buffer.insert(buffer.end(), id.begin(), id.end());
        particles.pack(p, buffer);
        leaving.push_back(p);
      }
    if (Utilities::MPI::sum(n_too_far, communicator) > 0)
      throw InstabilityError(
        "Unstable at step " + std::to_string(step + 1) +
        ": a particle moved by more than one cell in one step (a CFL number "
        "above 1 or a blow-up). Use a smaller time step.");

    const std::map<unsigned int, std::vector<char>> incoming =
      Utilities::MPI::some_to_some(communicator, outgoing);
    particles.remove(leaving);
    for (const auto &[from, buffer] : incoming)
      {
        (void)from;
        std::size_t position = 0;
        while (position < buffer.size())
          {
            unsigned int length;
            std::memcpy(&length, buffer.data() + position, sizeof(length));
            position += sizeof(length);
            const std::string id(buffer.data() + position, length);
            position += length;
            const unsigned int c = grid.cell_index(id);
            Assert(grid.is_locally_owned(c), ExcInternalError());
            particles.unpack(buffer, position, c);
          }
      }
    return !leaving.empty() || !incoming.empty();
  }



  template <int dim>
  void
  Simulator<dim>::balance_load()
  {
    TimerOutput::Scope t(*timer, "0 load balancing");
    // Cell weights: p4est's 1000 per cell plus the particles' share.
    const unsigned int  particle_weight = parameters.parallel.particle_weight;
    ParticleStore<dim> &old             = particles;
    ParticleStore<dim>  moved           = particles.empty_copy();
    // Per cell: each step plugin's node state (a fixed size per plugin),
    // then the cell's particles.
    std::size_t plugin_bytes = 0;
    for (const auto &plugin : plugins)
      plugin_bytes += plugin->cell_state_size();
    grid.repartition(
      [&](const unsigned int c) {
        return particle_weight *
               (old.cell_offsets[c + 1] - old.cell_offsets[c]);
      },
      [&](const unsigned int c) {
        std::vector<char> buffer;
        for (const auto &plugin : plugins)
          plugin->pack_cell(plugin_state(last_time_step), c, buffer);
        Assert(buffer.size() == plugin_bytes, ExcInternalError());
        old.pack_cell(c, buffer);
        return buffer;
      },
      [&](const unsigned int c, const std::vector<char> &buffer) {
        std::size_t offset = 0;
        for (const auto &plugin : plugins)
          {
            StepPlugins::StepState<dim> state = plugin_state(last_time_step);
            plugin->unpack_cell(state, c, buffer.data() + offset);
            offset += plugin->cell_state_size();
          }
        moved.unpack_cell(buffer, plugin_bytes, c);
      });
    particles = std::move(moved);
    particles.sort_by_cell(grid.n_cells());
    rebuild_node_structures();
    for (const auto &plugin : plugins)
      {
        StepPlugins::StepState<dim> state = plugin_state(last_time_step);
        plugin->after_repartition(state);
      }
  }



  template <int dim>
  void
  Simulator<dim>::rebuild_node_structures()
  {
    boundary_conditions = BoundaryConditions<dim>(grid, parameters.boundary);
    constrained_components =
      boundary_conditions.constrained_components(grid.n_nodes());
    mass_matrix->reinit(grid, constrained_components, communicator);
    // The node numbers changed: shape functions that look nodes up by
    // their place in the mesh (B-splines, GIMP) renumber.
    transfer.get_shape_functions().initialize(grid, parameters);
    nodes.reinit(grid.n_nodes());
  }



  template <int dim>
  void
  Simulator<dim>::sum_particle_sums_over_processes()
  {
    // Nodes on partition boundaries got sums from the particles of several
    // processes: add them up, every particle-sum node field of a velocity
    // field (and of the total) in one exchange.
    std::vector<double> buffer;
    for (NodeFields<dim> *field : fields->node_data())
      {
        field->pack_particle_sums(buffer, grid.n_nodes());
        grid.sum_over_processes(buffer.data(),
                                field->n_particle_sum_components());
        field->unpack_particle_sums(buffer, grid.n_nodes());
      }
  }



  template <int dim>
  void
  Simulator<dim>::distribute_forces_across_processes(
    const DistributionCoefficients &dca,
    NodeFields<dim>                &field)
  {
    // Each process distributes the forces of the small nodes it owns; what
    // that moves onto nodes of other processes is added there.
    dca.distribute_forces(field.internal_force,
                          [&](std::vector<Tensor<1, dim>> &change) {
                            grid.sum_over_processes(&change[0][0], dim);
                          });
  }



  // Only the members defined here: the class is instantiated in
  // simulator.cc.
#define DCMPM_INSTANTIATE(dim)                                      \
  template bool Simulator<dim>::migrate_particles();                \
  template void Simulator<dim>::balance_load();                     \
  template void Simulator<dim>::rebuild_node_structures();          \
  template void Simulator<dim>::sum_particle_sums_over_processes(); \
  template void Simulator<dim>::distribute_forces_across_processes( \
    const DistributionCoefficients &,                               \
    NodeFields<dim> &);
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE



  void
  ParallelParameters::visit(ParameterVisitor &v)
  {
    v.entry("Load balancing interval",
            load_balancing_interval,
            Patterns::Integer(0),
            "In runs on several MPI processes: repartition the "
            "mesh every this many steps so that the cell weights "
            "(1000 per cell plus 'Particle weight' per particle) "
            "are balanced, moving the particles with their "
            "cells; 0 keeps the first partition.");
    v.entry("Particle weight",
            particle_weight,
            Patterns::Integer(0),
            "Load of one particle against p4est's 1000 per cell "
            "in the load balancing: the particle loops dominate "
            "the cost of a step, so the default balances "
            "particle counts.");
  }
} // namespace dcmpm
