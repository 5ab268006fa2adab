// The plain-array limit (plain_array_limit.h), compiled with -O3
// -march=native (bench/CMakeLists.txt).

#include "plain_array_limit.h"

#include <chrono>

#include "hand_written.h"

namespace bench
{
  namespace
  {
    // Index of component (c, d) of a symmetric tensor in deal.II's order:
    // the diagonal first, then (0,1), (0,2), (1,2).
    template <int dim>
    constexpr unsigned int
    symmetric_index(const unsigned int c, const unsigned int d)
    {
      if (c == d)
        return c;
      const unsigned int a = std::min(c, d), b = std::max(c, d);
      if (dim == 2)
        return 2;
      return (a == 0 ? (b == 1 ? 3 : 4) : 5);
    }

    // The cell of a particle and its separable linear weights.
    template <int dim>
    struct Weights
    {
      unsigned int base;
      double       w[dim][2];
    };

    template <int dim>
    inline Weights<dim>
    weights(const double *const *x,
            const std::size_t    p,
            const double         inverse_h,
            const unsigned int   n,
            const unsigned int  *stride)
    {
      Weights<dim> result;
      result.base = 0;
      for (unsigned int d = 0; d < dim; ++d)
        {
          const double       s = x[d][p] * inverse_h;
          const unsigned int i =
            std::min(n - 1, static_cast<unsigned int>(std::max(0.0, s)));
          const double xi = s - i;
          result.base += i * stride[d];
          result.w[d][0] = 1 - xi;
          result.w[d][1] = xi;
        }
      return result;
    }

    // Value and gradient of the shape function of local node a.
    template <int dim>
    inline void
    shape(const Weights<dim> &wt,
          const unsigned int  a,
          const double        inverse_h,
          double             &N,
          double (&G)[dim])
    {
      N = 1;
      for (unsigned int d = 0; d < dim; ++d)
        N *= wt.w[d][(a >> d) & 1u];
      for (unsigned int d = 0; d < dim; ++d)
        {
          double g = ((a >> d) & 1u) ? inverse_h : -inverse_h;
          for (unsigned int e = 0; e < dim; ++e)
            if (e != d)
              g *= wt.w[e][(a >> e) & 1u];
          G[d] = g;
        }
    }

    template <int dim>
    inline unsigned int
    local_offset(const unsigned int a, const unsigned int *stride)
    {
      unsigned int offset = 0;
      for (unsigned int d = 0; d < dim; ++d)
        offset += ((a >> d) & 1u) * stride[d];
      return offset;
    }
  } // namespace



  template <int dim, Variant variant>
  PlainArrayLimit<dim, variant>::PlainArrayLimit(const unsigned int n,
                                                 const double       density)
    : n(n)
    , h(1.0 / n)
    , inverse_h(n)
  {
    unsigned int n_nodes = 1;
    for (unsigned int d = 0; d < dim; ++d)
      {
        stride[d] = n_nodes;
        n_nodes *= n + 1;
      }
    node_sums.resize(n_nodes * (1 + 2 * dim));
    node_velocities.resize(n_nodes * 2 * dim);
    // The same particles in the same order as the hand-written loop.
    unsigned int total = 1;
    for (unsigned int d = 0; d < dim; ++d)
      total *= n;
    for (unsigned int d = 0; d < dim; ++d)
      {
        x[d].resize(total);
        v[d].assign(total, 0.0);
      }
    double cell_volume = 1;
    for (unsigned int d = 0; d < dim; ++d)
      cell_volume *= h / 2;
    mass.assign(total, density * cell_volume);
    volume.assign(total, cell_volume);
    for (auto &s : stress)
      s.assign(total, 0.0);
    if (full)
      strain_energy.assign(total, 0.0);
    if (full)
      for (unsigned int c = 0; c < dim; ++c)
        for (unsigned int d = 0; d < dim; ++d)
          F[c * dim + d].assign(total, c == d ? 1.0 : 0.0);
    for (unsigned int k = 0; k < total; ++k)
      {
        unsigned int rest = k;
        for (unsigned int d = 0; d < dim; ++d)
          {
            x[d][k] = 0.25 + (rest % n + 0.5) * (0.5 / n);
            rest /= n;
          }
        v[0][k] = 0.1 * std::sin(3.14 * x[0][k]);
      }
  }



