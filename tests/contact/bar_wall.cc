// An elastic bar (L = 1, c = 10) hitting a rigid wall at v0 = 0.1
// (prm/contact_bar_wall_1d.prm): the elastic solution keeps the bar in
// contact for 2 L / c = 0.2 with the force rho c v0 A = 1 on the wall and
// lets it leave at -v0. Checked: the contact lasts 2 L / c within 2 %; the
// wall's force is 1 within 2 % over the middle of the contact (the mean
// over t in [0.02, 0.18]); the bar leaves at -v0 within 2 %; after it has
// left, nothing acts on it (its momentum is constant to 1e-12 over the
// last 0.1); the impulse of the wall's force equals the bar's momentum
// change (1e-12). Measured values go to stdout.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  Simulator<1> simulator(Parameters::read_file(
    SOURCE_DIR "/../../prm/contact_bar_wall_1d.prm",
    {"Output/Write particles=false", "Output/Write grid=false"}));
  const double p0      = simulator.get_energies().momentum[0];
  double       impulse = 0, end_of_contact = 0, force_sum = 0, force_time = 0;
  double       p_after = 0, largest_change_after = 0;
  while (!simulator.finished())
    {
      const double t0 = simulator.get_time();
      simulator.advance();
      const double dt    = simulator.get_time_step();
      const double force = simulator.history_value("rigid_force_x");
      impulse += force * dt;
      if (force != 0)
        end_of_contact = simulator.get_time();
      if (t0 >= 0.02 && t0 < 0.18)
        {
          force_sum += -force * dt;
          force_time += dt;
        }
      const double p = simulator.get_energies().momentum[0];
      if (t0 >= 0.25)
        {
          if (p_after != 0)
            largest_change_after =
              std::max(largest_change_after, std::abs(p - p_after));
          p_after = p;
        }
    }
  const double p_end      = simulator.get_energies().momentum[0];
  const double mean_force = force_sum / force_time;
  std::cout << "contact ends at " << end_of_contact << ", mean force "
            << mean_force << ", rebound " << p_end / p0 << ", impulse error "
            << std::abs(p_end - (p0 + impulse)) / p0
            << ", momentum change after " << largest_change_after / p0
            << std::endl;
  deallog << "contact time 2 L / c = 0.2 within 2 %: "
          << yes_no(std::abs(end_of_contact / 0.2 - 1) < 0.02) << std::endl;
  deallog << "contact force rho c v0 = 1 within 2 %: "
          << yes_no(std::abs(mean_force - 1) < 0.02) << std::endl;
  deallog << "rebound speed = impact speed within 2 %: "
          << yes_no(std::abs(-p_end / p0 - 1) < 0.02) << std::endl;
  deallog << "free after the rebound (momentum constant, 1e-12): "
          << yes_no(largest_change_after < 1e-12 * std::abs(p0)) << std::endl;
  deallog << "wall impulse = the bar's momentum change (1e-12): "
          << yes_no(std::abs(p_end - (p0 + impulse)) < 1e-12 * std::abs(p0))
          << std::endl;
}
