#include <dcmpm/app/application.h>
#include <dcmpm/app/stable_step.h>
#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/mass_matrix/interface.h>
#include <dcmpm/output/checkpoint_directory.h>
#include <dcmpm/output/run_record.h>
#include <dcmpm/plugins/registry.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>

#include <sc.h>

namespace dcmpm
{
  namespace
  {
    const char *usage =
      "Usage: dcmpm [--help | --version | --print-parameters |\n"
      "              [--find-stable-step] FILE.prm [--set S/E=V]... [--overwrite] |\n"
      "              --resume DIR [--set S/E=V]...] [--stop-after-steps N]\n"
      "\n"
      "dcmpm runs the explicit material point method with the distribution\n"
      "coefficient algorithm for small-mass nodes on a deal.II mesh.\n"
      "\n"
      "  FILE.prm            run the case described by the parameter file\n"
      "  --set S/E=V         then set entry E of subsection S to V, e.g.\n"
      "                      --set 'Simulation/Time step=1e-8' (repeatable)\n"
      "  --overwrite         replace an earlier run's results in the output\n"
      "                      directory (otherwise the run refuses to start)\n"
      "  --resume DIR        continue the run saved in the checkpoint DIR, or\n"
      "                      in DIR/checkpoint if DIR is an output directory,\n"
      "                      with the parameters saved there (--set may\n"
      "                      change e.g. the end time); it may run on another\n"
      "                      number of MPI processes\n"
      "  --stop-after-steps N  after step N act as on SIGTERM: write a\n"
      "                      checkpoint and stop with exit code 143 (a\n"
      "                      signal at a step the run counts itself)\n"
      "  --find-stable-step  instead of one run, bisect the largest stable\n"
      "                      fixed step up to the end time, with and without\n"
      "                      distribution coefficients (subsection 'Stable\n"
      "                      step finder'), and print both and their ratio\n"
      "  --print-parameters  print every parameter with its default and\n"
      "                      documentation (a template for FILE.prm)\n"
      "  --version           dcmpm's version and git revision, and deal.II's\n"
      "  --help              this text\n"
      "\n"
      "Results (VTU/PVD for ParaView, history.csv) go to the directory\n"
      "named by 'subsection Output / set Directory', with parameters.prm\n"
      "(every entry's value: the run can be repeated from it) and run.json\n"
      "(the command line, versions, processes, start and end).\n"
      "Checkpoints (subsection 'Checkpoint') go to DIR/checkpoint; SIGINT\n"
      "and SIGTERM write one and stop the run.\n"
      "Exit codes: 0 success, 2 bad input, 3 unstable run, 4 internal\n"
      "error, 5 a particle left the mesh, 6 a mass-matrix solve failed,\n"
      "128 + N stopped by signal N after writing a checkpoint.\n";

    // The parameters of `dcmpm --resume ARGUMENT`: those saved in the
    // checkpoint, then @p overrides, then 'Checkpoint/Resume from'.
    Parameters
    resume_parameters(const std::string       &argument,
                      std::vector<std::string> overrides,
                      const MPI_Comm           communicator)
    {
      const std::string directory = checkpoint::locate(argument);
      std::string       message;
      if (Utilities::MPI::this_mpi_process(communicator) == 0)
        // The Simulator checks the other files before it reads them.
        message = checkpoint::verify(directory, "parameters.prm");
      message = Utilities::MPI::broadcast(communicator, message, 0);
      DCMPM_CHECK_INPUT(message.empty(), message);
      const auto         manifest = checkpoint::read_manifest(directory);
      std::ifstream      in(directory + "/parameters.prm");
      std::ostringstream text;
      text << in.rdbuf();
      overrides.push_back("Checkpoint/Resume from=" + directory);
      return Parameters::read_string(text.str(),
                                     manifest.count("input_directory") ?
                                       manifest.at("input_directory") :
                                       std::string("."),
                                     overrides,
                                     directory + "/parameters.prm");
    }

    // Where process > 0 writes what only process 0 prints.
    std::ostream &
    null_stream()
    {
      static std::ofstream null;
      return null;
    }

    // An error on one process of a parallel run: stop all of them.
    void
    abort_other_processes(const int code)
    {
      if (Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
        MPI_Abort(MPI_COMM_WORLD, code);
    }

    // p4est (through libsc) aborts instead of throwing when an allocation
    // fails, e.g. while refining a box that does not fit; its library
    // build has no other run-time checks that abort. Say so in one line,
    // as for std::bad_alloc, instead of a SIGABRT with a backtrace.
    [[noreturn]] void
    p4est_aborted()
    {
      std::cerr << "dcmpm: error: out of memory while " << current_activity()
                << " (p4est could not allocate: a smaller problem, more "
                   "processes or a machine with more memory)"
                << std::endl;
      abort_other_processes(ExitCode::internal_error);
      std::_Exit(ExitCode::internal_error);
    }

    template <int dim>
    void
    run_case(const Parameters &parameters)
    {
      // What an std::bad_alloc names (the bodies and the mass matrix set
      // their own).
      const ActivityScope setting_up("building the mesh and the bodies");
      Simulator<dim>      simulator(parameters);
      const ActivityScope running("running the time steps");
      simulator.run();
    }
  } // namespace



