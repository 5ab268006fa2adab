#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/mass_matrix/consistent.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/transfer/transfer.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/patterns.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

#include "consistent_objects.h"

namespace dcmpm
{
  namespace MassMatrix
  {



    namespace
    {
      /**
       * The mass matrix with the unknowns of one velocity component that a
       * boundary condition prescribes to zero eliminated: those rows and
       * columns act as the identity. CG on this operator, with zero right-hand
       * side and starting value there, solves the reduced system.
       */
      class ConstrainedMatrix
      {
      public:
        ConstrainedMatrix(const TrilinosWrappers::SparseMatrix       &matrix,
                          const std::vector<types::global_dof_index> &fixed)
          : matrix(matrix)
          , fixed(fixed)
        {}

        void
        vmult(TrilinosWrappers::MPI::Vector       &dst,
              const TrilinosWrappers::MPI::Vector &src) const
        {
          if (fixed.empty())
            {
              matrix.vmult(dst, src);
              return;
            }
          tmp.reinit(src, false);
          tmp = src;
          for (const auto i : fixed)
            tmp[i] = 0;
          matrix.vmult(dst, tmp);
          for (const auto i : fixed)
            dst[i] = src[i];
        }

      private:
        const TrilinosWrappers::SparseMatrix       &matrix;
        const std::vector<types::global_dof_index> &fixed;
        mutable TrilinosWrappers::MPI::Vector       tmp;
      };



    } // namespace



    template <int dim>
    Consistent<dim>::Consistent() = default;



    template <int dim>
    void
    Consistent<dim>::initialize(const BackgroundGrid<dim>        &grid,
                                const Parameters                 &parameters,
                                const std::vector<unsigned char> &constrained,
                                const MPI_Comm                    communicator)
    {
      this->parameters = parameters.consistent_mass;
      reinit(grid, constrained, communicator);
    }



    template <int dim>
    void
    Consistent<dim>::reinit(const BackgroundGrid<dim>        &grid,
                            const std::vector<unsigned char> &constrained,
                            const MPI_Comm                    communicator)
    {
      this->grid        = &grid;
      this->constrained = constrained;
      previous_velocity.clear();
      previous_increment.clear();
      trilinos        = std::make_unique<TrilinosObjects>();
      trilinos->owned = grid.get_dof_handler().locally_owned_dofs();
      if (Utilities::MPI::n_mpi_processes(communicator) == 1)
        {
          trilinos->serial = true;
          return;
        }
      // The Q1 pattern in global node numbers; rows of ghost nodes go to
      // their owners.
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(grid.get_dof_handler(), relevant);
      DynamicSparsityPattern dsp(relevant);
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        for (unsigned int k = grid.adjacency_offsets[i];
             k < grid.adjacency_offsets[i + 1];
             ++k)
          dsp.add(grid.global_node(i),
                  grid.global_node(grid.adjacency_indices[k]));
      SparsityTools::distribute_sparsity_pattern(dsp,
                                                 trilinos->owned,
                                                 communicator,
                                                 relevant);
      trilinos->matrix.reinit(trilinos->owned,
                              trilinos->owned,
                              dsp,
                              communicator);
      trilinos->x.reinit(trilinos->owned, communicator);
      trilinos->b.reinit(trilinos->owned, communicator);
    }



    template <int dim>
    Consistent<dim>::~Consistent() = default;



    template <int dim>
    void
    Consistent<dim>::compact_pattern(const BackgroundGrid<dim> &grid,
                                     const NodeFields<dim>     &nodes)
    {
      // The Q1 pattern restricted to the nodes with mass, zero values, and
      // the preconditioner on them; massless nodes are out of the system.
      TrilinosObjects   &t       = *trilinos;
      const unsigned int n_nodes = grid.n_nodes();
      t.compact.assign(n_nodes, numbers::invalid_unsigned_int);
      t.active.clear();
      for (unsigned int i = 0; i < n_nodes; ++i)
        if (nodes.mass[i] > 0)
          {
            t.compact[i] = t.active.size();
            t.active.push_back(i);
          }
      t.compact_offsets.assign(1, 0);
      t.compact_columns.clear();
      t.inverse_mass.resize(t.active.size());
      for (unsigned int k = 0; k < t.active.size(); ++k)
        {
          const unsigned int i = t.active[k];
          for (unsigned int e = grid.adjacency_offsets[i];
               e < grid.adjacency_offsets[i + 1];
               ++e)
            if (t.compact[grid.adjacency_indices[e]] !=
                numbers::invalid_unsigned_int)
              t.compact_columns.push_back(t.compact[grid.adjacency_indices[e]]);
          t.compact_offsets.push_back(t.compact_columns.size());
          t.inverse_mass[k] = 1.0 / nodes.mass[i];
        }
      t.compact_values.assign(t.compact_columns.size(), 0.0);
    }



