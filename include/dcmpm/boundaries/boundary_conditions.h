#ifndef dcmpm_boundaries_boundary_conditions_h
#define dcmpm_boundaries_boundary_conditions_h

#include <dcmpm/base/parameters.h>

#include <deal.II/base/tensor.h>

#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;

  /**
   * Velocity conditions at the nodes of boundary faces, per boundary id:
   * 'fixed' zeroes the node velocity, 'slip' its component along the
   * boundary normal. Normals come from deal.II's FEFaceValues (MappingQ1) at
   * the face centres. At a node shared by slip faces whose normals differ by
   * more than 30 degrees (a corner) each direction is constrained; nearly
   * parallel normals (a curved boundary) are averaged into one.
   */
  template <int dim>
  class BoundaryConditions
  {
  public:
    BoundaryConditions(const BackgroundGrid<dim> &grid,
                       const BoundaryParameters  &parameters);

    /// Impose the conditions on node velocities (or momenta).
    void
    apply(std::vector<Tensor<1, dim>> &velocity) const;

    /// Nodes with all components fixed.
    const std::vector<unsigned int> &
    get_fixed_nodes() const
    {
      return fixed_nodes;
    }

    /**
     * For each node, bit d is set when velocity component d is zero by a
     * condition: all components of fixed nodes, component d of slip nodes
     * whose normal is the d-th axis. The consistent mass solve eliminates
     * these components inside the linear system; slip conditions with other
     * normals are imposed after the solve by apply().
     */
    std::vector<unsigned char>
    constrained_components(const unsigned int n_nodes) const;

    /// Number of nodes with at least one constrained normal direction.
    unsigned int
    n_slip_nodes() const
    {
      return slip_nodes.size();
    }

  private:
    std::vector<unsigned int>   fixed_nodes;
    std::vector<unsigned int>   slip_nodes;
    std::vector<unsigned int>   normal_offsets;
    std::vector<Tensor<1, dim>> normals;
  };
} // namespace dcmpm

#endif
