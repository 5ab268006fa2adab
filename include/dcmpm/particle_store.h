#ifndef dcmpm_particle_store_h
#define dcmpm_particle_store_h

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;

  /**
   * dcmpm's particle handler: the material points as a structure of arrays,
   * kept sorted by cell so that the particles of a cell are contiguous and
   * the P2G and G2P loops walk memory in order.
   *
   * Each particle keeps its cell (active cell index) and its reference
   * coordinates in that cell, so the shape functions are evaluated without
   * searching. relocate() finds the new cell after a move, looking at the
   * old cell and its neighbours first.
   */
  template <int dim>
  class ParticleStore
  {
  public:
    /// Current position x_p.
    std::vector<Point<dim>> position;
    /// Reference coordinates of x_p in its cell.
    std::vector<Point<dim>> reference_position;
    /// Velocity u_p.
    std::vector<Tensor<1, dim>> velocity;
    /// Mass m_p (fixed).
    std::vector<double> mass;
    /// Material volume v_p (the paper's v_p: volume fraction times region
    /// volume), updated with det(I + dt L_p) every step.
    std::vector<double> volume;
    /// Cauchy stress sigma_p.
    std::vector<SymmetricTensor<2, dim>> stress;
    /// Hoop stress sigma_thetatheta of an axisymmetric run (zero otherwise).
    std::vector<double> hoop_stress;
    /// Deformation gradient F_p, accumulated as (I + dt L_p) F_p.
    std::vector<Tensor<2, dim>> deformation_gradient;
    /// Strain energy of the particle: the accumulated stress power
    /// (the paper's m_p u_p of eq. 30).
    std::vector<double> strain_energy;
    /// Active cell index of the cell holding the particle.
    std::vector<unsigned int> cell;
    /// Which body (and so which material) the particle belongs to.
    std::vector<unsigned int> body;
    /// A number that stays with the particle through sorting and removal.
    std::vector<unsigned int> id;

    /// Number of particles.
    unsigned int
    size() const
    {
      return position.size();
    }

    /// Append one particle; call sort_by_cell() after adding.
    void
    add(const Point<dim>     &x,
        const Point<dim>     &xi,
        const unsigned int    cell_index,
        const Tensor<1, dim> &u,
        const double          m,
        const double          v,
        const unsigned int    body_index);

    /**
     * Reorder all arrays so that particles are sorted by cell (a stable
     * counting sort) and fill cell_offsets: the particles of cell c are
     * cell_offsets[c] ... cell_offsets[c+1]-1.
     */
    void
    sort_by_cell(const unsigned int n_cells);

    /// See sort_by_cell().
    std::vector<unsigned int> cell_offsets;

    /**
     * After positions changed, find each particle's cell and reference
     * coordinates. Particles that left the mesh are collected in
     * @p outside (indices before any removal) and their cell is set to
     * numbers::invalid_unsigned_int. Returns whether any particle changed
     * cell.
     */
    bool
    relocate(const BackgroundGrid<dim> &grid,
             std::vector<unsigned int> &outside);

    /// Remove the particles whose indices are in @p indices (sorted).
    void
    remove(const std::vector<unsigned int> &indices);

    /// Append the state of particle @p p (all but its cell) to @p buffer,
    /// for moving it to another process.
    void
    pack(const unsigned int p, std::vector<char> &buffer) const;

    /// Add a particle in cell @p cell_index from the bytes at @p position
    /// of @p buffer written by pack(); advances @p position.
    void
    unpack(const std::vector<char> &buffer,
           std::size_t             &position,
           const unsigned int       cell_index);

    /// Append the particles of cell @p c (pack() each) to @p buffer: what
    /// travels with a cell when the mesh is repartitioned or saved.
    void
    pack_cell(const unsigned int c, std::vector<char> &buffer) const;

    /// Add every particle packed in @p buffer from @p position on to cell
    /// @p cell_index (the opposite of pack_cell()).
    void
    unpack_cell(const std::vector<char> &buffer,
                std::size_t              position,
                const unsigned int       cell_index);

    /// Remove every particle.
    void
    clear();

    /// Bytes stored per particle (the persistent arrays above).
    static constexpr std::size_t
    bytes_per_particle()
    {
      return 3 * sizeof(Point<dim>) + sizeof(SymmetricTensor<2, dim>) +
             sizeof(Tensor<2, dim>) + 4 * sizeof(double) +
             3 * sizeof(unsigned int);
    }

  private:
    template <typename T>
    void
    permute(std::vector<T> &array, const std::vector<unsigned int> &order);

    /// Replace every array by its entries new_to_old[0], new_to_old[1], ...
    void
    gather(const std::vector<unsigned int> &new_to_old);

    std::vector<unsigned int> order;
  };
} // namespace dcmpm

#endif
