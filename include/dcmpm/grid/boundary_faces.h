#ifndef dcmpm_grid_boundary_faces_h
#define dcmpm_grid_boundary_faces_h

#include <dcmpm/grid/background_grid.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <array>
#include <memory>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  /**
   * One face of the background mesh on its boundary, as the boundary
   * conditions and boundary loads see it.
   */
  template <int dim>
  struct BoundaryFace
  {
    /// The active index of the cell the face belongs to.
    unsigned int cell;
    /// The face's number within that cell (deal.II's numbering).
    unsigned int face;
    /// The face's boundary id.
    types::boundary_id boundary_id;
    /// Whether this process owns the cell: loads are added on owned cells
    /// only (the node exchange sums them), conditions on every cell.
    bool locally_owned;
    /// The grid nodes at the face's vertices.
    std::array<unsigned int, GeometryInfo<dim>::vertices_per_face> nodes;
    /// The face's centre.
    Point<dim> center;
    /// The diameter of the cell, the scale for geometric tolerances.
    double cell_diameter;
  };



  /**
   * The faces of the background mesh on its boundary in the cells this
   * process computes (owned and ghost cells), and integration over them with
   * the Q1 functions: Gauss points on the face, their weights times the
   * face's measure, the outward normal and the values of the cell's Q1
   * functions (numbered as BackgroundGrid::cell_nodes()).
   *
   * Build it again after the mesh changes (refinement, repartitioning).
   */
  template <int dim>
  class BoundaryFaces
  {
  public:
    /**
     * Collect the boundary faces of @p grid, with a face quadrature of
     * @p n_points_1d Gauss points per direction for reinit().
     */
    BoundaryFaces(const BackgroundGrid<dim> &grid,
                  const unsigned int         n_points_1d = 1);

    ~BoundaryFaces();

    /// The boundary faces of owned and ghost cells, in the order of the
    /// active cells and their faces.
    const std::vector<BoundaryFace<dim>> &
    faces() const
    {
      return faces_;
    }

    /// Evaluate the face quadrature on @p face.
    void
    reinit(const BoundaryFace<dim> &face);

    /// The number of quadrature points on a face.
    unsigned int
    n_quadrature_points() const;

    /// The quadrature weight times the face's measure at point @p q.
    double
    JxW(const unsigned int q) const;

    /// The position of point @p q.
    Point<dim>
    quadrature_point(const unsigned int q) const;

    /// The outward unit normal at point @p q.
    Tensor<1, dim>
    normal_vector(const unsigned int q) const;

    /// The Q1 function of cell node @p i at point @p q.
    double
    shape_value(const unsigned int i, const unsigned int q) const;

  private:
    std::vector<BoundaryFace<dim>> faces_;
    struct DealIIObjects;
    std::unique_ptr<DealIIObjects> deal;
  };
} // namespace dcmpm

#endif
