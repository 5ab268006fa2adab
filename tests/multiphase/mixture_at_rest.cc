// A mixture at rest at a uniform pressure stays at rest: the paper's
// argument for the form of its eq. 1 (section 6.2: with s = sigma + P I
// and the pressure gradient, "the velocity change u^(2) - u^n is exactly
// zero"; written as P grad(theta) the volume-fraction gradient would
// accelerate the edge of a body). A 2D disk of linear elastic material
// points (radius 0.3 in a 1 x 1 box of 20 x 20 cells, 2 x 2 points per
// cell, so its edge cuts cells and the solid's fraction at the nodes goes
// from 1 to 0) in air at one atmosphere, walls all round, 1000 steps of the
// CFL-0.5 step with the DCA: every particle velocity and every gas velocity
// zero to round-off (1e-12 of the solid's wave speed), the gas pressure
// P_0 and the solid's stress -P_0 I to 1e-12 P_0; the mass of each phase
// exact. The same in 1D.

#include <dcmpm/multiphase/gas_phase.h>
#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  template <int dim>
  void
  check(const std::string &geometry)
  {
    const double      P0 = 1.01325e6;
    const std::string text =
      "set Dimension = " + std::to_string(dim) + "\n" + geometry +
      "subsection Simulation\n"
      "  set Time step mode = cfl\n"
      "  set CFL number = 0.5\n"
      "  set End time = 1\n"
      "  set Maximum number of steps = 1000\n"
      "end\n"
      "subsection Algorithm\n"
      "  set Small mass algorithm = distribution coefficients\n"
      "end\n"
      "subsection Body 0\n"
      "  set Density = 2\n"
      "  set Material = linear elastic\n"
      "  subsection Linear elastic\n"
      "    set Young's modulus = 1e11\n"
      "    set Poisson's ratio = 0.3\n"
      "  end\n"
      "end\n"
      "subsection Gas\n"
      "  set Enabled = true\n"
      "  set Density = 1.225e-3\n"
      "  set Pressure = 1.01325e6\n"
      "end\n"
      "subsection Output\n"
      "  set Progress = false\n"
      "end\n";
    Simulator<dim> simulator(Parameters::read_string(text, "."));
    const auto    *gas = dynamic_cast<const Multiphase::GasPhase<dim> *>(
      simulator.get_step_plugins().at(0).get());
    const double c       = std::sqrt(1e11 / 2);
    const double mass0   = simulator.get_energies().mass;
    double       worst_u = 0, worst_gas_u = 0, worst_p = 0, worst_stress = 0;
    double       gas_mass0 = -1;
    while (!simulator.finished())
      {
        simulator.advance();
        const auto &particles = simulator.get_particles();
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            worst_u = std::max(worst_u, particles.velocity[p].norm());
            SymmetricTensor<2, dim> s = particles.stress[p];
            for (unsigned int d = 0; d < dim; ++d)
              s[d][d] += P0;
            worst_stress = std::max(worst_stress, s.norm());
          }
        double gas_mass = 0;
        for (unsigned int i = 0; i < gas->density().size(); ++i)
          {
            worst_gas_u = std::max(worst_gas_u, gas->velocity()[i].norm());
            worst_p =
              std::max(worst_p,
                       std::abs(gas->pressure(gas->material_density()[i]) -
                                P0));
            gas_mass += gas->density()[i];
          }
        if (gas_mass0 < 0)
          gas_mass0 = gas_mass;
        else
          worst_p =
            std::max(worst_p, P0 * std::abs(gas_mass - gas_mass0) / gas_mass0);
      }
    std::cout << dim << "D, " << simulator.get_step()
              << " steps: largest particle speed " << worst_u << ", gas speed "
              << worst_gas_u << ", |P - P_0| " << worst_p / P0
              << " P_0, |sigma + P_0 I| " << worst_stress / P0
              << " P_0, particle mass change "
              << simulator.get_energies().mass - mass0 << std::endl;
    deallog << dim << "D: " << simulator.get_step() << " steps" << std::endl;
    deallog << "particles at rest (1e-12 c): " << yes_no(worst_u < 1e-12 * c)
            << std::endl;
    deallog << "gas at rest (1e-12 c): " << yes_no(worst_gas_u < 1e-12 * c)
            << std::endl;
    deallog << "gas pressure P_0 and gas mass exact (1e-12): "
            << yes_no(worst_p < 1e-12 * P0) << std::endl;
    deallog << "solid stress -P_0 I (1e-12 P_0): "
            << yes_no(worst_stress < 1e-12 * P0) << std::endl;
    deallog << "particle mass exact: "
            << yes_no(simulator.get_energies().mass == mass0) << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  check<2>("subsection Mesh\n"
           "  set Box lower corner = 0, 0\n"
           "  set Box upper corner = 1, 1\n"
           "  set Subdivisions = 20\n"
           "end\n"
           "subsection Body 0\n"
           "  set Region = sphere\n"
           "  set Center = 0.5, 0.5\n"
           "  set Radius = 0.3\n"
           "end\n");
  check<1>("subsection Mesh\n"
           "  set Box lower corner = 0\n"
           "  set Box upper corner = 1\n"
           "  set Subdivisions = 20\n"
           "end\n"
           "subsection Body 0\n"
           "  set Region = box\n"
           "  set Box lower corner = 0.31\n"
           "  set Box upper corner = 0.62\n"
           "end\n");
}
