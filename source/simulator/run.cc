#include <dcmpm/base/exceptions.h>
#include <dcmpm/output/checkpoint_directory.h>
#include <dcmpm/output/output_writer.h>
#include <dcmpm/output/run_record.h>
#include <dcmpm/shape_functions/interface.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/tria.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace dcmpm
{
  namespace
  {
    // The first multiple k * interval (k = 1, 2, ...) after @p time: the next
    // snapshot or progress line. Computed from the multiple, not by adding
    // the interval until it passes @p time, so that an interval below the
    // floating-point resolution of t (say 1e-300) cannot loop for ever; a
    // result that does not exceed @p time (no representable multiple lies
    // between t and the next step) is the next representable number after
    // it, so such a schedule is served once per step.
    double
    next_multiple_after(const double time, const double interval)
    {
      const double k =
        std::floor(time * (1 + 1e-12) / interval) + 1; // inf if tiny
      const double next = k * interval;
      if (std::isfinite(next) && next > time)
        return next;
      return std::nextafter(time, std::numeric_limits<double>::infinity());
    }

    // "1 h 02 min", "3 min 20 s", "12.5 s": a duration on a progress line.
    std::string
    duration_text(const double seconds)
    {
      std::ostringstream text;
      const long         s = std::lround(seconds);
      if (s >= 3600)
        text << s / 3600 << " h " << std::setw(2) << std::setfill('0')
             << (s % 3600) / 60 << " min";
      else if (s >= 60)
        text << s / 60 << " min " << std::setw(2) << std::setfill('0') << s % 60
             << " s";
      else
        text << std::setprecision(3) << seconds << " s";
      return text.str();
    }
  } // namespace



  template <int dim>
  RunSummary
  Simulator<dim>::run()
  {
    const bool root = (Utilities::MPI::this_mpi_process(communicator) == 0);
    ConditionalOStream pcout(std::cout, root && parameters.output.progress);
    const std::unique_ptr<OutputWriter<dim>> writer =
      resumed ?
        std::make_unique<OutputWriter<dim>>(parameters.output,
                                            communicator,
                                            progress.series) :
        std::make_unique<OutputWriter<dim>>(parameters.output, communicator);
    // parameters.prm and run.json: what the results were made with.
    RunRecord                run_record(parameters, communicator, resumed);
    std::vector<std::string> plugin_columns;
    for (const auto &plugin : plugins)
      for (const std::string &column : plugin->history_columns())
        plugin_columns.push_back(column);
    History<dim> history(parameters.output.directory + "/history.csv",
                         probe_id >= 0,
                         communicator,
                         resumed ? progress.history_bytes : 0,
                         interaction ? interaction->history_columns() :
                                       std::vector<std::string>(),
                         plugin_columns);
    std::unique_ptr<checkpoint::SignalHandlers> signal_handlers;
    if (parameters.checkpoint.write_on_signal)
      signal_handlers = std::make_unique<checkpoint::SignalHandlers>(
        parameters.checkpoint.signal_grace_period);
    Timer  wall_timer;
    double last_checkpoint = 0;
    if (parameters.output.progress)
      timer->enable_output();

    const SimulationParameters &s = parameters.simulation;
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
    pcout << transfer.get_shape_functions().description()
          << " shape functions, " << mass_matrix->description() << ", ";
    pcout << small_nodes.description();
    for (const auto &plugin : plugins)
      pcout << ", " << plugin->description();
    pcout << ", end time " << s.end_time << ", dt ";
    if (s.time_step_mode == TimeStepMode::fixed)
      pcout << s.time_step << " (fixed)\n";
    else
      {
        pcout << "from CFL number " << s.cfl_number;
        if (cfl_limit() < mechanical_limit())
          pcout << " times the smaller of the mechanical limit "
                << mechanical_limit() << " and the step plugins' limit "
                << cfl_limit();
        pcout << '\n';
      }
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
        // With several velocity fields the step projects only the fields'
        // u^n; the snapshot shows the total's.
        if (fields->n_fields() > 1)
          {
            mass_matrix->project_velocities(nodes);
            boundary_conditions.apply(nodes.velocity);
          }
        nodes.lagrangian_velocity = nodes.velocity;
        update_record();
        writer->write(0, 0.0, grid, particles, nodes, coefficients);
        history.write(0, 0.0, 0.0, energies, record);
        progress.initial_total = energies.total();
        progress.next_output   = parameters.output.output_interval;
        progress.next_progress = 0.1 * s.end_time;
        progress.written_last  = true;
      }

    // Where this start began, for the step rate and the time left.
    const unsigned int first_step = step;
    const double       first_time = time;
    try
      {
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
                progress.next_output =
                  next_multiple_after(time, parameters.output.output_interval);
              }
            if (time >= progress.next_progress * (1 - 1e-12) || finished())
              {
                pcout << progress_line(first_step,
                                       first_time,
                                       wall_timer.wall_time());
                progress.next_progress =
                  next_multiple_after(time, 0.1 * s.end_time);
              }
            // As if the signal came from outside, after a step the run counts
            // itself (tests, and scripts that need a checkpoint at one step).
            if (parameters.checkpoint.stop_after_steps > 0 &&
                step == parameters.checkpoint.stop_after_steps)
              std::raise(SIGTERM);
            checkpoint_if_due(*writer,
                              history,
                              wall_timer.wall_time(),
                              last_checkpoint);
          }
        if (!progress.written_last)
          writer->write(step, time, grid, particles, nodes, coefficients);
      }
    catch (const std::exception &e)
      {
        // The record says how the run ended, then the error goes on to
        // the command line's handler.
        run_record.finish(e.what(), step, time, wall_timer.wall_time());
        throw;
      }
    run_record.finish("finished", step, time, wall_timer.wall_time());

    RunSummary summary;
    summary.n_steps             = step;
    summary.final_time          = time;
    summary.wall_time           = progress.wall_time + wall_timer.wall_time();
    summary.particle_steps      = progress.particle_steps;
    summary.n_removed_particles = n_removed;
    // Relative to the initial energy, or to the energy the loads put in
    // when the run starts at rest with no stress (K + U - W = 0 at t = 0).
    const double scale = std::max({std::abs(progress.initial_total),
                                   std::abs(energies.external_work),
                                   energies.kinetic + energies.strain,
                                   1e-300});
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



  template <int dim>
  std::string
  Simulator<dim>::progress_line(const unsigned int first_step,
                                const double       first_time,
                                const double       wall_time)
  {
    const SimulationParameters &s = parameters.simulation;
    std::ostringstream          line;
    line << "step " << std::setw(8) << step << "  t = " << std::setw(11)
         << std::setprecision(4) << std::scientific << time
         << "  dt = " << last_time_step << "  K = " << energies.kinetic
         << "  U = " << energies.strain;
    if (energies.plastic_work != 0)
      line << "  Wp = " << energies.plastic_work << "  K+U+Wp-W = ";
    else
      line << "  K+U-W = ";
    line << energies.total()
         << "  small nodes = " << coefficients.n_small_nodes();
    for (const auto &plugin : plugins)
      line << plugin->progress_text(plugin_state(last_time_step));
    line << std::defaultfloat << "  wall " << std::setprecision(3) << wall_time
         << " s";
    // The step rate of this start, and the time left at that rate, from
    // the larger of the simulated time's and the step limit's fractions
    // done.
    double done = (s.end_time > first_time) ?
                    (time - first_time) / (s.end_time - first_time) :
                    1.;
    if (s.max_steps > first_step)
      done = std::max(done,
                      static_cast<double>(step - first_step) /
                        (s.max_steps - first_step));
    if (wall_time > 0 && step > first_step)
      line << "  " << std::setprecision(3) << (step - first_step) / wall_time
           << " steps/s";
    if (!finished() && done > 0 && done < 1)
      line << "  left ~" << duration_text(wall_time * (1 - done) / done);
    line << '\n';
    return line.str();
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
    if (signal != 0)
      checkpoint::SignalHandlers::acknowledge();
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



  // Only the members defined here: the class is instantiated in
  // simulator.cc.
#define DCMPM_INSTANTIATE(dim)                                               \
  template RunSummary  Simulator<dim>::run();                                \
  template std::string Simulator<dim>::progress_line(const unsigned int,     \
                                                     const double,           \
                                                     const double);          \
  template void Simulator<dim>::checkpoint_if_due(const OutputWriter<dim> &, \
                                                  History<dim> &,            \
                                                  const double,              \
                                                  double &);
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
