#ifndef dcmpm_bench_hand_written_h
#define dcmpm_bench_hand_written_h
// The benchmark's problem constants and its first hand-written reference
// loop (arrays of structures, linear hat functions on a uniform grid, no
// mesh library, no DCA, the same arithmetic as dcmpm's step otherwise,
// three particle passes with the weights evaluated twice), compiled with
// deal.II's flags as dcmpm is. The plain-array limit that dcmpm is
// measured against is plain_array_limit.h. No deal.II here.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace bench
{
  constexpr double youngs_modulus = 1e6, poisson_ratio = 0.3, density = 1000;

  inline double
  lambda()
  {
    return youngs_modulus * poisson_ratio /
           ((1 + poisson_ratio) * (1 - 2 * poisson_ratio));
  }

  inline double
  mu()
  {
    return youngs_modulus / (2 * (1 + poisson_ratio));
  }

  inline double
  time_step(const unsigned int cells)
  {
    return 0.1 * (1.0 / cells) / std::sqrt((lambda() + 2 * mu()) / density);
  }

  // The hand-written loop: uniform grid on [0,1]^dim, n cells per direction.
  template <int dim>
  class HandWritten
  {
  public:
    HandWritten(const unsigned int n)
      : n(n)
      , h(1.0 / n)
    {
      unsigned int n_nodes = 1;
      for (unsigned int d = 0; d < dim; ++d)
        {
          stride[d] = n_nodes;
          n_nodes *= n + 1;
        }
      node_mass.resize(n_nodes);
      node_momentum.resize(n_nodes);
      node_force.resize(n_nodes);
      node_velocity.resize(n_nodes);
      node_lagrangian.resize(n_nodes);
      // 2 particles per cell per direction in the middle half
      const unsigned int per_direction = n; // 2 * (n / 2)
      const unsigned int total         = power(per_direction);
      for (unsigned int k = 0; k < total; ++k)
        {
          std::array<double, dim> p;
          unsigned int            rest = k;
          for (unsigned int d = 0; d < dim; ++d)
            {
              p[d] =
                0.25 + (rest % per_direction + 0.5) * (0.5 / per_direction);
              rest /= per_direction;
            }
          x.push_back(p);
          std::array<double, dim> u{};
          u[0] = 0.1 * std::sin(3.14 * p[0]);
          v.push_back(u);
          const double volume = power(h / 2);
          vol.push_back(volume);
          mass.push_back(density * volume);
          sigma.push_back({});
        }
    }

    unsigned int
    size() const
    {
      return x.size();
    }

    void
    step(const double dt)
    {
      constexpr unsigned int nc = 1u << dim;
      std::fill(node_mass.begin(), node_mass.end(), 0.0);
      std::fill(node_momentum.begin(), node_momentum.end(), Vec{});
      std::fill(node_force.begin(), node_force.end(), Vec{});
      unsigned int nodes[nc];
      double       N[nc];
      Vec          G[nc];
      for (unsigned int p = 0; p < x.size(); ++p)
        {
          shape(x[p], nodes, N, G);
          for (unsigned int a = 0; a < nc; ++a)
            {
              const unsigned int i = nodes[a];
              node_mass[i] += mass[p] * N[a];
              for (unsigned int c = 0; c < dim; ++c)
                {
                  node_momentum[i][c] += mass[p] * v[p][c] * N[a];
                  double f = 0;
                  for (unsigned int d = 0; d < dim; ++d)
                    f -= vol[p] * sigma[p][c * dim + d] * G[a][d];
                  node_force[i][c] += f;
                }
            }
        }
      for (unsigned int i = 0; i < node_mass.size(); ++i)
        if (node_mass[i] > 0)
          for (unsigned int c = 0; c < dim; ++c)
            {
              node_velocity[i][c] = node_momentum[i][c] / node_mass[i];
              node_lagrangian[i][c] =
                node_velocity[i][c] + dt * node_force[i][c] / node_mass[i];
            }
      const double l = lambda(), m2 = 2 * mu();
      for (unsigned int p = 0; p < x.size(); ++p)
        {
          shape(x[p], nodes, N, G);
          Vec    du{}, mean{};
          double L[dim][dim] = {};
          for (unsigned int a = 0; a < nc; ++a)
            {
              const unsigned int i = nodes[a];
              for (unsigned int c = 0; c < dim; ++c)
                {
                  du[c] += N[a] * (node_lagrangian[i][c] - node_velocity[i][c]);
                  mean[c] +=
                    N[a] * (node_lagrangian[i][c] + node_velocity[i][c]);
                  for (unsigned int d = 0; d < dim; ++d)
                    L[c][d] += node_lagrangian[i][c] * G[a][d];
                }
            }
          for (unsigned int c = 0; c < dim; ++c)
            {
              v[p][c] += du[c];
              x[p][c] += 0.5 * dt * mean[c];
            }
          // Jaumann rate of linear elasticity, as in dcmpm
          double trace = 0;
          for (unsigned int c = 0; c < dim; ++c)
            trace += L[c][c];
          std::array<double, dim *dim> s = sigma[p];
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              {
                const double D        = 0.5 * (L[c][d] + L[d][c]);
                double       rotation = 0;
                for (unsigned int e = 0; e < dim; ++e)
                  rotation += 0.5 * (L[c][e] - L[e][c]) * s[e * dim + d] -
                              s[c * dim + e] * 0.5 * (L[e][d] - L[d][e]);
                sigma[p][c * dim + d] +=
                  dt * ((c == d ? l * trace : 0.0) + m2 * D + rotation);
              }
          double F[dim][dim];
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int d = 0; d < dim; ++d)
              F[c][d] = (c == d ? 1.0 : 0.0) + dt * L[c][d];
          vol[p] *= determinant(F);
        }
    }

    /// Sum over the particles of |x_p| + |u_p| (compared with the
    /// plain-array limit's in the bench: the same step).
    double
    checksum() const
    {
      double sum = 0;
      for (unsigned int p = 0; p < x.size(); ++p)
        for (unsigned int d = 0; d < dim; ++d)
          sum += std::abs(x[p][d]) + std::abs(v[p][d]);
      return sum;
    }

    static constexpr std::size_t
    bytes_per_particle()
    {
      return (2 * dim + 2 + dim * dim) * sizeof(double);
    }

  private:
    using Vec = std::array<double, dim>;

    template <typename Number>
    static Number
    power(const Number base)
    {
      Number result = 1;
      for (unsigned int d = 0; d < dim; ++d)
        result *= base;
      return result;
    }

    static double
    determinant(const double (&F)[dim][dim])
    {
      if constexpr (dim == 1)
        return F[0][0];
      else if constexpr (dim == 2)
        return F[0][0] * F[1][1] - F[0][1] * F[1][0];
      else
        return F[0][0] * (F[1][1] * F[2][2] - F[1][2] * F[2][1]) -
               F[0][1] * (F[1][0] * F[2][2] - F[1][2] * F[2][0]) +
               F[0][2] * (F[1][0] * F[2][1] - F[1][1] * F[2][0]);
    }

    const unsigned int                         n;
    const double                               h;
    unsigned int                               stride[dim];
    std::vector<Vec>                           x, v;
    std::vector<double>                        mass, vol;
    std::vector<std::array<double, dim * dim>> sigma;
    std::vector<double>                        node_mass;
    std::vector<Vec> node_momentum, node_force, node_velocity, node_lagrangian;

    void
    shape(const Vec &p, unsigned int *nodes, double *N, Vec *G) const
    {
      unsigned int base = 0;
      double       w[dim][2], dw[dim][2];
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double       s = p[d] / h;
          const unsigned int i =
            std::min(n - 1, static_cast<unsigned int>(std::max(0.0, s)));
          const double xi = s - i;
          base += i * stride[d];
          w[d][0]  = 1 - xi;
          w[d][1]  = xi;
          dw[d][0] = -1 / h;
          dw[d][1] = 1 / h;
        }
      for (unsigned int a = 0; a < (1u << dim); ++a)
        {
          unsigned int node  = base;
          double       value = 1;
          for (unsigned int d = 0; d < dim; ++d)
            {
              const unsigned int b = (a >> d) & 1u;
              node += b * stride[d];
              value *= w[d][b];
            }
          nodes[a] = node;
          N[a]     = value;
          for (unsigned int d = 0; d < dim; ++d)
            {
              double g = dw[d][(a >> d) & 1u];
              for (unsigned int e = 0; e < dim; ++e)
                if (e != d)
                  g *= w[e][(a >> e) & 1u];
              G[a][d] = g;
            }
        }
    }
  };


} // namespace bench

#endif
