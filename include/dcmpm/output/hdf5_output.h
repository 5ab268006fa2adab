#ifndef dcmpm_output_hdf5_output_h
#define dcmpm_output_hdf5_output_h

#include <dcmpm/output/grid_vtu.h>

#include <string>
#include <vector>

#include <mpi.h>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;

  /**
   * `Output/Format = hdf5`: one HDF5 file per snapshot for any number of
   * processes (written collectively with parallel HDF5, through deal.II's
   * DataOutBase::write_hdf5_parallel()), and per series one XDMF file that
   * ParaView and VisIt open as a time series. The HDF5 file holds `nodes`
   * (the points, dim coordinates), `cells` (their connectivity) and one
   * dataset per field (double precision): for the particles every field
   * flagged for output (vectors as one dataset of dim components, tensors
   * as one scalar dataset per component, `stress_xx`, `stress_xy`, ...);
   * for the grid the node fields of the VTU grid files. Nodes that
   * several processes share appear once per process (deal.II's filter
   * joins duplicates within a process only).
   */
  namespace Hdf5Output
  {
    /**
     * Write the particles into @p filename (every process calls it) and
     * return the XDMF entry of the snapshot at @p time, which refers to
     * the file as @p name (relative to the XDMF file).
     */
    template <int dim>
    std::string
    write_particles(const std::string        &filename,
                    const std::string        &name,
                    const double              time,
                    const ParticleStore<dim> &particles,
                    const MPI_Comm            communicator);

    /// The same for the grid's locally owned cells with @p arrays.
    template <int dim>
    std::string
    write_grid(const std::string                     &filename,
               const std::string                     &name,
               const double                           time,
               const BackgroundGrid<dim>             &grid,
               const std::vector<GridVtu::NodeArray> &arrays,
               const MPI_Comm                         communicator);

    /// Write the XDMF time series of @p entries (process 0 only).
    void
    write_xdmf(const std::string              &filename,
               const std::vector<std::string> &entries);
  } // namespace Hdf5Output
} // namespace dcmpm

#endif
