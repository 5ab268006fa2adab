// Paper Example 2 without the distribution coefficients. At dt = 3.0e-8 the
// small-mass node at x = 0.5125 (mass ratio 7.425e-5 / 0.01863675 = 0.004)
// makes the run unstable: the stability monitor must stop it and name that
// node. At dt = 1.0e-9 the same bar runs the 20 microseconds stably with the
// wave-equation period and amplitude (paper section 5: the stable step
// shrinks like sqrt(m_l) without the DCA).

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

  Parameters parameters =
    Parameters::read_file(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm");
  parameters.algorithm.small_mass_algorithm = SmallMassAlgorithm::none;

  {
    parameters.simulation.time_step = 3.0e-8;
    Simulator<1> simulator(parameters);
    bool         stopped = false;
    std::string  message;
    try
      {
        bar::run_and_record(simulator, 80);
      }
    catch (const InstabilityError &e)
      {
        stopped = true;
        message = e.what();
      }
    std::cout << message << std::endl;
    deallog << "dt = 3e-8 without DCA stopped by the stability monitor: "
            << yes_no(stopped) << std::endl;
    deallog << "the message names the node at x = 0.5125: "
            << yes_no(message.find("at (0.5125)") != std::string::npos)
            << std::endl;
    deallog << "the message suggests the distribution coefficients: "
            << yes_no(message.find("distribution coefficients") !=
                      std::string::npos)
            << std::endl;
  }

  {
    parameters.simulation.time_step = 1.0e-9;
    Simulator<1>      simulator(parameters);
    const bar::Record record    = bar::run_and_record(simulator, 80);
    const double      period    = record.measured_period();
    const double      amplitude = record.measured_amplitude();
    std::cout << "period " << period << " amplitude " << amplitude << std::endl;
    deallog << "dt = 1e-9 without DCA reached t = 2e-5: "
            << yes_no(simulator.get_time() >= 2e-5 * (1 - 1e-9)) << std::endl;
    deallog << "period within 1 %: "
            << yes_no(std::abs(period / bar::period() - 1) < 0.01) << std::endl;
    deallog << "amplitude within 3 %: "
            << yes_no(std::abs(amplitude / bar::amplitude() - 1) < 0.03)
            << std::endl;
  }
}
