// The shape functions of 'Algorithm/Shape functions' (linear, gimp,
// quadratic b-spline, cubic b-spline) at 300 random particles on a box mesh
// of 12 (1D, 2D) or 10 (3D) cells per direction, in 1D, 2D and 3D, half of
// them in the mesh's interior, four cells or more from every edge:
//  - partition of unity: sum_i S_i(x_p) = 1 and sum_i grad S_i(x_p) = 0
//    (1e-13): mass and momentum exact in P2G, no internal force from a
//    uniform stress;
//  - no negative value (the lumped node masses are positive);
//  - linear completeness, sum_i S_i x_i = x_p and sum_i x_i grad S_i^T = I
//    (1e-13), at the interior particles (the B-splines of the nodes within
//    two cells of an edge, 2.5 for the quadratic ones, are the clamped
//    knots' functions, centred off their nodes by design);
//  - the gradients are the derivatives of the values (central differences,
//    1e-6 of 1/h), GIMP's also, its particle domain inside the mesh;
//  - on the mesh's edge x_0 = 0 only the edge's nodes carry a value
//    (linear, B-splines: a velocity condition on the edge's nodes holds
//    there exactly); GIMP's domain, clipped at the edge, still sums to one
//    there;
//  - the linear plugin is the cell's Q1 functions, as BackgroundGrid
//    evaluates them (bitwise), on the cell's nodes (uses_cell_nodes()).
// CPDI (check_cpdi) is checked with the particles' domains deformed by a
// random F (stretches from 0.5 to 2, shear, rotation), on the box mesh and
// on a randomly distorted one (its cells are general quadrilaterals and
// hexahedra): partition of unity, no negative value, linear completeness
// (every particle whose domain lies in the mesh). Its gradient is the
// domain average of the corner interpolant's gradient, not the derivative
// of S: instead, an axis-aligned domain (F diagonal) that lies in one cell
// gives the Q1 functions and gradients at x_p exactly (a multilinear
// function's average over a box centred on x_p is its value there, 1e-12).
// CPDI2 (check_cpdi2): with its corners not set (CPDI's parallelepiped
// from F) and with them set to that parallelepiped, the Gauss rule gives
// CPDI's closed-form functions (1e-13); with every corner moved at random
// by up to a fifth of the domain's side (general quadrilaterals and
// hexahedra), the partition of unity, sum_i x_i grad S_i^T = I and no
// negative value.
// Measured values go to stdout.

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/grid/shape_functions.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  template <int dim>
  struct Evaluation
  {
    std::vector<unsigned int>   nodes;
    std::vector<double>         values;
    std::vector<Tensor<1, dim>> gradients;
  };

  template <int dim>
  Evaluation<dim>
  evaluate(ShapeFunctions::Interface<dim> &functions,
           const BackgroundGrid<dim>      &grid,
           const std::vector<Point<dim>>  &points,
           const double                    volume)
  {
    ParticleStore<dim> particles;
    for (const Point<dim> &x : points)
      {
        unsigned int cell = 0;
        Point<dim>   xi;
        const bool   found = grid.locate(x, 0, cell, xi);
        AssertThrow(found, ExcInternalError());
        particles.add(x, xi, cell, Tensor<1, dim>(), 1, volume, 0);
      }
    functions.prepare(grid, particles);
    const unsigned int n = functions.n_nodes_per_particle();
    Evaluation<dim>    e;
    e.nodes.resize(points.size() * n);
    e.values.resize(points.size() * n);
    e.gradients.resize(points.size() * n);
    functions.evaluate(grid,
                       particles,
                       e.nodes.data(),
                       e.values.data(),
                       e.gradients.data());
    // Functions on the cell's nodes leave the lists to the grid's table.
    if (functions.uses_cell_nodes())
      for (unsigned int p = 0; p < points.size(); ++p)
        for (unsigned int k = 0; k < n; ++k)
          e.nodes[p * n + k] = grid.cell_nodes(particles.cell[p])[k];
    return e;
  }

  template <int dim>
  void
  check(const std::string &name)
  {
    const unsigned int n_cells = dim == 3 ? 10 : 12;
    MeshParameters     mesh;
    mesh.lower_corner.assign(dim, 0.0);
    mesh.upper_corner.assign(dim, 1.0);
    mesh.subdivisions.assign(dim, n_cells);
    const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
    const double              h = 1.0 / n_cells;
    Parameters                parameters;
    auto functions = ShapeFunctions::Registry::find(name, "shape functions")
                       .template create<dim>();
    functions->initialize(grid, parameters);
    const unsigned int n      = functions->n_nodes_per_particle();
    const double       volume = std::pow(h / 2, dim); // 2 per cell and side

    std::mt19937                     random(11);
    std::uniform_real_distribution<> unit(0, 1);
    std::vector<Point<dim>>          points(300);
    for (unsigned int p = 0; p < points.size(); ++p)
      for (unsigned int d = 0; d < dim; ++d)
        points[p][d] =
          p % 2 == 0 ? unit(random) : 4 * h + (1 - 8 * h) * unit(random);
    // Some on the edge x_0 = 0.
    for (unsigned int p = 0; p < 20; ++p)
      points[p][0] = 0;
    const Evaluation<dim> e = evaluate(*functions, grid, points, volume);

    double unity = 0, gradient_sum = 0, negative = 0, position = 0,
           gradient_identity = 0, derivative = 0, off_edge = 0;
    for (unsigned int p = 0; p < points.size(); ++p)
      {
        double         sum = 0;
        Tensor<1, dim> g, x;
        Tensor<2, dim> xg;
        for (unsigned int k = 0; k < n; ++k)
          {
            const double          S  = e.values[p * n + k];
            const Tensor<1, dim> &dS = e.gradients[p * n + k];
            const Point<dim>     &xi = grid.node_position(e.nodes[p * n + k]);
            sum += S;
            g += dS;
            x += S * xi;
            xg += outer_product(xi, dS);
            negative = std::max(negative, -S);
            if (p < 20 && std::abs(xi[0]) > 1e-12 && name != "gimp")
              off_edge = std::max(off_edge, std::abs(S));
          }
        unity         = std::max(unity, std::abs(sum - 1));
        gradient_sum  = std::max(gradient_sum, g.norm() * h);
        bool interior = true;
        for (unsigned int d = 0; d < dim; ++d)
          interior =
            interior && points[p][d] >= 4 * h && points[p][d] <= 1 - 4 * h;
        if (!interior)
          continue;
        position = std::max(position, (x - points[p]).norm());
        gradient_identity =
          std::max(gradient_identity,
                   (xg - unit_symmetric_tensor<dim>()).norm());
        // Central differences of the values in each direction.
        const double eps = 1e-6 * h;
        for (unsigned int d = 0; d < dim; ++d)
          {
            std::vector<Point<dim>> shifted = {points[p], points[p]};
            shifted[0][d] += eps;
            shifted[1][d] -= eps;
            const Evaluation<dim> s =
              evaluate(*functions, grid, shifted, volume);
            std::map<unsigned int, double> difference;
            for (unsigned int k = 0; k < n; ++k)
              {
                difference[s.nodes[k]] += s.values[k] / (2 * eps);
                difference[s.nodes[n + k]] -= s.values[n + k] / (2 * eps);
                difference[e.nodes[p * n + k]] -= e.gradients[p * n + k][d];
              }
            for (const auto &entry : difference)
              derivative = std::max(derivative, std::abs(entry.second) * h);
          }
      }
    std::cout << dim << "D " << name << ": |sum S - 1| " << unity
              << ", |sum grad S| h " << gradient_sum << ", min S " << -negative
              << ", |sum S x_i - x_p| " << position << ", |sum x_i grad S - I| "
              << gradient_identity << ", derivative error " << derivative
              << ", off-edge value " << off_edge << std::endl;
    deallog << dim << "D " << name << ": partition of unity, gradients sum to "
            << "zero: " << yes_no(unity < 1e-13 && gradient_sum < 1e-13)
            << "; no negative value: " << yes_no(negative == 0)
            << "; linear completeness in the interior: "
            << yes_no(position < 1e-13 && gradient_identity < 1e-12)
            << "; gradients are the values' derivatives: "
            << yes_no(derivative < 1e-6) << "; on the edge x = 0 only its "
            << "nodes: " << yes_no(off_edge < 1e-14) << std::endl;

    if (name == "linear")
      {
        // The same as BackgroundGrid's Q1 evaluation, bitwise.
        std::vector<double>         values(n);
        std::vector<Tensor<1, dim>> gradients(n);
        bool                        same = true;
        for (unsigned int p = 0; p < points.size(); ++p)
          {
            unsigned int cell = 0;
            Point<dim>   xi;
            grid.locate(points[p], 0, cell, xi);
            grid.shape_values_and_gradients(cell,
                                            xi,
                                            values.data(),
                                            gradients.data());
            for (unsigned int k = 0; k < n; ++k)
              same = same && e.nodes[p * n + k] == grid.cell_nodes(cell)[k] &&
                     e.values[p * n + k] == values[k] &&
                     e.gradients[p * n + k] == gradients[k];
          }
        deallog << dim << "D linear: the cell's Q1 functions, bitwise, on "
                << "the cell's nodes: "
                << yes_no(same && functions->uses_cell_nodes()) << std::endl;
      }
  }

  /// Add a particle at @p x whose undeformed cube of side @p side is
  /// deformed by @p F.
  template <int dim>
  void
  add_deformed(const BackgroundGrid<dim> &grid,
               const Point<dim>          &x,
               const Tensor<2, dim>      &F,
               const double               side,
               ParticleStore<dim>        &particles)
  {
    unsigned int cell = 0;
    Point<dim>   xi;
    AssertThrow(grid.locate(x, 0, cell, xi), ExcInternalError());
    particles.add(x,
                  xi,
                  cell,
                  Tensor<1, dim>(),
                  1,
                  std::pow(side, dim) * determinant(F),
                  0);
    particles.deformation_gradient.back() = F;
  }



  template <int dim>
  void
  check_cpdi(const double distortion)
  {
    const unsigned int n_cells = dim == 3 ? 6 : 10;
    MeshParameters     mesh;
    mesh.lower_corner.assign(dim, 0.0);
    mesh.upper_corner.assign(dim, 1.0);
    mesh.subdivisions.assign(dim, n_cells);
    mesh.random_distortion = distortion;
    const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
    const double              h = 1.0 / n_cells;
    Parameters                parameters;
    auto functions = ShapeFunctions::Registry::find("cpdi", "shape functions")
                       .template create<dim>();
    functions->initialize(grid, parameters);

    std::mt19937                     random(5);
    std::uniform_real_distribution<> unit(0, 1);
    ParticleStore<dim>               particles;
    std::vector<bool>                in_one_cell;
    for (unsigned int p = 0; p < 400; ++p)
      {
        // Undeformed cube of side h / 2 (2 per cell and side); F a
        // rotation times a stretch times a shear, det F > 0.
        const double   side = h / 2;
        Tensor<2, dim> F;
        for (unsigned int d = 0; d < dim; ++d)
          F[d][d] = p % 4 == 0 ? 1 : std::pow(2.0, 2 * unit(random) - 1);
        if (p % 4 > 1)
          for (unsigned int d = 1; d < dim; ++d)
            F[0][d] = 0.6 * (unit(random) - 0.5);
        if (dim > 1 && p % 4 > 1)
          {
            const double   a = 6.3 * unit(random);
            Tensor<2, dim> Q = unit_symmetric_tensor<dim>();
            Q[0][0] = Q[1][1] = std::cos(a);
            Q[0][1]           = -std::sin(a);
            Q[1][0]           = std::sin(a);
            F                 = Q * F;
          }
        // The domain's extent, to keep it in the mesh.
        double reach = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            double row = 0;
            for (unsigned int e = 0; e < dim; ++e)
              row += std::abs(F[d][e]) * side / 2;
            reach = std::max(reach, row);
          }
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = 2 * h + (1 - 4 * h) * unit(random);
        add_deformed(grid, x, F, side, particles);
        // An axis-aligned domain (F diagonal) with every corner in the
        // particle's cell (a Cartesian test; the distorted mesh skips it).
        bool one = distortion == 0 && p % 4 <= 1;
        for (unsigned int c = 0; c < (1u << dim) && one; ++c)
          {
            Point<dim> corner = x;
            for (unsigned int d = 0; d < dim; ++d)
              for (unsigned int e = 0; e < dim; ++e)
                corner[d] +=
                  F[d][e] * side / 2 * (((c >> e) & 1u) ? 1.0 : -1.0);
            unsigned int corner_cell;
            Point<dim>   eta;
            one =
              grid.locate(corner, particles.cell.back(), corner_cell, eta) &&
              corner_cell == particles.cell.back();
          }
        in_one_cell.push_back(one);
        AssertThrow(reach < 2 * h, ExcInternalError());
      }
    functions->prepare(grid, particles);
    const unsigned int          n = functions->n_nodes_per_particle();
    std::vector<unsigned int>   nodes(particles.size() * n);
    std::vector<double>         values(particles.size() * n);
    std::vector<Tensor<1, dim>> gradients(particles.size() * n);
    functions->evaluate(grid,
                        particles,
                        nodes.data(),
                        values.data(),
                        gradients.data());

    double unity = 0, gradient_sum = 0, negative = 0, position = 0,
           gradient_identity = 0, q1 = 0;
    unsigned int n_one_cell = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        double         sum = 0;
        Tensor<1, dim> g, x;
        Tensor<2, dim> xg;
        for (unsigned int k = 0; k < n; ++k)
          {
            const double          S  = values[p * n + k];
            const Tensor<1, dim> &dS = gradients[p * n + k];
            const Point<dim>     &xi = grid.node_position(nodes[p * n + k]);
            sum += S;
            g += dS;
            x += S * xi;
            xg += outer_product(xi, dS);
            negative = std::max(negative, -S);
          }
        unity        = std::max(unity, std::abs(sum - 1));
        gradient_sum = std::max(gradient_sum, g.norm() * h);
        position     = std::max(position, (x - particles.position[p]).norm());
        gradient_identity =
          std::max(gradient_identity,
                   (xg - unit_symmetric_tensor<dim>()).norm());
        if (in_one_cell[p])
          {
            ++n_one_cell;
            double         N[Q1<dim>::n_nodes];
            Tensor<1, dim> dN[Q1<dim>::n_nodes];
            grid.shape_values_and_gradients(particles.cell[p],
                                            particles.reference_position[p],
                                            N,
                                            dN);
            for (unsigned int v = 0; v < Q1<dim>::n_nodes; ++v)
              {
                double         S = 0;
                Tensor<1, dim> dS;
                for (unsigned int k = 0; k < n; ++k)
                  if (nodes[p * n + k] == grid.cell_nodes(particles.cell[p])[v])
                    {
                      S += values[p * n + k];
                      dS += gradients[p * n + k];
                    }
                q1 =
                  std::max({q1, std::abs(S - N[v]), (dS - dN[v]).norm() * h});
              }
          }
      }
    std::cout << dim << "D cpdi, distortion " << distortion << ": |sum S - 1| "
              << unity << ", |sum grad S| h " << gradient_sum << ", min S "
              << -negative << ", |sum S x_i - x_p| " << position
              << ", |sum x_i grad S - I| " << gradient_identity << ", "
              << n_one_cell << " domains in one cell, |S - Q1| " << q1
              << std::endl;
    deallog << dim << "D cpdi, deformed domains, "
            << (distortion == 0 ? "box mesh" : "distorted mesh")
            << ": partition of unity, gradients sum to zero: "
            << yes_no(unity < 1e-13 && gradient_sum < 1e-12)
            << "; no negative value: " << yes_no(negative == 0)
            << "; linear completeness: "
            << yes_no(position < 1e-13 && gradient_identity < 1e-11);
    if (distortion == 0)
      deallog
        << "; an axis-aligned domain in one cell gives the Q1 functions at x_p: "
        << yes_no(n_one_cell > 10 && q1 < 1e-12);
    deallog << std::endl;
  }

  /// CPDI2 against CPDI and on general quadrilateral / hexahedral domains.
  template <int dim>
  void
  check_cpdi2()
  {
    const unsigned int n_cells = dim == 3 ? 6 : 10;
    MeshParameters     mesh;
    mesh.lower_corner.assign(dim, 0.0);
    mesh.upper_corner.assign(dim, 1.0);
    mesh.subdivisions.assign(dim, n_cells);
    const BackgroundGrid<dim> grid(mesh, ".", MPI_COMM_WORLD);
    const double              h = 1.0 / n_cells;
    Parameters                parameters;
    auto cpdi = ShapeFunctions::Registry::find("cpdi", "shape functions")
                  .template create<dim>();
    auto cpdi2 = ShapeFunctions::Registry::find("cpdi2", "shape functions")
                   .template create<dim>();
    cpdi->initialize(grid, parameters);
    cpdi2->initialize(grid, parameters);
    ParticleStore<dim> particles;
    cpdi2->declare_particle_fields(particles);

    std::mt19937                     random(7);
    std::uniform_real_distribution<> unit(0, 1);
    const double                     side = h / 2;
    for (unsigned int p = 0; p < 200; ++p)
      {
        Tensor<2, dim> F;
        for (unsigned int d = 0; d < dim; ++d)
          F[d][d] = std::pow(2.0, unit(random) - 0.5);
        for (unsigned int d = 1; d < dim; ++d)
          F[0][d] = 0.4 * (unit(random) - 0.5);
        Point<dim> x;
        for (unsigned int d = 0; d < dim; ++d)
          x[d] = 2 * h + (1 - 4 * h) * unit(random);
        add_deformed(grid, x, F, side, particles);
      }
    const auto evaluate = [&](ShapeFunctions::Interface<dim> &functions) {
      functions.prepare(grid, particles);
      const unsigned int n = functions.n_nodes_per_particle();
      Evaluation<dim>    e;
      e.nodes.resize(particles.size() * n);
      e.values.resize(particles.size() * n);
      e.gradients.resize(particles.size() * n);
      functions.evaluate(grid,
                         particles,
                         e.nodes.data(),
                         e.values.data(),
                         e.gradients.data());
      return std::make_pair(e, n);
    };
    // Per particle and node: S and grad S summed by node number.
    const auto by_node = [&](const Evaluation<dim> &e,
                             const unsigned int     n,
                             const unsigned int     p) {
      std::map<unsigned int, std::pair<double, Tensor<1, dim>>> m;
      for (unsigned int k = 0; k < n; ++k)
        {
          m[e.nodes[p * n + k]].first += e.values[p * n + k];
          m[e.nodes[p * n + k]].second += e.gradients[p * n + k];
        }
      return m;
    };
    const auto difference = [&](const auto &a, const auto &b) {
      double largest = 0;
      for (const auto &[node, v] : a)
        {
          const auto other = b.count(node) ? b.at(node) : decltype(v)();
          largest          = std::max({largest,
                                       std::abs(v.first - other.first),
                                       (v.second - other.second).norm() * h});
        }
      for (const auto &[node, v] : b)
        if (a.count(node) == 0)
          largest = std::max({largest, std::abs(v.first), v.second.norm() * h});
      return largest;
    };

    // 1. Corners not set: CPDI's parallelepiped, through the Gauss rule.
    const auto [reference, n_reference] = evaluate(*cpdi);
    const auto [unset, n_unset]         = evaluate(*cpdi2);
    double same_unset                   = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      same_unset = std::max(same_unset,
                            difference(by_node(reference, n_reference, p),
                                       by_node(unset, n_unset, p)));
    // 2. The same corners set explicitly.
    constexpr unsigned int n_corners   = 1u << dim;
    const auto             set_corners = [&](const double perturbation) {
      for (unsigned int p = 0; p < particles.size(); ++p)
        {
          const Tensor<2, dim> F = particles.deformation_gradient[p];
          for (unsigned int c = 0; c < n_corners; ++c)
            {
              Tensor<1, dim> s;
              for (unsigned int d = 0; d < dim; ++d)
                s[d] = ((c >> d) & 1u) ? 1.0 : -1.0;
              Tensor<1, dim> offset = F * (side / 2 * s);
              for (unsigned int d = 0; d < dim; ++d)
                offset[d] += perturbation * side * (unit(random) - 0.5);
              particles.template field<Tensor<1, dim>>(particles.field_index(
                "domain_corner_" + std::to_string(c)))[p] = offset;
            }
        }
    };
    set_corners(0);
    const auto [explicit_corners, n_explicit] = evaluate(*cpdi2);
    double same_set                           = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      same_set = std::max(same_set,
                          difference(by_node(reference, n_reference, p),
                                     by_node(explicit_corners, n_explicit, p)));
    // 3. General quadrilaterals / hexahedra: every corner moved by up to
    // 0.2 of the side.
    set_corners(0.4);
    const auto [general, n_general] = evaluate(*cpdi2);
    double unity = 0, gradient_sum = 0, negative = 0, gradient_identity = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        double         sum = 0;
        Tensor<1, dim> g;
        Tensor<2, dim> xg;
        for (unsigned int k = 0; k < n_general; ++k)
          {
            const unsigned int i = general.nodes[p * n_general + k];
            sum += general.values[p * n_general + k];
            g += general.gradients[p * n_general + k];
            xg += outer_product(grid.node_position(i),
                                general.gradients[p * n_general + k]);
            negative = std::max(negative, -general.values[p * n_general + k]);
          }
        unity        = std::max(unity, std::abs(sum - 1));
        gradient_sum = std::max(gradient_sum, g.norm() * h);
        gradient_identity =
          std::max(gradient_identity,
                   (xg - unit_symmetric_tensor<dim>()).norm());
      }
    std::cout << dim << "D cpdi2: against cpdi, corners unset " << same_unset
              << ", set " << same_set << "; general domains: |sum S - 1| "
              << unity << ", |sum grad S| h " << gradient_sum << ", min S "
              << -negative << ", |sum x_i grad S - I| " << gradient_identity
              << std::endl;
    deallog << dim << "D cpdi2: a parallelepiped (corners from F, or set) "
            << "gives CPDI's functions (1e-13): "
            << yes_no(same_unset < 1e-13 && same_set < 1e-13)
            << "; general domains: partition of unity, gradients sum to "
               "zero, no negative value, sum x_i grad S^T = I: "
            << yes_no(unity < 1e-13 && gradient_sum < 1e-12 && negative == 0 &&
                      gradient_identity < 1e-11)
            << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();
  for (const std::string name :
       {"linear", "gimp", "quadratic b-spline", "cubic b-spline"})
    {
      check<1>(name);
      check<2>(name);
      check<3>(name);
    }
  for (const double distortion : {0.0, 0.2})
    {
      check_cpdi<1>(distortion);
      check_cpdi<2>(distortion);
      check_cpdi<3>(distortion);
    }
  check_cpdi2<1>();
  check_cpdi2<2>();
  check_cpdi2<3>();
}
