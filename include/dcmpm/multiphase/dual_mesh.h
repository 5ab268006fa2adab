#ifndef dcmpm_multiphase_dual_mesh_h
#define dcmpm_multiphase_dual_mesh_h

#include <dcmpm/grid/background_grid.h>

#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <array>
#include <vector>

namespace dcmpm
{
  namespace Multiphase
  {
    /**
     * The node-centred control volumes of the Q1 mesh (the median dual mesh)
     * on which an Eulerian phase lives: a finite volume per node, its faces
     * between neighbouring nodes and on the boundary.
     *
     * - volume(i) = V_i, the integral of the node's shape function S_i (the
     *   paper's eq. 17), by the 2^dim-point Gauss rule on each cell (exact
     *   for Q1 on any mesh of parallelograms, where it equals the median
     *   dual's volume; on other meshes the two differ by O(dx^2), which the
     *   paper neglects);
     * - one face per pair of nodes joined by a cell edge, with its area
     *   vector pointing from the first node to the second: the sum over
     *   the cells at the edge of the piece of the median dual inside each
     *   (in 2D the segment from the edge's midpoint to the cell's centroid,
     *   in 3D the quadrilateral of the edge's midpoint, the centres of the
     *   two faces at the edge and the cell's centre; in 1D the point
     *   between the two nodes, area 1);
     * - one boundary face per node and boundary face of a cell, with the
     *   outward area vector of the part of the cell face nearest the node
     *   (the face's area vector divided among its vertices).
     *
     * For every node, the area vectors of its faces (taken outward) and of
     * its boundary faces sum to zero up to round-off, so a uniform state is
     * kept exactly (tests/multiphase/sod_shock_tube checks this too).
     *
     * Only locally owned cells contribute: on several processes the faces
     * of a node are split between the processes that own its cells, and
     * fluxes summed into the nodes must be added over the processes
     * (BackgroundGrid::sum_over_processes()), as P2G sums are.
     */
    template <int dim>
    class DualMesh
    {
    public:
      /// A face between nodes @p first and @p second (local numbers).
      struct Face
      {
        unsigned int   first;
        unsigned int   second;
        Tensor<1, dim> area;
      };

      /// A boundary face of node @p node on boundary @p boundary_id.
      struct BoundaryFace
      {
        unsigned int       node;
        types::boundary_id boundary_id;
        Tensor<1, dim>     area;
      };

      /// Build the control volumes of @p grid's locally owned cells.
      explicit DualMesh(const BackgroundGrid<dim> &grid);

      /// V_i of local node @p i (summed over processes).
      double
      volume(const unsigned int i) const
      {
        return volumes[i];
      }

      /// The interior faces of the locally owned cells.
      const std::vector<Face> &
      faces() const
      {
        return faces_;
      }

      /// The boundary faces of the locally owned cells.
      const std::vector<BoundaryFace> &
      boundary_faces() const
      {
        return boundary_faces_;
      }

    private:
      std::vector<double>       volumes;
      std::vector<Face>         faces_;
      std::vector<BoundaryFace> boundary_faces_;
    };
  } // namespace Multiphase
} // namespace dcmpm

#endif
