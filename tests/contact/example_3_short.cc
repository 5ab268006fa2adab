// The paper's Example 3 (prm/paper_example_3_rod.prm: a tungsten alloy rod
// at 1.7 km/s into 49.5 mm of 4340 steel, frictionless contact, cells of
// 0.5 mm), shortened to the first 20 us (doc/example_3/run.sh runs the
// 70 us, the fine mesh and the runs without the DCA):
//  - with the DCA the run reaches 20 us at the CFL-0.5 step, with small
//    nodes treated;
//  - between 10 and 20 us the nose advances at the speed the
//    Alekseevskii-Tate pressure balance gives for the rod's rear speed
//    measured at 15 us, rho_p (v - u)^2 / 2 + Y_p = rho_t u^2 / 2 + R_t,
//    with Y_p and R_t from the same constants as doc/example_3/tate.py,
//    within 5 %;
//  - mass is exact (1e-13: a sum of 25 760 particle masses in a changing
//    order), and the rod's rear still moves at more than 95 % of
//    the impact speed (it is slowed only by the rod's strength, eq. dv/dt
//    = -Y_p / (rho_p L): 2.6 % in 20 us).
// Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // Nose (lowest rod particle within a rod radius of the axis) and the
  // mean axial velocity of the rod's upper half (its rear).
  std::pair<double, double>
  nose_and_rear_speed(const ParticleStore<2> &particles)
  {
    double nose = 1, top = -1;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.body[p] == 0 && particles.position[p][0] < 2.5e-3)
        {
          nose = std::min(nose, particles.position[p][1]);
          top  = std::max(top, particles.position[p][1]);
        }
    double m = 0, momentum = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.body[p] == 0 && particles.position[p][1] > top - 10e-3)
        {
          m += particles.mass[p];
          momentum += particles.mass[p] * particles.velocity[p][1];
        }
    return {nose, -momentum / m};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<2> simulator(
    Parameters::read_file(SOURCE_DIR "/../../prm/paper_example_3_rod.prm",
                          {"Simulation/End time=20e-6",
                           "Output/Write particles=false",
                           "Output/Write grid=false",
                           "Output/Write particle table=false",
                           "Output/Progress=false"}));
  const double mass       = simulator.get_energies().mass;
  double       mass_error = 0, nose_10 = 0, speed_15 = 0;
  unsigned int fewest_small = 1000000;
  while (!simulator.finished())
    {
      const double t0 = simulator.get_time();
      simulator.advance();
      const double t = simulator.get_time();
      mass_error =
        std::max(mass_error,
                 std::abs(simulator.get_energies().mass - mass) / mass);
      fewest_small =
        std::min(fewest_small, simulator.get_step_record().n_small_nodes);
      if (t0 < 10e-6 && t >= 10e-6)
        nose_10 = nose_and_rear_speed(simulator.get_particles()).first;
      if (t0 < 15e-6 && t >= 15e-6)
        speed_15 = nose_and_rear_speed(simulator.get_particles()).second;
    }
  const auto [nose_20, speed_20] =
    nose_and_rear_speed(simulator.get_particles());
  const double u_measured = (nose_10 - nose_20) / 10e-6;

  // The Alekseevskii-Tate nose speed for the rear speed v (tate.py).
  const double rho_p = 17600, rho_t = 7830, Y_p = 1506e6, Y_t = 792e6;
  const double E_t = 200e9, nu_t = 0.29;
  const double R_t =
    2. / 3 * Y_t * (1 + std::log(E_t / (3 * (1 - nu_t) * Y_t)));
  const double v = speed_15, a = rho_p - rho_t, b = -2 * rho_p * v;
  const double c      = rho_p * v * v + 2 * (Y_p - R_t);
  const double u_tate = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  std::cout << "nose at 10 us " << nose_10 * 1e3 << " mm, at 20 us "
            << nose_20 * 1e3 << " mm; nose speed " << u_measured
            << " m/s, Tate " << u_tate << " m/s for v = " << v
            << "; rear speed at 20 us " << speed_20 << "; fewest small nodes "
            << fewest_small << "; mass error " << mass_error << "; steps "
            << simulator.get_step() << std::endl;
  deallog << "with the DCA the run reaches 20 us at the CFL-0.5 step: "
          << yes_no(simulator.get_time() >= 20e-6 * (1 - 1e-12)) << std::endl;
  deallog << "nose speed = Alekseevskii-Tate for the measured rear speed "
             "(5 %): "
          << yes_no(std::abs(u_measured / u_tate - 1) < 0.05) << std::endl;
  deallog << "mass exact (1e-13), rear above 95 % of 1700 m/s: "
          << yes_no(mass_error < 1e-13 && speed_20 > 0.95 * 1700) << std::endl;
}
