// The paper's Example 5, shortened to two periods: the copper half disk of
// prm/paper_example_5_disk.prm (plane strain, slip on the cut), started in
// its fundamental radial mode. With and without DCA at dt = 5e-8 s the
// period, from the zero crossings of the radial displacement at r = 0.5,
// is within 1 % of 2 pi R / (c_p x1), x1 the first root of
// ((1 - nu)/(1 - 2 nu)) x J0(x) = J1(x) (computed here with the C++17
// Bessel functions).

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../probe_crossings.h"
#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const double R = 0.6, rho = 8.9, E = 1.1e12, nu = 0.34;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu     = E / (2 * (1 + nu));
  const double c_p    = std::sqrt((lambda + 2 * mu) / rho);
  const auto   f      = [nu](const double x) {
    return (1 - nu) / (1 - 2 * nu) * x * std::cyl_bessel_j(0., x) -
           std::cyl_bessel_j(1., x);
  };
  double low = 1, high = 3;
  for (unsigned int k = 0; k < 60; ++k)
    {
      const double middle                    = 0.5 * (low + high);
      (f(low) * f(middle) <= 0 ? high : low) = middle;
    }
  const double x1     = 0.5 * (low + high);
  const double theory = 2 * M_PI * R / (c_p * x1);
  deallog << "x1 = " << x1 << ", theory: period " << theory * 1e6 << " us"
          << std::endl;

  for (const std::string algorithm : {"distribution coefficients", "none"})
    {
      Simulator<2> simulator(
        Parameters::read_file(SOURCE_DIR "/../../prm/paper_example_5_disk.prm",
                              {"Simulation/End time=8.5e-6",
                               "Algorithm/Small mass algorithm=" + algorithm}));
      const std::vector<double> crossings = probe_zero_crossings(simulator);
      // Crossings at T/2, T, 3T/2, 2T: the mean of the full periods.
      const double period =
        (crossings.size() >= 4 ? 0.5 * ((crossings[2] - crossings[0]) +
                                        (crossings[3] - crossings[1])) :
                                 0);
      std::cout << algorithm << ": period " << period << " ("
                << crossings.size() << " crossings)" << std::endl;
      deallog << algorithm << ": period within 1 %: "
              << yes_no(std::abs(period / theory - 1) < 0.01) << std::endl;
    }
}
