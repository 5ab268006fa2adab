// The Taylor impact of prm/taylor_impact_copper.prm (coarse: cells of
// 0.4 mm, as verification/taylor_impact) run twice: against the
// frictionless wall of the mesh boundary (a slip condition) and, in
// prm/taylor_impact_copper_anvil.prm, against a rigid anvil (Body 1,
// 0.8 mm thick, at rest) with frictionless contact, the rod 0.8 mm higher. The
// wall and the anvil are the same obstacle, so the rod's final length (top
// minus bottom, 80 us after impact) agrees within 1 %, the mushroom radius
// within 2 %; the anvil's reaction force (history's rigid_force_y) integrated
// over the run equals the rod's momentum change (1e-10 of the initial
// momentum): the anvil took exactly what the rod lost.

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct Shape
  {
    double length = 0, radius = 0, momentum_error = 0;
  };

  Shape
  run(const std::string &prm, const std::vector<std::string> &overrides)
  {
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/" + prm, overrides));
    double       impulse = 0;
    const double p0      = simulator.get_energies().momentum[1];
    // The wall run has one velocity field and no contact law.
    const bool contact = simulator.get_velocity_fields().n_fields() > 1;
    while (!simulator.finished())
      {
        simulator.advance();
        if (contact)
          impulse += simulator.history_value("rigid_force_y") *
                     simulator.get_time_step();
      }
    const auto &particles = simulator.get_particles();
    double      top = -1, bottom = 1, radius = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.body[p] == 0)
        {
          top    = std::max(top, particles.position[p][1]);
          bottom = std::min(bottom, particles.position[p][1]);
          radius = std::max(radius, particles.position[p][0]);
        }
    Shape s;
    // The surfaces lie half a particle spacing (h / 4) beyond the last
    // particle centres.
    s.length = top - bottom + 0.2e-3;
    s.radius = radius + 0.1e-3;
    // The rod's momentum against p0 plus the impulse of the force the
    // anvil exerted on it (history.csv's rigid_force).
    double p_rod = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      if (particles.body[p] == 0)
        p_rod += particles.mass[p] * particles.velocity[p][1];
    s.momentum_error = std::abs(p_rod - (p0 + impulse)) / std::abs(p0);
    std::cout << "length " << s.length * 1e3 << " mm, radius " << s.radius * 1e3
              << " mm, impulse " << impulse << ", p0 " << p0 << ", p_rod "
              << p_rod << ", momentum error " << s.momentum_error << std::endl;
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  const std::vector<std::string> coarse = {"Mesh/Subdivisions=24, 84",
                                           "Output/Write particles=false",
                                           "Output/Write grid=false",
                                           "Output/Progress=false",
                                           "Output/Write particle table=false"};
  const Shape                    wall = run("taylor_impact_copper.prm", coarse);

  const Shape rigid = run("taylor_impact_copper_anvil.prm", coarse);

  deallog << "final length against the anvil = against the wall (1 %): "
          << yes_no(std::abs(rigid.length / wall.length - 1) < 0.01)
          << std::endl;
  deallog << "mushroom radius against the anvil = against the wall (2 %): "
          << yes_no(std::abs(rigid.radius / wall.radius - 1) < 0.02)
          << std::endl;
  deallog << "the anvil's reaction impulse = the rod's momentum change "
             "(1e-10): "
          << yes_no(rigid.momentum_error < 1e-10) << std::endl;
}
