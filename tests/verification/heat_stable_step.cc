// The stable conduction step against the distance delta of the last
// particle past a node (doc/heat_conduction.md): a 1D bar on 16 cells of
// h = 1/16 with particles at (delta / h + n / 2) h, n = 0..16, so the node
// past the last one gets the heat capacity m_p c delta / h; conduction
// only, a step in the initial temperature to excite every mode, each trial
// 20 full-node limits long, bisection to 5 % (doc/verification.md case 8
// runs 8 distances, 40 limits, 2 %). The full-node limit is
// dt_full = rho c h^2 / (2 k) (the lumped 1D lattice).
// The node past the last particle has its own step 2 H_l / K_l =
// 2 (delta / h) dt_full. Two forms of the scheme:
//  - 'Temperature gradient = projected' (the default): the gradient comes
//    from the node temperatures projected from the particles at every step,
//    and the small node's increment dt q_l / H_l reaches its particle
//    weighted by S_l(x_p) = delta / h, as small as H_l: the step does not
//    collapse, with or without the distribution coefficients (above dt_full
//    for every delta);
//  - 'updated': the particles carry grad T, updated from the updated node
//    temperatures T + dT as the stress is from the updated velocities, which
//    weights the small node's increment by grad S_l: without the DCA the
//    step falls with delta (below dt_full, and by more than 10x from
//    delta / h = 0.25 to 0.001), with it the step stays within a factor 2
//    of dt_full for every delta: the paper's result carried over to heat.

#include <dcmpm/app/stable_step.h>

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "../tests.h"

using namespace dcmpm;
using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const double h = 1.0 / 16, rho = 2, c = 0.2, k = 0.4;
  const double full = rho * c * h * h / (2 * k);
  // [gradient form][algorithm] -> the largest stable step / dt_full per
  // delta.
  std::map<std::string, std::map<std::string, std::vector<double>>> steps;
  const std::vector<double> deltas = {0.25, 0.01, 0.001};
  for (const double delta : deltas)
    {
      const std::string file = std::filesystem::current_path().string() +
                               "/bar_" + std::to_string(delta) + ".txt";
      {
        std::ofstream out(file);
        out << std::setprecision(17);
        for (unsigned int n = 0; n <= 16; ++n)
          out << (delta + n / 2.0) * h << '\n';
      }
      for (const std::string gradient : {"projected", "updated"})
        for (const std::string algorithm :
             {"distribution coefficients", "none"})
          {
            std::ostringstream text;
            text << std::setprecision(17) << R"(
set Dimension = 1
subsection Simulation
  set End time = )"
                 << 20 * full << R"(
  set Time step mode = fixed
end
subsection Mesh
  set Subdivisions = 16
end
subsection Algorithm
  set Small mass algorithm = )"
                 << algorithm << R"(
end
subsection Simulation
  set Mechanics = false
end
subsection Heat conduction
  set Enabled = true
  set Temperature gradient = )"
                 << gradient << R"(
end
subsection Body 0
  set Region = file
  set Particle file = )"
                 << file << R"(
  set Particle volume = )"
                 << h / 2 << R"(
  set Density = 2
  subsection Heat
    set Conductivity = 0.4
    set Specific heat = 0.2
    set Initial temperature = x > 0.25 ? 1 : 0
  end
end
subsection Stable step finder
  set Relative tolerance = 0.05
  set Lower bound = )"
                 << 0.1 * delta * full << R"(
  set Upper bound = )"
                 << 4 * full << R"(
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
end
)";
            const StableStepResult result =
              find_largest_stable_step(Parameters::read_string(text.str()));
            steps[gradient][algorithm].push_back(result.largest_stable / full);
          }
      std::cout << "delta / h = " << delta
                << ": largest stable step / dt_full, projected: "
                << steps["projected"]["distribution coefficients"].back()
                << " with DCA, " << steps["projected"]["none"].back()
                << " without; updated: "
                << steps["updated"]["distribution coefficients"].back()
                << " with DCA, " << steps["updated"]["none"].back()
                << " without" << std::endl;
    }
  const auto smallest = [](const std::vector<double> &values) {
    return *std::min_element(values.begin(), values.end());
  };
  deallog << "projected, without DCA: the step stays above dt_full for "
             "every delta: "
          << yes_no(smallest(steps["projected"]["none"]) > 1) << std::endl;
  deallog << "projected, with DCA: the step stays above dt_full for every "
             "delta: "
          << yes_no(smallest(steps["projected"]["distribution coefficients"]) >
                    1)
          << std::endl;
  const std::vector<double> &updated_without = steps["updated"]["none"];
  deallog << "updated, without DCA: the step falls below dt_full and by more "
             "than 10x from delta / h = 0.25 to 0.001: "
          << yes_no(smallest(updated_without) < 1 &&
                    updated_without.front() > 10 * updated_without.back())
          << std::endl;
  deallog << "updated, with DCA: the step stays within a factor 2 of dt_full "
             "for every delta: "
          << yes_no(smallest(steps["updated"]["distribution coefficients"]) >
                    0.5)
          << std::endl;
}
