#ifndef dcmpm_mass_matrix_interface_h
#define dcmpm_mass_matrix_interface_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/plugins/registry.h>
#include <dcmpm/transfer/node_fields.h>

#include <deal.II/base/mpi.h>

#include <memory>
#include <stdexcept>
#include <string>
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
   * The node equations of a step with the lumped (Lumped) or the
   * consistent (Consistent) mass matrix, chosen by `Algorithm/Mass matrix`.
   */
  namespace MassMatrix
  {
    /**
     * The two node solves of a step:
     *  - the velocity projection sum_j m_ij u_j^n = sum_p m_p u_p S_i
     *    (eq. 12; lumped: eq. 13),
     *  - the Lagrangian update sum_j m_ij (u_j^L - u_j^n) = dt f_i
     *    (eq. 19; lumped: eq. 9),
     * and what the energy bookkeeping, the tests and checkpoints ask of the
     * matrix.
     */
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /**
       * Set up for @p grid with the run's @p parameters (the matrix reads
       * what it needs of them, e.g. subsection `Consistent mass`), then as
       * reinit(). Called once, right after the registry created the
       * matrix.
       */
      virtual void
      initialize(const BackgroundGrid<dim>        &grid,
                 const Parameters                 &parameters,
                 const std::vector<unsigned char> &constrained,
                 const MPI_Comm                    communicator) = 0;

      /**
       * Set up for the mesh's current partition (at the start and after
       * load balancing). @p constrained has, per node, bit d set when
       * velocity component d is prescribed to zero
       * (BoundaryConditions::constrained_components()).
       */
      virtual void
      reinit(const BackgroundGrid<dim>        &grid,
             const std::vector<unsigned char> &constrained,
             const MPI_Comm                    communicator) = 0;

      /// Build the matrix of this step from the particles (after the DCA
      /// has classified the small nodes).
      virtual void
      assemble(const BackgroundGrid<dim>      &grid,
               const ParticleStore<dim>       &particles,
               const Transfer<dim>            &transfer,
               const NodeFields<dim>          &nodes,
               const DistributionCoefficients &coefficients) = 0;

      /// nodes.velocity from nodes.momentum.
      virtual void
      project_velocities(NodeFields<dim> &nodes) = 0;

      /**
       * nodes.lagrangian_velocity = nodes.velocity + du with
       * M du = dt (internal_force + external_force).
       */
      virtual void
      solve_lagrangian_velocities(NodeFields<dim> &nodes, const double dt) = 0;

      /// sum_i du_i . (M du)_i over all processes, for the energy
      /// identities and the dissipation D (eq. 37).
      virtual double
      energy_norm(const std::vector<Tensor<1, dim>> &du,
                  const std::vector<double>         &lumped_mass) const = 0;

      /// Entry m_ij of the matrix (local node numbers); for tests.
      virtual double
      entry(const unsigned int     i,
            const unsigned int     j,
            const NodeFields<dim> &nodes) const = 0;

      /// How the run header names the matrix ("lumped mass", ...).
      virtual std::string
      description() const = 0;

      /// Iterations of the last step's solves (all components); 0 for a
      /// direct solve.
      virtual unsigned int
      last_iterations() const
      {
        return 0;
      }

      /// The largest final residual of the last step's solves, relative to
      /// the right-hand side; 0 for a direct solve.
      virtual double
      last_residual() const
      {
        return 0;
      }

      /**
       * Bytes of state per node that a checkpoint keeps so that a resumed
       * run repeats the same iterations (the CG starting values); 0: none.
       */
      virtual std::size_t
      node_state_size() const
      {
        return 0;
      }

      /// Append node_state_size() bytes of local node @p i to @p bytes.
      virtual void
      save_node_state(const unsigned int i, std::vector<char> &bytes) const;

      /**
       * Take the states of all local nodes, node_state_size() bytes each
       * (zero bytes where a node had none), after reinit().
       */
      virtual void
      load_node_states(const std::vector<char> &states);
    };

    /// The registry of mass matrices (`Algorithm/Mass matrix` names one).
    using Registry = Plugins::Registry<Interface>;

    /// The matrix that `Algorithm/Mass matrix` selects, initialized.
    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const BackgroundGrid<dim>        &grid,
           const Parameters                 &parameters,
           const std::vector<unsigned char> &constrained,
           const MPI_Comm                    communicator);
  } // namespace MassMatrix
} // namespace dcmpm

namespace dcmpm
{
  // One registry, in source/mass_matrix/interface.cc.
  extern template class Plugins::Registry<MassMatrix::Interface>;
} // namespace dcmpm

/**
 * Register mass matrix @p Class (a template over dim) under the name @p name of
 * `Algorithm/Mass matrix`, with the description @p text, in its .cc file.
 */
#define DCMPM_REGISTER_MASS_MATRIX(Class, name, text) \
  DCMPM_REGISTER_PLUGIN(::dcmpm::MassMatrix::Interface, Class, name, text)

#endif
