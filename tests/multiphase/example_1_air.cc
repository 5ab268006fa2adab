// The paper's Example 1 as the paper ran it (prm/paper_example_1_air.prm):
// four material points of a porous elastic solid (theta = 0.5, rho^0 = 2
// g/cm^3, E = 10 GPa) translating with air at 10 m/s through ten cells,
// air flowing in on the left, one atmosphere held on the right, the DCA at
// 4 %, 5000 steps of 8.92e-8 s. The paper: "pressure of the air, the stress
// in the solid and the velocities of both phases remain constant", the
// points end at 0.871, 0.921, 0.971 and the fourth (x0 = 0.575) leaves the
// mesh (x0 + 1000 t passes 1 at t = 4.25e-4 s: in step 4765). Checked at
// every step: the gas pressure at every node and the solid's stress
// sigma = -P_0 to 1e-9 P_0, both velocities 1000 cm/s to 1e-9, the common
// pressure change below 1e-9 P_0; at the end the positions. The same with
// the step ten times smaller for 50 000 steps (the paper: "the results are
// the same"). Without the DCA at the paper's step the run stops (the
// stability monitor; the paper's run without it lost stability at 1.5e-8 s;
// doc/multiphase.md has the largest stable steps found by bisection).

#include <dcmpm/base/exceptions.h>
#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  void
  run(const std::vector<std::string> &overrides)
  {
    Simulator<1> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/paper_example_1_air.prm",
                            overrides));
    const auto *gas = dynamic_cast<const Multiphase::GasPhase<1> *>(
      simulator.get_step_plugins().at(0).get());
    const double P0             = 1.01325e6;
    unsigned int removal_step   = 0;
    double       worst_pressure = 0, worst_stress = 0, worst_solid_u = 0,
           worst_gas_u = 0, worst_change = 0;
    while (!simulator.finished())
      {
        simulator.advance();
        if (removal_step == 0 && simulator.n_removed_particles() > 0)
          removal_step = simulator.get_step();
        const auto &particles = simulator.get_particles();
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            worst_stress =
              std::max(worst_stress, std::abs(particles.stress[p][0][0] + P0));
            worst_solid_u =
              std::max(worst_solid_u,
                       std::abs(particles.velocity[p][0] - 1000) / 1000);
          }
        for (unsigned int i = 0; i < gas->density().size(); ++i)
          {
            worst_pressure =
              std::max(worst_pressure,
                       std::abs(gas->pressure(gas->material_density()[i]) -
                                P0));
            worst_gas_u =
              std::max(worst_gas_u,
                       std::abs(gas->velocity()[i][0] - 1000) / 1000);
            worst_change =
              std::max(worst_change, std::abs(gas->pressure_change()[i]));
          }
      }
    std::cout << "largest deviations: gas pressure " << worst_pressure / P0
              << " P_0, solid stress " << worst_stress / P0
              << " P_0, solid velocity " << worst_solid_u << ", gas velocity "
              << worst_gas_u << ", pressure change " << worst_change / P0
              << " P_0" << std::endl;
    const auto &particles = simulator.get_particles();
    deallog << "steps " << simulator.get_step() << ", particles left "
            << particles.size() << ", removed "
            << simulator.n_removed_particles() << " in step " << removal_step
            << std::endl;
    for (unsigned int p = 0; p < particles.size(); ++p)
      deallog << "particle " << particles.id[p] << " at "
              << particles.position[p][0] << std::endl;
    deallog << "gas pressure at every node P_0 (1e-9): "
            << yes_no(worst_pressure < 1e-9 * P0) << std::endl;
    deallog << "solid stress -P_0 (1e-9 P_0): "
            << yes_no(worst_stress < 1e-9 * P0) << std::endl;
    deallog << "both velocities 1000 cm/s (1e-9): "
            << yes_no(worst_solid_u < 1e-9 && worst_gas_u < 1e-9) << std::endl;
    deallog << "common pressure change below 1e-9 P_0: "
            << yes_no(worst_change < 1e-9 * P0) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  deallog << "dt = 8.92e-8 s, 5000 steps" << std::endl;
  run({"Output/Progress=false"});
  deallog << "dt = 8.92e-9 s, 50000 steps" << std::endl;
  run({"Output/Progress=false", "Simulation/Time step=8.92e-9"});

  bool stopped = false;
  try
    {
      Simulator<1> simulator(Parameters::read_file(
        SOURCE_DIR "/../../prm/paper_example_1_air.prm",
        {"Output/Progress=false", "Algorithm/Small mass algorithm=none"}));
      while (!simulator.finished())
        simulator.advance();
    }
  catch (const InstabilityError &error)
    {
      stopped = true;
      std::cout << "without DCA: " << error.what() << std::endl;
    }
  deallog << "without the DCA at dt = 8.92e-8 s: the run stops as unstable: "
          << yes_no(stopped) << std::endl;
}
