// CB-Geo's hydrostatic column (prm/benchmarks/hydrostatic_column_2d.prm)
// run to its end with extra entries, and its particles against the closed
// form at rest: settlement rho g (H y - y^2 / 2) / E, stress sigma_yy =
// -rho g (H - y). Shared by the tests that run the column with a choice of
// the algorithm.
#ifndef dcmpm_tests_hydrostatic_column_h
#define dcmpm_tests_hydrostatic_column_h

#include <dcmpm/simulator/simulator.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hydrostatic_column
{
  using namespace dcmpm;

  constexpr double rho = 1800, g = 9.81, H = 0.1, E = 1e6, h = 0.01;

  /// The errors of one run, the settlement in units of rho g H^2 / 2E,
  /// the stresses in units of rho g H.
  struct Errors
  {
    double settlement = 0;
    /// Against -rho g (H - y_p) at every particle.
    double stress = 0;
    /// The same, for the particles more than a cell from base and surface.
    double interior_stress = 0;
    /// The same, for the particles in the top cell.
    double top_cell_stress = 0;
    /// Against the value at the centre of the particle's starting cell.
    double cell_centre_stress = 0;
    /// sigma_yy / (rho g H) of every particle, by id.
    std::vector<double> stress_by_id;
  };

  inline Errors
  run(const std::vector<std::string> &settings)
  {
    std::vector<std::string> all = {"Output/Write particles=false",
                                    "Output/Write grid=false",
                                    "Output/Write particle table=false",
                                    "Output/Progress=false"};
    all.insert(all.end(), settings.begin(), settings.end());
    Simulator<2> simulator(
      Parameters::read_file(SOURCE_DIR
                            "/../../prm/benchmarks/hydrostatic_column_2d.prm",
                            all));
    const ParticleStore<2> &particles = simulator.get_particles();
    std::vector<double>     start(particles.size());
    for (unsigned int p = 0; p < particles.size(); ++p)
      start[particles.id[p]] = particles.position[p][1];
    while (!simulator.finished())
      simulator.advance();
    const double top = rho * g * H * H / (2 * E);
    Errors       e;
    e.stress_by_id.resize(particles.size());
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        const double y0    = start[particles.id[p]];
        const double y     = particles.position[p][1];
        const double u     = rho * g * (H * y0 - y0 * y0 / 2) / E;
        e.settlement       = std::max(e.settlement, std::abs(y0 - y - u) / top);
        const double sigma = particles.stress[p][1][1];
        e.stress_by_id[particles.id[p]] = sigma / (rho * g * H);
        const double error =
          std::abs(sigma + rho * g * (H - y)) / (rho * g * H);
        e.stress = std::max(e.stress, error);
        if (y0 > h && y0 < H - h)
          e.interior_stress = std::max(e.interior_stress, error);
        if (y0 > H - h)
          e.top_cell_stress = std::max(e.top_cell_stress, error);
        const double centre = (std::floor(y0 / h) + 0.5) * h;
        e.cell_centre_stress =
          std::max(e.cell_centre_stress,
                   std::abs(sigma + rho * g * (H - centre)) / (rho * g * H));
      }
    return e;
  }
} // namespace hydrostatic_column

#endif
