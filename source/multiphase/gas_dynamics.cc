#include <dcmpm/base/exceptions.h>
#include <dcmpm/multiphase/gas_dynamics.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace dcmpm
{
  namespace Multiphase
  {
    namespace
    {
      template <int dim>
      using Conserved = std::array<double, dim + 2>;

      template <int dim>
      struct Primitive
      {
        double         density;
        Tensor<1, dim> velocity;
        double         pressure;
        double         energy; // rho E
      };

      template <int dim>
      Primitive<dim>
      primitive(const double *u, const double gamma)
      {
        Primitive<dim> w;
        w.density = u[0];
        for (unsigned int d = 0; d < dim; ++d)
          w.velocity[d] = u[1 + d] / u[0];
        w.energy = u[dim + 1];
        w.pressure =
          (gamma - 1) * (w.energy - 0.5 * w.density * w.velocity.norm_square());
        return w;
      }

      template <int dim>
      Conserved<dim>
      conserved_of(const double          density,
                   const Tensor<1, dim> &velocity,
                   const double          pressure,
                   const double          gamma)
      {
        Conserved<dim> u;
        u[0] = density;
        for (unsigned int d = 0; d < dim; ++d)
          u[1 + d] = density * velocity[d];
        u[dim + 1] =
          pressure / (gamma - 1) + 0.5 * density * velocity.norm_square();
        return u;
      }

      /**
       * The HLLC flux through a face of unit normal @p n between the states
       * @p left (inside) and @p right (Toro 2009, eqs. 10.37-10.39 with the
       * wave speeds of eq. 10.48 and S* of eq. 10.37).
       */
      template <int dim>
      Conserved<dim>
      hllc_flux(const Primitive<dim> &left,
                const Primitive<dim> &right,
                const Tensor<1, dim> &n,
                const double          gamma)
      {
        const double ul = left.velocity * n, ur = right.velocity * n;
        const double cl = std::sqrt(gamma * left.pressure / left.density);
        const double cr = std::sqrt(gamma * right.pressure / right.density);
        const double sl = std::min(ul - cl, ur - cr);
        const double sr = std::max(ul + cl, ur + cr);
        const double s_star =
          (right.pressure - left.pressure + left.density * ul * (sl - ul) -
           right.density * ur * (sr - ur)) /
          (left.density * (sl - ul) - right.density * (sr - ur));

        const auto physical = [&n](const Primitive<dim> &w, const double un) {
          Conserved<dim> f;
          f[0] = w.density * un;
          for (unsigned int d = 0; d < dim; ++d)
            f[1 + d] = w.density * w.velocity[d] * un + w.pressure * n[d];
          f[dim + 1] = (w.energy + w.pressure) * un;
          return f;
        };
        // F*_K = F_K + S_K (U*_K - U_K).
        const auto star =
          [&](const Primitive<dim> &w, const double un, const double s) {
            Conserved<dim>       f      = physical(w, un);
            const double         factor = w.density * (s - un) / (s - s_star);
            const Tensor<1, dim> velocity_star = w.velocity + (s_star - un) * n;
            const double         energy_star =
              factor *
              (w.energy / w.density +
               (s_star - un) * (s_star + w.pressure / (w.density * (s - un))));
            f[0] += s * (factor - w.density);
            for (unsigned int d = 0; d < dim; ++d)
              f[1 + d] +=
                s * (factor * velocity_star[d] - w.density * w.velocity[d]);
            f[dim + 1] += s * (energy_star - w.energy);
            return f;
          };
        if (sl >= 0)
          return physical(left, ul);
        if (s_star >= 0)
          return star(left, ul, sl);
        if (sr > 0)
          return star(right, ur, sr);
        return physical(right, ur);
      }
    } // namespace



    template <int dim>
    GasDynamics<dim>::GasDynamics(
      const BackgroundGrid<dim>                             &grid,
      const DualMesh<dim>                                   &dual,
      const double                                           gamma,
      const std::map<types::boundary_id, BoundaryCondition> &boundaries,
      const unsigned int                                     order)
      : grid(grid)
      , dual(dual)
      , gamma(gamma)
      , order(order)
      , boundaries(boundaries)
      , conserved(grid.n_nodes() * n_components, 0.0)
      , residual(grid.n_nodes() * n_components, 0.0)
    {
      DCMPM_CHECK_INPUT(order == 1 || order == 2,
                        "The gas scheme's order is " << order
                                                     << "; it is 1 or 2.");
      DCMPM_CHECK_INPUT(gamma > 1,
                        "The adiabatic exponent of the gas is "
                          << gamma << "; an ideal gas needs gamma > 1.");
    }



    template <int dim>
    void
    GasDynamics<dim>::set_state(
      const std::function<State(const Point<dim> &)> &state)
    {
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          const State w = state(grid.node_position(i));
          DCMPM_CHECK_INPUT(w.density > 0 && w.pressure > 0,
                            "The gas at (" << grid.node_position(i)
                                           << ") has density " << w.density
                                           << " and pressure " << w.pressure
                                           << "; both must be positive.");
          const Conserved<dim> u =
            conserved_of<dim>(w.density, w.velocity, w.pressure, gamma);
          std::copy(u.begin(), u.end(), &conserved[i * n_components]);
        }
    }



    template <int dim>
    typename GasDynamics<dim>::State
    GasDynamics<dim>::state(const unsigned int i) const
    {
      const Primitive<dim> w =
        primitive<dim>(&conserved[i * n_components], gamma);
      return {w.density, w.velocity, w.pressure};
    }



    template <int dim>
    double
    GasDynamics<dim>::stable_time_step(const double courant) const
    {
      std::vector<double> rate(grid.n_nodes(), 0.0);
      const auto speed = [this](const unsigned int i, const Tensor<1, dim> &n) {
        const Primitive<dim> w =
          primitive<dim>(&conserved[i * n_components], gamma);
        return std::abs(w.velocity * n) +
               std::sqrt(gamma * w.pressure / w.density);
      };
      for (const auto &face : dual.faces())
        {
          const double         a = face.area.norm();
          const Tensor<1, dim> n = face.area / a;
          const double         s =
            std::max(speed(face.first, n), speed(face.second, n));
          rate[face.first] += a * s;
          rate[face.second] += a * s;
        }
      for (const auto &face : dual.boundary_faces())
        {
          const double a = face.area.norm();
          rate[face.node] += a * speed(face.node, face.area / a);
        }
      grid.sum_over_processes(rate.data(), 1);
      double step = std::numeric_limits<double>::max();
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        if (rate[i] > 0)
          step = std::min(step, dual.volume(i) / rate[i]);
      return courant * Utilities::MPI::min(step, grid.get_communicator());
    }



    template <int dim>
    void
    GasDynamics<dim>::compute_residual(std::vector<double> &state,
                                       std::vector<double> &result) const
    {
      constexpr unsigned int nc = n_components;
      grid.update_ghosts(state.data(), nc);
      const unsigned int n_nodes = grid.n_nodes();
      // Primitive variables (rho, u, p) per node: what is reconstructed.
      std::vector<double> w(n_nodes * nc);
      for (unsigned int i = 0; i < n_nodes; ++i)
        {
          const Primitive<dim> p = primitive<dim>(&state[i * nc], gamma);
          w[i * nc]              = p.density;
          for (unsigned int d = 0; d < dim; ++d)
            w[i * nc + 1 + d] = p.velocity[d];
          w[i * nc + dim + 1] = p.pressure;
        }
      const auto to_primitive = [this](const double *v) {
        Primitive<dim> p;
        p.density = v[0];
        for (unsigned int d = 0; d < dim; ++d)
          p.velocity[d] = v[1 + d];
        p.pressure = v[dim + 1];
        p.energy =
          p.pressure / (gamma - 1) + 0.5 * p.density * p.velocity.norm_square();
        return p;
      };

      // Second order: Green-Gauss gradients of the primitive variables on
      // the control volumes, grad w_i = (1/V_i) sum over the faces of the
      // face value times the outward area vector.
      std::vector<Tensor<1, dim>> gradient;
      if (order == 2)
        {
          gradient.assign(n_nodes * nc, Tensor<1, dim>());
          for (const auto &face : dual.faces())
            for (unsigned int k = 0; k < nc; ++k)
              {
                const Tensor<1, dim> g =
                  0.5 * (w[face.first * nc + k] + w[face.second * nc + k]) *
                  face.area;
                gradient[face.first * nc + k] += g;
                gradient[face.second * nc + k] -= g;
              }
          for (const auto &face : dual.boundary_faces())
            for (unsigned int k = 0; k < nc; ++k)
              gradient[face.node * nc + k] += w[face.node * nc + k] * face.area;
          grid.sum_over_processes(reinterpret_cast<double *>(gradient.data()),
                                  nc * dim);
          for (unsigned int i = 0; i < n_nodes; ++i)
            for (unsigned int k = 0; k < nc; ++k)
              gradient[i * nc + k] /= dual.volume(i);
        }
      // Van Leer's limited average of two slopes (zero at an extremum).
      const auto limited = [](const double a, const double b) {
        return (a * b > 0) ? 2 * a * b / (a + b) : 0.0;
      };

      std::fill(result.begin(), result.end(), 0.0);
      const auto add = [&result](const unsigned int    i,
                                 const double          factor,
                                 const Conserved<dim> &f) {
        for (unsigned int k = 0; k < nc; ++k)
          result[i * nc + k] += factor * f[k];
      };
      std::array<double, nc> left, right;
      for (const auto &face : dual.faces())
        {
          const unsigned int i = face.first, j = face.second;
          std::copy(&w[i * nc], &w[i * nc] + nc, left.begin());
          std::copy(&w[j * nc], &w[j * nc] + nc, right.begin());
          if (order == 2)
            {
              // The upwind-biased MUSCL slopes along the edge (Blazek,
              // "Computational Fluid Dynamics: Principles and
              // Applications", 2nd ed., Elsevier 2005, section 5.3.3):
              // 2 grad w . d - (w_j - w_i) against w_j - w_i on each side.
              const Tensor<1, dim> d =
                grid.node_position(j) - grid.node_position(i);
              for (unsigned int k = 0; k < nc; ++k)
                {
                  const double delta = right[k] - left[k];
                  left[k] +=
                    0.5 *
                    limited(2 * (gradient[i * nc + k] * d) - delta, delta);
                  right[k] -=
                    0.5 *
                    limited(2 * (gradient[j * nc + k] * d) - delta, delta);
                }
              // Keep the face states physical: first order where not.
              if (!(left[0] > 0 && left[dim + 1] > 0 && right[0] > 0 &&
                    right[dim + 1] > 0))
                {
                  std::copy(&w[i * nc], &w[i * nc] + nc, left.begin());
                  std::copy(&w[j * nc], &w[j * nc] + nc, right.begin());
                }
            }
          const double         a = face.area.norm();
          const Tensor<1, dim> n = face.area / a;
          const Conserved<dim> f = hllc_flux<dim>(to_primitive(left.data()),
                                                  to_primitive(right.data()),
                                                  n,
                                                  gamma);
          add(i, -a, f);
          add(j, a, f);
        }
      for (const auto &face : dual.boundary_faces())
        {
          const double         a = face.area.norm();
          const Tensor<1, dim> n = face.area / a;
          const Primitive<dim> inside =
            primitive<dim>(&state[face.node * nc], gamma);
          Primitive<dim> outside = inside;
          const auto     found   = boundaries.find(face.boundary_id);
          using Type             = typename BoundaryCondition::Type;
          const Type type =
            (found == boundaries.end() ? Type::wall : found->second.type);
          switch (type)
            {
              case Type::transmissive:
                break;
              case Type::wall:
                outside.velocity -= 2 * (inside.velocity * n) * n;
                break;
              case Type::inflow:
                outside.density  = found->second.outside.density;
                outside.velocity = found->second.outside.velocity;
                break;
              case Type::pressure_outlet:
                outside.pressure = found->second.outside.pressure;
                break;
            }
          outside.energy =
            outside.pressure / (gamma - 1) +
            0.5 * outside.density * outside.velocity.norm_square();
          add(face.node, -a, hllc_flux<dim>(inside, outside, n, gamma));
        }
      grid.sum_over_processes(result.data(), nc);
    }



    template <int dim>
    void
    GasDynamics<dim>::update(const std::vector<double> &base,
                             const double               dt,
                             std::vector<double>       &state) const
    {
      for (unsigned int i = 0; i < grid.n_nodes(); ++i)
        {
          double *u = &state[i * n_components];
          for (unsigned int k = 0; k < n_components; ++k)
            u[k] = base[i * n_components + k] +
                   dt / dual.volume(i) * residual[i * n_components + k];
          const Primitive<dim> w = primitive<dim>(u, gamma);
          if (!(w.density > 0) || !(w.pressure > 0))
            {
              std::ostringstream message;
              message << "The gas at node " << grid.global_node(i) << " at ("
                      << grid.node_position(i) << ") reached density "
                      << w.density << " and pressure " << w.pressure
                      << " (dt = " << dt << "): use a smaller time step.";
              throw InstabilityError(message.str());
            }
        }
    }



    template <int dim>
    void
    GasDynamics<dim>::advance(const double dt)
    {
      compute_residual(conserved, residual);
      if (order == 1)
        {
          update(conserved, dt, conserved);
          return;
        }
      // Heun's method (the two-stage strong-stability-preserving
      // Runge-Kutta scheme): U1 = U + dt R(U), U = (U + U1 + dt R(U1)) / 2.
      std::vector<double> stage(conserved.size());
      update(conserved, dt, stage);
      compute_residual(stage, residual);
      update(stage, dt, stage);
      for (unsigned int k = 0; k < conserved.size(); ++k)
        conserved[k] = 0.5 * (conserved[k] + stage[k]);
    }



    template <int dim>
    std::array<double, GasDynamics<dim>::n_components>
    GasDynamics<dim>::totals() const
    {
      std::array<double, n_components> sums{};
      for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
        for (unsigned int k = 0; k < n_components; ++k)
          sums[k] += dual.volume(i) * conserved[i * n_components + k];
      std::array<double, n_components> global{};
      Utilities::MPI::sum(ArrayView<const double>(sums.data(), n_components),
                          grid.get_communicator(),
                          ArrayView<double>(global.data(), n_components));
      return global;
    }



    template class GasDynamics<1>;
    template class GasDynamics<2>;
    template class GasDynamics<3>;
  } // namespace Multiphase
} // namespace dcmpm
