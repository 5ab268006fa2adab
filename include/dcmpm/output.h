#ifndef dcmpm_output_h
#define dcmpm_output_h

#include <dcmpm/parameters.h>

#include <string>
#include <utility>
#include <vector>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;
  template <int dim>
  struct NodeFields;
  class DistributionCoefficients;

  /**
   * VTU snapshots that ParaView opens: particles-NNNNN.vtu (points with
   * velocity, stress, mass, volume, body and id) and grid-NNNNN.vtu (the
   * mesh with node mass, velocity and the small-node flag), each series
   * listed with its times in particles.pvd and grid.pvd; optionally
   * particles-NNNNN.csv tables for scripts. The .pvd files are
   * rewritten after every snapshot, so they stay valid if a run stops.
   */
  template <int dim>
  class OutputWriter
  {
  public:
    /// With @p axisymmetric the particle files carry the hoop stress too.
    explicit OutputWriter(const OutputParameters &parameters,
                          const bool              axisymmetric = false);

    /// Write one snapshot (as the parameters ask) and update the .pvd files.
    void
    write(const unsigned int              step,
          const double                    time,
          const BackgroundGrid<dim>      &grid,
          const ParticleStore<dim>       &particles,
          const NodeFields<dim>          &nodes,
          const DistributionCoefficients &coefficients);

    /// The output directory.
    const std::string &
    directory() const
    {
      return parameters.directory;
    }

  private:
    OutputParameters                            parameters;
    bool                                        axisymmetric;
    unsigned int                                n_written = 0;
    std::vector<std::pair<double, std::string>> particle_records;
    std::vector<std::pair<double, std::string>> grid_records;

    void
    write_particles(const std::string        &filename,
                    const ParticleStore<dim> &particles) const;

    void
    write_particle_table(const std::string        &filename,
                         const double              time,
                         const ParticleStore<dim> &particles) const;

    void
    write_grid(const std::string              &filename,
               const BackgroundGrid<dim>      &grid,
               const NodeFields<dim>          &nodes,
               const DistributionCoefficients &coefficients) const;
  };
} // namespace dcmpm

#endif