  int
  run_application(const std::vector<std::string> &arguments)
  {
    // p4est's aborts (allocation failures) as one line: p4est_aborted().
    sc_set_abort_handler(&p4est_aborted);
    // Errors that every process meets in the same way (bad input, a
    // blow-up seen by the global energies, a particle leaving the mesh, a
    // CG failure) are printed once, by process 0, and every process
    // returns the same exit code. Anything else may have hit one process
    // only: it prints its message and aborts all of them, so that none is
    // left waiting in a collective call.
    const bool root   = (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
    std::ostream &err = root ? std::cerr : null_stream();
    if (arguments.empty())
      {
        err << "dcmpm: error: expected a parameter file.\n" << usage;
        return ExitCode::input_error;
      }
    const bool find_stable_step =
      (arguments[0] == "--find-stable-step" && arguments.size() > 1);
    const bool resume = (arguments[0] == "--resume");
    if (resume && arguments.size() < 2)
      {
        err << "dcmpm: error: --resume needs a checkpoint or output "
               "directory.\n";
        return ExitCode::input_error;
      }
    const std::string &argument =
      arguments[(find_stable_step || resume) ? 1 : 0];
    if (argument == "--help" || argument == "-h")
      {
        if (root)
          std::cout << usage;
        return ExitCode::success;
      }
    if (argument == "--version")
      {
        if (root)
          std::cout << version_text() << '\n';
        return ExitCode::success;
      }
    if (argument == "--print-parameters")
      {
        if (root)
          print_parameters(std::cout);
        return ExitCode::success;
      }
    if (!resume && !argument.empty() && argument[0] == '-')
      {
        err << "dcmpm: error: unknown option '" << argument << "'.\n" << usage;
        return ExitCode::input_error;
      }
    std::vector<std::string> overrides;
    unsigned int             stop_after_steps = 0;
    for (unsigned int k = ((find_stable_step || resume) ? 2 : 1);
         k < arguments.size();
         ++k)
      {
        if (arguments[k] == "--overwrite" && !resume)
          {
            overrides.emplace_back("Output/Overwrite=true");
            continue;
          }
        if (arguments[k] == "--stop-after-steps" && !find_stable_step)
          {
            const std::string value =
              k + 1 < arguments.size() ? arguments[k + 1] : "";
            char      *end   = nullptr;
            const long steps = std::strtol(value.c_str(), &end, 10);
            if (value.empty() || *end != '\0' || steps <= 0)
              {
                err << "dcmpm: error: --stop-after-steps needs a positive "
                       "number of steps, not '"
                    << value << "'.\n";
                return ExitCode::input_error;
              }
            stop_after_steps = static_cast<unsigned int>(steps);
            ++k;
            continue;
          }
        if (arguments[k] != "--set" || k + 1 == arguments.size())
          {
            err << "dcmpm: error: unexpected argument '" << arguments[k]
                << "' after the parameter file (only --set S/E=V, "
                   "--overwrite and --stop-after-steps N may follow).\n";
            return ExitCode::input_error;
          }
        overrides.push_back(arguments[++k]);
      }

    try
      {
        Parameters parameters =
          resume ? resume_parameters(argument, overrides, MPI_COMM_WORLD) :
                   Parameters::read_file(argument, overrides);
        parameters.checkpoint.stop_after_steps = stop_after_steps;
        parameters.command_line                = arguments;
        DCMPM_CHECK_INPUT(
          parameters.simulation.dimension > 1 ||
            Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 1,
          "Dimension = 1 runs on one MPI process only (p4est has no 1D "
          "forest); run it without mpirun, or with -np 1.");
        if (find_stable_step)
          {
            report_stable_steps(parameters, root ? std::cout : null_stream());
            return ExitCode::success;
          }
        Plugins::with_dimension(parameters.simulation.dimension,
                                [&](const auto dim) {
                                  run_case<dim>(parameters);
                                });
        return ExitCode::success;
      }
    catch (const InputError &e)
      {
        err << "dcmpm: error: " << e.what() << '\n';
        return ExitCode::input_error;
      }
    catch (const InterruptedError &e)
      {
        err << "dcmpm: " << e.what() << '\n';
        return ExitCode::interrupted_base + e.signal();
      }
    catch (const InstabilityError &e)
      {
        err << "dcmpm: unstable: " << e.what() << '\n';
        return ExitCode::instability;
      }
    catch (const ParticleLeftMeshError &e)
      {
        err << "dcmpm: error: " << e.what() << '\n';
        return ExitCode::particle_left_mesh;
      }
    catch (const SolverError &e)
      {
        err << "dcmpm: solver failure: " << e.what() << '\n';
        return ExitCode::solver_failure;
      }
    catch (const std::bad_alloc &)
      {
        std::cerr << "dcmpm: error: out of memory while " << current_activity()
                  << " (a smaller problem, more processes or a machine with "
                     "more memory)\n";
        abort_other_processes(ExitCode::internal_error);
        return ExitCode::internal_error;
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::cerr << "dcmpm: internal error: " << one_line_message(e) << '\n';
        abort_other_processes(ExitCode::internal_error);
        return ExitCode::internal_error;
      }
    catch (const std::exception &e)
      {
        std::cerr << "dcmpm: internal error: " << e.what() << '\n';
        abort_other_processes(ExitCode::internal_error);
        return ExitCode::internal_error;
      }
  }
} // namespace dcmpm
