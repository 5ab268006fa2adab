// The paper's Example 1 (prm/paper_example_1.prm): rigid translation of four
// particles at 1000 cm/s for 5000 steps of 8.92e-8 s with the distribution
// coefficients. The paper's end positions 0.871, 0.921, 0.971 are
// x0 + 1000 * 4.46e-4; the fourth particle (x0 = 0.575) passes x = 1 at
// t = 4.25e-4, i.e. in step 4765, and is removed; a rigid translation has no
// strain, so the stresses stay zero.

#include <dcmpm/simulator/simulator.h>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<1> simulator(
    Parameters::read_file(SOURCE_DIR "/../../prm/paper_example_1.prm"));
  unsigned int removal_step   = 0;
  double       largest_stress = 0;
  while (!simulator.finished())
    {
      simulator.advance();
      if (removal_step == 0 && simulator.n_removed_particles() > 0)
        removal_step = simulator.get_step();
      for (const auto &s : simulator.get_particles().stress)
        largest_stress = std::max(largest_stress, s.norm());
    }
  const auto &particles = simulator.get_particles();
  deallog << "steps " << simulator.get_step() << ", particles left "
          << particles.size() << ", removed " << simulator.n_removed_particles()
          << " in step " << removal_step << std::endl;
  for (unsigned int p = 0; p < particles.size(); ++p)
    deallog << "particle " << particles.id[p] << " at "
            << particles.position[p][0] << " moving at "
            << particles.velocity[p][0] << std::endl;
  deallog << "largest |stress| / E below 1e-12: "
          << yes_no(largest_stress / 1e11 < 1e-12) << std::endl;
}
