// The Q1 map of the grid's cells: real points of reference points, the
// reference point of a real point (closed form on Cartesian and 2D cells,
// Newton's method on 3D ones) and the shape functions with their real-space
// gradients. Members of BackgroundGrid (include/dcmpm/grid/background_grid.h);
// the rest of the class is in background_grid.cc.

#include <dcmpm/grid/background_grid.h>

#include <array>
#include <cmath>
#include <limits>

namespace dcmpm
{
  template <int dim>
  Point<dim>
  BackgroundGrid<dim>::map_to_real(const unsigned int c,
                                   const Point<dim>  &xi) const
  {
    if (cartesian[c])
      {
        Point<dim> x = lower_corner[c];
        for (unsigned int d = 0; d < dim; ++d)
          x[d] += xi[d] / inverse_size[c][d];
        return x;
      }
    double values[nodes_per_cell];
    Q1<dim>::evaluate_values(xi, values);
    Point<dim> x;
    for (unsigned int v = 0; v < nodes_per_cell; ++v)
      x += values[v] * vertices[c][v];
    return x;
  }



  namespace
  {
    /**
     * The reference point of @p x in the bilinear quadrilateral with
     * vertices @p X (deal.II's order: (0,0), (1,0), (0,1), (1,1)) in closed
     * form: x = a + b xi + c eta + d xi eta with a = X_0, b = X_1 - X_0,
     * c = X_2 - X_0, d = X_3 - X_2 - X_1 + X_0 gives, with h = x - a and
     * the 2D cross product u x v = u_0 v_1 - u_1 v_0, crossing with
     * c + d xi, the quadratic (b x d) xi^2 + (b x c - h x d) xi - h x c = 0
     * (zero leading coefficient on a parallelogram). Its roots by the
     * cancellation-free formula, the one nearest the cell taken, then
     * eta from h - b xi = eta (c + d xi) by least squares. About a third of
     * the arithmetic of the two or three Newton iterations this replaces.
     * Returns false where the quadratic has no real root or the cell is
     * degenerate (the caller then uses Newton's method).
     */
    bool
    inverse_bilinear_map(const std::array<Point<2>, 4> &X,
                         const Point<2>                &x,
                         Point<2>                      &xi)
    {
      const auto cross = [](const Tensor<1, 2> &u, const Tensor<1, 2> &v) {
        return u[0] * v[1] - u[1] * v[0];
      };
      const Tensor<1, 2> b = X[1] - X[0], c = X[2] - X[0],
                         d = (X[3] - X[2]) - (X[1] - X[0]), h = x - X[0];
      const double A = cross(b, d), B = cross(b, c) - cross(h, d),
                   C            = -cross(h, c);
      const double discriminant = B * B - 4 * A * C;
      if (!(discriminant >= 0))
        return false;
      const double q = -0.5 * (B + std::copysign(std::sqrt(discriminant), B));
      // The roots are q / A and C / q; on a parallelogram (A = 0) only the
      // second is finite. Each root xi gives its eta; the pair nearer the
      // cell (in the maximum norm about its centre) is the point.
      double     best_distance = std::numeric_limits<double>::infinity();
      const auto try_root      = [&](const double s) {
        const Tensor<1, 2> direction = c + s * d;
        const double       length2   = direction.norm_square();
        if (!std::isfinite(s) || !(length2 > 0))
          return;
        const double t        = ((h - s * b) * direction) / length2;
        const double distance = std::max(std::abs(s - 0.5), std::abs(t - 0.5));
        if (distance < best_distance)
          {
            best_distance = distance;
            xi[0]         = s;
            xi[1]         = t;
          }
      };
      // The root C / q first: on a near-parallelogram it is the one in the
      // cell, and a point it puts in the cell needs no second root (at most
      // one preimage lies in a convex cell).
      try_root(q != 0 ? C / q : 0.0);
      if (A != 0 && !(best_distance <= 0.5))
        try_root(q / A);
      return best_distance < std::numeric_limits<double>::infinity();
    }

    /// inverse_bilinear_map() in 2D; no closed form in 1D (Cartesian) and
    /// 3D (Newton's method).
    template <int dim>
    bool
    closed_form_reference_point(
      const std::array<Point<dim>, Q1<dim>::n_nodes> &X,
      const Point<dim>                               &x,
      Point<dim>                                     &xi)
    {
      if constexpr (dim == 2)
        return inverse_bilinear_map(X, x, xi);
      else
        return false;
    }
  } // namespace



