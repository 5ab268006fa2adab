#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/grid/boundary_faces.h>
#include <dcmpm/loads/boundary_ids.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/tria.h>

#include <map>

namespace dcmpm
{
  namespace Loads
  {
    void
    declare_boundary_ids(dealii::ParameterHandler &prm, const std::string &text)
    {
      prm.declare_entry("Boundary ids",
                        "",
                        dealii::Patterns::List(
                          dealii::Patterns::Integer(0, 255)),
                        text);
    }



    std::vector<unsigned int>
    read_boundary_ids(dealii::ParameterHandler &prm,
                      const std::string        &subsection)
    {
      std::vector<unsigned int> ids;
      for (const std::string &id :
           dealii::Utilities::split_string_list(prm.get("Boundary ids")))
        ids.push_back(dealii::Utilities::string_to_int(id));
      DCMPM_CHECK_INPUT(!ids.empty(),
                        subsection << "/Boundary ids is empty: name the "
                                      "boundary ids it acts on.");
      return ids;
    }



    template <int dim>
    void
    check_boundary_ids(const BackgroundGrid<dim>       &grid,
                       const Parameters                &parameters,
                       const std::vector<unsigned int> &ids,
                       const std::string               &subsection,
                       const std::string               &role)
    {
      const std::vector<dealii::types::boundary_id> mesh_ids =
        grid.get_triangulation().get_boundary_ids();
      for (const unsigned int id : ids)
        {
          DCMPM_CHECK_INPUT(std::find(mesh_ids.begin(), mesh_ids.end(), id) !=
                              mesh_ids.end(),
                            subsection
                              << "/Boundary ids: boundary id " << id
                              << " does not occur on the mesh (its boundary "
                                 "ids: "
                              << format_boundary_ids(
                                   std::vector<unsigned int>(mesh_ids.begin(),
                                                             mesh_ids.end()))
                              << ").");
          if (role.empty())
            continue;
          const auto condition = parameters.boundary.conditions.find(id);
          DCMPM_CHECK_INPUT(condition == parameters.boundary.conditions.end() ||
                              condition->second == BoundaryType::free,
                            "Boundary id "
                              << id << " " << role
                              << " and a condition in 'Boundary "
                                 "conditions/Velocity conditions': give it "
                                 "one of them.");
        }
    }



    std::string
    format_boundary_ids(const std::vector<unsigned int> &ids)
    {
      std::string text;
      for (const unsigned int id : ids)
        text += (text.empty() ? "" : ", ") + std::to_string(id);
      return text;
    }



    template <int dim>
    BoundaryNodes<dim>
    boundary_nodes(const BackgroundGrid<dim>       &grid,
                   const std::vector<unsigned int> &ids,
                   const bool                       axisymmetric)
    {
      BoundaryFaces<dim> faces(grid, 2);
      std::map<unsigned int, std::pair<double, dealii::Tensor<1, dim>>> sums;
      for (const BoundaryFace<dim> &face : faces.faces())
        if (contains(ids, face.boundary_id))
          {
            faces.reinit(face);
            const auto &cell_nodes = grid.cell_nodes(face.cell);
            for (unsigned int q = 0; q < faces.n_quadrature_points(); ++q)
              {
                const double weight =
                  faces.JxW(q) *
                  (axisymmetric ?
                     2 * dealii::numbers::PI * faces.quadrature_point(q)[0] :
                     1.0);
                for (unsigned int i = 0; i < cell_nodes.size(); ++i)
                  {
                    const double w = faces.shape_value(i, q) * weight;
                    if (w == 0)
                      continue;
                    auto &sum = sums[cell_nodes[i]];
                    sum.first += w;
                    sum.second += w * faces.normal_vector(q);
                  }
              }
          }
      BoundaryNodes<dim> result;
      for (const auto &[node, sum] : sums)
        if (sum.first > 0)
          {
            result.nodes.push_back(node);
            result.areas.push_back(sum.first);
            result.normals.push_back(sum.second / sum.second.norm());
          }
      return result;
    }



    template void
    check_boundary_ids<1>(const BackgroundGrid<1> &,
                          const Parameters &,
                          const std::vector<unsigned int> &,
                          const std::string &,
                          const std::string &);
    template void
    check_boundary_ids<2>(const BackgroundGrid<2> &,
                          const Parameters &,
                          const std::vector<unsigned int> &,
                          const std::string &,
                          const std::string &);
    template void
    check_boundary_ids<3>(const BackgroundGrid<3> &,
                          const Parameters &,
                          const std::vector<unsigned int> &,
                          const std::string &,
                          const std::string &);
    template BoundaryNodes<1>
    boundary_nodes<1>(const BackgroundGrid<1> &,
                      const std::vector<unsigned int> &,
                      const bool);
    template BoundaryNodes<2>
    boundary_nodes<2>(const BackgroundGrid<2> &,
                      const std::vector<unsigned int> &,
                      const bool);
    template BoundaryNodes<3>
    boundary_nodes<3>(const BackgroundGrid<3> &,
                      const std::vector<unsigned int> &,
                      const bool);
  } // namespace Loads
} // namespace dcmpm
