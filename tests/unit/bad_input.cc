// Bad input through the dcmpm command line (dcmpm::run_application): each
// mistake gives one line on stderr that names the cause, and a non-zero exit
// code (2 bad input, 3 unstable, 5 particle left the mesh). After an
// instability the files written before it are still complete.

#include <dcmpm/app/application.h>

#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dealii;
using namespace dcmpm;

namespace
{
  const std::string valid_case = R"(set Dimension = 2
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 4
end
subsection Simulation
  set End time = 0.01
  set Time step = 0.005
end
subsection Output
  set Directory = results-bad-input
  set Overwrite = true
  set Progress = false
end
subsection Body 0
  set Region = box
  set Box lower corner = 0.2, 0.2
  set Box upper corner = 0.6, 0.6
  set Density = 1
end
)";

  // Run dcmpm on @p name, log the exit code and stderr.
  std::string last_message;

  void
  run_file(const std::string &name, const bool log_message = true)
  {
    std::ostringstream captured;
    std::streambuf    *old  = std::cerr.rdbuf(captured.rdbuf());
    const int          code = run_application({name});
    std::cerr.rdbuf(old);
    std::string message = captured.str();
    const bool  one_line =
      !message.empty() && message.find('\n') == message.size() - 1;
    if (!message.empty() && message.back() == '\n')
      message.pop_back();
    deallog << name << ": exit code " << code << ", one line: "
            << (message.empty() ? "(no message)" : yes_no(one_line))
            << std::endl;
    if (log_message)
      deallog << "  " << message << std::endl;
    last_message = message;
  }

  // Write @p text to @p name and run dcmpm on it.
  void
  run(const std::string &name,
      const std::string &text,
      const bool         log_message = true)
  {
    {
      std::ofstream file(name);
      file << text;
    }
    run_file(name, log_message);
  }

  std::string
  replace(std::string text, const std::string &from, const std::string &to)
  {
    const std::size_t at = text.find(from);
    AssertThrow(at != std::string::npos, ExcMessage(from));
    return text.replace(at, from.size(), to);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  run("valid.prm", valid_case);
  run("misspelt.prm", replace(valid_case, "set Density", "set Densty"));
  run("out_of_range.prm",
      replace(valid_case,
              "set End time = 0.01",
              "set End time = 0.01\n  set CFL number = -1"));
  run("not_a_number.prm",
      replace(valid_case, "set Density = 1", "set Density = heavy"));
  run("negative_density.prm",
      replace(valid_case, "set Density = 1", "set Density = -2"));
  run("wrong_length.prm",
      replace(valid_case,
              "set Box upper corner = 0.6, 0.6",
              "set Box upper corner = 0.6"));
  run("missing_mesh.prm",
      replace(valid_case,
              "set Subdivisions = 4",
              "set Type = gmsh\n  set Gmsh file = missing.msh"));
  run("body_outside.prm",
      replace(
        valid_case,
        "set Box lower corner = 0.2, 0.2\n  set Box upper corner = 0.6, 0.6",
        "set Box lower corner = 2, 2\n  set Box upper corner = 3, 3"));
  run("bad_expression.prm",
      replace(valid_case,
              "set Density = 1",
              "set Density = 1\n  set Initial velocity = sin(w*x); 0"));
  {
    std::ofstream file("outside.txt");
    file << "0.5 0.5\n1.5 0.5\n";
  }
  run("file_outside.prm",
      replace(replace(valid_case, "set Region = box", "set Region = file"),
              "set Density = 1",
              "set Density = 1\n  set Particle file = outside.txt\n"
              "  set Particle volume = 0.01"));
  run("leaves_mesh.prm",
      replace(replace(valid_case, "set End time = 0.01", "set End time = 1"),
              "set Density = 1",
              "set Density = 1\n  set Initial velocity = 1; 0"));
  // The cases of the reliability issue; none may leave result files.
  const auto new_case = [](const std::string &name, const std::string &text) {
    run(name, replace(text, "results-bad-input", "results-" + name));
    deallog << "  no result files left: "
            << yes_no(!std::ifstream("results-" + name + "/history.csv") &&
                      !std::ifstream("results-" + name + "/particles.pvd"))
            << std::endl;
  };
  new_case("unbalanced.prm", valid_case + "subsection Mesh\n");
  new_case("zero_particles_per_cell.prm",
           replace(valid_case,
                   "set Density = 1",
                   "set Density = 1\n  set Particles per cell per direction "
                   "= 0"));
  new_case("zero_time_step.prm",
           replace(valid_case, "set Time step = 0.005", "set Time step = 0"));
  new_case("cfl_above_one.prm",
           replace(valid_case,
                   "set Time step = 0.005",
                   "set Time step mode = cfl\n  set CFL number = 1.5"));
  new_case("unknown_boundary.prm",
           valid_case + "subsection Boundary conditions\n  set Velocity "
                        "conditions = 7: fixed\nend\n");
  new_case(
    "nan_velocity.prm",
    replace(valid_case,
            "set Density = 1",
            "set Density = 1\n  set Initial velocity = sqrt(x - 0.5); 0"));
  {
    std::ofstream file("not_a_mesh.msh");
    file << "this is not a mesh\n";
  }
  new_case("unreadable_mesh.prm",
           replace(valid_case,
                   "set Subdivisions = 4",
                   "set Type = gmsh\n  set Gmsh file = not_a_mesh.msh"));
  {
    std::ofstream file("empty.txt");
    file << "# no particles\n";
  }
  new_case("empty_body.prm",
           replace(replace(valid_case, "set Region = box", "set Region = file"),
                   "set Density = 1",
                   "set Density = 1\n  set Particle file = empty.txt\n"
                   "  set Particle volume = 0.01"));
  run("unwritable_output.prm",
      replace(valid_case,
              "set Directory = results-bad-input",
              "set Directory = /proc/dcmpm-results"));
  // valid.prm left its results in results-bad-input: a second run there
  // without Overwrite is refused, and the earlier results stay.
  run("refuses_overwrite.prm",
      replace(valid_case, "set Overwrite = true", "set Overwrite = false"));
  deallog << "  the earlier history is still there: "
          << yes_no(bool(std::ifstream("results-bad-input/history.csv")))
          << std::endl;
  run_file("no-such-file.prm");
  {
    std::ostringstream captured;
    std::streambuf    *old  = std::cerr.rdbuf(captured.rdbuf());
    const int          code = run_application({"--no-such-option"});
    std::cerr.rdbuf(old);
    deallog << "--no-such-option: exit code " << code << std::endl;
  }

  // The vibrating bar without the DCA at dt = 3e-8 blows up at step 3.
  std::ifstream bar(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm");
  std::string   bar_text((std::istreambuf_iterator<char>(bar)),
                       std::istreambuf_iterator<char>());
  bar_text = replace(bar_text,
                     "set Small mass algorithm = distribution coefficients",
                     "set Small mass algorithm = none");
  bar_text =
    replace(bar_text,
            "data/vibrating_bar_1d_particles.txt",
            SOURCE_DIR "/../../prm/data/vibrating_bar_1d_particles.txt");
  bar_text = replace(bar_text, "results-vibrating-bar-1d", "results-unstable");
  bar_text = replace(bar_text,
                     "set History interval = 1",
                     "set History interval = 1\n  set Progress = false\n"
                     "  set Overwrite = true");
  // The energies in the message are those of the run; check its parts.
  run("unstable.prm", bar_text, false);
  for (const std::string part :
       {"dcmpm: unstable: Unstable at step ",
        "it started at node ",
        " at (0.5125) with mass ratio ",
        "Set 'Small mass algorithm = distribution coefficients' or use a "
        "smaller time step."})
    deallog << "  the message says '" << part
            << "': " << yes_no(last_message.find(part) != std::string::npos)
            << std::endl;

  // What was written before the blow-up is complete: the history has one
  // full row per finished step (0, 1, 2) and the .pvd file is closed.
  std::ifstream history("results-unstable/history.csv");
  std::string   line;
  unsigned int  rows = 0, bad_rows = 0;
  std::getline(history, line);
  const auto n_fields = std::count(line.begin(), line.end(), ',');
  while (std::getline(history, line))
    {
      ++rows;
      if (std::count(line.begin(), line.end(), ',') != n_fields)
        ++bad_rows;
    }
  deallog << "history rows after the blow-up: " << rows
          << ", incomplete rows: " << bad_rows << std::endl;
  std::ifstream pvd("results-unstable/particles.pvd");
  std::string   pvd_text((std::istreambuf_iterator<char>(pvd)),
                       std::istreambuf_iterator<char>());
  deallog << "particles.pvd is closed: "
          << yes_no(pvd_text.find("</VTKFile>") != std::string::npos)
          << std::endl;

  // An impossible CG tolerance with a tiny iteration limit: exit code 6.
  run("cg_fails.prm",
      replace(bar_text, "results-unstable", "results-cg") +
        "subsection Algorithm\n  set Mass matrix = consistent\n"
        "  set Small mass algorithm = distribution coefficients\n"
        "end\nsubsection Consistent mass\n  set CG tolerance = 1e-30\n"
        "  set Maximum CG iterations = 2\nend\n",
      false);
  for (const std::string part :
       {"dcmpm: solver failure: The consistent-mass CG solve for the node "
        "velocities (eq. 12) did not converge: residual ",
        " after 2 iterations, tolerance 1e-30. Raise 'Consistent "
        "mass/Maximum CG iterations'"})
    deallog << "  the message says '" << part
            << "': " << yes_no(last_message.find(part) != std::string::npos)
            << std::endl;
}