  template <int dim>
  bool
  BackgroundGrid<dim>::general_reference_point(const unsigned int c,
                                               const Point<dim>  &x,
                                               Point<dim>        &xi) const
  {
    Assert(!cartesian[c], ExcInternalError());
    if (!closed_form_reference_point(vertices[c], x, xi))
      {
        // 3D (and 2D cells where the closed form fails: degenerate ones).
        // Newton's method on the Q1 map x(xi) = sum_v N_v(xi) X_v, from the
        // given xi when it is near the cell (the particle's previous
        // reference point: one or two steps suffice), else from the cell
        // centre. It converges in a few steps on any reasonably shaped
        // cell; a point far outside may not converge, which is "outside".
        for (unsigned int d = 0; d < dim; ++d)
          if (!(xi[d] > -0.5 && xi[d] < 1.5))
            {
              for (unsigned int e = 0; e < dim; ++e)
                xi[e] = 0.5;
              break;
            }
        bool   converged     = false;
        double previous_size = std::numeric_limits<double>::max();
        for (unsigned int iteration = 0; iteration < 30; ++iteration)
          {
            double         values[nodes_per_cell];
            Tensor<1, dim> gradients[nodes_per_cell];
            Q1<dim>::evaluate(xi, values, gradients);
            Tensor<1, dim> residual = -x;
            Tensor<2, dim> jacobian;
            for (unsigned int v = 0; v < nodes_per_cell; ++v)
              {
                residual += values[v] * vertices[c][v];
                jacobian += outer_product(vertices[c][v], gradients[v]);
              }
            const double det = determinant(jacobian);
            if (!(std::abs(det) > 0))
              return false;
            const Tensor<1, dim> step = invert(jacobian) * residual;
            xi -= step;
            // In reference coordinates, so 1e-12 is 1e-12 of the cell size.
            // Round-off in x(xi) is about 1e-16 |x| / h in these units,
            // which for small cells far from the origin is larger: there
            // the iteration stalls at that level, which counts as
            // converged too.
            // Newton converges quadratically: with the contraction
            // estimate K = size / previous_size^2 the error left after this
            // step is about K size^2, so once that is below 1e-16 (round-off
            // in these units) the next iteration would change nothing
            // (this saves the last of the usual four iterations).
            const double size = step.norm();
            if (size < 1e-12 ||
                (iteration > 0 && size < 1e-4 &&
                 size * size * size < 1e-16 * previous_size * previous_size) ||
                (iteration > 1 && size > 0.5 * previous_size && size < 1e-8))
              {
                converged = true;
                break;
              }
            previous_size = size;
            if (xi.norm() > 10)
              return false;
          }
        if (!converged)
          return false;
      }
    return inside_then_clamp(xi);
  }



  template <int dim>
  double
  BackgroundGrid<dim>::shape_values_and_gradients(
    const unsigned int c,
    const Point<dim>  &xi,
    double            *values,
    Tensor<1, dim>    *gradients) const
  {
    // The gradients by the batch version (what the time step uses, so
    // that tests/unit/q1_shape_functions checks it), the determinant here.
    shape_values_and_gradients(&c, &xi, 1, values, gradients);
    if (cartesian[c])
      {
        double det = 1;
        for (unsigned int d = 0; d < dim; ++d)
          det /= inverse_size[c][d];
        return det;
      }
    double         reference_values[nodes_per_cell];
    Tensor<1, dim> reference_gradients[nodes_per_cell];
    Q1<dim>::evaluate(xi, reference_values, reference_gradients);
    Tensor<2, dim> jacobian;
    for (unsigned int v = 0; v < nodes_per_cell; ++v)
      jacobian += outer_product(vertices[c][v], reference_gradients[v]);
    return determinant(jacobian);
  }



