#include <dcmpm/base/exceptions.h>
#include <dcmpm/output/checkpoint_directory.h>
#include <dcmpm/output/output_writer.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

// What a checkpoint keeps of the simulator, and resuming from one; the
// files, their manifest and rotation are in
// source/output/checkpoint_directory.cc.

namespace dcmpm
{
  template <int dim>
  template <class Archive>
  void
  Simulator<dim>::serialize_state(Archive &archive, RunProgress &run_progress)
  {
    archive &time &step &last_time_step &external_work &n_removed &probe_id
      &probe_origin &balance_due &record &energies &monitor &run_progress;
  }



  template <int dim>
  void
  Simulator<dim>::write_checkpoint(const OutputWriter<dim> &writer,
                                   History<dim>            &history,
                                   const double             wall_time)
  {
    TimerOutput::Scope t(*timer, "9 checkpoint");
    Timer              clock;
    namespace fs    = std::filesystem;
    const bool root = (Utilities::MPI::this_mpi_process(communicator) == 0);
    const std::string output    = parameters.output.directory;
    const std::string directory = checkpoint::new_directory(output);

    std::string message;
    if (root)
      {
        std::error_code error;
        fs::remove_all(directory, error);
        fs::create_directories(directory, error);
        if (error)
          message = "Cannot create the checkpoint directory <" + directory +
                    ">: " + error.message() + ".";
      }
    message = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);

    // Per cell: with consistent mass the CG starting values at its nodes
    // (so that the resumed run iterates exactly as the stopped one would
    // have), then its particles.
    grid.save(directory + "/mesh", [this](const unsigned int c) {
      std::vector<char> bytes;
      if (mass_matrix->node_state_size() > 0)
        for (const unsigned int i : grid.cell_nodes(c))
          mass_matrix->save_node_state(i, bytes);
      particles.pack_cell(c, bytes);
      return bytes;
    });

    // The step plugins' own files (every process takes part).
    for (const auto &plugin : plugins)
      plugin->save_checkpoint(plugin_state(last_time_step), directory);

    if (root)
      {
        RunProgress saved   = progress;
        saved.series        = writer.get_series();
        saved.history_bytes = history.bytes_written();
        saved.wall_time += wall_time;
        {
          std::ofstream out(directory + "/state.bin", std::ios::binary);
          boost::archive::binary_oarchive archive(out);
          serialize_state(archive, saved);
        }
        std::ofstream prm(directory + "/parameters.prm");
        prm << parameters.text;
        prm.close();
        if (!prm)
          message = "Cannot write the checkpoint into <" + directory + ">.";
        else
          {
            std::ostringstream time_text;
            time_text << std::setprecision(17) << time;
            message = checkpoint::commit(
              output,
              {{"dimension", std::to_string(dim)},
               {"processes", std::to_string(n_processes)},
               {"step", std::to_string(step)},
               {"time", time_text.str()},
               {"input_directory",
                fs::absolute(parameters.input_directory).string()}});
          }
      }
    message = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);
    if (root && parameters.output.progress)
      {
        std::ostringstream line;
        line << "Checkpoint of step " << step << " (t = " << time << ") in <"
             << checkpoint::latest_directory(output) << "> ("
             << std::setprecision(3) << clock.wall_time() << " s)\n";
        std::cout << line.str() << std::flush;
      }
  }



  template <int dim>
  void
  Simulator<dim>::load_checkpoint(const std::string &directory)
  {
    const bool  root    = (Utilities::MPI::this_mpi_process(communicator) == 0);
    std::string message = root ? checkpoint::verify(directory) : "";
    message             = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);
    const std::map<std::string, std::string> manifest =
      checkpoint::read_manifest(directory);
    DCMPM_CHECK_INPUT(manifest.count("dimension") &&
                        manifest.at("dimension") == std::to_string(dim),
                      "The checkpoint <"
                        << directory
                        << "> is not of a run with Dimension = " << dim << ".");

    // The mesh is built from the parameters and then takes the saved
    // refinement and vertices: its parameters must be the saved ones.
    {
      std::ifstream      in(directory + "/parameters.prm");
      std::ostringstream saved;
      saved << in.rdbuf();
      const std::vector<std::string> before =
        checkpoint::subsection_lines(saved.str(), "Mesh");
      const std::vector<std::string> now =
        checkpoint::subsection_lines(parameters.text, "Mesh");
      for (unsigned int k = 0; k < std::max(before.size(), now.size()); ++k)
        DCMPM_CHECK_INPUT(
          k < before.size() && k < now.size() && before[k] == now[k],
          "The parameters change subsection Mesh of the run "
          "saved in <"
            << directory << "> ('"
            << Utilities::trim(k < now.size() ? now[k] : "") << "' instead of '"
            << Utilities::trim(k < before.size() ? before[k] : "")
            << "'): a run resumes on the mesh it was saved "
               "with.");
    }

    particles.clear();
    // Per cell: the mass matrix's state at its nodes, then its particles.
    const std::size_t state_size = mass_matrix->node_state_size();
    std::vector<char> node_states;
    grid.load(directory + "/mesh",
              [&](const unsigned int c, const std::vector<char> &bytes) {
                std::size_t position = 0;
                if (state_size > 0)
                  {
                    node_states.resize(grid.n_nodes() * state_size);
                    for (const unsigned int i : grid.cell_nodes(c))
                      {
                        DCMPM_CHECK_INPUT(position + state_size <= bytes.size(),
                                          "The checkpoint <"
                                            << directory
                                            << "> was not written by a "
                                               "consistent-mass run.");
                        std::memcpy(node_states.data() + i * state_size,
                                    bytes.data() + position,
                                    state_size);
                        position += state_size;
                      }
                  }
                particles.unpack_cell(bytes, position, c);
              });
    particles.sort_by_cell(grid.n_cells());
    rebuild_node_structures();
    if (state_size > 0)
      mass_matrix->load_node_states(node_states);

    try
      {
        std::ifstream in(directory + "/state.bin", std::ios::binary);
        boost::archive::binary_iarchive archive(in);
        serialize_state(archive, progress);
      }
    catch (const boost::archive::archive_exception &exc)
      {
        throw InputError("The checkpoint state <" + directory +
                         "/state.bin> cannot be read: " + exc.what() + ".");
      }
    const unsigned int n_particles =
      Utilities::MPI::sum(particles.size(), communicator);
    DCMPM_CHECK_INPUT(n_particles == record.n_particles,
                      "The checkpoint <" << directory << "> holds "
                                         << n_particles
                                         << " particles but its state says "
                                         << record.n_particles << ".");
    resumed = true;
    // On as many processes as before, p4est restores the saved partition
    // and the run goes on exactly as if never stopped; on another number
    // it balances cell counts, so balance particles at once.
    if (n_processes > 1 && parameters.parallel.load_balancing_interval > 0 &&
        (manifest.count("processes") == 0 ||
         manifest.at("processes") != std::to_string(n_processes)))
      balance_due = true;
  }



  // Only the members defined here: the class is instantiated in
  // simulator.cc.
#define DCMPM_INSTANTIATE(dim)                                              \
  template void Simulator<dim>::write_checkpoint(const OutputWriter<dim> &, \
                                                 History<dim> &,            \
                                                 const double);             \
  template void Simulator<dim>::load_checkpoint(const std::string &);
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
