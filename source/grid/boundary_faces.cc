#include <dcmpm/grid/boundary_faces.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>

namespace dcmpm
{
  template <int dim>
  struct BoundaryFaces<dim>::DealIIObjects
  {
    DealIIObjects(const unsigned int n_points_1d)
      : face_values(mapping,
                    fe,
                    QGauss<dim - 1>(n_points_1d),
                    update_values | update_JxW_values |
                      update_quadrature_points | update_normal_vectors)
    {}

    MappingQ1<dim>    mapping;
    FE_Q<dim>         fe{1};
    FEFaceValues<dim> face_values;
    /// The cells by active index, for reinit().
    std::vector<typename Triangulation<dim>::active_cell_iterator> cells;
  };



  template <int dim>
  BoundaryFaces<dim>::BoundaryFaces(const BackgroundGrid<dim> &grid,
                                    const unsigned int         n_points_1d)
    : deal(std::make_unique<DealIIObjects>(n_points_1d))
  {
    const Triangulation<dim> &tria = grid.get_triangulation();
    deal->cells.resize(tria.n_active_cells());
    for (const auto &cell : tria.active_cell_iterators())
      {
        deal->cells[cell->active_cell_index()] = cell;
        if (cell->is_artificial() || !cell->at_boundary())
          continue;
        const auto &cell_nodes = grid.cell_nodes(cell->active_cell_index());
        for (const unsigned int f : cell->face_indices())
          {
            if (!cell->face(f)->at_boundary())
              continue;
            BoundaryFace<dim> face;
            face.cell          = cell->active_cell_index();
            face.face          = f;
            face.boundary_id   = cell->face(f)->boundary_id();
            face.locally_owned = cell->is_locally_owned();
            for (unsigned int v = 0; v < GeometryInfo<dim>::vertices_per_face;
                 ++v)
              face.nodes[v] =
                cell_nodes[GeometryInfo<dim>::face_to_cell_vertices(f, v)];
            face.center        = cell->face(f)->center();
            face.cell_diameter = cell->diameter();
            faces_.push_back(face);
          }
      }
  }



  template <int dim>
  BoundaryFaces<dim>::~BoundaryFaces() = default;



  template <int dim>
  void
  BoundaryFaces<dim>::reinit(const BoundaryFace<dim> &face)
  {
    deal->face_values.reinit(deal->cells[face.cell], face.face);
  }



  template <int dim>
  unsigned int
  BoundaryFaces<dim>::n_quadrature_points() const
  {
    return deal->face_values.n_quadrature_points;
  }



  template <int dim>
  double
  BoundaryFaces<dim>::JxW(const unsigned int q) const
  {
    return deal->face_values.JxW(q);
  }



  template <int dim>
  Point<dim>
  BoundaryFaces<dim>::quadrature_point(const unsigned int q) const
  {
    return deal->face_values.quadrature_point(q);
  }



  template <int dim>
  Tensor<1, dim>
  BoundaryFaces<dim>::normal_vector(const unsigned int q) const
  {
    return deal->face_values.normal_vector(q);
  }



  template <int dim>
  double
  BoundaryFaces<dim>::shape_value(const unsigned int i,
                                  const unsigned int q) const
  {
    return deal->face_values.shape_value(i, q);
  }



  template class BoundaryFaces<1>;
  template class BoundaryFaces<2>;
  template class BoundaryFaces<3>;
} // namespace dcmpm
