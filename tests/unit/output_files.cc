// What a run writes: 20 steps of 0.01 with Output interval 0.05 give
// snapshots at t = 0, 0.05, 0.1, 0.15, 0.2 in particles.pvd and grid.pvd;
// each particle VTU holds every particle with the fields velocity (a
// vector), stress (a tensor), mass, volume, body and id; with History
// interval 3 the history has the rows of steps 0, 3, ..., 18 and the last
// step 20, each with the 19 columns of a 2D run (step, time, dt, the kinetic
// and strain energy, external work, total energy, two momentum components,
// mass, smallest mass ratio, small nodes, particles, dissipation and its
// sum, CG iterations and residual, the staggered total energy, and the
// plastic work).

#include <dcmpm/simulator/simulator.h>

#include <fstream>
#include <sstream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  std::string
  read(const std::string &name)
  {
    std::ifstream      in(name);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  unsigned int
  count(const std::string &text, const std::string &what)
  {
    unsigned int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos;
         at             = text.find(what, at + 1))
      ++n;
    return n;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<2>       simulator(Parameters::read_string(R"(
set Dimension = 2
subsection Simulation
  set End time = 0.2
  set Time step = 0.01
end
subsection Mesh
  set Subdivisions = 8
end
subsection Body 0
  set Region = annulus
  set Center = 0.5, 0.5
  set Radius = 0.3
  set Inner radius = 0.15
  set Density = 10
  set Initial velocity = 0.1 * (x - 0.5); 0.1 * (y - 0.5)
  subsection Linear elastic
    set Young's modulus = 100
    set Poisson's ratio = 0.2
  end
end
subsection Output
  set Directory = results-output-test
  set Overwrite = true
  set Output interval = 0.05
  set History interval = 3
  set Progress = false
end
)"));
  const unsigned int n_particles = simulator.get_particles().size();
  simulator.run();

  const std::string directory = "results-output-test/";
  const std::string pvd       = read(directory + "particles.pvd");
  deallog << "particles.pvd records: " << count(pvd, "<DataSet") << std::endl;
  for (const std::string t : {"timestep=\"0\"",
                              "timestep=\"0.05\"",
                              "timestep=\"0.1\"",
                              "timestep=\"0.15\"",
                              "timestep=\"0.2\""})
    deallog << "  " << t << ": " << yes_no(pvd.find(t) != std::string::npos)
            << std::endl;
  deallog << "grid.pvd records: "
          << count(read(directory + "grid.pvd"), "<DataSet") << std::endl;

  const std::string vtu = read(directory + "particles-00004.vtu");
  deallog << "last particle VTU has all particles: "
          << yes_no(vtu.find("NumberOfPoints=\"" + std::to_string(n_particles) +
                             "\"") != std::string::npos)
          << std::endl;
  for (const std::string field :
       {"velocity", "stress", "mass", "volume", "body", "id"})
    deallog << "  field " << field << ": "
            << yes_no(vtu.find("Name=\"" + field + "\"") != std::string::npos)
            << std::endl;
  deallog << "  stress has 9 components: "
          << yes_no(vtu.find("Name=\"stress\" NumberOfComponents=\"9\"") !=
                    std::string::npos)
          << std::endl;
  const std::string grid = read(directory + "grid-00004.vtu");
  for (const std::string field :
       {"node_mass", "small_node", "node_mass_ratio", "node_velocity_x"})
    deallog << "  grid field " << field << ": "
            << yes_no(grid.find("Name=\"" + field + "\"") != std::string::npos)
            << std::endl;

  std::ifstream history(directory + "history.csv");
  std::string   line;
  std::getline(history, line);
  deallog << "history columns: " << count(line, ",") + 1 << std::endl;
  deallog << "history steps:";
  while (std::getline(history, line))
    deallog << ' ' << line.substr(0, line.find(','));
  deallog << std::endl;
}
