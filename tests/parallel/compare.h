#ifndef dcmpm_tests_parallel_compare_h
#define dcmpm_tests_parallel_compare_h
// Run a case serially (on MPI_COMM_SELF, on every process) and in parallel
// (on MPI_COMM_WORLD) and compare what a user sees: the global sums of the
// history at every step and the final particles.

#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <vector>

namespace parallel_compare
{
  using namespace dcmpm;
  using namespace dealii;

  /// The history of one run: per step mass, momentum, energies, counts.
  struct Run
  {
    std::vector<std::vector<double>> rows;
    /// Final particle positions and velocities of all processes, sorted.
    std::vector<std::vector<double>> particles;
    /// Particles per process after the run.
    std::vector<unsigned int> per_process;
    /// Whether the particle count was the same at every step.
    bool count_constant = true;
  };

  template <int dim>
  Run
  run(const Parameters &parameters, const MPI_Comm communicator)
  {
    Run            result;
    Simulator<dim> simulator(parameters, communicator);
    const auto     record = [&]() {
      const auto         &e   = simulator.get_energies();
      const auto         &r   = simulator.get_step_record();
      std::vector<double> row = {e.mass,
                                 e.kinetic,
                                 e.strain,
                                 e.external_work,
                                 r.staggered_total_energy,
                                 r.cumulative_dissipation,
                                 double(r.n_small_nodes),
                                 double(r.n_particles)};
      for (unsigned int d = 0; d < dim; ++d)
        row.push_back(e.momentum[d]);
      // The step plugins' history columns (a gas phase's), last.
      row.insert(row.end(), r.plugin_values.begin(), r.plugin_values.end());
      result.rows.push_back(row);
    };
    record();
    const double n0 = result.rows[0][7];
    while (!simulator.finished())
      {
        simulator.advance();
        record();
        result.count_constant =
          result.count_constant && result.rows.back()[7] == n0;
      }
    const ParticleStore<dim> &particles = simulator.get_particles();
    std::vector<double>       local;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(particles.position[p][d]);
        for (unsigned int d = 0; d < dim; ++d)
          local.push_back(particles.velocity[p][d]);
      }
    for (const auto &part : Utilities::MPI::all_gather(communicator, local))
      for (unsigned int k = 0; k < part.size(); k += 2 * dim)
        result.particles.emplace_back(part.begin() + k,
                                      part.begin() + k + 2 * dim);
    // Sort by position rounded to 1e-9, so that round-off differences
    // between the runs cannot change the order.
    const auto key = [](const std::vector<double> &x) {
      std::vector<long long> k;
      for (const double v : x)
        k.push_back(std::llround(v * 1e9));
      return k;
    };
    std::sort(result.particles.begin(),
              result.particles.end(),
              [&key](const std::vector<double> &a,
                     const std::vector<double> &b) { return key(a) < key(b); });
    result.per_process =
      Utilities::MPI::all_gather(communicator,
                                 static_cast<unsigned int>(particles.size()));
    return result;
  }

  /// Largest difference of the histories: the energies (columns 1 to 5)
  /// relative to the largest kinetic + strain energy of the run, the mass
  /// and the momenta relative to the mass (speeds are of order 1), the
  /// counts exactly. The step plugins' columns (after the momenta) are not
  /// compared here: their scales are the plugin's (see gas_phase.cc).
  /// @p energy_floor: the energy scale of a run whose K + U stays at
  /// round-off (a body at rest in its initial stress).
  inline double
  history_difference(const Run         &a,
                     const Run         &b,
                     const unsigned int dim          = 3,
                     const double       energy_floor = 0)
  {
    if (a.rows.size() != b.rows.size())
      return 1e300;
    double energy = energy_floor;
    for (const auto &row : a.rows)
      energy = std::max(energy, std::abs(row[1]) + std::abs(row[2]));
    double worst = 0;
    for (unsigned int c = 0; c < a.rows[0].size(); ++c)
      {
        if (c >= 8 + dim)
          break;
        const double scale = (c >= 1 && c <= 5) ? energy :
                             (c == 6 || c == 7) ? 1.0 :
                                                  a.rows[0][0];
        for (unsigned int k = 0; k < a.rows.size(); ++k)
          worst = std::max(worst,
                           std::abs(a.rows[k][c] - b.rows[k][c]) /
                             std::max(scale, 1e-300));
      }
    return worst;
  }

  /// Largest difference of the sorted final particle states, relative to
  /// @p scale.
  inline double
  particle_difference(const Run &a, const Run &b, const double scale)
  {
    if (a.particles.size() != b.particles.size())
      return 1e300;
    double worst = 0;
    for (unsigned int k = 0; k < a.particles.size(); ++k)
      for (unsigned int c = 0; c < a.particles[k].size(); ++c)
        worst =
          std::max(worst, std::abs(a.particles[k][c] - b.particles[k][c]));
    return worst / scale;
  }
} // namespace parallel_compare

#endif
