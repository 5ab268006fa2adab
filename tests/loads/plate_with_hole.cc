// CB-Geo's plate with a hole (prm/benchmarks/plate_with_hole_2d.prm, where
// the case and its sources are named) against Kirsch's solution, on cells
// of 0.125 m and 0.0625 m with 2 x 2 particles per cell, at rest under
// T = 1 Pa:
//  - far from the hole (3 < x < 3.9) the mean sigma_xx is T (1 %);
//  - the stress concentration is resolved better on the finer mesh: the
//    largest sigma_xx on the ligament x = 0 (at the top of the hole,
//    Kirsch: 3 T) and the smallest sigma_yy on y = 0 (at the side of the
//    hole: -T) are nearer Kirsch's values on the finer mesh, and within
//    15 % of them there. With hat functions a particle's stress is its
//    cell's, sampled a quarter cell from the hole, so the peak is
//    underestimated (doc/benchmarks.md gives the numbers, CB-Geo's
//    resolution of 4 x 4 particles per cell included);
//  - on the body-fitted Gmsh mesh of plate_with_hole_gmsh_2d.prm (read
//    with GridIn, the load on the mesh face x = 4): the far field 1 %, the
//    peak sigma_xx and sigma_yy at the side within 5 % of Kirsch's.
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
  struct PlateResult
  {
    double far_field, peak_xx, side_yy;
  };

  // The stresses of the plate at rest: with @p n_x x @p n_y cells, the
  // traction on the particles at x > @p surface, or (n_x = 0) on the Gmsh
  // mesh, where @p h is the band of particles at the hole's top and side.
  PlateResult
  plate(const unsigned int n_x,
        const unsigned int n_y,
        const double       surface,
        const double       h)
  {
    std::vector<std::string> settings = {"Output/Write particles=false",
                                         "Output/Write grid=false",
                                         "Output/Write particle table=false",
                                         "Output/Progress=false"};
    if (n_x > 0)
      {
        settings.emplace_back("Mesh/Subdivisions=" + std::to_string(n_x) +
                              ", " + std::to_string(n_y));
        settings.emplace_back("Body 0/Particles per cell per direction=2");
        settings.emplace_back("Particle traction/Surface=x > " +
                              std::to_string(surface));
      }
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR "/../../prm/benchmarks/" +
                              std::string(n_x > 0 ?
                                            "plate_with_hole_2d.prm" :
                                            "plate_with_hole_gmsh_2d.prm"),
                            settings));
    while (!simulator.finished())
      simulator.advance();
    const ParticleStore<2> &particles = simulator.get_particles();
    double                  far = 0, n_far = 0, peak = 0, side = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const Point<2>              &x = particles.position[p];
        const SymmetricTensor<2, 2> &s = particles.stress[p];
        if (x[0] > 3 && x[0] < 3.9)
          {
            far += s[0][0];
            ++n_far;
          }
        if (x[0] < h)
          peak = std::max(peak, s[0][0]);
        if (x[1] < h)
          side = std::min(side, s[1][1]);
      }
    return {far / n_far, peak, side};
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  const double      T      = 1;
  const PlateResult coarse = plate(32, 20, 3.95, 0.125),
                    fine   = plate(64, 40, 3.97, 0.0625),
                    fitted = plate(0, 0, 0, 0.03);
  for (const auto &[name, r] : {std::make_pair("cells of 0.125 m", coarse),
                                std::make_pair("cells of 0.0625 m", fine),
                                std::make_pair("the Gmsh mesh", fitted)})
    std::cout << name << ": far-field sigma_xx " << r.far_field
              << ", peak sigma_xx at the top of the hole " << r.peak_xx
              << " (Kirsch 3, error " << (r.peak_xx - 3 * T) / (3 * T)
              << "), sigma_yy at its side " << r.side_yy
              << " (Kirsch -1, error " << (r.side_yy + T) / T << ")"
              << std::endl;
  deallog << "far from the hole sigma_xx = T on both meshes (1 %): "
          << yes_no(std::abs(coarse.far_field - T) < 0.01 * T &&
                    std::abs(fine.far_field - T) < 0.01 * T)
          << std::endl;
  deallog << "the peak sigma_xx nearer 3 T on the finer mesh, within 15 % "
             "there: "
          << yes_no(std::abs(fine.peak_xx - 3 * T) <
                      std::abs(coarse.peak_xx - 3 * T) &&
                    std::abs(fine.peak_xx - 3 * T) < 0.15 * 3 * T)
          << std::endl;
  deallog << "sigma_yy at the side of the hole nearer -T on the finer mesh, "
             "within 15 % there: "
          << yes_no(std::abs(fine.side_yy + T) < std::abs(coarse.side_yy + T) &&
                    std::abs(fine.side_yy + T) < 0.15 * T)
          << std::endl;
  deallog << "body-fitted Gmsh mesh: far field T (1 %), the peak sigma_xx "
             "3 T and sigma_yy at the side -T (5 %): "
          << yes_no(std::abs(fitted.far_field - T) < 0.01 * T &&
                    std::abs(fitted.peak_xx - 3 * T) < 0.05 * 3 * T &&
                    std::abs(fitted.side_yy + T) < 0.05 * T)
          << std::endl;
}
