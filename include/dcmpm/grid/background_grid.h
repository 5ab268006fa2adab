#ifndef dcmpm_grid_background_grid_h
#define dcmpm_grid_background_grid_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/grid/shape_functions.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  template <int dim, int spacedim>
  class Triangulation;
  template <int dim, int spacedim>
  class DoFHandler;
} // namespace dealii

namespace dcmpm
{
  using namespace dealii;

  /**
   * The background mesh and everything the particle code reads from it.
   *
   * deal.II owns the mesh (a serial Triangulation on one process, a
   * parallel::distributed::Triangulation on several), the Q1 element and
   * the node numbering (a DoFHandler with FE_Q<dim>(1): node i is degree of
   * freedom i) and the node adjacency N(l) of the distribution coefficient
   * algorithm, which is exactly the Q1 sparsity pattern from
   * DoFTools::make_sparsity_pattern.
   *
   * For the per-particle loops this class keeps flat copies of what they
   * need, indexed by the active cell index: the nodes of each cell, whether
   * the cell is an axis-aligned box (then the reference map is closed form)
   * and its vertices (otherwise it is the Q1 map, the same as deal.II's
   * MappingQ1).
   */
  template <int dim>
  class BackgroundGrid
  {
  public:
    /// Nodes per cell.
    static constexpr unsigned int nodes_per_cell = Q1<dim>::n_nodes;

    /**
     * Build the mesh from the "Mesh" parameters; file names are resolved
     * relative to @p input_directory.
     */
    BackgroundGrid(const MeshParameters &parameters,
                   const std::string    &input_directory,
                   const MPI_Comm        communicator);

    ~BackgroundGrid();

    /// The deal.II mesh.
    const Triangulation<dim, dim> &
    get_triangulation() const;

    /// The Q1 node numbering.
    const DoFHandler<dim, dim> &
    get_dof_handler() const;

    /// Number of active cells; cells are numbered by active_cell_index().
    unsigned int
    n_cells() const
    {
      return cell_nodes_.size();
    }

    /**
     * Number of nodes (Q1 degrees of freedom) this process stores: the
     * locally relevant ones, numbered locally with the locally owned nodes
     * first (0 ... n_owned_nodes()-1, in the order of their global
     * indices), then the ghost nodes (sorted by global index). This is the
     * storage layout of a deal.II LinearAlgebra::distributed::Vector, so
     * node arrays exchange with sum_to_owners() and update_ghosts() without
     * reordering. On one process local and global numbers agree.
     */
    unsigned int
    n_nodes() const
    {
      return node_positions.size();
    }

    /// Number of locally owned nodes (the first ones of the local numbering).
    unsigned int
    n_owned_nodes() const
    {
      return n_owned;
    }

    /// Total number of nodes over all processes.
    types::global_dof_index
    n_global_nodes() const;

    /// The global index (deal.II's DoF index) of local node @p i.
    types::global_dof_index
    global_node(const unsigned int i) const
    {
      return global_nodes[i];
    }

    /**
     * Whether cell @p c is locally owned: this process holds its particles.
     * Ghost cells (owned by a neighbour process) have nodes too; artificial
     * cells have none (their cell_nodes() are invalid).
     */
    bool
    is_locally_owned(const unsigned int c) const
    {
      return cell_owner[c] == this_process;
    }

    /// The process owning cell @p c, or numbers::invalid_unsigned_int for an
    /// artificial cell.
    unsigned int
    owner(const unsigned int c) const
    {
      return cell_owner[c];
    }

    /// deal.II's CellId of cell @p c, as a string (stable across processes).
    std::string
    cell_id(const unsigned int c) const;

    /// The local index of the cell with CellId @p id (from cell_id()).
    unsigned int
    cell_index(const std::string &id) const;

    /// The MPI communicator of the mesh.
    MPI_Comm
    get_communicator() const;

    /**
     * Add, on every process, the values that other processes hold for its
     * owned nodes, then copy the sums to the ghost nodes: afterwards every
     * locally relevant node holds the global sum. @p data holds
     * @p n_components doubles per local node. Does nothing on one process.
     */
    void
    sum_over_processes(double *data, const unsigned int n_components) const;

    /**
     * Repartition the mesh (p4est) so that the weights 1000 + @p weight(c)
     * of the cells are balanced over the processes. @p pack(c) returns the
     * bytes that travel with cell c (its particles) and is called for every
     * locally owned cell before the move; after the new partition is set
     * up (node numbering, cell data, adjacency), @p unpack(c, bytes) is
     * called for every new locally owned cell c with what was packed for
     * it. Cell and node numbers change. On a serial mesh (one process)
     * nothing happens.
     */
    void
    repartition(
      const std::function<unsigned int(const unsigned int)>      &weight,
      const std::function<std::vector<char>(const unsigned int)> &pack,
      const std::function<void(const unsigned int, const std::vector<char> &)>
        &unpack);

