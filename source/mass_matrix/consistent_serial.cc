// MassMatrix::Consistent on one process: the CG of all velocity components
// in one loop on the compact matrix of the nodes with mass (built by
// Consistent::assemble(), consistent.cc).

#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/grid/background_grid.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "consistent_objects.h"

namespace dcmpm
{
  namespace MassMatrix
  {
    template <int dim>
    void
    Consistent<dim>::solve_serial(const std::vector<Tensor<1, dim>> &rhs,
                                  const std::vector<double>   &lumped_mass,
                                  std::vector<Tensor<1, dim>> &solution,
                                  std::vector<Tensor<1, dim>> &previous,
                                  const char                  *what)
    {
      // The CG of deal.II's SolverCG (the same start, updates, and stopping
      // test on the unpreconditioned residual), run for the dim components
      // side by side: each has its own scalars and stops on its own, the
      // matrix is read once per iteration for all of them.
      const TrilinosObjects           &t       = *trilinos;
      const unsigned int               n       = t.active.size();
      const std::vector<unsigned int> &offsets = t.compact_offsets;
      const std::vector<unsigned int> &columns = t.compact_columns;
      const std::vector<double>       &values  = t.compact_values;
      const std::vector<double>       &inverse = t.inverse_mass;
      std::vector<Tensor<1, dim>> &x = t.x_serial, &b = t.b_serial, &r = t.r,
                                  &p = t.p, &q = t.q;
      for (auto *v : {&x, &b, &r, &p, &q})
        v->resize(n);

      // The components a velocity condition fixes stay zero in every
      // vector, so that their rows and columns act as the identity's.
      std::vector<std::pair<unsigned int, unsigned int>> fixed;
      Tensor<1, dim>                                     b_norm, rho, target;
      for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int i = t.active[k];
          for (unsigned int d = 0; d < dim; ++d)
            if (constrained[i] & (1u << d))
              {
                fixed.emplace_back(k, d);
                b[k][d] = x[k][d] = 0;
              }
            else
              {
                b[k][d] = rhs[i][d];
                // Warm start as in the parallel path.
                x[k][d] =
                  previous[i][d] != 0 ? previous[i][d] : rhs[i][d] * inverse[k];
                b_norm[d] += b[k][d] * b[k][d];
              }
        }
      // q = M v on the free unknowns; returns v . q per component (v is
      // zero at the fixed ones). The loops are fused so that an iteration
      // makes three passes over the unknowns: this is memory-bound.
      const auto multiply = [&](const std::vector<Tensor<1, dim>> &v) {
        Tensor<1, dim> v_dot_q;
        for (unsigned int k = 0; k < n; ++k)
          {
            Tensor<1, dim> sum;
            for (unsigned int e = offsets[k]; e < offsets[k + 1]; ++e)
              sum += values[e] * v[columns[e]];
            q[k] = sum;
            v_dot_q += schur_product(v[k], sum);
          }
        for (const auto &[k, d] : fixed)
          q[k][d] = 0;
        return v_dot_q;
      };
      multiply(x);
      Tensor<1, dim> r_norm;
      for (unsigned int k = 0; k < n; ++k)
        {
          r[k] = b[k] - q[k];
          p[k] = inverse[k] * r[k];
          r_norm += schur_product(r[k], r[k]);
          rho += schur_product(r[k], p[k]);
        }
      std::array<bool, dim>         active;
      std::array<unsigned int, dim> steps{};
      for (unsigned int d = 0; d < dim; ++d)
        {
          b_norm[d] = std::sqrt(b_norm[d]);
          target[d] = parameters.tolerance * b_norm[d];
          active[d] = b_norm[d] > 0 && std::sqrt(r_norm[d]) > target[d];
        }
      while (std::any_of(active.begin(), active.end(), [](const bool a) {
        return a;
      }))
        {
          for (unsigned int d = 0; d < dim; ++d)
            if (active[d] && steps[d] >= parameters.max_iterations)
              {
                throw SolverError(
                  internal::no_convergence(what,
                                           std::sqrt(r_norm[d]) / b_norm[d],
                                           steps[d],
                                           parameters.tolerance));
              }
          const Tensor<1, dim> pq = multiply(p);
          // A component that has stopped keeps its x and r (alpha = 0).
          Tensor<1, dim> alpha, rho_new, beta;
          for (unsigned int d = 0; d < dim; ++d)
            alpha[d] = active[d] ? rho[d] / pq[d] : 0.0;
          r_norm = Tensor<1, dim>();
          for (unsigned int k = 0; k < n; ++k)
            {
              x[k] += schur_product(alpha, p[k]);
              r[k] -= schur_product(alpha, q[k]);
              r_norm += schur_product(r[k], r[k]);
              rho_new += inverse[k] * schur_product(r[k], r[k]);
            }
          for (unsigned int d = 0; d < dim; ++d)
            if (active[d])
              {
                ++steps[d];
                active[d] = std::sqrt(r_norm[d]) > target[d];
                beta[d]   = rho_new[d] / rho[d];
                rho[d]    = rho_new[d];
              }
          // p = M_L^{-1} r + beta p
          for (unsigned int k = 0; k < n; ++k)
            p[k] = inverse[k] * r[k] + schur_product(beta, p[k]);
        }
      for (unsigned int d = 0; d < dim; ++d)
        {
          iterations += steps[d];
          if (b_norm[d] > 0)
            residual = std::max(residual, std::sqrt(r_norm[d]) / b_norm[d]);
        }
      for (auto &v : solution)
        v = Tensor<1, dim>();
      for (unsigned int k = 0; k < n; ++k)
        solution[t.active[k]] = x[k];
      internal::conserve_momentum(rhs,
                                  lumped_mass,
                                  constrained,
                                  solution.size(),
                                  grid->get_communicator(),
                                  solution);
      previous = solution;
    }



    template void
    Consistent<1>::solve_serial(const std::vector<Tensor<1, 1>> &,
                                const std::vector<double> &,
                                std::vector<Tensor<1, 1>> &,
                                std::vector<Tensor<1, 1>> &,
                                const char *);
    template void
    Consistent<2>::solve_serial(const std::vector<Tensor<1, 2>> &,
                                const std::vector<double> &,
                                std::vector<Tensor<1, 2>> &,
                                std::vector<Tensor<1, 2>> &,
                                const char *);
    template void
    Consistent<3>::solve_serial(const std::vector<Tensor<1, 3>> &,
                                const std::vector<double> &,
                                std::vector<Tensor<1, 3>> &,
                                std::vector<Tensor<1, 3>> &,
                                const char *);
  } // namespace MassMatrix
} // namespace dcmpm
