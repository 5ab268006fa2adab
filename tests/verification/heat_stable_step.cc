// The stable conduction step against the distance delta of the last
// particle past a node (doc/heat_conduction.md): a 1D bar on 16 cells of
// h = 1/16 with particles at (delta / h + n / 2) h, n = 0..16, so the node
// past the last one gets the heat capacity m_p c delta / h; conduction
// only, a step in the initial temperature to excite every mode, each trial
// 40 full-node limits long, bisection to 2 %. The full-node limit is
// dt_full = rho c h^2 / (2 k) (the lumped 1D lattice).
// The node past the last particle has its own step 2 H_l / K_l =
// 2 (delta / h) dt_full, but the step of the scheme does not collapse with
// it: the node's temperature is projected from the particles at every step
// (here it is the last particle's own temperature), and its increment
// dt q_l / H_l reaches that particle weighted by S_l(x_p) = delta / h, as
// small as H_l, so the particle sees a change of order dt k / (rho c h^2)
// (doc/heat_conduction.md). The mechanical step collapses because the
// stress update takes the gradient of the updated node velocities, which
// weights the small node's increment by grad S_l instead. So:
//  - without the distribution coefficients the largest stable step stays
//    above dt_full for every delta / h from 0.25 down to 0.001;
//  - with them as well.

#include <dcmpm/stable_step.h>

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;
using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const double        h = 1.0 / 16, rho = 2, c = 0.2, k = 0.4;
  const double        full = rho * c * h * h / (2 * k);
  std::vector<double> with_dca, without;
  for (const double delta : {0.25, 0.05, 0.01, 0.001})
    {
      const std::string file = std::filesystem::current_path().string() +
                               "/bar_" + std::to_string(delta) + ".txt";
      {
        std::ofstream out(file);
        out << std::setprecision(17);
        for (unsigned int n = 0; n <= 16; ++n)
          out << (delta + n / 2.0) * h << '\n';
      }
      for (const std::string algorithm : {"distribution coefficients", "none"})
        {
          std::ostringstream text;
          text << std::setprecision(17) << R"(
set Dimension = 1
subsection Simulation
  set End time = )"
               << 40 * full << R"(
  set Time step mode = fixed
end
subsection Mesh
  set Subdivisions = 16
end
subsection Algorithm
  set Small mass algorithm = )"
               << algorithm << R"(
end
subsection Heat conduction
  set Enabled = true
  set Mechanics = false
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
  set Relative tolerance = 0.02
  set Lower bound = )"
               << 0.5 * delta * full << R"(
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
          (algorithm == "none" ? without : with_dca)
            .push_back(result.largest_stable / full);
        }
      std::cout << "delta / h = " << delta << ": largest stable step / dt_full "
                << with_dca.back() << " with DCA, " << without.back()
                << " without" << std::endl;
    }
  deallog << "without DCA the step stays above dt_full for every delta: "
          << yes_no(*std::min_element(without.begin(), without.end()) > 1)
          << std::endl;
  deallog << "with DCA the step stays above dt_full for every delta: "
          << yes_no(*std::min_element(with_dca.begin(), with_dca.end()) > 1)
          << std::endl;
}
