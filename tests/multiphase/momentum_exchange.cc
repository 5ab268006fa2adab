// Momentum between the phases (the paper's eqs. 47 and 48), 1D, air at one
// atmosphere, linear elastic solid (E = 10 GPa, rho^0 = 2 g/cm^3), units
// cm, g, s:
//  - a slug of porous solid (theta = 0.5, [1.81, 2.19] in [0, 4], 80
//    cells) at 10 m/s through still air, with the drag coefficient kappa =
//    1e5 and without drag, 2e-5 s at CFL 0.5 (the pressure waves it makes,
//    5 % of an atmosphere, travel 0.7 cm and do not reach the walls): the
//    total momentum of particles and gas is exact (1e-13): the pressure
//    forces of the two phases add up to -grad P (they are weighted with
//    theta_k / sum theta) and the drag is equal and opposite; with drag the
//    gas gains more momentum than without;
//  - the implicit drag of eq. 48 on its own: solid (theta = 0.5) and gas
//    filling [0, 1] with opposite velocities, u_s = 1 cm/s and u_g such
//    that the total momentum is zero (no pressure gradient arises in the
//    interior), kappa = 3e3 (5 % per step): after 50 steps of dt the relative
//    velocity at the middle node is w_0 / (1 + kappa dt (1 / rho_s + 1 /
//    rho_g))^n (1e-9), the implicit Euler step of dw/dt = -kappa (1 / rho_s + 1
//    / rho_g) w.

#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  const std::string
  gas_section(const std::string &kappa, const std::string &velocity = "0")
  {
    return "subsection Gas\n"
           "  set Enabled = true\n"
           "  set Density = 1.225e-3\n"
           "  set Pressure = 1.01325e6\n"
           "  set Initial velocity = " +
           velocity +
           "\n"
           "  set Drag coefficient = " +
           kappa +
           "\n"
           "end\n"
           "subsection Output\n"
           "  set Progress = false\n"
           "end\n";
  }

  const std::string
  solid_section(const std::string &lower,
                const std::string &upper,
                const std::string &velocity)
  {
    return "subsection Body 0\n"
           "  set Region = box\n"
           "  set Box lower corner = " +
           lower + "\n  set Box upper corner = " + upper +
           "\n"
           "  set Density = 2\n"
           "  set Volume fraction = 0.5\n"
           "  set Initial velocity = " +
           velocity +
           "\n"
           "  subsection Linear elastic\n"
           "    set Young's modulus = 1e11\n"
           "  end\n"
           "end\n";
  }

  // Total momentum drift and the gas's momentum at the end.
  std::pair<double, double>
  slug(const std::string &kappa)
  {
    const std::string text = "set Dimension = 1\n"
                             "subsection Mesh\n"
                             "  set Box lower corner = 0\n"
                             "  set Box upper corner = 4\n"
                             "  set Subdivisions = 80\n"
                             "end\n"
                             "subsection Simulation\n"
                             "  set Time step mode = cfl\n"
                             "  set CFL number = 0.5\n"
                             "  set End time = 2e-5\n"
                             "end\n" +
                             solid_section("1.81", "2.19", "1000") +
                             gas_section(kappa);
    Simulator<1> simulator(Parameters::read_string(text, "."));
    // Before the first step: the particles' momentum, the gas at rest.
    const double initial = simulator.get_energies().momentum[0];
    double       worst = 0, gas = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        gas   = simulator.get_step_record().plugin_values.at(1);
        worst = std::max(worst,
                         std::abs(simulator.get_energies().momentum[0] + gas -
                                  initial) /
                           initial);
      }
    std::cout << "slug, kappa = " << kappa << ": " << simulator.get_step()
              << " steps, largest relative change of the total momentum "
              << worst << ", gas momentum " << gas << " of " << initial
              << std::endl;
    return {worst, gas};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const auto with_drag    = slug("1e5");
  const auto without_drag = slug("0");
  deallog << "total momentum exact with drag (1e-13): "
          << yes_no(with_drag.first < 1e-13) << std::endl;
  deallog << "total momentum exact without drag (1e-13): "
          << yes_no(without_drag.first < 1e-13) << std::endl;
  deallog << "drag gives the gas more momentum: "
          << yes_no(with_drag.second > 1.1 * without_drag.second) << std::endl;

  // Drag alone: opposite velocities, zero total momentum.
  {
    const double rho_s = 0.5 * 2, rho_g = 0.5 * 1.225e-3, kappa = 3e3,
                 dt = 1e-8, u_s = 1, u_g = -u_s * rho_s / rho_g;
    const unsigned int n_steps = 50;
    const std::string  text    = "set Dimension = 1\n"
                                 "subsection Mesh\n"
                                 "  set Box lower corner = 0\n"
                                 "  set Box upper corner = 1\n"
                                 "  set Subdivisions = 20\n"
                                 "end\n"
                                 "subsection Simulation\n"
                                 "  set Time step = 1e-8\n"
                                 "  set End time = 5e-7\n"
                                 "end\n" +
                             solid_section("0", "1", "1") +
                             gas_section("3e3", std::to_string(u_g));
    Simulator<1> simulator(Parameters::read_string(text, "."));
    const auto  *gas = dynamic_cast<const Multiphase::GasPhase<1> *>(
      simulator.get_step_plugins().at(0).get());
    while (!simulator.finished())
      simulator.advance();
    // The node at x = 0.5.
    const unsigned int middle = 10;
    Assert(std::abs(simulator.get_grid().node_position(middle)[0] - 0.5) <
             1e-12,
           ExcInternalError());
    const double w = gas->velocity()[middle][0] -
                     simulator.get_nodes().lagrangian_velocity[middle][0];
    const double expected =
      (u_g - u_s) /
      std::pow(1 + kappa * dt * (1 / rho_s + 1 / rho_g), double(n_steps));
    std::cout << "drag alone after " << simulator.get_step()
              << " steps: relative velocity " << w << ", implicit Euler "
              << expected << std::endl;
    deallog << "drag alone: relative velocity as the implicit Euler step "
               "(1e-9): "
            << yes_no(simulator.get_step() == n_steps &&
                      std::abs(w - expected) < 1e-9 * std::abs(u_g - u_s))
            << std::endl;
  }
}
