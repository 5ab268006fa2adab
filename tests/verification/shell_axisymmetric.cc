// The paper's Example 4, shortened to one period: the thin spherical shell
// of prm/paper_example_4_shell.prm (axisymmetric, on the curved half-annulus
// mesh, axis conditions on r = 0), started with 50 m/s outward.
//  - The initial kinetic energy is (1/2) rho (4/3) pi (b^3 - a^3) v^2 (ring
//    volumes on the polygonal mesh: 0.5 %);
//  - with DCA at dt = 0.01 us the period, from the zero crossings of the
//    radial displacement at the equator, is within 0.3 % of
//    pi a sqrt((rho/mu)(1 - nu)/(1 + nu)) = 29.27 us (the paper: 29.28);
//  - without DCA at the same step the stability monitor stops the run.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/numbers.h>

#include <iostream>

#include "../probe_crossings.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::string file = SOURCE_DIR "/../../prm/paper_example_4_shell.prm";
  const double      rho = 2.7, E = 7.038e11, nu = 0.275, a = 3.95;
  const double      mu = E / (2 * (1 + nu));
  const double      theory =
    numbers::PI * a * std::sqrt(rho / mu * (1 - nu) / (1 + nu));

  {
    Simulator<2> simulator(Parameters::read_file(
      file,
      {"Simulation/End time=3.1e-5", "Output/Write particles=false"}));
    const double kinetic = 0.5 * rho * 4. / 3 * numbers::PI *
                           (std::pow(4.0, 3) - std::pow(3.9, 3)) * 5000. *
                           5000.;
    std::cout << "K0 " << simulator.get_energies().kinetic << " exact "
              << kinetic << std::endl;
    deallog << "initial kinetic energy = rho V v^2 / 2 of the shell (0.5 %): "
            << yes_no(std::abs(simulator.get_energies().kinetic / kinetic - 1) <
                      5e-3)
            << std::endl;

    const std::vector<double> crossings = probe_zero_crossings(simulator);
    // Crossings at T/2 and T.
    const double period =
      (crossings.size() >= 2 ? 2 * (crossings[1] - crossings[0]) : 0);
    std::cout << "period " << period << " theory " << theory << " crossings "
              << crossings.size() << std::endl;
    deallog << "theory: period " << theory * 1e6 << " us" << std::endl;
    deallog << "with DCA at dt = 0.01 us the period is within 0.3 %: "
            << yes_no(std::abs(period / theory - 1) < 3e-3) << std::endl;
  }

  {
    Simulator<2> simulator(Parameters::read_file(
      file,
      {"Simulation/End time=5e-6", "Algorithm/Small mass algorithm=none"}));
    bool         unstable = false;
    try
      {
        while (!simulator.finished())
          simulator.advance();
      }
    catch (const InstabilityError &e)
      {
        unstable = true;
        std::cout << e.what() << std::endl;
      }
    deallog << "without DCA at dt = 0.01 us the monitor reports instability: "
            << yes_no(unstable) << std::endl;
  }
}