  template <int dim>
  void
  BackgroundGrid<dim>::shape_values_and_gradients(
    const unsigned int *cells,
    const Point<dim>   *xi,
    const unsigned int  n,
    double             *values,
    Tensor<1, dim>     *gradients) const
  {
    for (unsigned int p = 0; p < n; ++p)
      {
        const unsigned int    c  = cells[p];
        double *const         N  = values + p * nodes_per_cell;
        Tensor<1, dim> *const dN = gradients + p * nodes_per_cell;
        Q1<dim>::evaluate(xi[p], N, dN);
        if (cartesian[c])
          {
            const Tensor<1, dim> &scale = inverse_size[c];
            for (unsigned int v = 0; v < nodes_per_cell; ++v)
              for (unsigned int d = 0; d < dim; ++d)
                dN[v][d] *= scale[d];
          }
        else
          {
            // grad_x N = J^{-T} grad_xi N with J = sum_v X_v (x) grad_xi N_v,
            // which is what deal.II's MappingQ1 computes. On the components,
            // with one division (deal.II's invert() divides every entry by
            // the determinant): this branch is the extra cost of P2G on a
            // distorted mesh.
            double J[dim][dim] = {};
            for (unsigned int v = 0; v < nodes_per_cell; ++v)
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  J[a][b] += vertices[c][v][a] * dN[v][b];
            // G = J^{-T} = cofactor(J) / det J
            double G[dim][dim];
            if constexpr (dim == 1)
              G[0][0] = 1.0 / J[0][0];
            else if constexpr (dim == 2)
              {
                const double r = 1.0 / (J[0][0] * J[1][1] - J[0][1] * J[1][0]);
                G[0][0]        = J[1][1] * r;
                G[0][1]        = -J[1][0] * r;
                G[1][0]        = -J[0][1] * r;
                G[1][1]        = J[0][0] * r;
              }
            else
              {
                for (unsigned int a = 0; a < 3; ++a)
                  for (unsigned int b = 0; b < 3; ++b)
                    {
                      const unsigned int a1 = (a + 1) % 3, a2 = (a + 2) % 3,
                                         b1 = (b + 1) % 3, b2 = (b + 2) % 3;
                      G[a][b] = J[a1][b1] * J[a2][b2] - J[a1][b2] * J[a2][b1];
                    }
                const double r = 1.0 / (J[0][0] * G[0][0] + J[0][1] * G[0][1] +
                                        J[0][2] * G[0][2]);
                for (unsigned int a = 0; a < 3; ++a)
                  for (unsigned int b = 0; b < 3; ++b)
                    G[a][b] *= r;
              }
            for (unsigned int v = 0; v < nodes_per_cell; ++v)
              {
                double g[dim];
                for (unsigned int a = 0; a < dim; ++a)
                  {
                    g[a] = 0;
                    for (unsigned int b = 0; b < dim; ++b)
                      g[a] += G[a][b] * dN[v][b];
                  }
                for (unsigned int a = 0; a < dim; ++a)
                  dN[v][a] = g[a];
              }
          }
      }
  }


  template <int dim>
  std::vector<double>
  BackgroundGrid<dim>::node_volumes(const bool ring) const
  {
    constexpr unsigned int n = nodes_per_cell;
    // The 2^dim-point Gauss rule on [0,1]^dim (weight 1 / 2^dim each).
    std::array<Point<dim>, n> gauss;
    for (unsigned int q = 0; q < n; ++q)
      for (unsigned int d = 0; d < dim; ++d)
        gauss[q][d] = 0.5 + (((q >> d) & 1u) ? 0.5 : -0.5) / std::sqrt(3.0);
    std::vector<double> volumes(n_nodes(), 0.0);
    for (unsigned int c = 0; c < n_cells(); ++c)
      if (is_locally_owned(c))
        {
          const auto &nodes = cell_nodes(c);
          for (const Point<dim> &xi : gauss)
            {
              double         values[n];
              Tensor<1, dim> gradients[n];
              Q1<dim>::evaluate(xi, values, gradients);
              // The Jacobian determinant of the Q1 map at the point.
              Tensor<2, dim> jacobian;
              double         r = 0;
              for (unsigned int v = 0; v < n; ++v)
                {
                  jacobian +=
                    outer_product(node_position(nodes[v]), gradients[v]);
                  r += values[v] * node_position(nodes[v])[0];
                }
              double weight = determinant(jacobian) / n;
              if (ring)
                weight *= 2 * numbers::PI * r;
              for (unsigned int v = 0; v < n; ++v)
                volumes[nodes[v]] += values[v] * weight;
            }
        }
    sum_over_processes(volumes.data(), 1);
    return volumes;
  }



#define DCMPM_INSTANTIATE(dim)                                               \
  template Point<dim> BackgroundGrid<dim>::map_to_real(const unsigned int,   \
                                                       const Point<dim> &)   \
    const;                                                                   \
  template std::vector<double> BackgroundGrid<dim>::node_volumes(const bool) \
    const;                                                                   \
  template bool BackgroundGrid<dim>::general_reference_point(                \
    const unsigned int,                                                      \
    const Point<dim> &,                                                      \
    Point<dim> &) const;                                                     \
  template double BackgroundGrid<dim>::shape_values_and_gradients(           \
    const unsigned int,                                                      \
    const Point<dim> &,                                                      \
    double *,                                                                \
    Tensor<1, dim> *) const;                                                 \
  template void BackgroundGrid<dim>::shape_values_and_gradients(             \
    const unsigned int *,                                                    \
    const Point<dim> *,                                                      \
    const unsigned int,                                                      \
    double *,                                                                \
    Tensor<1, dim> *) const;
  DCMPM_INSTANTIATE(1)
  DCMPM_INSTANTIATE(2)
  DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
} // namespace dcmpm
