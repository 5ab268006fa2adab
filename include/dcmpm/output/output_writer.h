#ifndef dcmpm_output_output_writer_h
#define dcmpm_output_output_writer_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/output/grid_vtu.h>

#include <deal.II/base/mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;
  template <int dim>
  struct NodeFields;
  class DistributionCoefficients;

  /**
   * What an OutputWriter has written so far: the number of snapshots and
   * the (time, file) records of the .pvd series. A checkpoint keeps it so
   * that a resumed run continues the series.
   */
  struct OutputSeries
  {
    unsigned int                                n_written = 0;
    std::vector<std::pair<double, std::string>> particle_records;
    std::vector<std::pair<double, std::string>> grid_records;
    /// `Output/Format = hdf5`: the XDMF entries of the snapshots written.
    std::vector<std::string> particle_xdmf;
    std::vector<std::string> grid_xdmf;

    /// For Boost serialization (checkpoints).
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &n_written &particle_records &grid_records &particle_xdmf
        &grid_xdmf;
    }
  };

  /**
   * VTU snapshots that ParaView opens: particles-NNNNN.vtu (points with
   * velocity, stress, mass, volume, body and id) and grid-NNNNN.vtu (the
   * mesh's cells with one point per node, GridVtu, and the node fields
   * flagged for output: node mass, velocity, the small-node flag), each series
   * listed with its times in particles.pvd and grid.pvd; optionally
   * particles-NNNNN.csv tables for scripts. The .pvd files are
   * rewritten after every snapshot, so they stay valid if a run stops.
   */
  template <int dim>
  class OutputWriter
  {
  public:
    /**
     * The particle files carry the fields of the ParticleStore flagged for
     * output (FieldFlags::vtu, FieldFlags::table). In a parallel run (more than
     * one process in @p communicator) every process writes its own
     * NAME-NNNNN.RRRR.vtu and process 0 the NAME-NNNNN.pvtu record and the .pvd
     * series.
     */
    explicit OutputWriter(const OutputParameters &parameters,
                          const MPI_Comm          communicator = MPI_COMM_SELF);

    /**
     * Continue the series @p series of a run resumed from a checkpoint:
     * the directory's earlier results stay (snapshot files numbered from
     * series.n_written on, left by the interrupted run, are deleted).
     */
    OutputWriter(const OutputParameters &parameters,
                 const MPI_Comm          communicator,
                 const OutputSeries     &series);

    /// What has been written so far.
    const OutputSeries &
    get_series() const
    {
      return series;
    }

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
    OutputParameters parameters;
    MPI_Comm         communicator;
    unsigned int     this_process;
    unsigned int     n_processes;
    OutputSeries     series;

    /// NAME-NNNNN(.RRRR)EXT of this snapshot for process @p process.
    std::string
    piece_name(const std::string &base,
               const unsigned int process,
               const char        *extension) const;

    /// In parallel, write the grid's .pvtu record with the node fields
    /// @p names (process 0); returns the name the .pvd series lists.
    std::string
    write_grid_record(const std::vector<std::string> &names) const;

    /// The same for the particle files.
    std::string
    write_particle_record(const ParticleStore<dim> &particles) const;

    std::vector<std::string>
    grid_names(const NodeFields<dim> &nodes) const;

    /// The grid's node fields (in the order of grid_names()), each with
    /// its value at every local node (the owners' values).
    std::vector<GridVtu::NodeArray>
    grid_arrays(const BackgroundGrid<dim>      &grid,
                const NodeFields<dim>          &nodes,
                const DistributionCoefficients &coefficients) const;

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

    /// `Output/Format = hdf5`: the snapshot as HDF5 files and the XDMF
    /// series.
    void
    write_hdf5(const double                    time,
               const BackgroundGrid<dim>      &grid,
               const ParticleStore<dim>       &particles,
               const NodeFields<dim>          &nodes,
               const DistributionCoefficients &coefficients);
  };
} // namespace dcmpm

#endif
