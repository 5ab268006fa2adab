#ifndef dcmpm_grid_shape_functions_h
#define dcmpm_grid_shape_functions_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

namespace dcmpm
{
  using namespace dealii;

  /**
   * The Q1 (multilinear) basis of deal.II's FE_Q<dim>(1) on the reference
   * cell [0,1]^dim, written out as the tensor product of the two linear
   * polynomials 1 - xi and xi.
   *
   * Shape function i belongs to vertex i in deal.II's numbering, so bit d of
   * i says whether the function is xi_d or 1 - xi_d in direction d; the
   * unit test tests/unit/q1_shape_functions checks that these values and
   * gradients are exactly FE_Q<dim>(1)::shape_value() and shape_grad() and
   * that the node numbering matches the DoFHandler. We evaluate them here
   * instead of through the virtual FiniteElement interface because P2G and
   * G2P call this once per particle per step: written out, the compiler
   * keeps all 2^dim values in registers.
   */
  template <int dim>
  struct Q1
  {
    /// Number of nodes (vertices) of a cell.
    static constexpr unsigned int n_nodes = 1u << dim;

    /**
     * Values @p values[i] and reference-cell gradients @p gradients[i] of
     * all shape functions at the reference point @p xi.
     */
    static inline void
    evaluate(const Point<dim> &xi, double *values, Tensor<1, dim> *gradients)
    {
      double linear[dim][2];
      for (unsigned int d = 0; d < dim; ++d)
        {
          linear[d][0] = 1.0 - xi[d];
          linear[d][1] = xi[d];
        }
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          double value = 1.0;
          for (unsigned int d = 0; d < dim; ++d)
            value *= linear[d][(i >> d) & 1u];
          values[i] = value;
          for (unsigned int d = 0; d < dim; ++d)
            {
              double derivative = ((i >> d) & 1u) ? 1.0 : -1.0;
              for (unsigned int e = 0; e < dim; ++e)
                if (e != d)
                  derivative *= linear[e][(i >> e) & 1u];
              gradients[i][d] = derivative;
            }
        }
    }

    /// Values only.
    static inline void
    evaluate_values(const Point<dim> &xi, double *values)
    {
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          double value = 1.0;
          for (unsigned int d = 0; d < dim; ++d)
            value *= ((i >> d) & 1u) ? xi[d] : 1.0 - xi[d];
          values[i] = value;
        }
    }
  };
} // namespace dcmpm

#endif
