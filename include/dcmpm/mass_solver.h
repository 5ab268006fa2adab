#ifndef dcmpm_mass_solver_h
#define dcmpm_mass_solver_h

#include <dcmpm/node_fields.h>
#include <dcmpm/parameters.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <vector>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;
  template <int dim>
  class Transfer;
  class DistributionCoefficients;

  /**
   * A consistent-mass solve that did not converge. The executable exits
   * with ExitCode::solver_failure; a quietly wrong velocity is never used.
   */
  class SolverError : public std::runtime_error
  {
  public:
    explicit SolverError(const std::string &message)
      : std::runtime_error(message)
    {}
  };

  /**
   * The two node solves of a step behind one interface, for the lumped or
   * the consistent mass matrix:
   *  - the velocity projection sum_j m_ij u_j^n = sum_p m_p u_p S_i
   *    (eq. 12; lumped: eq. 13),
   *  - the Lagrangian update sum_j m_ij (u_j^L - u_j^n) = dt f_i
   *    (eq. 19; lumped: eq. 9).
   *
   * The consistent matrix m_ij = sum_p m_p S_i(x_p) S_j(x_p) (eq. 4) is
   * assembled every step into a TrilinosWrappers::SparseMatrix on the Q1
   * sparsity pattern, cell by cell; each component is solved by CG with a
   * Jacobi preconditioner, starting from the lumped solution. Near
   * small-mass nodes this matrix is singular or nearly so; with the remedy,
   * every entry m_lj coupling a node l whose mass ratio m_l / max_{N(l)} m_j
   * is below the remedy threshold to another node j is moved to the
   * diagonals m_ll and m_jj when the cell matrices are added, which keeps
   * the matrix symmetric and its row sums equal to the lumped masses.
   * Rows of massless nodes are set to the identity (their velocity is zero).
   */
  template <int dim>
  class MassSolver
  {
  public:
    /**
     * @p constrained has, per node, bit d set when velocity component d is
     * prescribed to zero (BoundaryConditions::constrained_components()); the
     * consistent solves eliminate those unknowns, so that the projection
     * (12) and the update (19) hold on the remaining ones.
     */
    MassSolver(const BackgroundGrid<dim>        &grid,
               const MassMatrixType              type,
               const ConsistentMassParameters   &parameters,
               const std::vector<unsigned char> &constrained,
               const MPI_Comm                    communicator);

    ~MassSolver();

    /// Set up again for a new partition of the mesh (after load balancing).
    void
    reinit(const BackgroundGrid<dim>        &grid,
           const std::vector<unsigned char> &constrained,
           const MPI_Comm                    communicator);

    /// Build the consistent matrix (nothing for lumped).
    void
    assemble(const BackgroundGrid<dim>      &grid,
             const ParticleStore<dim>       &particles,
             const Transfer<dim>            &transfer,
             const NodeFields<dim>          &nodes,
             const DistributionCoefficients &coefficients);

    /// nodes.velocity from nodes.momentum.
    void
    project_velocities(NodeFields<dim> &nodes);

    /**
     * nodes.lagrangian_velocity = nodes.velocity + du with
     * M du = dt (internal_force + external_force).
     */
    void
    solve_lagrangian_velocities(NodeFields<dim> &nodes, const double dt);

    /// sum_i du_i . (M du)_i, for the energy identities and D.
    double
    energy_norm(const std::vector<Tensor<1, dim>> &du,
                const std::vector<double>         &lumped_mass) const;

    /// Entry m_ij of the matrix in use (lumped: m_i delta_ij); for tests.
    double
    entry(const unsigned int     i,
          const unsigned int     j,
          const NodeFields<dim> &nodes) const;

    /// Whether the consistent matrix is used.
    bool
    is_consistent() const
    {
      return type == MassMatrixType::consistent;
    }

    /// CG iterations of the last step (all solves and components).
    unsigned int
    last_iterations() const
    {
      return iterations;
    }

    /// The largest final CG residual of the last step, relative to the
    /// right-hand side.
    double
    last_residual() const
    {
      return residual;
    }

    /**
     * The CG starting values at local node @p i (the previous step's
     * solutions for the velocity and for the increment), zero where there
     * are none; a checkpoint keeps them so that a resumed run repeats the
     * same iterations.
     */
    std::array<Tensor<1, dim>, 2>
    warm_start(const unsigned int i) const
    {
      return {
        {i < previous_velocity.size() ? previous_velocity[i] : Tensor<1, dim>(),
         i < previous_increment.size() ? previous_increment[i] :
                                         Tensor<1, dim>()}};
    }

    /// Set the starting values of warm_start() for every local node.
    void
    set_warm_start(std::vector<Tensor<1, dim>> velocity,
                   std::vector<Tensor<1, dim>> increment)
    {
      previous_velocity  = std::move(velocity);
      previous_increment = std::move(increment);
    }

  private:
    struct TrilinosObjects;
    std::unique_ptr<TrilinosObjects> trilinos;
    /// The mesh: its local node numbering and the ghost exchange.
    const BackgroundGrid<dim> *grid;
    std::vector<unsigned char> constrained;
    MassMatrixType             type;
    ConsistentMassParameters   parameters;
    unsigned int               iterations = 0;
    double                     residual   = 0;

    /// The solutions of the previous step: the CG starting values.
    std::vector<Tensor<1, dim>> previous_velocity, previous_increment;

    void
    solve(const std::vector<Tensor<1, dim>> &rhs,
          const std::vector<double>         &lumped_mass,
          std::vector<Tensor<1, dim>>       &solution,
          std::vector<Tensor<1, dim>>       &previous,
          const char                        *what);
  };
} // namespace dcmpm

#endif
