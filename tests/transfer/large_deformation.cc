// The hanging bar (prm/benchmarks/hanging_bar_1d.prm): a neo-Hookean bar,
// nu = 0, hung from x = 1 under its own weight and damped to rest,
// stretched 2.81 times at the top, where its particles end 1.4 cells
// apart. The closed form at rest: mu (lambda - 1 / lambda) = rho_0 g X
// (the Cauchy stress carries the weight below reference height X), so
// lambda(X) = (q + sqrt(q^2 + 4)) / 2, q = rho_0 g X / mu, and the
// displacement of the material at X is the integral of lambda - 1 from X
// to L (0.825 m at the free end).
//  - linear and gimp: the particles separate (their functions reach one
//    cell, a particle's uGIMP domain keeps its size): the bar breaks while
//    it stretches and its lower part falls out of the mesh (particles
//    removed);
//  - cpdi: the domains stretch with F and keep the bar whole; at rest
//    every particle's displacement within 4 % of the free end's (the
//    error is first order in h: 3.1 % here, 1.5 % on twice as many cells,
//    doc/shape_functions.md), its stress within 2 % of rho_0 g L (1.4 %);
//  - cpdi2: its domain ends move with the grid velocity: whole too,
//    displacements within 7 % of the free end's (6.2 %: first order, 3.8 %
//    on twice as many cells), stresses within 5 % of rho_0 g L (3.7 %).
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  constexpr double rho = 1000, g = 9.81, mu = 8000 / 2., L = 1;

  /// The integral of lambda from 0 to X.
  double
  stretch_integral(const double X)
  {
    const double a    = rho * g / mu;
    const auto   part = [](const double q) {
      const double r = std::sqrt(q * q + 4);
      return q / 2 * r + 2 * std::log(q + r);
    };
    return (a * X * X / 2 + (part(a * X) - part(0)) / a) / 2;
  }

  /// The displacement (downwards) of the material at reference X.
  double
  displacement(const double X)
  {
    return stretch_integral(L) - stretch_integral(X) - (L - X);
  }

  struct Result
  {
    unsigned int n_particles        = 0;
    double       displacement_error = 0, stress_error = 0;
  };

  Result
  run(const std::string &functions)
  {
    Simulator<1> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/hanging_bar_1d.prm",
                            {"Algorithm/Shape functions=" + functions,
                             "Simulation/End time=20",
                             "Output/Write particles=false",
                             "Output/Write grid=false",
                             "Output/Write particle table=false",
                             "Output/Progress=false"}));
    const ParticleStore<1> &particles = simulator.get_particles();
    const unsigned int      n         = particles.size();
    while (!simulator.finished())
      simulator.advance();
    Result r;
    r.n_particles = particles.size();
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        // Particle k starts at (k + 1/2) L / n.
        const double X = (particles.id[p] + 0.5) * L / n;
        r.displacement_error =
          std::max(r.displacement_error,
                   std::abs(X - particles.position[p][0] - displacement(X)) /
                     displacement(0));
        r.stress_error =
          std::max(r.stress_error,
                   std::abs(particles.stress[p][0][0] - rho * g * X) /
                     (rho * g * L));
      }
    std::cout << functions << ": " << r.n_particles << " of " << n
              << " particles left; displacement error " << r.displacement_error
              << " of the free end's " << displacement(0) << " m, stress error "
              << r.stress_error << " of rho g L" << std::endl;
    return r;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const Result linear = run("linear"), gimp = run("gimp"), cpdi = run("cpdi"),
               cpdi2 = run("cpdi2");
  deallog << "linear: the bar breaks, particles fall out of the mesh: "
          << yes_no(linear.n_particles < 40) << std::endl;
  deallog << "gimp: the bar breaks, particles fall out of the mesh: "
          << yes_no(gimp.n_particles < 40) << std::endl;
  deallog << "cpdi: the bar stays whole, displacements within 4 % of the "
             "free end's, stresses within 2 % of rho g L: "
          << yes_no(cpdi.n_particles == 40 && cpdi.displacement_error < 0.04 &&
                    cpdi.stress_error < 0.02)
          << std::endl;
  deallog << "cpdi2: the bar stays whole, displacements within 7 % of the "
             "free end's, stresses within 5 % of rho g L: "
          << yes_no(cpdi2.n_particles == 40 &&
                    cpdi2.displacement_error < 0.07 &&
                    cpdi2.stress_error < 0.05)
          << std::endl;
}
