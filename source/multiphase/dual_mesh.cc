#include <dcmpm/grid/shape_functions.h>
#include <dcmpm/multiphase/dual_mesh.h>

#include <deal.II/base/geometry_info.h>

#include <deal.II/grid/tria.h>

#include <cmath>
#include <map>

namespace dcmpm
{
  namespace Multiphase
  {
    namespace
    {
      /// The cross product in 3D (the area vectors of 3D face pieces).
      Tensor<1, 3>
      cross(const Tensor<1, 3> &a, const Tensor<1, 3> &b)
      {
        Tensor<1, 3> c;
        c[0] = a[1] * b[2] - a[2] * b[1];
        c[1] = a[2] * b[0] - a[0] * b[2];
        c[2] = a[0] * b[1] - a[1] * b[0];
        return c;
      }

      /**
       * The area vector of the median dual's piece inside a cell for the
       * edge between vertices @p a and @p b (differing in bit @p d), up to
       * its sign; @p x holds the cell's vertices.
       */
      template <int dim>
      Tensor<1, dim>
      piece_area(const std::array<Point<dim>, Q1<dim>::n_nodes> &x,
                 const unsigned int                              a,
                 const unsigned int                              b,
                 const unsigned int                              d)
      {
        Tensor<1, dim> area;
        if constexpr (dim == 1)
          {
            (void)x;
            (void)a;
            (void)b;
            (void)d;
            area[0] = 1;
          }
        else
          {
            Point<dim> centre;
            for (const auto &v : x)
              centre += v / static_cast<double>(x.size());
            const Point<dim> midpoint = (x[a] + x[b]) / 2.;
            if constexpr (dim == 2)
              {
                const Tensor<1, 2> t = centre - midpoint;
                area[0]              = t[1];
                area[1]              = -t[0];
              }
            else
              {
                // The centres of the two cell faces at the edge: in each,
                // one of the other two coordinates keeps a's value.
                std::array<Point<3>, 2> face_centre;
                unsigned int            k = 0;
                for (unsigned int e = 0; e < 3; ++e)
                  if (e != d)
                    {
                      for (unsigned int v = 0; v < 8; ++v)
                        if (((v >> e) & 1u) == ((a >> e) & 1u))
                          face_centre[k] += x[v] / 4.;
                      ++k;
                    }
                // A quadrilateral's area vector is half the cross product
                // of its diagonals.
                area = 0.5 * cross(centre - midpoint,
                                   face_centre[1] - face_centre[0]);
              }
          }
        // Oriented from a to b.
        if (area * (x[b] - x[a]) < 0)
          area = -area;
        return area;
      }
    } // namespace



    template <int dim>
    DualMesh<dim>::DualMesh(const BackgroundGrid<dim> &grid)
      // V_i = int S_i.
      : volumes(grid.node_volumes())
    {
      constexpr unsigned int n = Q1<dim>::n_nodes;

      std::map<std::pair<unsigned int, unsigned int>, unsigned int> face_of;
      for (const auto &cell : grid.get_triangulation().active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          const unsigned int        c     = cell->active_cell_index();
          const auto               &nodes = grid.cell_nodes(c);
          std::array<Point<dim>, n> x;
          for (unsigned int v = 0; v < n; ++v)
            x[v] = cell->vertex(v);

          // The edges: vertex pairs that differ in one bit.
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int d = 0; d < dim; ++d)
              if (((a >> d) & 1u) == 0)
                {
                  const unsigned int b    = a | (1u << d);
                  Tensor<1, dim>     area = piece_area<dim>(x, a, b, d);
                  unsigned int       i = nodes[a], j = nodes[b];
                  if (i > j)
                    {
                      std::swap(i, j);
                      area = -area;
                    }
                  const auto found =
                    face_of.emplace(std::make_pair(i, j), faces_.size());
                  if (found.second)
                    faces_.push_back({i, j, area});
                  else
                    faces_[found.first->second].area += area;
                }

          // Boundary faces, divided equally among their vertices.
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                constexpr unsigned int per_face =
                  GeometryInfo<dim>::vertices_per_face;
                Tensor<1, dim> area;
                if constexpr (dim == 1)
                  area[0] = (f == 0 ? -1 : 1);
                else
                  {
                    std::array<Point<dim>, per_face> y;
                    for (unsigned int v = 0; v < per_face; ++v)
                      y[v] = x[GeometryInfo<dim>::face_to_cell_vertices(f, v)];
                    if constexpr (dim == 2)
                      {
                        const Tensor<1, 2> t = y[1] - y[0];
                        area[0]              = t[1];
                        area[1]              = -t[0];
                      }
                    else
                      area = 0.5 * cross(y[3] - y[0], y[2] - y[1]);
                    // Outward: away from the cell's centre.
                    Point<dim> centre;
                    for (const auto &v : x)
                      centre += v / static_cast<double>(n);
                    if (area * (y[0] - centre) < 0)
                      area = -area;
                  }
                for (unsigned int v = 0; v < per_face; ++v)
                  boundary_faces_.push_back(
                    {nodes[GeometryInfo<dim>::face_to_cell_vertices(f, v)],
                     cell->face(f)->boundary_id(),
                     area / static_cast<double>(per_face)});
              }
        }
    }



    template class DualMesh<1>;
    template class DualMesh<2>;
    template class DualMesh<3>;
  } // namespace Multiphase
} // namespace dcmpm
