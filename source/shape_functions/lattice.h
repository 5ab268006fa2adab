#ifndef dcmpm_shape_functions_lattice_h
#define dcmpm_shape_functions_lattice_h

// Private to source/shape_functions: the structured view of a uniform box
// mesh that the shape functions reaching beyond a particle's cell (GIMP,
// B-splines) need, and the tensor product of their 1D factors.

#include <deal.II/base/exceptions.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;

  namespace ShapeFunctions
  {
    /**
     * The nodes of a mesh of equal axis-aligned cells filling a box, by
     * their lattice index: node (k_0, ..., k_{dim-1}) sits at origin + sum_d
     * k_d h_d e_d. On several processes every process knows the whole
     * lattice's extent and the local numbers of the nodes it stores (the
     * owned and ghost nodes; the others are invalid).
     */
    template <int dim>
    class Lattice
    {
    public:
      /**
       * Build the lattice of @p grid; throws InputError naming @p who (the
       * shape functions) if the mesh is not a box of equal axis-aligned
       * cells, or has fewer than @p min_cells cells in a direction.
       */
      void
      build(const BackgroundGrid<dim> &grid,
            const std::string         &who,
            const unsigned int         min_cells);

      /// The local number of the node with lattice index @p k, or
      /// numbers::invalid_unsigned_int if this process does not store it.
      unsigned int
      node(const std::array<unsigned int, dim> &k) const
      {
        unsigned int flat = 0;
        for (int d = dim - 1; d >= 0; --d)
          flat = flat * (n_cells[d] + 1) + k[d];
        return nodes[flat];
      }

      /// The lower corner of the box.
      Point<dim> origin;
      /// The cell size per direction.
      Tensor<1, dim> h;
      /// 1 / h per direction.
      Tensor<1, dim> inverse_h;
      /// The number of cells per direction.
      std::array<unsigned int, dim> n_cells;

    private:
      std::vector<unsigned int> nodes;
    };



    /**
     * The tensor product of 1D factors with @p n nodes per direction: for
     * direction d, the lattice index @p first[d] of the first node, the
     * values @p value[d][k] and the derivatives with respect to the lattice
     * coordinate @p derivative[d][k]. Writes n^dim node numbers, values and
     * real-space gradients (the derivatives times 1/h). A node this process
     * does not store is an internal error (the ghost layer of one cell holds
     * every node of a support that reaches one cell beyond the particle's).
     */
    template <int dim, unsigned int n>
    inline void
    tensor_product(const Lattice<dim>                  &lattice,
                   const std::array<unsigned int, dim> &first,
                   const double (&value)[dim][n],
                   const double (&derivative)[dim][n],
                   unsigned int   *nodes,
                   double         *values,
                   Tensor<1, dim> *gradients)
    {
      constexpr unsigned int n_total = dim == 1 ? n :
                                       dim == 2 ? n * n :
                                                  n * n * n;
      for (unsigned int k = 0; k < n_total; ++k)
        {
          std::array<unsigned int, dim> index;
          unsigned int                  local[dim];
          unsigned int                  rest = k;
          for (unsigned int d = 0; d < dim; ++d)
            {
              local[d] = rest % n;
              rest /= n;
              index[d] = first[d] + local[d];
            }
          double v = 1;
          for (unsigned int d = 0; d < dim; ++d)
            v *= value[d][local[d]];
          for (unsigned int d = 0; d < dim; ++d)
            {
              double g = derivative[d][local[d]] * lattice.inverse_h[d];
              for (unsigned int e = 0; e < dim; ++e)
                if (e != d)
                  g *= value[e][local[e]];
              gradients[k][d] = g;
            }
          values[k] = v;
          nodes[k]  = lattice.node(index);
          AssertThrow(nodes[k] != numbers::invalid_unsigned_int || v == 0,
                      ExcMessage("A particle's support reaches a node that "
                                 "this process does not store."));
        }
      // A node beyond this process's ghost layer carries a zero weight
      // (checked above): any stored node of the list stands in for it.
      unsigned int stored = numbers::invalid_unsigned_int;
      for (unsigned int k = 0; k < n_total; ++k)
        if (nodes[k] != numbers::invalid_unsigned_int)
          stored = nodes[k];
      for (unsigned int k = 0; k < n_total; ++k)
        if (nodes[k] == numbers::invalid_unsigned_int)
          nodes[k] = stored;
    }
  } // namespace ShapeFunctions
} // namespace dcmpm

#endif