    template <int dim>
    void
    Consistent<dim>::assemble(const BackgroundGrid<dim>      &grid,
                              const ParticleStore<dim>       &particles,
                              const Transfer<dim>            &transfer,
                              const NodeFields<dim>          &nodes,
                              const DistributionCoefficients &coefficients)
    {
      constexpr unsigned int          n      = Q1<dim>::n_nodes;
      TrilinosWrappers::SparseMatrix &matrix = trilinos->matrix;
      if (trilinos->serial)
        compact_pattern(grid, nodes);
      else
        matrix = 0;

      FullMatrix<double>                   local(n, n);
      std::vector<types::global_dof_index> indices(n);
      for (unsigned int c = 0; c < grid.n_cells(); ++c)
        {
          const unsigned int first = particles.cell_offsets[c];
          const unsigned int last  = particles.cell_offsets[c + 1];
          if (first == last)
            continue;
          local = 0;
          for (unsigned int p = first; p < last; ++p)
            {
              const double *S = transfer.shape_values(p);
              const double  m = particles.mass[p];
              for (unsigned int a = 0; a < n; ++a)
                for (unsigned int b = 0; b < n; ++b)
                  local(a, b) += m * S[a] * S[b];
            }
          const auto &cell_nodes = grid.cell_nodes(c);
          if (parameters.lump_small_nodes)
            // The remedy, cell by cell: the sum over cells of what is moved
            // is the global lumping of the rows and columns of small nodes,
            // and it needs no access to rows owned by other processes.
            for (unsigned int a = 0; a < n; ++a)
              for (unsigned int b = 0; b < n; ++b)
                if (a != b && (coefficients.mass_ratio(cell_nodes[a]) <
                                 parameters.remedy_threshold ||
                               coefficients.mass_ratio(cell_nodes[b]) <
                                 parameters.remedy_threshold))
                  {
                    local(a, a) += local(a, b);
                    local(a, b) = 0;
                  }
          if (trilinos->serial)
            {
              // A node of a cell with particles has no mass only where every
              // particle sits on the cell's far side (S = 0): its row and
              // column of the cell matrix are zero. A compact row's columns
              // are sorted and few (3^dim): a linear search.
              TrilinosObjects &t = *trilinos;
              for (unsigned int a = 0; a < n; ++a)
                {
                  const unsigned int k = t.compact[cell_nodes[a]];
                  if (k == numbers::invalid_unsigned_int)
                    continue;
                  for (unsigned int b = 0; b < n; ++b)
                    {
                      const unsigned int column = t.compact[cell_nodes[b]];
                      if (column == numbers::invalid_unsigned_int)
                        continue;
                      unsigned int e = t.compact_offsets[k];
                      while (t.compact_columns[e] != column)
                        ++e;
                      Assert(e < t.compact_offsets[k + 1], ExcInternalError());
                      t.compact_values[e] += local(a, b);
                    }
                }
              continue;
            }
          for (unsigned int a = 0; a < n; ++a)
            indices[a] = grid.global_node(cell_nodes[a]);
          matrix.add(indices, local);
        }
      iterations = 0;
      residual   = 0;
      if (trilinos->serial)
        return;
      matrix.compress(VectorOperation::add);

      // Massless nodes: identity rows, so that the system is regular there.
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        if (!(nodes.mass[i] > 0))
          matrix.set(grid.global_node(i), grid.global_node(i), 1.0);
      matrix.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector &inverse =
        trilinos->preconditioner.get_vector();
      inverse.reinit(trilinos->owned, matrix.get_mpi_communicator());
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        inverse[grid.global_node(i)] =
          (nodes.mass[i] > 0 ? 1.0 / nodes.mass[i] : 1.0);
      inverse.compress(VectorOperation::insert);
      iterations = 0;
      residual   = 0;
    }



