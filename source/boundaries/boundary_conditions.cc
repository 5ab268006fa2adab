#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/boundaries/boundary_conditions.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/grid/boundary_faces.h>

#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <deal.II/grid/tria.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace dcmpm
{
  template <int dim>
  BoundaryConditions<dim>::BoundaryConditions(
    const BackgroundGrid<dim> &grid,
    const BoundaryParameters  &parameters)
  {
    if (parameters.conditions.empty())
      return;

    // A condition on an id the mesh does not have is a typo, not a no-op.
    const std::vector<types::boundary_id> ids =
      grid.get_triangulation().get_boundary_ids();
    for (const auto &[id, type] : parameters.conditions)
      if (std::find(ids.begin(), ids.end(), id) == ids.end())
        {
          std::ostringstream list;
          for (unsigned int k = 0; k < ids.size(); ++k)
            list << (k > 0 ? ", " : "") << static_cast<unsigned int>(ids[k]);
          throw InputError("Boundary conditions/Velocity conditions: boundary "
                           "id " +
                           std::to_string(id) +
                           " does not occur on the mesh (its boundary ids: " +
                           list.str() + ").");
        }

    BoundaryFaces<dim> boundary(grid);
    std::vector<bool>  is_fixed(grid.n_nodes());
    std::map<unsigned int, std::vector<Tensor<1, dim>>> node_normals;

    // Owned and ghost cells: the conditions must hold at every node this
    // process computes a velocity for.
    for (const BoundaryFace<dim> &face : boundary.faces())
      {
        const auto condition = parameters.conditions.find(face.boundary_id);
        if (condition == parameters.conditions.end() ||
            condition->second == BoundaryType::free)
          continue;
        boundary.reinit(face);
        Tensor<1, dim> normal = boundary.normal_vector(0);
        if (condition->second == BoundaryType::axis)
          {
            DCMPM_CHECK_INPUT(
              std::abs(face.center[0]) <= 1e-8 * face.cell_diameter,
              "Boundary id "
                << condition->first << " is 'axis' but has a face at x = "
                << face.center[0] << ", not on the axis r = x = 0.");
            // Exactly radial, whatever the face's round-off.
            normal    = Tensor<1, dim>();
            normal[0] = 1;
          }
        for (const unsigned int node : face.nodes)
          if (condition->second == BoundaryType::fixed)
            is_fixed[node] = true;
          else
            node_normals[node].push_back(normal);
      }

    for (unsigned int i = 0; i < grid.n_nodes(); ++i)
      if (is_fixed[i])
        fixed_nodes.push_back(i);

    normal_offsets.push_back(0);
    for (const auto &[node, list] : node_normals)
      {
        if (is_fixed[node])
          continue;
        // Group nearly parallel normals (a smooth boundary) and keep one
        // direction per group (a corner has several).
        std::vector<Tensor<1, dim>> groups;
        for (const Tensor<1, dim> &n : list)
          {
            bool merged = false;
            for (Tensor<1, dim> &g : groups)
              if (n * g / g.norm() > std::cos(M_PI / 6))
                {
                  g += n;
                  merged = true;
                  break;
                }
            if (!merged)
              groups.push_back(n);
          }
        // Orthonormalise so that removing the components one after the
        // other removes all of them.
        std::vector<Tensor<1, dim>> basis;
        for (Tensor<1, dim> g : groups)
          {
            for (const Tensor<1, dim> &e : basis)
              g -= (g * e) * e;
            if (g.norm() > 1e-8 && basis.size() < dim)
              basis.push_back(g / g.norm());
          }
        slip_nodes.push_back(node);
        for (const Tensor<1, dim> &e : basis)
          normals.push_back(e);
        normal_offsets.push_back(normals.size());
      }
  }



  template <int dim>
  void
  BoundaryConditions<dim>::apply(std::vector<Tensor<1, dim>> &velocity) const
  {
    for (const unsigned int i : fixed_nodes)
      velocity[i] = 0;
    for (unsigned int k = 0; k < slip_nodes.size(); ++k)
      {
        Tensor<1, dim> &u = velocity[slip_nodes[k]];
        for (unsigned int e = normal_offsets[k]; e < normal_offsets[k + 1]; ++e)
          u -= (u * normals[e]) * normals[e];
      }
  }



  template <int dim>
  std::vector<unsigned char>
  BoundaryConditions<dim>::constrained_components(
    const unsigned int n_nodes) const
  {
    std::vector<unsigned char> mask(n_nodes, 0);
    for (const unsigned int i : fixed_nodes)
      mask[i] = (1u << dim) - 1;
    for (unsigned int k = 0; k < slip_nodes.size(); ++k)
      for (unsigned int e = normal_offsets[k]; e < normal_offsets[k + 1]; ++e)
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(std::abs(normals[e][d]) - 1) < 1e-12)
            mask[slip_nodes[k]] |= (1u << d);
    return mask;
  }



  template class BoundaryConditions<1>;
  template class BoundaryConditions<2>;
  template class BoundaryConditions<3>;



  void
  BoundaryParameters::visit(ParameterVisitor &v)
  {
    using namespace dealii;
    const std::vector<std::pair<std::string, BoundaryType>> names = {
      {"fixed", BoundaryType::fixed},
      {"slip", BoundaryType::slip},
      {"axis", BoundaryType::axis},
      {"free", BoundaryType::free}};
    std::string text;
    for (const auto &[id, type] : conditions)
      for (const auto &[name, t] : names)
        if (t == type)
          text += (text.empty() ? "" : ", ") + std::to_string(id) + ": " + name;
    v.entry("Velocity conditions",
            text,
            Patterns::Map(Patterns::Integer(0, 255),
                          Patterns::Selection("fixed|slip|axis|free")),
            "Velocity condition per boundary id, e.g. '0: fixed, 2: slip'. "
            "'fixed' sets the node velocity to zero, 'slip' its component "
            "normal to the boundary, 'axis' its radial (x) component on the "
            "symmetry axis r = 0 of an axisymmetric run, 'free' nothing. Ids "
            "not listed are free.");
    if (v.declaring())
      return;
    conditions.clear();
    for (const std::string &pair : Utilities::split_string_list(text, ','))
      {
        const std::vector<std::string> key_value =
          Utilities::split_string_list(pair, ':');
        for (const auto &[name, type] : names)
          if (name == key_value[1])
            conditions[Utilities::string_to_int(key_value[0])] = type;
      }
  }
} // namespace dcmpm
