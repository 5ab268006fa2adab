#ifndef dcmpm_bench_plain_array_limit_h
#define dcmpm_bench_plain_array_limit_h
// The plain-array limit of the benchmark: the bench's
// explicit step written as fast as this author could write it without a
// mesh library, compiled with -O3 -march=native (plain_array_limit.cc):
//  - structure of arrays for the particles (one array per component),
//    nodes as one contiguous record each (mass, momentum, force; then
//    u^n and u^L), so that a particle's scatter and gather touch one
//    cache line per node;
//  - separable linear weights computed on the fly in each of the two
//    particle passes (4 multiplications per node in 2D) instead of stored;
//  - two particle passes per step: P2G (mass, momentum, internal force),
//    then one fused pass for G2P, the velocity gradient, the stress
//    update, the volume and F;
//  - no DCA (these bodies have no small nodes, so the DCA's weighted
//    velocity is u^L), no energy bookkeeping, no stability monitor.
// `Variant::dcmpm_arithmetic` does what dcmpm's step does per particle
// (Jaumann rate with its spin term, v_p *= det(I + dt L), F_p update);
// `Variant::no_spin_or_f` leaves out the spin term and F (a hypoelastic
// step without rotation): a lower bound on the work of a step.
// No deal.II here.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace bench
{
  enum class Variant
  {
    dcmpm_arithmetic,
    no_spin_or_f
  };

  template <int dim, Variant variant>
  class PlainArrayLimit
  {
  public:
    static constexpr unsigned int n_stress = dim * (dim + 1) / 2;
    static constexpr bool         full = (variant == Variant::dcmpm_arithmetic);

    /// The bench's problem: the middle half of [0,1]^dim with 2^dim
    /// particles per cell of an n^dim grid, v_x = 0.1 sin(3.14 x).
    PlainArrayLimit(const unsigned int n, const double density);

    std::size_t
    size() const
    {
      return mass.size();
    }

    void
    step(const double dt, const double lambda, const double mu);

    /// What the particle arrays hold per particle.
    static constexpr std::size_t
    bytes_per_particle()
    {
      return (2 * dim + 2 + n_stress + (full ? dim * dim + 1 : 0)) *
             sizeof(double);
    }

    /// Sum over the particles of |x_p| + |u_p| (a check that two
    /// implementations computed the same step).
    double
    checksum() const
    {
      double sum = 0;
      for (std::size_t p = 0; p < size(); ++p)
        for (unsigned int d = 0; d < dim; ++d)
          sum += std::abs(x[d][p]) + std::abs(v[d][p]);
      return sum;
    }

  private:
    const unsigned int n;
    const double       h, inverse_h;
    unsigned int       stride[dim];
    // particles, one array per component
    std::vector<double> x[dim], v[dim], mass, volume, stress[n_stress],
      F[full ? dim * dim : 1], strain_energy;
    // nodes: {m, p_0..p_dim-1, f_0..f_dim-1} and then {u_0.., uL_0..}
    std::vector<double> node_sums, node_velocities;
  };

  /// Seconds of each of @p steps steps of the limit (after one untimed
  /// step) on the bench's problem with @p cells cells per direction;
  /// @p checksum gets checksum() after the last step.
  template <int dim, Variant variant>
  std::vector<double>
  limit_step_seconds(const unsigned int cells,
                     const unsigned int steps,
                     double            &checksum);
} // namespace bench

#endif