    /**
     * Write the mesh and, for every locally owned cell c, its vertices and
     * the bytes @p pack(c) returns (its particles) to @p filename: with
     * p4est's save (files @p filename, .info and _variable.data) on
     * several processes, as one record per cell on a serial mesh.
     * Collective.
     */
    void
    save(
      const std::string                                          &filename,
      const std::function<std::vector<char>(const unsigned int)> &pack) const;

    /**
     * Replace the mesh by the one save() wrote, which may come from another
     * number of processes (p4est then balances the cell counts), restore the
     * vertices and call @p unpack(c, bytes) for every new locally owned cell
     * c with what pack(c) returned for it. The mesh parameters must be
     * those of the saved run. A p4est save makes the mesh p4est's, also on
     * one process; a serial save is read on any number of processes.
     * Collective.
     */
    void
    load(const std::string                                    &filename,
         const std::function<void(const unsigned int,
                                  const std::vector<char> &)> &unpack);

    /// Copy the owners' values of every node to its ghost copies.
    void
    update_ghosts(double *data, const unsigned int n_components) const;

    /// The nodes of cell @p c in the order of the Q1 shape functions.
    const std::array<unsigned int, nodes_per_cell> &
    cell_nodes(const unsigned int c) const
    {
      return cell_nodes_[c];
    }

    /// Position of node @p i.
    const Point<dim> &
    node_position(const unsigned int i) const
    {
      return node_positions[i];
    }

    /**
     * Node adjacency in compressed rows: the nodes sharing a cell with node
     * @p i, including i itself, are adjacency_indices[adjacency_offsets[i]]
     * ... adjacency_indices[adjacency_offsets[i+1]-1].
     */
    std::vector<unsigned int> adjacency_offsets;
    /// See adjacency_offsets.
    std::vector<unsigned int> adjacency_indices;

    /// Whether cell @p c is an axis-aligned box.
    bool
    is_cartesian(const unsigned int c) const
    {
      return cartesian[c] != 0;
    }

    /// Whether every cell is an axis-aligned box.
    bool
    all_cells_cartesian() const
    {
      return all_cartesian;
    }

    /// The smallest edge length of all cells (the h of the CFL condition).
    double
    minimum_cell_size() const
    {
      return min_cell_size;
    }

    /// The real point of reference point @p xi in cell @p c.
    Point<dim>
    map_to_real(const unsigned int c, const Point<dim> &xi) const;

    /**
     * V_i = int S_i of every locally relevant node (the node's control
     * volume, the paper's eq. 17), by the 2^dim-point Gauss rule of each
     * locally owned cell (exact for the Q1 map), summed over the
     * processes; with @p ring, int S_i 2 pi r (axisymmetric runs, whose
     * particle volumes are rings).
     */
    std::vector<double>
    node_volumes(const bool ring = false) const;

    /**
     * Compute the reference coordinates @p xi of @p x in cell @p c. Returns
     * whether @p x lies in the cell (within a relative tolerance of
     * 1e-10); when it does, @p xi is clamped to [0,1]^dim. Cartesian
     * cells and 2D quadrilaterals have closed forms (the latter the root
     * of a quadratic); 3D cells use Newton's method on the Q1 map, and on
     * entry @p xi is its starting guess (the particle's previous reference
     * point, say; values far outside the cell mean "start from the
     * centre").
     */
    bool
    reference_point(const unsigned int c,
                    const Point<dim>  &x,
                    Point<dim>        &xi) const
    {
      if (!cartesian[c])
        return general_reference_point(c, x, xi);
      // Inline: relocation asks this of every particle in every step, and
      // on a Cartesian cell it is a few operations.
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = (x[d] - lower_corner[c][d]) * inverse_size[c][d];
      return inside_then_clamp(xi);
    }

    /**
     * Shape values and real-space gradients at reference point @p xi of
     * cell @p c; also returns the Jacobian determinant of the cell map.
     */
    double
    shape_values_and_gradients(const unsigned int c,
                               const Point<dim>  &xi,
                               double            *values,
                               Tensor<1, dim>    *gradients) const;

