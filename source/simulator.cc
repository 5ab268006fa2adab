#include <dcmpm/bodies.h>
#include <dcmpm/checkpoint.h>
#include <dcmpm/exceptions.h>
#include <dcmpm/expressions.h>
#include <dcmpm/material/stress_update.h>
#include <dcmpm/output.h>
#include <dcmpm/simulator.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <cctype>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace dcmpm
{
  namespace
  {
    // Whether an expression mentions one of the variables x, y, z, t; if
    // not, it is evaluated once instead of at every node and step.
    bool
    depends_on_variables(const std::string &expression)
    {
      const std::set<std::string> variables = {"x", "y", "z", "t"};
      std::string                 word;
      for (const char c : expression + " ")
        {
          if (std::isalnum(static_cast<unsigned char>(c)) || c == '_')
            word += c;
          else
            {
              if (variables.count(word) > 0)
                return true;
              word.clear();
            }
        }
      return false;
    }


    // An axisymmetric mesh must lie in the half plane r = x >= 0.
    template <int dim>
    void
    check_half_plane(const BackgroundGrid<dim> &grid)
    {
      const Triangulation<dim> &tria = grid.get_triangulation();
      double                    size = 0, min_radius = 0;
      for (const auto &cell : tria.active_cell_iterators())
        {
          size = std::max(size, cell->diameter());
          for (const unsigned int v : cell->vertex_indices())
            min_radius = std::min(min_radius, cell->vertex(v)[0]);
        }
      DCMPM_CHECK_INPUT(min_radius >= -1e-10 * size,
                        "Simulation/Geometry = axisymmetric needs a mesh in "
                        "the half plane r = x >= 0, but a vertex has x = "
                          << min_radius << ".");
    }
  } // namespace



  template <int dim>
  Simulator<dim>::Simulator(const Parameters &parameters,
                            const MPI_Comm    communicator)
    : parameters(parameters)
    , communicator(communicator)
    , n_processes(Utilities::MPI::n_mpi_processes(communicator))
    , grid(parameters.mesh, parameters.input_directory, communicator)
    , materials(Material::create_models<dim>(parameters))
    , boundary_conditions(grid, parameters.boundary)
    , mass_matrix(MassMatrix::create(
        grid,
        parameters.algorithm.mass_matrix,
        parameters.consistent_mass,
        boundary_conditions.constrained_components(grid.n_nodes()),
        communicator))
    , transfer(parameters.simulation.geometry == Geometry::axisymmetric)
    , monitor(parameters.stability)
  {
    DCMPM_CHECK_INPUT(parameters.simulation.dimension == dim,
                      "Internal: a " << dim << "D simulator got Dimension = "
                                     << parameters.simulation.dimension);
    if (parameters.simulation.geometry == Geometry::axisymmetric)
      check_half_plane(grid);
    // The particle fields: the hoop stress is written only where it means
    // something; the models add their state before any particle exists.
    particles.set_output("hoop_stress",
                         parameters.simulation.geometry ==
                           Geometry::axisymmetric);
    for (const auto &model : materials)
      model->declare_particle_fields(particles);
    timer      = std::make_unique<TimerOutput>(std::cout,
                                          TimerOutput::never,
                                          TimerOutput::wall_times);
    body_force = parse_expression<dim>(parameters.body_force.expression,
                                       parameters.body_force.constants,
                                       dim,
                                       true,
                                       "Body force/Expression");
    body_force_is_constant =
      !depends_on_variables(parameters.body_force.expression);
    if (body_force_is_constant)
      for (unsigned int d = 0; d < dim; ++d)
        constant_body_force[d] = body_force->value(Point<dim>(), d);

    if (!parameters.checkpoint.resume_from.empty())
      {
        load_checkpoint(parameters.checkpoint.resume_from);
        nodes.reinit(grid.n_nodes());
        return;
      }
    create_particles(parameters, grid, particles);
    // p4est's first partition balances cells; balance particles at once.
    if (n_processes > 1 && parameters.parallel.load_balancing_interval > 0)
      balance_load();
    find_probe();

    nodes.reinit(grid.n_nodes());
    energies.evaluate(particles, 0.0, communicator);
    monitor.initialize(energies);
    record.staggered_total_energy = energies.total();
    update_record();
  }



  template <int dim>
  void
  Simulator<dim>::find_probe()
  {
    probe_id = parameters.output.probe_particle;
    if (!parameters.output.probe_point.empty())
      {
        DCMPM_CHECK_INPUT(parameters.output.probe_point.size() >= dim,
                          "Output/Probe point needs " << dim
                                                      << " coordinates.");
        Point<dim> target;
        for (unsigned int d = 0; d < dim; ++d)
          target[d] = parameters.output.probe_point[d];
        // The nearest particle over all processes (ties: the smaller id).
        std::pair<double, int> nearest(std::numeric_limits<double>::max(), -1);
        for (unsigned int p = 0; p < particles.size(); ++p)
          nearest =
            std::min(nearest,
                     std::make_pair(particles.position[p].distance(target),
                                    static_cast<int>(particles.id[p])));
        for (const auto &candidate :
             Utilities::MPI::all_gather(communicator, nearest))
          nearest = std::min(nearest, candidate);
        probe_id = nearest.second;
      }
    if (probe_id >= 0)
      {
        bool           found = false;
        Tensor<1, dim> origin;
        for (unsigned int p = 0; p < particles.size(); ++p)
          if (particles.id[p] == static_cast<unsigned int>(probe_id))
            {
              origin = particles.position[p];
              found  = true;
            }
        // Every process knows the origin: the probe may migrate.
        probe_origin = Point<dim>(Utilities::MPI::sum(origin, communicator));
        DCMPM_CHECK_INPUT(Utilities::MPI::logical_or(found, communicator),
                          "Output/Probe particle = "
                            << parameters.output.probe_particle
                            << " but there are only "
                            << Utilities::MPI::sum(particles.size(),
                                                   communicator)
                            << " particles.");
      }
  }



  template <int dim>
  Simulator<dim>::~Simulator() = default;



  template <int dim>
  bool
  Simulator<dim>::finished() const
  {
    const SimulationParameters &s = parameters.simulation;
    if (s.max_steps > 0 && step >= s.max_steps)
      return true;
    if (s.time_step_mode == TimeStepMode::fixed)
      // Count steps instead of comparing accumulated times, so that
      // End time = N * Time step gives exactly N steps.
      return step >= static_cast<unsigned int>(
                       std::ceil(s.end_time / s.time_step - 1e-6));
    return time >= s.end_time * (1 - 1e-12);
  }



  template <int dim>
  double
  Simulator<dim>::cfl_limit() const
  {
    double fastest = 0;
    for (unsigned int b = 0; b < materials.size(); ++b)
      fastest = std::max(fastest, materials[b]->max_signal_speed(particles, b));
    return grid.minimum_cell_size() /
           Utilities::MPI::max(fastest, communicator);
  }



  template <int dim>
  double
  Simulator<dim>::compute_time_step() const
  {
    const SimulationParameters &s = parameters.simulation;
    if (s.time_step_mode == TimeStepMode::fixed)
      return s.time_step;
    return std::min(s.cfl_number * cfl_limit(), s.end_time - time);
  }



  template <int dim>
  void
  Simulator<dim>::map_particles_to_grid()
  {
    TimerOutput::Scope t(*timer, "1 particles to grid");
    nodes.reinit(grid.n_nodes());
    transfer.evaluate_shape_functions(grid, particles);
    transfer.particles_to_grid(grid, particles, nodes);
    if (n_processes > 1)
      {
        // Nodes on partition boundaries got sums from the particles of
        // several processes: add them up, every particle-sum field in one
        // exchange.
        std::vector<double> buffer;
        nodes.pack_particle_sums(buffer, grid.n_nodes());
        grid.sum_over_processes(buffer.data(),
                                nodes.n_particle_sum_components());
        nodes.unpack_particle_sums(buffer, grid.n_nodes());
      }
  }



  template <int dim>
  void
  Simulator<dim>::compute_node_velocities()
  {
    TimerOutput::Scope t(*timer, "3 mass solve: node velocities");
    mass_matrix->assemble(grid, particles, transfer, nodes, coefficients);
    mass_matrix->project_velocities(nodes);
    boundary_conditions.apply(nodes.velocity);

    // External force m_i b(x_i, t): stays at its node (not distributed).
    if (body_force_is_constant)
      {
        if (constant_body_force.norm() > 0)
          for (unsigned int i = 0; i < grid.n_nodes(); ++i)
            nodes.external_force[i] = nodes.mass[i] * constant_body_force;
      }
    else
      {
        body_force->set_time(time);
        Vector<double> b(dim);
        for (unsigned int i = 0; i < grid.n_nodes(); ++i)
          if (nodes.mass[i] > 0)
            {
              body_force->vector_value(grid.node_position(i), b);
              for (unsigned int d = 0; d < dim; ++d)
                nodes.external_force[i][d] = nodes.mass[i] * b[d];
            }
      }
  }



  template <int dim>
  void
  Simulator<dim>::apply_distribution_coefficients()
  {
    TimerOutput::Scope t(*timer, "2 distribution coefficients");
    const double       threshold = parameters.algorithm.small_mass_threshold;
    coefficients.compute(nodes.mass,
                         nodes.touched,
                         grid.adjacency_offsets,
                         grid.adjacency_indices,
                         threshold,
                         parameters.algorithm.small_mass_algorithm ==
                           SmallMassAlgorithm::distribution_coefficients,
                         grid.n_owned_nodes());
    if (n_processes == 1)
      {
        coefficients.distribute_forces(nodes.internal_force);
        return;
      }
    // Each process distributes the forces of the small nodes it owns; what
    // that moves onto nodes of other processes is added there.
    grid.update_ghosts(coefficients.mass_ratios().data(), 1);
    coefficients.set_ghost_ratios(nodes.mass, threshold, grid.n_owned_nodes());
    std::vector<Tensor<1, dim>> change = nodes.internal_force;
    coefficients.distribute_forces(change);
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      change[i] -= nodes.internal_force[i];
    grid.sum_over_processes(&change[0][0], dim);
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      nodes.internal_force[i] += change[i];
  }



  template <int dim>
  void
  Simulator<dim>::update_lagrangian_velocities(const double dt)
  {
    TimerOutput::Scope t(*timer, "4 mass solve: Lagrangian velocities");
    mass_matrix->solve_lagrangian_velocities(nodes, dt);
    boundary_conditions.apply(nodes.lagrangian_velocity);

    // Work of the body forces over the step with the mid-step velocity
    // (the third term of eq. 32), over the owned nodes of every process.
    double work = 0;
    for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
      if (nodes.mass[i] > 0)
        work += 0.5 * dt * nodes.external_force[i] *
                (nodes.lagrangian_velocity[i] + nodes.velocity[i]);
    external_work += Utilities::MPI::sum(work, communicator);
  }



  template <int dim>
  void
  Simulator<dim>::update_particles(const double dt)
  {
    TimerOutput::Scope t(*timer, "5 grid to particles");
    auto sums = transfer.grid_to_particles(grid, nodes, dt, particles);
    if (n_processes > 1)
      {
        double local[2] = {sums.change_squared, sums.old_times_new};
        double global[2];
        Utilities::MPI::sum(ArrayView<const double>(local, 2),
                            communicator,
                            ArrayView<double>(global, 2));
        sums.change_squared = global[0];
        sums.old_times_new  = global[1];
      }
    // The staggered energy sum_p m_p u_p^n . u_p^{n+1} / 2 + U^n - W^n is
    // what this explicit scheme conserves (for a linear spring exactly, as
    // the leapfrog method does); K + U - W at one instant oscillates about
    // it by O(omega dt). U^n and W^n are still those of the step's start.
    record.staggered_total_energy =
      0.5 * sums.old_times_new + energies.strain - energies.external_work;

    // The mass-matrix dissipation (eqs. 36-37): with u_p^{n+1} - u_p^n =
    // sum_i du_i S_i, the kinetic energy changes by
    // sum_i (u_i^n + du_i/2) . (M du)_i - D, D = (du . M du - sum_p m_p
    // |du_p|^2) / 2, which is zero for the particle-built consistent matrix
    // and the D of eq. (37) for the lumped one.
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      nodes.velocity_change[i] =
        nodes.lagrangian_velocity[i] - nodes.velocity[i];
    record.dissipation =
      0.5 * (mass_matrix->energy_norm(nodes.velocity_change, nodes.mass) -
             sums.change_squared);
    record.cumulative_dissipation += record.dissipation;
  }



  template <int dim>
  void
  Simulator<dim>::update_stresses(const double dt)
  {
    TimerOutput::Scope t(*timer, "6 stress update");
    coefficients.weight_velocities(nodes.lagrangian_velocity,
                                   nodes.weighted_velocity);
    // The owners weighted their nodes; the ghost copies follow.
    if (n_processes > 1)
      grid.update_ghosts(&nodes.weighted_velocity[0][0], dim);
    const Material::StressUpdateData<dim> data{grid,
                                               transfer,
                                               nodes,
                                               dt,
                                               transfer.is_axisymmetric(),
                                               materials.size() == 1};
    for (unsigned int b = 0; b < materials.size(); ++b)
      materials[b]->update_stresses(data, b, particles);
  }



  template <int dim>
  void
  Simulator<dim>::relocate_particles()
  {
    TimerOutput::Scope        t(*timer, "7 relocate");
    std::vector<unsigned int> outside;
    bool                      changed = particles.relocate(grid, outside);
    const unsigned int        n_outside =
      Utilities::MPI::sum(static_cast<unsigned int>(outside.size()),
                          communicator);
    if (n_outside > 0)
      {
        std::string where;
        if (!outside.empty())
          {
            const unsigned int p = outside.front();
            std::ostringstream text;
            text << "particle " << particles.id[p] << " (body "
                 << particles.body[p] << ") left the mesh at step " << step + 1
                 << " (t = " << time + last_time_step << "), now at ("
                 << particles.position[p] << ")";
            where = text.str();
          }
        // Every process reports the same particle: the first one found.
        if (n_processes > 1)
          for (const std::string &other :
               Utilities::MPI::all_gather(communicator, where))
            if (!other.empty())
              {
                where = other;
                break;
              }
        if (parameters.algorithm.leaving_policy == LeavingPolicy::error)
          throw ParticleLeftMeshError(
            "A " + where +
            "; set 'Particles leaving the mesh = remove' to delete such "
            "particles.");
        if (parameters.output.progress &&
            Utilities::MPI::this_mpi_process(communicator) == 0)
          std::cout << "Removed " << n_outside << " particle(s): the " << where
                    << (n_outside > 1 ? ", ..." : "") << '\n';
        particles.remove(outside);
        n_removed += n_outside;
      }
    if (n_processes > 1)
      changed = migrate_particles() || changed;
    if (changed)
      particles.sort_by_cell(grid.n_cells());
  }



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
    TimerOutput::Scope t(*timer, "8 load balancing");
    // Cell weights: p4est's 1000 per cell plus the particles' share.
    const unsigned int  particle_weight = parameters.parallel.particle_weight;
    ParticleStore<dim> &old             = particles;
    ParticleStore<dim>  moved           = particles.empty_copy();
    grid.repartition(
      [&](const unsigned int c) {
        return particle_weight *
               (old.cell_offsets[c + 1] - old.cell_offsets[c]);
      },
      [&](const unsigned int c) {
        std::vector<char> buffer;
        old.pack_cell(c, buffer);
        return buffer;
      },
      [&](const unsigned int c, const std::vector<char> &buffer) {
        moved.unpack_cell(buffer, 0, c);
      });
    particles = std::move(moved);
    particles.sort_by_cell(grid.n_cells());
    rebuild_node_structures();
  }



  template <int dim>
  void
  Simulator<dim>::rebuild_node_structures()
  {
    boundary_conditions = BoundaryConditions<dim>(grid, parameters.boundary);
    mass_matrix->reinit(grid,
                       boundary_conditions.constrained_components(
                         grid.n_nodes()),
                       communicator);
    nodes.reinit(grid.n_nodes());
  }



  template <int dim>
  void
  Simulator<dim>::monitor_stability(const double dt)
  {
    energies.evaluate(particles, external_work, communicator);
    monitor.check(step,
                  time,
                  dt,
                  energies,
                  nodes,
                  grid,
                  coefficients,
                  parameters.algorithm.small_mass_algorithm ==
                    SmallMassAlgorithm::distribution_coefficients);
  }



  template <int dim>
  void
  Simulator<dim>::advance()
  {
    // Repartition before the step, not after the one that made it due:
    // the node fields and coefficients that output and checkpoints read
    // after a step stay in the numbering they were computed in.
    if (balance_due)
      {
        balance_load();
        balance_due = false;
      }
    const double dt = compute_time_step();
    last_time_step  = dt;

    map_particles_to_grid();
    apply_distribution_coefficients();
    compute_node_velocities();
    update_lagrangian_velocities(dt);
    update_particles(dt);
    update_stresses(dt);
    relocate_particles();

    time += dt;
    ++step;
    const unsigned int interval = parameters.parallel.load_balancing_interval;
    balance_due = (n_processes > 1 && interval > 0 && step % interval == 0);
    update_record();
    monitor_stability(dt);
  }



  template <int dim>
  void
  Simulator<dim>::update_record()
  {
    record.smallest_mass_ratio =
      Utilities::MPI::min(coefficients.smallest_mass_ratio(), communicator);
    record.n_small_nodes =
      Utilities::MPI::sum(coefficients.n_small_nodes(), communicator);
    record.n_particles   = Utilities::MPI::sum(particles.size(), communicator);
    record.cg_iterations = mass_matrix->last_iterations();
    record.cg_residual   = mass_matrix->last_residual();
    if (probe_id >= 0)
      {
        // The probe lives on one process; the others add zero. Particles
        // are reordered only when they change cells, so the last index is
        // usually still right; search only when it is not.
        const unsigned int id = probe_id;
        if (probe_index >= particles.size() || particles.id[probe_index] != id)
          {
            probe_index = numbers::invalid_unsigned_int;
            for (unsigned int p = 0; p < particles.size(); ++p)
              if (particles.id[p] == id)
                probe_index = p;
          }
        Tensor<1, dim> displacement;
        if (probe_index != numbers::invalid_unsigned_int)
          displacement = particles.position[probe_index] - probe_origin;
        record.probe_displacement =
          Utilities::MPI::sum(displacement, communicator);
      }
  }



  template <int dim>
  void
  Simulator<dim>::checkpoint_if_due(const OutputWriter<dim> &writer,
                                    History<dim>            &history,
                                    const double             wall_time,
                                    double                  &last_checkpoint)
  {
    const CheckpointParameters &c = parameters.checkpoint;
    // A signal may reach only some processes, and only process 0's clock
    // counts: all decide together.
    int flags[2] = {checkpoint::SignalHandlers::received(),
                    (Utilities::MPI::this_mpi_process(communicator) == 0 &&
                     c.interval_minutes > 0 &&
                     wall_time - last_checkpoint >= 60 * c.interval_minutes) ?
                      1 :
                      0};
    if (n_processes > 1)
      Utilities::MPI::max(ArrayView<const int>(flags, 2),
                          communicator,
                          ArrayView<int>(flags, 2));
    const int  signal = flags[0];
    const bool due    = signal != 0 || flags[1] != 0 ||
                     (c.interval_steps > 0 && step % c.interval_steps == 0);
    // A run that has just finished needs no checkpoint, signal or not.
    if (!due || finished())
      return;
    write_checkpoint(writer, history, wall_time);
    last_checkpoint = wall_time;
    if (signal != 0)
      {
        std::ostringstream message;
        message << "stopped by " << checkpoint::signal_name(signal)
                << " after step " << step << " (t = " << time
                << "); the checkpoint is in <"
                << checkpoint::latest_directory(parameters.output.directory)
                << ">, continue with: dcmpm --resume "
                << parameters.output.directory;
        throw InterruptedError(message.str(), signal);
      }
  }



  template <int dim>
  RunSummary
  Simulator<dim>::run()
  {
    const bool root = (Utilities::MPI::this_mpi_process(communicator) == 0);
    ConditionalOStream pcout(std::cout, root && parameters.output.progress);
    const std::unique_ptr<OutputWriter<dim>> writer =
      resumed ? std::make_unique<OutputWriter<dim>>(parameters.output,
                                                    communicator,
                                                    progress.series) :
                std::make_unique<OutputWriter<dim>>(parameters.output,
                                                    communicator);
    History<dim> history(parameters.output.directory + "/history.csv",
                         probe_id >= 0,
                         communicator,
                         resumed ? progress.history_bytes : 0);
    std::unique_ptr<checkpoint::SignalHandlers> signal_handlers;
    if (parameters.checkpoint.write_on_signal)
      signal_handlers = std::make_unique<checkpoint::SignalHandlers>();
    Timer  wall_timer;
    double last_checkpoint = 0;
    if (parameters.output.progress)
      timer->enable_output();

    const SimulationParameters &s = parameters.simulation;
    const bool dca                = parameters.algorithm.small_mass_algorithm ==
                     SmallMassAlgorithm::distribution_coefficients;
    pcout << "dcmpm: " << dim << "D, "
          << grid.get_triangulation().n_global_active_cells() << " cells, "
          << grid.n_global_nodes() << " nodes, "
          << Utilities::MPI::sum(particles.size(), communicator)
          << " particles, ";
    if (n_processes > 1)
      {
        const auto particle_counts =
          Utilities::MPI::min_max_avg(static_cast<double>(particles.size()),
                                      communicator);
        pcout << n_processes << " MPI processes (" << particle_counts.min
              << " to " << particle_counts.max << " particles and up to "
              << Utilities::MPI::max(grid.n_nodes() - grid.n_owned_nodes(),
                                     communicator)
              << " ghost nodes per process), ";
      }
    pcout << mass_matrix->description() << ", ";
    if (dca)
      pcout << "distribution coefficients (alpha = "
            << parameters.algorithm.small_mass_threshold << ")";
    else
      pcout << "no small-mass algorithm";
    pcout << ", end time " << s.end_time << ", dt ";
    if (s.time_step_mode == TimeStepMode::fixed)
      pcout << s.time_step << " (fixed)\n";
    else
      pcout << "from CFL number " << s.cfl_number << '\n';
    pcout << "Output in <" << writer->directory() << ">";
    const CheckpointParameters &c = parameters.checkpoint;
    if (c.interval_steps > 0 || c.interval_minutes > 0)
      {
        pcout << ", checkpoints every ";
        if (c.interval_steps > 0)
          pcout << c.interval_steps << " steps"
                << (c.interval_minutes > 0 ? " or " : "");
        if (c.interval_minutes > 0)
          pcout << c.interval_minutes << " minutes";
      }
    if (c.write_on_signal)
      pcout << (c.interval_steps > 0 || c.interval_minutes > 0 ?
                  " and" :
                  ", a checkpoint")
            << " on SIGINT/SIGTERM";
    pcout << '\n';

    if (resumed)
      pcout << "Resumed from <" << parameters.checkpoint.resume_from
            << "> at step " << step << ", t = " << time << '\n';
    else
      {
        // Node fields of the initial state, for the first snapshot.
        map_particles_to_grid();
        apply_distribution_coefficients();
        compute_node_velocities();
        nodes.lagrangian_velocity = nodes.velocity;
        update_record();
        writer->write(0, 0.0, grid, particles, nodes, coefficients);
        history.write(0, 0.0, 0.0, energies, record);
        progress.initial_total = energies.total();
        progress.next_output   = parameters.output.output_interval;
        progress.next_progress = 0.1 * s.end_time;
        progress.written_last  = true;
      }

    while (!finished())
      {
        progress.particle_steps += record.n_particles;
        advance();
        progress.written_last = false;
        if (step % parameters.output.history_interval == 0 || finished())
          history.write(step, time, last_time_step, energies, record);
        if (parameters.output.output_interval > 0 &&
            time >= progress.next_output * (1 - 1e-12))
          {
            writer->write(step, time, grid, particles, nodes, coefficients);
            progress.written_last = true;
            while (progress.next_output <= time * (1 + 1e-12))
              progress.next_output += parameters.output.output_interval;
          }
        if (time >= progress.next_progress * (1 - 1e-12) || finished())
          {
            pcout << "step " << std::setw(8) << step
                  << "  t = " << std::setw(11) << std::setprecision(4)
                  << std::scientific << time << "  dt = " << last_time_step
                  << "  K = " << energies.kinetic << "  U = " << energies.strain
                  << "  K+U-W = " << energies.total()
                  << "  small nodes = " << coefficients.n_small_nodes()
                  << std::defaultfloat << "  wall " << std::setprecision(3)
                  << wall_timer.wall_time() << " s\n";
            while (progress.next_progress <= time * (1 + 1e-12))
              progress.next_progress += 0.1 * s.end_time;
          }
        checkpoint_if_due(*writer,
                          history,
                          wall_timer.wall_time(),
                          last_checkpoint);
      }
    if (!progress.written_last)
      writer->write(step, time, grid, particles, nodes, coefficients);

    RunSummary summary;
    summary.n_steps             = step;
    summary.final_time          = time;
    summary.wall_time           = progress.wall_time + wall_timer.wall_time();
    summary.particle_steps      = progress.particle_steps;
    summary.n_removed_particles = n_removed;
    const double scale = std::max(std::abs(progress.initial_total), 1e-300);
    summary.relative_energy_drift =
      (energies.total() - progress.initial_total) / scale;

    pcout << "Finished " << step << " steps to t = " << time << " in "
          << summary.wall_time << " s: " << std::setprecision(3)
          << summary.particle_steps / std::max(summary.wall_time, 1e-9)
          << " particle-steps/s; relative change of K+U-W: "
          << summary.relative_energy_drift;
    if (n_removed > 0)
      pcout << "; " << n_removed
            << " particle(s) left the mesh and were removed";
    pcout << '\n';
    if (parameters.output.progress && root)
      timer->print_summary();
    // (On other processes the timer's table goes nowhere.)
    return summary;
  }



  template class Simulator<1>;
  template class Simulator<2>;
  template class Simulator<3>;
} // namespace dcmpm
