#include <dcmpm/bodies.h>
#include <dcmpm/exceptions.h>
#include <dcmpm/expressions.h>
#include <dcmpm/output.h>
#include <dcmpm/simulator.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <cctype>
#include <iomanip>
#include <iostream>
#include <limits>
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
    , grid(parameters.mesh, parameters.input_directory, communicator)
    , materials(create_materials<dim>(parameters))
    , boundary_conditions(grid, parameters.boundary)
    , mass_solver(grid,
                  parameters.algorithm.mass_matrix,
                  parameters.consistent_mass,
                  boundary_conditions.constrained_components(grid.n_nodes()),
                  communicator)
    , transfer(parameters.simulation.geometry == Geometry::axisymmetric)
    , monitor(parameters.stability)
  {
    DCMPM_CHECK_INPUT(parameters.simulation.dimension == dim,
                      "Internal: a " << dim << "D simulator got Dimension = "
                                     << parameters.simulation.dimension);
    if (parameters.simulation.geometry == Geometry::axisymmetric)
      check_half_plane(grid);
    create_particles(parameters, grid, particles);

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

    timer = std::make_unique<TimerOutput>(std::cout,
                                          TimerOutput::never,
                                          TimerOutput::wall_times);

    probe_id = parameters.output.probe_particle;
    if (!parameters.output.probe_point.empty())
      {
        DCMPM_CHECK_INPUT(parameters.output.probe_point.size() >= dim,
                          "Output/Probe point needs " << dim
                                                      << " coordinates.");
        Point<dim> target;
        for (unsigned int d = 0; d < dim; ++d)
          target[d] = parameters.output.probe_point[d];
        double nearest = std::numeric_limits<double>::max();
        for (unsigned int p = 0; p < particles.size(); ++p)
          if (particles.position[p].distance(target) < nearest)
            {
              nearest  = particles.position[p].distance(target);
              probe_id = particles.id[p];
            }
      }
    if (probe_id >= 0)
      {
        bool found = false;
        for (unsigned int p = 0; p < particles.size(); ++p)
          if (particles.id[p] == static_cast<unsigned int>(probe_id))
            {
              probe_origin = particles.position[p];
              found        = true;
            }
        DCMPM_CHECK_INPUT(found,
                          "Output/Probe particle = "
                            << parameters.output.probe_particle
                            << " but there are only " << particles.size()
                            << " particles (ids 0 to " << particles.size() - 1
                            << ").");
      }

    nodes.reinit(grid.n_nodes());
    energies.evaluate(particles, 0.0);
    monitor.initialize(energies);
    record.staggered_total_energy = energies.total();
    update_record();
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
    for (unsigned int p = 0; p < particles.size(); ++p)
      fastest = std::max(fastest,
                         materials[particles.body[p]].wave_speed() +
                           particles.velocity[p].norm());
    return grid.minimum_cell_size() / fastest;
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
  }



  template <int dim>
  void
  Simulator<dim>::compute_node_velocities()
  {
    TimerOutput::Scope t(*timer, "3 mass solve: node velocities");
    mass_solver.assemble(grid, particles, transfer, nodes, coefficients);
    mass_solver.project_velocities(nodes);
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
    coefficients.compute(nodes.mass,
                         nodes.touched,
                         grid.adjacency_offsets,
                         grid.adjacency_indices,
                         parameters.algorithm.small_mass_threshold,
                         parameters.algorithm.small_mass_algorithm ==
                           SmallMassAlgorithm::distribution_coefficients);
    coefficients.distribute_forces(nodes.internal_force);
  }



  template <int dim>
  void
  Simulator<dim>::update_lagrangian_velocities(const double dt)
  {
    TimerOutput::Scope t(*timer, "4 mass solve: Lagrangian velocities");
    mass_solver.solve_lagrangian_velocities(nodes, dt);
    boundary_conditions.apply(nodes.lagrangian_velocity);

    // Work of the body forces over the step with the mid-step velocity
    // (the third term of eq. 32).
    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      if (nodes.mass[i] > 0)
        external_work += 0.5 * dt * nodes.external_force[i] *
                         (nodes.lagrangian_velocity[i] + nodes.velocity[i]);
  }



  template <int dim>
  void
  Simulator<dim>::update_particles(const double dt)
  {
    TimerOutput::Scope t(*timer, "5 grid to particles");
    const auto sums = transfer.grid_to_particles(grid, nodes, dt, particles);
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
      0.5 * (mass_solver.energy_norm(nodes.velocity_change, nodes.mass) -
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
    transfer.update_stresses(grid, nodes, materials, dt, particles);
  }



  template <int dim>
  void
  Simulator<dim>::relocate_particles()
  {
    TimerOutput::Scope        t(*timer, "7 relocate");
    std::vector<unsigned int> outside;
    const bool                changed = particles.relocate(grid, outside);
    if (!outside.empty())
      {
        const unsigned int p = outside.front();
        std::ostringstream where;
        where << "particle " << particles.id[p] << " (body "
              << particles.body[p] << ") left the mesh at step " << step + 1
              << " (t = " << time + last_time_step << "), now at ("
              << particles.position[p] << ")";
        if (parameters.algorithm.leaving_policy == LeavingPolicy::error)
          throw ParticleLeftMeshError(
            "A " + where.str() +
            "; set 'Particles leaving the mesh = remove' to delete such "
            "particles.");
        if (parameters.output.progress)
          std::cout << "Removed " << outside.size() << " particle(s): the "
                    << where.str() << (outside.size() > 1 ? ", ..." : "")
                    << '\n';
        particles.remove(outside);
        n_removed += outside.size();
      }
    if (changed)
      particles.sort_by_cell(grid.n_cells());
  }



  template <int dim>
  void
  Simulator<dim>::monitor_stability(const double dt)
  {
    energies.evaluate(particles, external_work);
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
    update_record();
    monitor_stability(dt);
  }



  template <int dim>
  void
  Simulator<dim>::update_record()
  {
    record.smallest_mass_ratio = coefficients.smallest_mass_ratio();
    record.n_small_nodes       = coefficients.n_small_nodes();
    record.n_particles         = particles.size();
    record.cg_iterations       = mass_solver.last_iterations();
    record.cg_residual         = mass_solver.last_residual();
    if (probe_id >= 0)
      for (unsigned int p = 0; p < particles.size(); ++p)
        if (particles.id[p] == static_cast<unsigned int>(probe_id))
          record.probe_displacement = particles.position[p] - probe_origin;
  }



  template <int dim>
  RunSummary
  Simulator<dim>::run()
  {
    const bool root = (Utilities::MPI::this_mpi_process(communicator) == 0);
    ConditionalOStream pcout(std::cout, root && parameters.output.progress);
    OutputWriter<dim>  writer(parameters.output,
                             parameters.simulation.geometry ==
                               Geometry::axisymmetric);
    History<dim>       history(parameters.output.directory + "/history.csv",
                         probe_id >= 0);
    Timer              wall_timer;
    if (parameters.output.progress)
      timer->enable_output();

    const SimulationParameters &s = parameters.simulation;
    const bool dca                = parameters.algorithm.small_mass_algorithm ==
                     SmallMassAlgorithm::distribution_coefficients;
    pcout << "dcmpm: " << dim << "D, " << grid.n_cells() << " cells, "
          << grid.n_nodes() << " nodes, " << particles.size() << " particles, "
          << (mass_solver.is_consistent() ?
                (parameters.consistent_mass.lump_small_nodes ?
                   "consistent mass (small nodes lumped), " :
                   "consistent mass, ") :
                "lumped mass, ");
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
    pcout << "Output in <" << writer.directory() << ">\n";

    // Node fields of the initial state, for the first snapshot.
    map_particles_to_grid();
    apply_distribution_coefficients();
    compute_node_velocities();
    nodes.lagrangian_velocity = nodes.velocity;
    update_record();
    writer.write(0, 0.0, grid, particles, nodes, coefficients);
    history.write(0, 0.0, 0.0, energies, record);

    const double initial_total  = energies.total();
    double       particle_steps = 0;
    double       next_output    = parameters.output.output_interval;
    double       next_progress  = 0.1 * s.end_time;
    bool         written_last   = true;
    while (!finished())
      {
        particle_steps += particles.size();
        advance();
        written_last = false;
        if (step % parameters.output.history_interval == 0 || finished())
          history.write(step, time, last_time_step, energies, record);
        if (parameters.output.output_interval > 0 &&
            time >= next_output * (1 - 1e-12))
          {
            writer.write(step, time, grid, particles, nodes, coefficients);
            written_last = true;
            while (next_output <= time * (1 + 1e-12))
              next_output += parameters.output.output_interval;
          }
        if (time >= next_progress * (1 - 1e-12) || finished())
          {
            pcout << "step " << std::setw(8) << step
                  << "  t = " << std::setw(11) << std::setprecision(4)
                  << std::scientific << time << "  dt = " << last_time_step
                  << "  K = " << energies.kinetic << "  U = " << energies.strain
                  << "  K+U-W = " << energies.total()
                  << "  small nodes = " << coefficients.n_small_nodes()
                  << std::defaultfloat << "  wall " << std::setprecision(3)
                  << wall_timer.wall_time() << " s\n";
            while (next_progress <= time * (1 + 1e-12))
              next_progress += 0.1 * s.end_time;
          }
      }
    if (!written_last)
      writer.write(step, time, grid, particles, nodes, coefficients);

    RunSummary summary;
    summary.n_steps               = step;
    summary.final_time            = time;
    summary.wall_time             = wall_timer.wall_time();
    summary.particle_steps        = particle_steps;
    summary.n_removed_particles   = n_removed;
    const double scale            = std::max(std::abs(initial_total), 1e-300);
    summary.relative_energy_drift = (energies.total() - initial_total) / scale;

    pcout << "Finished " << step << " steps to t = " << time << " in "
          << summary.wall_time << " s: " << std::setprecision(3)
          << particle_steps / std::max(summary.wall_time, 1e-9)
          << " particle-steps/s; relative change of K+U-W: "
          << summary.relative_energy_drift;
    if (n_removed > 0)
      pcout << "; " << n_removed
            << " particle(s) left the mesh and were removed";
    pcout << '\n';
    if (parameters.output.progress && root)
      timer->print_summary();
    return summary;
  }



  template class Simulator<1>;
  template class Simulator<2>;
  template class Simulator<3>;
} // namespace dcmpm
