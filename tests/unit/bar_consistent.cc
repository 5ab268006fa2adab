// Paper Example 2 with the consistent mass matrix, the distribution
// coefficients and the small-node remedy at dt = 3.0e-8 (the step of the
// lumped main example): stable for 20 microseconds, the last particle's
// period within 1 % of 4 L / c and its amplitude within 3 % of the
// wave-equation solution. Without the remedy the same run is stopped by the
// stability monitor (the particle-built matrix is nearly singular at the
// small node).

#include <dcmpm/base/exceptions.h>

#include <iostream>

#include "../bar_wave.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::string prm = SOURCE_DIR "/../../prm/vibrating_bar_1d.prm";
  {
    Simulator<1> simulator(
      Parameters::read_file(prm, {"Algorithm/Mass matrix=consistent"}));
    const bar::Record record    = bar::run_and_record(simulator, 80);
    const double      period    = record.measured_period();
    const double      amplitude = record.measured_amplitude();
    std::cout << "period " << period << " amplitude " << amplitude
              << " CG iterations in the last step "
              << simulator.get_mass_matrix().last_iterations() << std::endl;
    deallog << "consistent + DCA + remedy at dt = 3e-8 reached t = 2e-5: "
            << yes_no(simulator.get_time() >= 2e-5) << std::endl;
    deallog << "period within 1 % of 4L/c: "
            << yes_no(std::abs(period / bar::period() - 1) < 0.01) << std::endl;
    deallog << "amplitude within 3 %: "
            << yes_no(std::abs(amplitude / bar::amplitude() - 1) < 0.03)
            << std::endl;
  }
  {
    Simulator<1> simulator(
      Parameters::read_file(prm,
                            {"Algorithm/Mass matrix=consistent",
                             "Consistent mass/Small mass remedy=none"}));
    bool stopped = false;
    try
      {
        bar::run_and_record(simulator, 80);
      }
    catch (const InstabilityError &)
      {
        stopped = true;
      }
    deallog << "without the remedy: stopped by the stability monitor: "
            << yes_no(stopped) << std::endl;
  }
}
