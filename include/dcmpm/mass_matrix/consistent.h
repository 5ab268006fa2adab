#ifndef dcmpm_mass_matrix_consistent_h
#define dcmpm_mass_matrix_consistent_h

#include <dcmpm/mass_matrix/interface.h>

#include <memory>

namespace dcmpm
{
  namespace MassMatrix
  {
    /**
     * The consistent matrix m_ij = sum_p m_p S_i(x_p) S_j(x_p) (eq. 4),
     * assembled every step on the Q1 sparsity pattern, cell by cell: into a
     * TrilinosWrappers::SparseMatrix on several processes, each velocity
     * component solved by SolverCG; on one process into compressed rows,
     * compacted to the nodes with mass, all components solved by one CG
     * loop (solve_serial()). Both use the inverse lumped masses M_L^{-1} as
     * the preconditioner (not the inverse diagonal m_ii: see
     * doc/mass_matrix.md) and start from the previous step's solution (u^L
     * for the projection of eq. 12); the result is shifted so that the
     * momentum is exact where no velocity condition acts.
     *
     * Near small-mass nodes this matrix is singular or nearly so; with the
     * remedy (`Consistent mass/Lump small nodes`), every entry m_lj coupling
     * a node l whose mass ratio m_l / max_{N(l)} m_j is below the remedy
     * threshold to another node j is moved to the diagonals m_ll and m_jj
     * when the cell matrices are added, which keeps the matrix symmetric and
     * its row sums equal to the lumped masses. Rows of massless nodes are
     * set to the identity (their velocity is zero). Velocity components that
     * a boundary condition prescribes to zero are eliminated, so that the
     * projection (12) and the update (19) hold on the remaining unknowns.
     */
    template <int dim>
    class Consistent : public Interface<dim>
    {
    public:
      Consistent();

      /// Takes subsection `Consistent mass` (ConsistentMassParameters,
      /// declared with the other subsections, so the class declares no
      /// entries of its own), then reinit().
      void
      initialize(const BackgroundGrid<dim>        &grid,
                 const Parameters                 &parameters,
                 const std::vector<unsigned char> &constrained,
                 const MPI_Comm                    communicator) override;

      ~Consistent() override;

      void
      reinit(const BackgroundGrid<dim>        &grid,
             const std::vector<unsigned char> &constrained,
             const MPI_Comm                    communicator) override;

      void
      assemble(const BackgroundGrid<dim>      &grid,
               const ParticleStore<dim>       &particles,
               const Transfer<dim>            &transfer,
               const NodeFields<dim>          &nodes,
               const DistributionCoefficients &coefficients) override;

      void
      project_velocities(NodeFields<dim> &nodes) override;

      void
      solve_lagrangian_velocities(NodeFields<dim> &nodes,
                                  const double     dt) override;

      double
      energy_norm(const std::vector<Tensor<1, dim>> &du,
                  const std::vector<double> &lumped_mass) const override;

      double
      entry(const unsigned int     i,
            const unsigned int     j,
            const NodeFields<dim> &nodes) const override;

      std::string
      description() const override;

      unsigned int
      last_iterations() const override
      {
        return iterations;
      }

      double
      last_residual() const override
      {
        return residual;
      }

      /// The CG starting values at a node: the previous step's solutions
      /// for the velocity and for the increment.
      std::size_t
      node_state_size() const override
      {
        return 2 * sizeof(Tensor<1, dim>);
      }

      void
      save_node_state(const unsigned int i,
                      std::vector<char> &bytes) const override;

      void
      load_node_states(const std::vector<char> &states) override;

    private:
      struct TrilinosObjects;
      std::unique_ptr<TrilinosObjects> trilinos;
      /// The mesh: its local node numbering and the ghost exchange.
      const BackgroundGrid<dim> *grid = nullptr;
      std::vector<unsigned char> constrained;
      ConsistentMassParameters   parameters;
      unsigned int               iterations = 0;
      double                     residual   = 0;
      /// The solutions of the previous step: the CG starting values.
      std::vector<Tensor<1, dim>> previous_velocity, previous_increment;

      /// Solve M x = rhs component by component (CG), starting from
      /// @p previous, which then holds the solution too.
      void
      solve(const std::vector<Tensor<1, dim>> &rhs,
            const std::vector<double>         &lumped_mass,
            std::vector<Tensor<1, dim>>       &solution,
            std::vector<Tensor<1, dim>>       &previous,
            const char                        *what);

      /// One process: the compact pattern of the nodes with mass (zero
      /// values) and the preconditioner, before the cells are added.
      void
      compact_pattern(const BackgroundGrid<dim> &grid,
                      const NodeFields<dim>     &nodes);

      /// solve() on one process: all components in one CG loop on the
      /// matrix in compressed rows.
      void
      solve_serial(const std::vector<Tensor<1, dim>> &rhs,
                   const std::vector<double>         &lumped_mass,
                   std::vector<Tensor<1, dim>>       &solution,
                   std::vector<Tensor<1, dim>>       &previous,
                   const char                        *what);
    };
  } // namespace MassMatrix
} // namespace dcmpm

#endif