    /**
     * shape_values_and_gradients() for @p n points at once: point p is
     * @p xi[p] in cell @p cells[p], its values go to
     * @p values[p * nodes_per_cell + v] and its gradients likewise (no
     * determinants). One call per step instead of one per particle, so the
     * Cartesian branch and the Q1 evaluation inline into the loop.
     */
    void
    shape_values_and_gradients(const unsigned int *cells,
                               const Point<dim>   *xi,
                               const unsigned int  n,
                               double             *values,
                               Tensor<1, dim>     *gradients) const;

    /**
     * Find the cell holding @p x: first @p hint, then the cells sharing a
     * vertex with it, then deal.II's GridTools::find_active_cell_around_point.
     * Returns false if @p x is outside the mesh.
     */
    bool
    locate(const Point<dim>  &x,
           const unsigned int hint,
           unsigned int      &cell,
           Point<dim>        &xi) const;

    /// Cells sharing at least one vertex with cell @p c (without c).
    const std::vector<unsigned int> &
    cell_neighbours(const unsigned int c) const
    {
      return neighbours[c];
    }

    /// Volume (area, length) of cell @p c.
    double
    cell_measure(const unsigned int c) const
    {
      return measures[c];
    }

  private:
    /// reference_point() on a non-Cartesian cell.
    bool
    general_reference_point(const unsigned int c,
                            const Point<dim>  &x,
                            Point<dim>        &xi) const;

    /// Whether @p xi lies in [0,1]^dim within 1e-10; if so, clamp it there.
    static bool
    inside_then_clamp(Point<dim> &xi)
    {
      constexpr double tolerance = 1e-10;
      for (unsigned int d = 0; d < dim; ++d)
        if (xi[d] < -tolerance || xi[d] > 1 + tolerance)
          return false;
      for (unsigned int d = 0; d < dim; ++d)
        xi[d] = std::min(1.0, std::max(0.0, xi[d]));
      return true;
    }

    struct DealIIObjects;
    std::unique_ptr<DealIIObjects> deal;
    const MeshParameters           mesh_parameters;
    const std::string              input_directory;

    unsigned int                         this_process = 0;
    unsigned int                         n_processes  = 1;
    unsigned int                         n_owned      = 0;
    std::vector<types::global_dof_index> global_nodes;
    std::vector<unsigned int>            cell_owner;

    std::vector<std::array<unsigned int, nodes_per_cell>> cell_nodes_;
    std::vector<Point<dim>>                               node_positions;
    std::vector<std::array<Point<dim>, nodes_per_cell>>   vertices;
    /// 1 for axis-aligned cells (bytes, not std::vector<bool>: read for
    /// every particle in every step).
    std::vector<unsigned char>             cartesian;
    std::vector<Point<dim>>                lower_corner;
    std::vector<Tensor<1, dim>>            inverse_size;
    std::vector<std::vector<unsigned int>> neighbours;
    std::vector<double>                    measures;
    bool                                   all_cartesian = true;
    double                                 min_cell_size = 0;

    void
    cache_cell_data();

    /**
     * Build the coarse mesh of the parameters (a box or a Gmsh file) in
     * @p tria and return the number of uniform refinements that turn it
     * into the box asked for (in 2D and 3D a box is built as its coarsest
     * power-of-two coarsening; zero for a Gmsh mesh and in 1D).
     */
    unsigned int
    create_coarse_mesh(Triangulation<dim, dim> &tria) const;

    /// The vertices of cell @p c followed by @p pack(c).
    std::vector<char>
    pack_cell(
      const unsigned int                                          c,
      const std::function<std::vector<char>(const unsigned int)> &pack) const;

    /// Undo pack_cell() for cell @p c: set its vertices (flagging them in
    /// @p moved) and give the rest to @p unpack.
    void
    unpack_cell(const unsigned int                                    c,
                const char                                           *begin,
                const char                                           *end,
                std::vector<bool>                                    &moved,
                const std::function<void(const unsigned int,
                                         const std::vector<char> &)> &unpack);

    /// load() of a serial save: its records, in the serial mesh's cell
    /// order, to the cells with the same CellId.
    void
    load_cell_records(
      const std::string &filename,
      const std::function<void(const unsigned int, const std::vector<char> &)>
        &unpack);

    /// notify_ready_to_unpack() with unpack_cell(), then
    /// finish_vertex_moves().
    void
    unpack_attached_data(
      const unsigned int handle,
      const std::function<void(const unsigned int, const std::vector<char> &)>
        &unpack);

    /// Send the restored vertices to the ghost copies and refresh the
    /// cached geometry.
    void
    finish_vertex_moves(std::vector<bool> &moved);

    // The exchange of sum_over_processes() and update_ghosts().
    void
    exchange(double            *data,
             const unsigned int n_components,
             const bool         add) const;
  };
} // namespace dcmpm

#endif