  template <int dim, Variant variant>
  void
  PlainArrayLimit<dim, variant>::step(const double dt,
                                      const double lambda,
                                      const double mu)
  {
    constexpr unsigned int nc          = 1u << dim;
    constexpr unsigned int ns          = 1 + 2 * dim; // node record of the sums
    const std::size_t      n_particles = size();
    const double          *xp[dim];
    double                *xw[dim], *vw[dim], *sw[n_stress];
    for (unsigned int d = 0; d < dim; ++d)
      {
        xp[d] = x[d].data();
        xw[d] = x[d].data();
        vw[d] = v[d].data();
      }
    for (unsigned int k = 0; k < n_stress; ++k)
      sw[k] = stress[k].data();
    double *__restrict const sums       = node_sums.data();
    double *__restrict const velocities = node_velocities.data();
    const double *const m               = mass.data();
    double *__restrict const vol        = volume.data();

    // P2G
    std::fill(node_sums.begin(), node_sums.end(), 0.0);
    for (std::size_t p = 0; p < n_particles; ++p)
      {
        const Weights<dim> wt = weights<dim>(xp, p, inverse_h, n, stride);
        double             mv[dim], vs[dim][dim];
        for (unsigned int c = 0; c < dim; ++c)
          {
            mv[c] = m[p] * vw[c][p];
            for (unsigned int d = 0; d < dim; ++d)
              vs[c][d] = -vol[p] * sw[symmetric_index<dim>(c, d)][p];
          }
        for (unsigned int a = 0; a < nc; ++a)
          {
            double N, G[dim];
            shape<dim>(wt, a, inverse_h, N, G);
            double *const node =
              sums + ns * (wt.base + local_offset<dim>(a, stride));
            node[0] += m[p] * N;
            for (unsigned int c = 0; c < dim; ++c)
              {
                node[1 + c] += N * mv[c];
                double f = 0;
                for (unsigned int d = 0; d < dim; ++d)
                  f += vs[c][d] * G[d];
                node[1 + dim + c] += f;
              }
          }
      }

    // Node solve (lumped)
    const std::size_t n_nodes = node_sums.size() / ns;
    for (std::size_t i = 0; i < n_nodes; ++i)
      {
        const double *const node = sums + ns * i;
        double *const       u    = velocities + 2 * dim * i;
        if (node[0] > 0)
          {
            const double inverse_mass = 1 / node[0];
            for (unsigned int c = 0; c < dim; ++c)
              {
                u[c]       = node[1 + c] * inverse_mass;
                u[dim + c] = u[c] + dt * node[1 + dim + c] * inverse_mass;
              }
          }
      }

    // G2P, velocity gradient, stress, volume and F in one pass
    for (std::size_t p = 0; p < n_particles; ++p)
      {
        const Weights<dim> wt      = weights<dim>(xp, p, inverse_h, n, stride);
        double             du[dim] = {}, mean[dim] = {}, L[dim][dim] = {};
        for (unsigned int a = 0; a < nc; ++a)
          {
            double N, G[dim];
            shape<dim>(wt, a, inverse_h, N, G);
            const double *const u =
              velocities + 2 * dim * (wt.base + local_offset<dim>(a, stride));
            for (unsigned int c = 0; c < dim; ++c)
              {
                du[c] += N * (u[dim + c] - u[c]);
                mean[c] += N * (u[dim + c] + u[c]);
                for (unsigned int d = 0; d < dim; ++d)
                  L[c][d] += u[dim + c] * G[d];
              }
          }
        for (unsigned int c = 0; c < dim; ++c)
          {
            vw[c][p] += du[c];
            xw[c][p] += 0.5 * dt * mean[c];
          }
        double trace = 0;
        for (unsigned int c = 0; c < dim; ++c)
          trace += L[c][c];
        double old[n_stress];
        for (unsigned int k = 0; k < n_stress; ++k)
          old[k] = sw[k][p];
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int d = c; d < dim; ++d)
            {
              const double D    = 0.5 * (L[c][d] + L[d][c]);
              double       rate = (c == d ? lambda * trace : 0.0) + 2 * mu * D;
              if (full)
                for (unsigned int e = 0; e < dim; ++e)
                  rate +=
                    0.5 * (L[c][e] - L[e][c]) *
                      old[symmetric_index<dim>(e, d)] -
                    old[symmetric_index<dim>(c, e)] * 0.5 * (L[e][d] - L[d][e]);
              sw[symmetric_index<dim>(c, d)][p] += dt * rate;
            }
        if constexpr (full)
          {
            // the stress power sigma_mid : D dt v_p (dcmpm's strain energy)
            double power = 0;
            for (unsigned int c = 0; c < dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const unsigned int k = symmetric_index<dim>(c, d);
                  power +=
                    0.5 * (old[k] + sw[k][p]) * 0.5 * (L[c][d] + L[d][c]);
                }
            strain_energy[p] += power * dt * vol[p];
          }
        double A[dim][dim];
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int d = 0; d < dim; ++d)
            A[c][d] = (c == d ? 1.0 : 0.0) + dt * L[c][d];
        double det;
        if constexpr (dim == 2)
          det = A[0][0] * A[1][1] - A[0][1] * A[1][0];
        else
          det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
        vol[p] *= det;
        if constexpr (full)
          {
            double Fp[dim][dim];
            for (unsigned int c = 0; c < dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                Fp[c][d] = F[c * dim + d][p];
            for (unsigned int c = 0; c < dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  double sum = 0;
                  for (unsigned int e = 0; e < dim; ++e)
                    sum += A[c][e] * Fp[e][d];
                  F[c * dim + d][p] = sum;
                }
          }
      }
  }



  template <int dim, Variant variant>
  std::vector<double>
  limit_step_seconds(const unsigned int cells,
                     const unsigned int steps,
                     double            &checksum)
  {
    PlainArrayLimit<dim, variant> loop(cells, density);
    const double                  dt = time_step(cells);
    loop.step(dt, lambda(), mu());
    std::vector<double> seconds;
    for (unsigned int s = 0; s < steps; ++s)
      {
        const auto start = std::chrono::steady_clock::now();
        loop.step(dt, lambda(), mu());
        seconds.push_back(std::chrono::duration<double>(
                            std::chrono::steady_clock::now() - start)
                            .count());
      }
    checksum = loop.checksum();
    return seconds;
  }

  template class PlainArrayLimit<2, Variant::dcmpm_arithmetic>;
  template class PlainArrayLimit<3, Variant::dcmpm_arithmetic>;
  template class PlainArrayLimit<2, Variant::no_spin_or_f>;
  template class PlainArrayLimit<3, Variant::no_spin_or_f>;
  template std::vector<double>
  limit_step_seconds<2, Variant::dcmpm_arithmetic>(const unsigned int,
                                                   const unsigned int,
                                                   double &);
  template std::vector<double>
  limit_step_seconds<3, Variant::dcmpm_arithmetic>(const unsigned int,
                                                   const unsigned int,
                                                   double &);
  template std::vector<double>
  limit_step_seconds<2, Variant::no_spin_or_f>(const unsigned int,
                                               const unsigned int,
                                               double &);
  template std::vector<double>
  limit_step_seconds<3, Variant::no_spin_or_f>(const unsigned int,
                                               const unsigned int,
                                               double &);
} // namespace bench
