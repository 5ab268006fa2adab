// Paper Example 2 with the distribution coefficients at dt = 3.0e-8 (the
// main example): stable for 20 microseconds, the last particle oscillates
// with period within 1 % of 4 L / c and amplitude within 3 % of the
// wave-equation solution (see ../bar_wave.h).

#include <iostream>

#include "../bar_wave.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const Parameters parameters =
    Parameters::read_file(SOURCE_DIR "/../../prm/vibrating_bar_1d.prm");
  Simulator<1>      simulator(parameters);
  const bar::Record record = bar::run_and_record(simulator, 80);

  const double period    = record.measured_period();
  const double amplitude = record.measured_amplitude();
  std::cout << "period " << period << " amplitude " << amplitude << std::endl;

  deallog << "wave-equation period 4L/c = " << bar::period() << std::endl;
  deallog << "wave-equation tip amplitude = " << bar::amplitude() << std::endl;
  deallog << "reached t = 2e-5: " << yes_no(simulator.get_time() >= 2e-5)
          << std::endl;
  deallog << "period within 1 %: "
          << yes_no(std::abs(period / bar::period() - 1) < 0.01) << std::endl;
  deallog << "amplitude within 3 %: "
          << yes_no(std::abs(amplitude / bar::amplitude() - 1) < 0.03)
          << std::endl;
}
