// The time scale of a small-mass node (the paper's section 5) on a smaller
// version of prm/small_mass_time_scale.prm: a free 10 x 10-particle block
// (particle spacing dx/2, dx = 0.1) whose right-hand row sits delta past
// the cell boundary x = 0.5, for delta/dx = 0.02 and 0.002. The
// stable-step finder (each trial to t = 5, bisection to 3 %) shows:
//  - without DCA the largest stable step scales like sqrt(delta): the
//    ratio of the two steps is sqrt(0.1) = 0.316 within 15 %;
//  - with DCA it stays above half the CFL-1 step dx / c_p at both;
//  - at delta/dx = 0.002 the DCA allows at least 8 times the step.

#include <dcmpm/app/stable_step.h>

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

  const double dx = 0.1;
  // c_p of E = 1, density 1, nu = 0.3.
  const double cfl_step = dx / std::sqrt(0.7 / (1.3 * 0.4));
  double       with_dca[2], without_dca[2];
  unsigned int k = 0;
  for (const double delta : {0.02, 0.002})
    {
      const std::string file =
        (std::filesystem::current_path() / "block.txt").string();
      {
        std::ofstream out(file);
        out << std::setprecision(15);
        for (unsigned int j = 0; j < 10; ++j)
          for (unsigned int i = 0; i < 10; ++i)
            out << 0.05 * (i + 1) + delta * dx << ' ' << 0.025 + 0.05 * j << ' '
                << 0.0025 << '\n';
      }
      Parameters parameters =
        Parameters::read_file(SOURCE_DIR "/../../prm/small_mass_time_scale.prm",
                              {"Body 0/Particle file=" + file,
                               "Mesh/Box upper corner=0.8, 0.5",
                               "Mesh/Subdivisions=8, 5",
                               "Simulation/End time=5",
                               "Stable step finder/Relative tolerance=0.03"});
      for (const bool dca : {true, false})
        {
          parameters.algorithm.small_mass_algorithm =
            (dca ? SmallMassAlgorithm::distribution_coefficients :
                   SmallMassAlgorithm::none);
          const double dt = find_largest_stable_step(parameters).largest_stable;
          (dca ? with_dca : without_dca)[k] = dt;
          std::cout << "delta/dx " << delta << (dca ? " DCA " : " no DCA ")
                    << dt / cfl_step << " of dx/c_p" << std::endl;
        }
      ++k;
    }
  const double ratio = without_dca[1] / without_dca[0];
  deallog << "without DCA dt(0.002)/dt(0.02) = sqrt(0.1) within 15 %: "
          << yes_no(std::abs(ratio / std::sqrt(0.1) - 1) < 0.15) << std::endl;
  deallog << "with DCA dt > dx / (2 c_p) at both distances: "
          << yes_no(with_dca[0] > 0.5 * cfl_step &&
                    with_dca[1] > 0.5 * cfl_step)
          << std::endl;
  deallog << "at delta/dx = 0.002 the DCA allows 8 times the step: "
          << yes_no(with_dca[1] > 8 * without_dca[1]) << std::endl;
}
