#include <dcmpm/base/exceptions.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>

#include <algorithm>
#include <vector>

#include "lattice.h"

namespace dcmpm
{
  namespace ShapeFunctions
  {
    namespace
    {
      /**
       * The 1D B-spline basis of degree p on n cells whose function k
       * belongs to node k (k = 0 ... n), in cell units. In the interior
       * these are the uniform B-splines centred on the nodes (Steffen,
       * Kirby and Berzins 2008): support [k - (p+1)/2, k + (p+1)/2], knots
       * at the cell midpoints for p = 2 and at the nodes for p = 3. At the
       * mesh edges the knot vector is clamped (the end knot repeated p + 1
       * times) and the knots nearest the ends are dropped, so that there
       * are exactly n + 1 functions:
       *   p = 2: 0 0 0, 1.5 2.5 ... n-1.5, n n n;
       *   p = 3: 0 0 0 0, 2 3 ... n-2, n n n n.
       * The modified functions next to an edge keep the partition of unity
       * and linear completeness, and only the edge node's function is
       * non-zero on the edge, so a velocity condition on the edge's nodes
       * holds there exactly.
       */
      class Basis1D
      {
      public:
        void
        build(const unsigned int degree, const unsigned int n_cells)
        {
          p = degree;
          t.assign(p + 1, 0.0);
          if (p == 2)
            for (unsigned int k = 1; k + 1 < n_cells; ++k)
              t.push_back(k + 0.5);
          else
            for (unsigned int k = 2; k + 2 <= n_cells; ++k)
              t.push_back(k);
          t.insert(t.end(), p + 1, double(n_cells));
          n = n_cells;
        }

        /**
         * The p + 1 functions that may be non-zero at @p s (clamped to
         * [0, n]): their first index, values and derivatives d/ds.
         */
        template <unsigned int n_values>
        unsigned int
        evaluate(double s,
                 double (&value)[n_values],
                 double (&derivative)[n_values]) const
        {
          Assert(n_values == p + 1, ExcInternalError());
          s = std::min(std::max(s, 0.0), double(n));
          // The knot span [t_k, t_k+1) holding s; the last non-empty one at
          // the upper end.
          const unsigned int last = t.size() - p - 2;
          unsigned int       k =
            std::upper_bound(t.begin(), t.end(), s) - t.begin() - 1;
          k = std::min(std::max(k, p), last);
          // Cox-de Boor: the degree p - 1 functions first (their values
          // give the derivatives), then degree p.
          double N[n_values] = {1.0}, left[n_values], right[n_values];
          double lower[n_values];
          for (unsigned int j = 1; j <= p; ++j)
            {
              if (j == p)
                std::copy(N, N + p, lower);
              left[j]      = s - t[k + 1 - j];
              right[j]     = t[k + j] - s;
              double saved = 0;
              for (unsigned int r = 0; r < j; ++r)
                {
                  const double temp = N[r] / (right[r + 1] + left[j - r]);
                  N[r]              = saved + right[r + 1] * temp;
                  saved             = left[j - r] * temp;
                }
              N[j] = saved;
            }
          const unsigned int first = k - p;
          for (unsigned int r = 0; r <= p; ++r)
            {
              const unsigned int i = first + r;
              double             d = 0;
              // A repeated knot makes a denominator zero where the lower
              // function vanishes: that term is zero.
              if (r >= 1 && t[i + p] > t[i])
                d += lower[r - 1] / (t[i + p] - t[i]);
              if (r + 1 <= p && t[i + p + 1] > t[i + 1])
                d -= lower[r] / (t[i + p + 1] - t[i + 1]);
              value[r]      = N[r];
              derivative[r] = p * d;
            }
          return first;
        }

      private:
        unsigned int        p = 2, n = 0;
        std::vector<double> t;
      };
    } // namespace



    /**
     * B-spline shape functions of degree @p degree on a uniform box mesh
     * (Steffen, Kirby and Berzins 2008, IJNME 76, 922-948): the tensor
     * products of the 1D functions of Basis1D, (degree + 1)^dim nodes per
     * particle. C^(degree-1) across cell faces, so a particle crossing a
     * face sees no jump in its gradients (the cell-crossing error of the
     * linear functions).
     */
    template <int dim, unsigned int degree>
    class BSpline : public Interface<dim>
    {
    public:
      void
      initialize(const BackgroundGrid<dim> &grid,
                 const Parameters          &parameters) override
      {
        const std::string name =
          degree == 2 ? "quadratic b-spline" : "cubic b-spline";
        DCMPM_CHECK_INPUT(parameters.simulation.geometry !=
                            Geometry::axisymmetric,
                          "Algorithm/Shape functions = "
                            << name
                            << " is not available in axisymmetric runs; use "
                               "'linear'.");
        lattice.build(grid, name, degree);
        for (unsigned int d = 0; d < dim; ++d)
          basis[d].build(degree, lattice.n_cells[d]);
      }

      unsigned int
      n_nodes_per_particle() const override
      {
        return Utilities::pow(degree + 1, dim);
      }

      void
      evaluate(const BackgroundGrid<dim> &,
               const ParticleStore<dim> &particles,
               unsigned int             *nodes,
               double                   *values,
               Tensor<1, dim>           *gradients) const override
      {
        constexpr unsigned int n      = degree + 1;
        const unsigned int     stride = n_nodes_per_particle();
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            double                        value[dim][n], derivative[dim][n];
            std::array<unsigned int, dim> first;
            for (unsigned int d = 0; d < dim; ++d)
              first[d] = basis[d].evaluate((particles.position[p][d] -
                                            lattice.origin[d]) *
                                             lattice.inverse_h[d],
                                           value[d],
                                           derivative[d]);
            tensor_product<dim, n>(lattice,
                                   first,
                                   value,
                                   derivative,
                                   nodes + p * stride,
                                   values + p * stride,
                                   gradients + p * stride);
          }
      }

      std::string
      description() const override
      {
        return degree == 2 ? "quadratic B-splines" : "cubic B-splines";
      }

    private:
      Lattice<dim> lattice;
      Basis1D      basis[dim];
    };

    template <int dim>
    class QuadraticBSpline : public BSpline<dim, 2>
    {};

    template <int dim>
    class CubicBSpline : public BSpline<dim, 3>
    {};

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      QuadraticBSpline,
      "quadratic b-spline",
      "quadratic B-splines centred on the nodes (Steffen, Kirby and Berzins "
      "2008), modified at the mesh edges, 3^dim nodes per particle; on a "
      "uniform box mesh only");
    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      CubicBSpline,
      "cubic b-spline",
      "cubic B-splines centred on the nodes, modified at the mesh edges, "
      "4^dim nodes per particle; on a uniform box mesh only");
  } // namespace ShapeFunctions
} // namespace dcmpm
