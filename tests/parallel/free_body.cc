// A free 2D disk that spins and translates (DCA on, small-mass nodes along
// its edge), one crossing a curved, refined mesh that is repartitioned
// every 10 steps, and a 3D sphere moving diagonally, each run serially and on
// all processes of the test (1, 2 and 3): the histories of total mass,
// momentum, kinetic, strain and staggered energy, dissipation and the
// numbers of small nodes and particles agree to 1e-10 of their largest
// values at every step, the particle count is the same at every step, and
// the final particle positions and velocities agree to 1e-12.

#include "../tests.h"
#include "compare.h"

using namespace parallel_compare;

namespace
{
  template <int dim>
  void
  check(const std::string &name, const std::string &text)
  {
    const Parameters parameters = Parameters::read_string(text);
    const Run        serial     = run<dim>(parameters, MPI_COMM_SELF);
    const Run        parallel   = run<dim>(parameters, MPI_COMM_WORLD);
    const double     history    = history_difference(serial, parallel);
    const double     state      = particle_difference(serial, parallel, 1.0);
    if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << name << ": history difference " << history
                << ", particle difference " << state << ", small nodes at "
                << "the end " << serial.rows.back()[6] << std::endl;
    deallog << name << ": histories equal the serial run (1e-10): "
            << yes_no(history < 1e-10) << std::endl;
    deallog << name
            << ": particle count constant: " << yes_no(parallel.count_constant)
            << std::endl;
    deallog << name << ": final particles equal the serial run (1e-12): "
            << yes_no(state < 1e-12) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  mpi_initlog();

  check<2>("2D spinning disk", R"(
set Dimension = 2
subsection Simulation
  set End time = 0.5
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 1, 1
  set Subdivisions = 20
end
subsection Body 0
  set Region = sphere
  set Center = 0.513, 0.494
  set Radius = 0.2
  set Density = 1000
  set Initial velocity = 0.1 - 2 * (y - 0.494); 0.05 + 2 * (x - 0.513)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Parallel
  set Load balancing interval = 10
end
)");

  // Repartitioning a refined, curved mesh while the disk crosses it: the
  // cells a process receives must keep the vertices of the transformed
  // mesh (they travel with the cells), not midpoints of the transformed
  // coarse cells (without that the strain energy differs from the serial
  // run's by 7e-5 of the kinetic energy here).
  check<2>("2D disk on a curved refined mesh", R"(
set Dimension = 2
subsection Simulation
  set End time = 1.2
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0
  set Box upper corner = 2, 1
  set Subdivisions = 10, 5
  set Global refinements = 2
  set Transformation = x + 0.1 * sin(pi * x / 2) * sin(pi * y); y
end
subsection Body 0
  set Region = sphere
  set Center = 0.4, 0.5
  set Radius = 0.25
  set Density = 1000
  set Initial velocity = 1.0 - 2 * (y - 0.5); 2 * (x - 0.4)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Parallel
  set Load balancing interval = 10
end
)");

  check<3>("3D sphere", R"(
set Dimension = 3
subsection Simulation
  set End time = 0.3
  set Time step = 1e-2
end
subsection Mesh
  set Box lower corner = 0, 0, 0
  set Box upper corner = 1, 1, 1
  set Subdivisions = 8
end
subsection Body 0
  set Region = sphere
  set Center = 0.45, 0.5, 0.52
  set Radius = 0.25
  set Density = 1000
  set Initial velocity = 0.2; 0.1 - (z - 0.52); 0.05 + (y - 0.5)
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
)");
}