    template <int dim>
    void
    Consistent<dim>::solve(const std::vector<Tensor<1, dim>> &rhs,
                           const std::vector<double>         &lumped_mass,
                           std::vector<Tensor<1, dim>>       &solution,
                           std::vector<Tensor<1, dim>>       &previous,
                           const char                        *what)
    {
      if (previous.size() != rhs.size())
        previous.assign(rhs.size(), Tensor<1, dim>());
      if (trilinos->serial)
        {
          solve_serial(rhs, lumped_mass, solution, previous, what);
          return;
        }
      TrilinosWrappers::MPI::Vector &x = trilinos->x;
      TrilinosWrappers::MPI::Vector &b = trilinos->b;
      for (unsigned int d = 0; d < dim; ++d)
        {
          // Warm start: the previous step's solution (for the velocities:
          // its u^L) where the node had mass then, the lumped solution (O(dx^2)
          // from the consistent one, eq. 6 versus eq. 3) at nodes that just got
          // mass. Local node i < n_owned is the global row g.
          const unsigned int n_owned = grid->n_owned_nodes();
          for (unsigned int i = 0; i < n_owned; ++i)
            {
              const auto g      = grid->global_node(i);
              const bool active = lumped_mass[i] > 0;
              b[g]              = active ? rhs[i][d] : 0.0;
              x[g]              = !active             ? 0.0 :
                                  previous[i][d] != 0 ? previous[i][d] :
                                                        rhs[i][d] / lumped_mass[i];
            }
          std::vector<types::global_dof_index> fixed;
          for (unsigned int i = 0; i < n_owned; ++i)
            if (constrained[i] & (1u << d))
              {
                const auto g = grid->global_node(i);
                fixed.push_back(g);
                b[g] = x[g] = 0;
              }
          b.compress(VectorOperation::insert);
          x.compress(VectorOperation::insert);
          const double norm = b.l2_norm();
          if (norm == 0)
            {
              for (unsigned int i = 0; i < grid->n_nodes(); ++i)
                solution[i][d] = previous[i][d] = 0;
              continue;
            }
          SolverControl control(parameters.max_iterations,
                                parameters.tolerance * norm,
                                false,
                                false);
          SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
          try
            {
              cg.solve(ConstrainedMatrix(trilinos->matrix, fixed),
                       x,
                       b,
                       trilinos->preconditioner);
            }
          catch (const SolverControl::NoConvergence &)
            {
              throw SolverError(
                internal::no_convergence(what,
                                         control.last_value() / norm,
                                         control.last_step(),
                                         parameters.tolerance));
            }
          iterations += control.last_step();
          residual = std::max(residual, control.last_value() / norm);
          for (unsigned int i = 0; i < n_owned; ++i)
            solution[i][d] = x[grid->global_node(i)];
        }
      internal::conserve_momentum(rhs,
                                  lumped_mass,
                                  constrained,
                                  grid->n_owned_nodes(),
                                  grid->get_communicator(),
                                  solution);
      for (unsigned int i = 0; i < grid->n_owned_nodes(); ++i)
        previous[i] = solution[i];
      // The owners solved for their nodes; the ghost copies follow.
      if (Utilities::MPI::n_mpi_processes(grid->get_communicator()) > 1)
        {
          grid->update_ghosts(&solution[0][0], dim);
          previous = solution;
        }
    }



    template <int dim>
    void
    Consistent<dim>::project_velocities(NodeFields<dim> &nodes)
    {
      solve(nodes.momentum,
            nodes.mass,
            nodes.velocity,
            previous_velocity,
            "node velocities (eq. 12)");
    }



    template <int dim>
    void
    Consistent<dim>::solve_lagrangian_velocities(NodeFields<dim> &nodes,
                                                 const double     dt)
    {
      const unsigned int          n_nodes = nodes.mass.size();
      std::vector<Tensor<1, dim>> impulse(n_nodes), du(n_nodes);
      for (unsigned int i = 0; i < n_nodes; ++i)
        impulse[i] = dt * (nodes.internal_force[i] + nodes.external_force[i]);
      solve(impulse,
            nodes.mass,
            du,
            previous_increment,
            "Lagrangian velocities (eq. 19)");
      for (unsigned int i = 0; i < n_nodes; ++i)
        nodes.lagrangian_velocity[i] =
          (nodes.mass[i] > 0 ? nodes.velocity[i] + du[i] : Tensor<1, dim>());
      // The next projection (12) starts from u^L: had the particles not
      // moved, the next step's matrix would be this one and its momentum
      // this momentum plus M du, so that u^L would solve it exactly; the
      // motion of one step changes it little (doc/mass_matrix.md).
      previous_velocity = nodes.lagrangian_velocity;
    }



    template <int dim>
    double
    Consistent<dim>::energy_norm(const std::vector<Tensor<1, dim>> &du,
                                 const std::vector<double> &lumped_mass) const
    {
      (void)lumped_mass;
      if (trilinos->serial)
        {
          const TrilinosObjects &t   = *trilinos;
          double                 sum = 0;
          for (unsigned int k = 0; k < t.active.size(); ++k)
            {
              Tensor<1, dim> row;
              for (unsigned int e = t.compact_offsets[k];
                   e < t.compact_offsets[k + 1];
                   ++e)
                row += t.compact_values[e] * du[t.active[t.compact_columns[e]]];
              sum += du[t.active[k]] * row;
            }
          return sum;
        }
      double                         sum = 0;
      TrilinosWrappers::MPI::Vector &x   = trilinos->x;
      TrilinosWrappers::MPI::Vector &y   = trilinos->b;
      for (unsigned int d = 0; d < dim; ++d)
        {
          for (unsigned int i = 0; i < grid->n_owned_nodes(); ++i)
            x[grid->global_node(i)] = du[i][d];
          x.compress(VectorOperation::insert);
          trilinos->matrix.vmult(y, x);
          sum += x * y;
        }
      return sum;
    }



