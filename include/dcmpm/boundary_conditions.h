#ifndef dcmpm_boundary_conditions_h
#define dcmpm_boundary_conditions_h

#include <dcmpm/parameters.h>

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
