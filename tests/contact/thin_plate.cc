// The DCA per velocity field: a thin elastic plate (0.1 of a cell thick,
// one row of particles in the lowest tenth of its cell row) pressed onto a
// rigid anvil and stretched in its plane, with frictionless contact. The
// plate's field has small-mass nodes all along its upper side (mass ratio
// about 0.05 to the contact nodes below), where the anvil has no mass, so
// only the plate field's own masses can classify them:
//  - with the DCA per field ('auto', the default) the run reaches its end
//    at the CFL-0.5 step, its small nodes treated at every full step, the
//    total
//    momentum changed only by the anvil (the anvil's impulse equals the
//    plate's momentum change, 1e-12);
//  - without the DCA at the same step the stability monitor stops it.

#include <dcmpm/base/exceptions.h>
#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  const char *case_text = R"(
set Dimension = 2
subsection Simulation
  set End time       = 2e-3
  set Time step mode = cfl
  set CFL number     = 0.5
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 2, 0.6
  set Subdivisions     = 20, 6
end
subsection Contact
  set Model = frictionless
end
subsection Bodies
  set Number of bodies = 2
end
subsection Body 0
  set Region           = box
  set Box lower corner = 0.5, 0.2
  set Box upper corner = 1.5, 0.21
  set Particles per cell per direction = 10
  set Density          = 7800
  set Initial velocity = 2 * (x - 1); -1
  set Material         = linear elastic
  subsection Linear elastic
    set Young's modulus = 200e9
    set Poisson's ratio = 0.3
  end
end
subsection Body 1
  set Region           = box
  set Box lower corner = 0, 0
  set Box upper corner = 2, 0.2
  set Density          = 7800
  subsection Contact
    set Rigid = true
  end
end
subsection Output
  set Progress = false
end
)";
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  {
    Simulator<2> simulator(Parameters::read_string(case_text));
    double       impulse = 0, fewest_small = 1e9, smallest_ratio = 1;
    const double p0 = simulator.get_energies().momentum[1];
    while (!simulator.finished())
      {
        simulator.advance();
        const auto &r = simulator.get_step_record();
        impulse +=
          simulator.history_value("rigid_force_y") * simulator.get_time_step();
        // The last step is cut short to end at 2e-3: too short for any
        // node to be small.
        if (!simulator.finished())
          fewest_small = std::min<double>(fewest_small, r.n_small_nodes);
        smallest_ratio = std::min(smallest_ratio, r.smallest_mass_ratio);
      }
    const double p1 = simulator.get_energies().momentum[1];
    std::cout << "with DCA: " << simulator.get_step() << " steps, dt "
              << simulator.get_time_step() << ", fewest small nodes "
              << fewest_small << ", smallest mass ratio " << smallest_ratio
              << ", impulse error " << std::abs(p1 - (p0 + impulse)) / p0
              << std::endl;
    deallog << "with the DCA per field: the end at the CFL-0.5 step, small "
               "nodes treated at every full step: "
            << yes_no(simulator.get_time() >= 2e-3 * (1 - 1e-12) &&
                      fewest_small > 0)
            << std::endl;
    deallog << "the anvil's impulse = the momentum change (1e-12): "
            << yes_no(std::abs(p1 - (p0 + impulse)) < 1e-12 * std::abs(p0))
            << std::endl;
  }
  {
    Simulator<2> simulator(
      Parameters::read_string(case_text,
                              ".",
                              {"Algorithm/Small mass algorithm=none"}));
    bool unstable = false;
    try
      {
        while (!simulator.finished())
          simulator.advance();
      }
    catch (const InstabilityError &e)
      {
        unstable = true;
        std::cout << "without DCA: " << e.what() << std::endl;
      }
    deallog << "without the DCA at the same step the monitor stops the run: "
            << yes_no(unstable) << std::endl;
  }
}