    template <int dim>
    double
    Consistent<dim>::entry(const unsigned int     i,
                           const unsigned int     j,
                           const NodeFields<dim> &nodes) const
    {
      (void)nodes;
      if (trilinos->serial)
        {
          // Massless nodes: identity rows.
          const TrilinosObjects &t = *trilinos;
          const unsigned int     k = t.compact[i], column = t.compact[j];
          if (k == numbers::invalid_unsigned_int ||
              column == numbers::invalid_unsigned_int)
            return i == j ? 1.0 : 0.0;
          for (unsigned int e = t.compact_offsets[k];
               e < t.compact_offsets[k + 1];
               ++e)
            if (t.compact_columns[e] == column)
              return t.compact_values[e];
          return 0;
        }
      return trilinos->matrix.el(i, j);
    }



    template <int dim>
    std::string
    Consistent<dim>::description() const
    {
      return parameters.lump_small_nodes ?
               "consistent mass (small nodes lumped)" :
               "consistent mass";
    }



    template <int dim>
    void
    Consistent<dim>::save_node_state(const unsigned int i,
                                     std::vector<char> &bytes) const
    {
      const Tensor<1, dim> values[2] = {i < previous_velocity.size() ?
                                          previous_velocity[i] :
                                          Tensor<1, dim>(),
                                        i < previous_increment.size() ?
                                          previous_increment[i] :
                                          Tensor<1, dim>()};
      const char *begin = reinterpret_cast<const char *>(values);
      bytes.insert(bytes.end(), begin, begin + sizeof(values));
    }



    template <int dim>
    void
    Consistent<dim>::load_node_states(const std::vector<char> &states)
    {
      const std::size_t  size    = node_state_size();
      const unsigned int n_nodes = states.size() / size;
      previous_velocity.resize(n_nodes);
      previous_increment.resize(n_nodes);
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          Tensor<1, dim> values[2];
          std::memcpy(values, states.data() + i * size, size);
          previous_velocity[i]  = values[0];
          previous_increment[i] = values[1];
        }
    }



    template class Consistent<1>;
    template class Consistent<2>;
    template class Consistent<3>;

    DCMPM_REGISTER_MASS_MATRIX(
      Consistent,
      "consistent",
      "m_ij = sum_p m_p S_i S_j (eq. 4), assembled every step; the velocity "
      "projection (eq. 12) and the Lagrangian update (eq. 19) solved by CG "
      "(subsection 'Consistent mass')")
  } // namespace MassMatrix



  void
  ConsistentMassParameters::visit(ParameterVisitor &v)
  {
    v.entry("CG tolerance",
            tolerance,
            Patterns::Double(0),
            "CG stops when the residual is below this fraction of "
            "the norm of the right-hand side. The default, 1e-6, changes "
            "the kinetic energy of the radial-disk case by 2e-7 of its "
            "largest value, while halving the time step changes it by "
            "2e-2 (doc/mass_matrix/tolerance_study.sh); momentum is exact "
            "at any tolerance where no velocity condition acts.");
    v.entry("Maximum CG iterations",
            max_iterations,
            Patterns::Integer(1),
            "A solve that has not converged after this many "
            "iterations stops the run with an error.");
    v.selection(
      "Small mass remedy",
      lump_small_nodes,
      {{"lump small nodes", true}, {"none", false}},
      "A particle-built consistent matrix is singular or nearly so at "
      "nodes that few particles see. 'lump small nodes' moves every entry "
      "m_lj coupling such a node l (m_l < Remedy threshold * "
      "max_{N(l)} m_j) to the diagonals m_ll and m_jj: the matrix stays "
      "symmetric and its row sums stay the lumped masses, so momentum "
      "stays exact. 'none' uses the matrix as assembled.");
    v.entry(
      "Remedy threshold",
      remedy_threshold,
      Patterns::Double(0, 1),
      "Mass ratio below which 'lump small nodes' lumps a node. It is larger "
      "than the DCA's 4 %: in 2D the particle-built matrix is too badly "
      "conditioned for a stable explicit step already at nodes with ratios "
      "of 0.05 to 0.2 (doc/mass_matrix.md has the measurements).");
  }
} // namespace dcmpm
