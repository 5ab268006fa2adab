// Heat conduction on several processes equals the serial run: a spinning
// elastic disk off the grid (small heat-capacity nodes on its rim, the DCA
// on, 'auto' threshold) with a hot half, conducting while it turns, and
// the 2D plate of verification/heat_erfc with its edges held at 0, both on
// the test's processes (2) and serially: the total heat and the heat
// supplied at every step, and every particle's final temperature, agree
// to 1e-12 of the temperature scale.

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

namespace
{
  struct HeatRun
  {
    std::vector<std::array<double, 2>> history;
    /// (rounded position, temperature) of every particle, by position.
    std::vector<std::pair<std::array<long long, 2>, double>> temperatures;
  };

  HeatRun
  heat_run(const Parameters &parameters, const MPI_Comm communicator)
  {
    HeatRun      result;
    Simulator<2> simulator(parameters, communicator);
    while (!simulator.finished())
      {
        simulator.advance();
        result.history.push_back({simulator.history_value("total_heat"),
                                  simulator.history_value("heat_supplied")});
      }
    const auto &particles = simulator.get_particles();
    const auto &T =
      particles.template field<double>(particles.field_index("temperature"));
    std::vector<double> local;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        local.push_back(particles.position[p][0]);
        local.push_back(particles.position[p][1]);
        local.push_back(T[p]);
      }
    // Particles are matched by position (rounded to 1e-9: the runs agree
    // to round-off), as parallel/compare.h does.
    for (const auto &part : Utilities::MPI::all_gather(communicator, local))
      for (unsigned int k = 0; k < part.size(); k += 3)
        result.temperatures.push_back(
          {{std::llround(part[k] * 1e9), std::llround(part[k + 1] * 1e9)},
           part[k + 2]});
    std::sort(result.temperatures.begin(), result.temperatures.end());
    return result;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();

  const std::string                                      common = R"(
set Dimension = 2
subsection Mesh
  set Subdivisions = 20
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
  const std::vector<std::pair<std::string, std::string>> cases  = {
     {"spinning disk", common + R"(
subsection Simulation
  set End time = 1
  set Time step mode = cfl
  set CFL number = 0.4
  set Maximum number of steps = 60
end
subsection Heat conduction
  set Enabled = true
end
subsection Body 0
  set Region = sphere
  set Center = 0.513, 0.494
  set Radius = 0.3
  set Density = 2
  set Initial velocity = -(y - 0.494); x - 0.513
  subsection Linear elastic
    set Young's modulus = 10
    set Poisson's ratio = 0.3
  end
  subsection Heat
    set Conductivity = 1
    set Specific heat = 1.5
    set Initial temperature = x > 0.5 ? 2 : 1
  end
end
)"},
     {"plate", common + R"(
subsection Simulation
  set End time = 0.01
  set Time step mode = cfl
  set CFL number = 0.5
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Fixed temperature = 0: 0, 1: 0, 2: 0, 3: 0
end
subsection Body 0
  set Density = 2
  subsection Heat
    set Conductivity = 0.4
    set Specific heat = 0.2
    set Initial temperature = 1
  end
end
)"}};
  for (const auto &[name, text] : cases)
    {
      const Parameters parameters = Parameters::read_string(text);
      const HeatRun    serial     = heat_run(parameters, MPI_COMM_SELF);
      const HeatRun    parallel   = heat_run(parameters, MPI_COMM_WORLD);
      double           history = 0, state = 0;
      const double     scale = std::abs(serial.history[0][0]);
      if (serial.history.size() != parallel.history.size())
        history = 1e300;
      else
        for (unsigned int k = 0; k < serial.history.size(); ++k)
          for (unsigned int c = 0; c < 2; ++c)
            history =
              std::max(history,
                       std::abs(serial.history[k][c] - parallel.history[k][c]) /
                         scale);
      if (serial.temperatures.size() != parallel.temperatures.size())
        state = 1e300;
      else
        for (unsigned int k = 0; k < serial.temperatures.size(); ++k)
          state = std::max(state,
                           std::abs(serial.temperatures[k].second -
                                    parallel.temperatures[k].second));
      if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << name << ": history difference " << history
                  << ", temperature difference " << state << std::endl;
      deallog << name << ": total and supplied heat equal the serial run "
              << "(1e-12): " << yes_no(history < 1e-12) << std::endl;
      deallog << name << ": final particle temperatures equal the serial run "
              << "(1e-12): " << yes_no(state < 1e-12) << std::endl;
    }
}
