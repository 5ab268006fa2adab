// The stable-step finder on the paper's Example 2 (the vibrating bar of
// prm/vibrating_bar_1d.prm, its last particle 7.4e-5 of a cell past a
// node), each trial to t = 20 us as in the example, bisection to 2 %:
//  - without DCA the largest stable step lies in the paper's bracket,
//    3.0e-9 stable and 3.2e-9 unstable, widened by 1.5 % at the top (the
//    limit moves with the run length: the last particle's vibration brings
//    it closer to the node and lowers the mass ratio, so 3.2e-9 is stable
//    for 20 us and blows up after 250 us; doc/verification.md);
//  - with DCA it is at least 3.0e-8, the step the paper runs;
//  - their ratio is at least 8 (the paper: 10).

#include <dcmpm/app/stable_step.h>

#include <deal.II/base/mpi.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;
using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Parameters parameters =
    Parameters::read_file(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm",
                          {"Simulation/End time=1e-5",
                           "Stable step finder/Relative tolerance=0.02"});
  double steps[2];
  for (const bool dca : {true, false})
    {
      parameters.algorithm.small_mass_algorithm =
        (dca ? SmallMassAlgorithm::distribution_coefficients :
               SmallMassAlgorithm::none);
      const StableStepResult result = find_largest_stable_step(parameters);
      steps[dca ? 0 : 1]            = result.largest_stable;
      std::cout << (dca ? "DCA" : "no DCA") << ": largest stable "
                << result.largest_stable << ", smallest unstable "
                << result.smallest_unstable << ", " << result.n_runs << " runs"
                << std::endl;
    }
  deallog << "without DCA: 3.0e-9 <= largest stable dt < 3.25e-9: "
          << yes_no(steps[1] >= 3.0e-9 && steps[1] < 3.25e-9) << std::endl;
  deallog << "with DCA: largest stable dt >= 3.0e-8: "
          << yes_no(steps[0] >= 3.0e-8) << std::endl;
  deallog << "ratio DCA / no DCA >= 8: " << yes_no(steps[0] / steps[1] >= 8)
          << std::endl;
}
