#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/output/grid_vtu.h>
#include <dcmpm/output/hdf5_output.h>
#include <dcmpm/output/output_writer.h>
#include <dcmpm/output/particle_vtu.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/node_fields.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/patterns.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dcmpm
{
  namespace
  {
    void
    write_pvd(const std::string                                 &filename,
              const std::vector<std::pair<double, std::string>> &records)
    {
      std::ofstream out(filename);
      DataOutBase::write_pvd_record(out, records);
    }

    const char *axes = "xyz";

    // The files a run writes into its directory.
    bool
    is_result_file(const std::string &name)
    {
      const auto ends_with = [&name](const std::string &suffix) {
        return name.size() >= suffix.size() &&
               name.compare(name.size() - suffix.size(),
                            suffix.size(),
                            suffix) == 0;
      };
      // (Not parameters.prm, which may be the user's own file in a
      // directory that is also the output directory: RunRecord replaces
      // only one that it wrote.)
      return name == "history.csv" || name == "run.json" || ends_with(".pvd") ||
             ends_with(".xdmf") ||
             ((name.rfind("particles-", 0) == 0 ||
               name.rfind("grid-", 0) == 0) &&
              (ends_with(".vtu") || ends_with(".pvtu") || ends_with(".csv") ||
               ends_with(".h5")));
    }

    std::string
    check_writable(const std::string &directory);

    // Create the output directory, or check that it holds no earlier
    // results (or delete them when overwriting). Returns an error message,
    // empty on success.
    std::string
    prepare_directory(const OutputParameters &parameters)
    {
      namespace fs = std::filesystem;
      std::error_code error;
      const fs::path  directory(parameters.directory);
      if (fs::is_directory(directory, error))
        {
          std::vector<fs::path> earlier;
          for (const auto &entry : fs::directory_iterator(directory, error))
            if (is_result_file(entry.path().filename().string()))
              earlier.push_back(entry.path());
          if (!earlier.empty() && !parameters.overwrite)
            return "Output/Directory <" + parameters.directory +
                   "> holds an earlier run's results (" +
                   (fs::exists(directory / "history.csv") ?
                      std::string("history.csv") :
                      earlier.front().filename().string()) +
                   "); choose another directory, remove it, or set "
                   "'Output/Overwrite = true' (dcmpm --overwrite).";
          for (const fs::path &file : earlier)
            fs::remove(file, error);
          // An earlier run's checkpoints would otherwise outlive it as
          // checkpoint-previous next to the new run's results.
          if (!earlier.empty())
            for (const char *name :
                 {"checkpoint", "checkpoint-previous", "checkpoint-new"})
              fs::remove_all(directory / name, error);
        }
      else
        fs::create_directories(directory, error);
      if (error)
        return "Cannot use the output directory <" + parameters.directory +
               ">: " + error.message() + ".";
      return check_writable(parameters.directory);
    }

    // Can we write into @p directory at all?
    std::string
    check_writable(const std::string &directory)
    {
      namespace fs = std::filesystem;
      std::error_code error;
      const fs::path  probe = fs::path(directory) / ".dcmpm-write-test";
      {
        std::ofstream out(probe);
        if (!out.good())
          return "Cannot write into the output directory <" + directory + ">.";
      }
      fs::remove(probe, error);
      return "";
    }

    // For a resumed run: delete the snapshots that the interrupted run
    // wrote after its checkpoint (numbers from @p n_written on), so that
    // the directory holds one consistent series.
    std::string
    remove_later_snapshots(const std::string &directory,
                           const unsigned int n_written)
    {
      namespace fs = std::filesystem;
      std::error_code error;
      if (!fs::is_directory(directory, error))
        return "The output directory <" + directory +
               "> of the resumed run is missing.";
      for (const auto &entry : fs::directory_iterator(directory, error))
        {
          const std::string name = entry.path().filename().string();
          if (!is_result_file(name) || name.find('-') == std::string::npos)
            continue;
          const std::string digits = name.substr(name.find('-') + 1, 5);
          if (digits.size() == 5 &&
              digits.find_first_not_of("0123456789") == std::string::npos &&
              static_cast<unsigned int>(std::stoul(digits)) >= n_written)
            fs::remove(entry.path(), error);
        }
      if (error)
        return "Cannot clean the output directory <" + directory +
               ">: " + error.message() + ".";
      return check_writable(directory);
    }
  } // namespace



  template <int dim>
  OutputWriter<dim>::OutputWriter(const OutputParameters &parameters,
                                  const MPI_Comm          communicator)
    : parameters(parameters)
    , communicator(communicator)
    , this_process(Utilities::MPI::this_mpi_process(communicator))
    , n_processes(Utilities::MPI::n_mpi_processes(communicator))
  {
    // Process 0 looks at the directory; every process gets its verdict.
    std::string message;
    if (this_process == 0)
      message = prepare_directory(parameters);
    message = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);
  }



  template <int dim>
  OutputWriter<dim>::OutputWriter(const OutputParameters &parameters,
                                  const MPI_Comm          communicator,
                                  const OutputSeries     &series)
    : parameters(parameters)
    , communicator(communicator)
    , this_process(Utilities::MPI::this_mpi_process(communicator))
    , n_processes(Utilities::MPI::n_mpi_processes(communicator))
    , series(series)
  {
    std::string message;
    if (this_process == 0)
      message = remove_later_snapshots(parameters.directory, series.n_written);
    message = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);
  }



  template <int dim>
  std::string
  OutputWriter<dim>::piece_name(const std::string &base,
                                const unsigned int process,
                                const char        *extension) const
  {
    std::ostringstream name;
    name << base << '-' << std::setw(5) << std::setfill('0')
         << series.n_written;
    if (n_processes > 1)
      name << '.' << std::setw(4) << std::setfill('0') << process;
    name << extension;
    return name.str();
  }



  template <int dim>
  std::string
  OutputWriter<dim>::write_grid_record(
    const std::vector<std::string> &names) const
  {
    if (n_processes == 1)
      return piece_name("grid", 0, ".vtu");
    std::ostringstream record;
    record << "grid-" << std::setw(5) << std::setfill('0') << series.n_written
           << ".pvtu";
    if (this_process == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < n_processes; ++r)
          pieces.push_back(piece_name("grid", r, ".vtu"));
        std::ofstream out(parameters.directory + "/" + record.str());
        GridVtu::write_record(out, pieces, names);
      }
    return record.str();
  }



  template <int dim>
  std::string
  OutputWriter<dim>::write_particle_record(
    const ParticleStore<dim> &particles) const
  {
    if (n_processes == 1)
      return piece_name("particles", 0, ".vtu");
    std::ostringstream record;
    record << "particles-" << std::setw(5) << std::setfill('0')
           << series.n_written << ".pvtu";
    if (this_process == 0)
      {
        std::vector<std::string> pieces;
        for (unsigned int r = 0; r < n_processes; ++r)
          pieces.push_back(piece_name("particles", r, ".vtu"));
        std::ofstream out(parameters.directory + "/" + record.str());
        ParticleVtu::write_record(out, pieces, particles);
      }
    return record.str();
  }



  template <int dim>
  void
  OutputWriter<dim>::write(const unsigned int              step,
                           const double                    time,
                           const BackgroundGrid<dim>      &grid,
                           const ParticleStore<dim>       &particles,
                           const NodeFields<dim>          &nodes,
                           const DistributionCoefficients &coefficients)
  {
    (void)step;
    if (parameters.format == OutputFormat::hdf5)
      {
        write_hdf5(time, grid, particles, nodes, coefficients);
        if (parameters.write_particle_table)
          write_particle_table(parameters.directory + "/" +
                                 piece_name("particles", this_process, ".csv"),
                               time,
                               particles);
        ++series.n_written;
        return;
      }
    // One file per process and a .pvtu record in parallel runs; the .pvd
    // series lists the records (or, on one process, the files).
    if (parameters.write_particles)
      {
        write_particles(parameters.directory + "/" +
                          piece_name("particles", this_process, ".vtu"),
                        particles);
        series.particle_records.emplace_back(time,
                                             write_particle_record(particles));
        if (this_process == 0)
          write_pvd(parameters.directory + "/particles.pvd",
                    series.particle_records);
      }
    if (parameters.write_particle_table)
      write_particle_table(parameters.directory + "/" +
                             piece_name("particles", this_process, ".csv"),
                           time,
                           particles);
    if (parameters.write_grid)
      {
        const std::string name = piece_name("grid", this_process, ".vtu");
        write_grid(parameters.directory + "/" + name,
                   grid,
                   nodes,
                   coefficients);
        series.grid_records.emplace_back(time,
                                         write_grid_record(grid_names(nodes)));
        if (this_process == 0)
          write_pvd(parameters.directory + "/grid.pvd", series.grid_records);
      }
    ++series.n_written;
  }



  template <int dim>
  std::vector<std::string>
  OutputWriter<dim>::grid_names(const NodeFields<dim> &nodes) const
  {
    // The node fields flagged for output (a vector as one scalar per
    // component), the DCA's small-node flag and mass ratio, the partition.
    std::vector<std::string> names;
    for (const auto &field : nodes.field_list())
      if (field->flags & NodeFieldFlags::output)
        for (unsigned int c = 0; c < field->n_components(); ++c)
          names.push_back(field->output_name + (field->n_components() > 1 ?
                                                  std::string("_") + axes[c] :
                                                  std::string()));
    names.emplace_back("small_node");
    names.emplace_back("node_mass_ratio");
    return names;
  }



  template <int dim>
  void
  OutputWriter<dim>::write_particles(const std::string        &filename,
                                     const ParticleStore<dim> &particles) const
  {
    std::ofstream out(filename);
    DCMPM_CHECK_INPUT(!Utilities::MPI::logical_or(!out.good(), communicator),
                      "Cannot write <" << filename << ">.");
    ParticleVtu::write(out, particles);
  }



  template <int dim>
  void
  OutputWriter<dim>::write_particle_table(
    const std::string        &filename,
    const double              time,
    const ParticleStore<dim> &particles) const
  {
    std::ofstream out(filename);
    DCMPM_CHECK_INPUT(!Utilities::MPI::logical_or(!out.good(), communicator),
                      "Cannot write <" << filename << ">.");
    // time, the position, then every field with the table flag in
    // declaration order; a symmetric tensor gives its upper triangle.
    std::vector<std::pair<const ParticleFieldBase *, unsigned int>> columns;
    out << "time";
    for (unsigned int d = 0; d < dim; ++d)
      out << ',' << axes[d];
    for (const auto &field : particles.field_list())
      if (field->flags & FieldFlags::table)
        switch (field->kind)
          {
            case FieldKind::vector:
              for (unsigned int d = 0; d < dim; ++d)
                {
                  out << ',' << field->name << '_' << axes[d];
                  columns.emplace_back(field.get(), d);
                }
              break;
            case FieldKind::symmetric_tensor:
            case FieldKind::tensor:
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b =
                       (field->kind == FieldKind::tensor ? 0 : a);
                     b < dim;
                     ++b)
                  {
                    out << ',' << field->name << '_' << axes[a] << axes[b];
                    columns.emplace_back(field.get(), a * dim + b);
                  }
              break;
            default:
              out << ',' << field->name;
              columns.emplace_back(field.get(), 0);
          }
    out << '\n' << std::setprecision(17);
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        out << time;
        for (unsigned int d = 0; d < dim; ++d)
          out << ',' << particles.position[p][d];
        for (const auto &[field, c] : columns)
          {
            if (field->kind == FieldKind::index)
              out << ',' << static_cast<unsigned long>(field->component(p, c));
            else
              out << ',' << field->component(p, c);
          }
        out << '\n';
      }
  }



  template <int dim>
  std::vector<GridVtu::NodeArray>
  OutputWriter<dim>::grid_arrays(
    const BackgroundGrid<dim>      &grid,
    const NodeFields<dim>          &nodes,
    const DistributionCoefficients &coefficients) const
  {
    // In the order of grid_names(): the node fields, small_node,
    // node_mass_ratio; each from the owners' values, copied to the ghost
    // nodes (a field need not be valid at ghost nodes).
    const std::vector<std::string>  names = grid_names(nodes);
    std::vector<GridVtu::NodeArray> arrays;
    const auto                      add = [&](const auto &value) {
      GridVtu::NodeArray array;
      array.name = names[arrays.size()];
      array.values.assign(grid.n_nodes(), 0.0);
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        array.values[i] = value(i);
      if (n_processes > 1)
        grid.update_ghosts(array.values.data(), 1);
      arrays.push_back(std::move(array));
    };
    for (const auto &field : nodes.field_list())
      if (field->flags & NodeFieldFlags::output)
        for (unsigned int c = 0; c < field->n_components(); ++c)
          add([&](const unsigned int i) { return field->component(i, c); });
    add([&](const unsigned int i) {
      return coefficients.is_small(i) ? 1.0 : 0.0;
    });
    add([&](const unsigned int i) { return coefficients.mass_ratio(i); });
    return arrays;
  }



  template <int dim>
  void
  OutputWriter<dim>::write_grid(
    const std::string              &filename,
    const BackgroundGrid<dim>      &grid,
    const NodeFields<dim>          &nodes,
    const DistributionCoefficients &coefficients) const
  {
    const std::vector<GridVtu::NodeArray> arrays =
      grid_arrays(grid, nodes, coefficients);
    std::ofstream out(filename);
    DCMPM_CHECK_INPUT(!Utilities::MPI::logical_or(!out.good(), communicator),
                      "Cannot write <" << filename << ">.");
    GridVtu::write(out, grid, arrays, n_processes > 1, this_process);
  }



  template <int dim>
  void
  OutputWriter<dim>::write_hdf5(const double                    time,
                                const BackgroundGrid<dim>      &grid,
                                const ParticleStore<dim>       &particles,
                                const NodeFields<dim>          &nodes,
                                const DistributionCoefficients &coefficients)
  {
    // One file per snapshot, written by all processes together; process 0
    // rewrites the XDMF series after each, so that it stays valid if the
    // run stops.
    std::ostringstream number;
    number << std::setw(5) << std::setfill('0') << series.n_written;
    if (parameters.write_particles)
      {
        const std::string name = "particles-" + number.str() + ".h5";
        series.particle_xdmf.push_back(
          Hdf5Output::write_particles(parameters.directory + "/" + name,
                                      name,
                                      time,
                                      particles,
                                      communicator));
        if (this_process == 0)
          Hdf5Output::write_xdmf(parameters.directory + "/particles.xdmf",
                                 series.particle_xdmf);
      }
    if (parameters.write_grid)
      {
        const std::string name = "grid-" + number.str() + ".h5";
        series.grid_xdmf.push_back(
          Hdf5Output::write_grid(parameters.directory + "/" + name,
                                 name,
                                 time,
                                 grid,
                                 grid_arrays(grid, nodes, coefficients),
                                 communicator));
        if (this_process == 0)
          Hdf5Output::write_xdmf(parameters.directory + "/grid.xdmf",
                                 series.grid_xdmf);
      }
  }



  template class OutputWriter<1>;
  template class OutputWriter<2>;
  template class OutputWriter<3>;



  void
  OutputParameters::visit(ParameterVisitor &v)
  {
    v.entry("Directory",
            directory,
            Patterns::Anything(),
            "Directory for VTU/PVD files and history.csv, "
            "created if missing, relative to the working "
            "directory.");
    v.selection("Format",
                format,
                {{"vtu", OutputFormat::vtu}, {"hdf5", OutputFormat::hdf5}},
                "The snapshots' format. 'vtu': particles-NNNNN.vtu and "
                "grid-NNNNN.vtu (one piece per process and a .pvtu record "
                "in parallel runs) listed in particles.pvd and grid.pvd. "
                "'hdf5': one particles-NNNNN.h5 and grid-NNNNN.h5 per "
                "snapshot whatever the number of processes (parallel HDF5), "
                "listed with their times in particles.xdmf and grid.xdmf, "
                "which ParaView and VisIt open as time series; for large "
                "runs. Particle tables (CSV) are written in either case.");
    v.entry("Overwrite",
            overwrite,
            "A run into a directory that holds an earlier run's "
            "results (history.csv or a .pvd file) stops with a "
            "message unless this is true (or the command line "
            "has --overwrite); then the earlier run's files "
            "(history.csv, *.pvd, particles-*, grid-*, its "
            "checkpoints) are deleted first.");
    v.entry("Output interval",
            output_interval,
            Patterns::Double(0),
            "Simulated time between particle and grid "
            "snapshots; 0 writes only the first and last step.");
    v.entry("Write particles",
            write_particles,
            "Write particles.pvd and particles-NNNNN.vtu.");
    v.entry("Write particle table",
            write_particle_table,
            "Also write particles-NNNNN.csv at every snapshot: "
            "time, id, body, position, velocity, mass, volume, stress "
            "(and hoop stress in axisymmetric runs), strain "
            "energy; for scripts.");
    v.entry("Write grid",
            write_grid,
            "Write grid.pvd and grid-NNNNN.vtu with the node "
            "mass, velocity and small-node flag.");
    v.entry("History interval",
            history_interval,
            Patterns::Integer(1),
            "Steps between rows of history.csv; the last step "
            "is always written.");
    v.entry("Progress",
            progress,
            "Print the run's set-up, about ten progress lines (step, time, "
            "step size, energies, small nodes, wall time, the step rate and "
            "the estimated time left) and the timer's table at the end; "
            "false: nothing but errors.");
    v.entry("Probe particle",
            probe_particle,
            Patterns::Integer(-1),
            "Id of a particle (its line in a particle file, or "
            "its order of creation) whose displacement from its "
            "initial position is written to history.csv as "
            "probe_displacement_x, ...; -1 for none.");
    v.entry("Probe point",
            probe_point,
            Patterns::List(Patterns::Double(), 0, 3),
            "Instead of 'Probe particle': the particle nearest "
            "to this point at the start is the probe. Empty: "
            "not used.");
  }
} // namespace dcmpm
