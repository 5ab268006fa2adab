// Heat conduction coupled to J2 plasticity's heating: the Johnson-Cook
// Taylor bar of prm/taylor_impact_johnson_cook.prm on a coarse mesh (0.254
// mm cells) for its first 5 us, with and without conduction (copper, k =
// 401 W/(m K), c = 383 J/(kg K) as the J2 model's; doc/heat_conduction.md).
// The thermal diffusion length sqrt(k t / (rho c)) = 0.024 mm is far below
// the cell size, so the temperature rise at the impact face must equal the
// adiabatic one (the run without conduction) within 5 %, and the heat the
// plastic work made, sum_p m_p c (T_p - 293 K), is the same within 1 %
// (conduction moves heat and makes none; the Johnson-Cook softening
// changes a little with the temperature field).

#include <dcmpm/simulator/simulator.h>

#include <iostream>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  struct Heating
  {
    double face_rise  = 0;
    double total_heat = 0;
  };

  Heating
  run(const bool conduction)
  {
    std::vector<std::string> overrides = {"Mesh/Subdivisions=35, 105",
                                          "Simulation/End time=5e-6",
                                          "Output/Write particles=false",
                                          "Output/Write grid=false",
                                          "Output/Progress=false",
                                          "Output/Write particle table=false"};
    if (conduction)
      {
        overrides.push_back("Heat conduction/Enabled=true");
        overrides.push_back("Body 0/Heat/Conductivity=401");
        overrides.push_back("Body 0/Heat/Specific heat=383");
      }
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/taylor_impact_johnson_cook.prm",
                            overrides));
    while (!simulator.finished())
      simulator.advance();
    const auto &particles = simulator.get_particles();
    const auto &T =
      particles.template field<double>(particles.field_index("temperature"));
    // The particles within 0.5 mm of the wall: the heated face.
    double  sum = 0, mass = 0, heat = 0;
    Heating result;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        heat += particles.mass[p] * 383 * (T[p] - 293);
        if (particles.position[p][1] < 0.5e-3)
          {
            sum += particles.mass[p] * (T[p] - 293);
            mass += particles.mass[p];
          }
      }
    result.face_rise  = sum / mass;
    result.total_heat = heat;
    return result;
  }
} // namespace


int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const Heating adiabatic = run(false);
  const Heating conducted = run(true);
  std::cout << "temperature rise at the impact face: adiabatic "
            << adiabatic.face_rise << " K, with conduction "
            << conducted.face_rise << " K; total heat " << adiabatic.total_heat
            << " / " << conducted.total_heat << std::endl;
  deallog << "the face heats (more than 10 K): "
          << yes_no(adiabatic.face_rise > 10) << std::endl;
  deallog << "with conduction the rise is the adiabatic one within 5 %: "
          << yes_no(std::abs(conducted.face_rise / adiabatic.face_rise - 1) <
                    0.05)
          << std::endl;
  deallog << "heat made by the plastic work equal within 1 %: "
          << yes_no(std::abs(conducted.total_heat / adiabatic.total_heat - 1) <
                    0.01)
          << std::endl;
}
