#ifndef dcmpm_loads_boundary_ids_h
#define dcmpm_loads_boundary_ids_h

#include <deal.II/base/tensor.h>

#include <algorithm>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace dcmpm
{
  struct Parameters;
  template <int dim>
  class BackgroundGrid;

  namespace Loads
  {
    /**
     * The entry "Boundary ids" of the loads on boundary faces, declared and
     * checked once: declare it in the entered subsection @p prm with the
     * help text @p text.
     */
    void
    declare_boundary_ids(dealii::ParameterHandler &prm,
                         const std::string        &text);

    /// Read it; an empty list is refused, naming @p subsection.
    std::vector<unsigned int>
    read_boundary_ids(dealii::ParameterHandler &prm,
                      const std::string        &subsection);

    /**
     * Refuse an id of @p ids that the mesh lacks, and, where @p role is not
     * empty, an id that also has a condition in `Boundary conditions/
     * Velocity conditions` ("Boundary id 3 has a prescribed velocity and a
     * condition in ...": @p role is "has a prescribed velocity").
     */
    template <int dim>
    void
    check_boundary_ids(const BackgroundGrid<dim>       &grid,
                       const Parameters                &parameters,
                       const std::vector<unsigned int> &ids,
                       const std::string               &subsection,
                       const std::string               &role = "");

    /// The ids as "0, 2".
    std::string
    format_boundary_ids(const std::vector<unsigned int> &ids);

    /**
     * The nodes of the faces with the boundary ids @p ids, in the owned and
     * ghost cells (so that every node of an owned cell sees all the faces
     * around it), each once, in increasing order, with its lumped face
     * area A_i = int S_i dA (2 pi r dA where @p axisymmetric) and its unit
     * normal n_i, the direction of int S_i n dA (at a corner the weighted
     * bisector).
     */
    template <int dim>
    struct BoundaryNodes
    {
      std::vector<unsigned int>           nodes;
      std::vector<double>                 areas;
      std::vector<dealii::Tensor<1, dim>> normals;
    };

    template <int dim>
    BoundaryNodes<dim>
    boundary_nodes(const BackgroundGrid<dim>       &grid,
                   const std::vector<unsigned int> &ids,
                   const bool                       axisymmetric);

    /// Whether @p id is one of @p ids.
    inline bool
    contains(const std::vector<unsigned int> &ids, const unsigned int id)
    {
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    }
  } // namespace Loads
} // namespace dcmpm

#endif
