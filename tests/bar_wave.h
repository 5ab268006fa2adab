#ifndef dcmpm_tests_bar_wave_h
#define dcmpm_tests_bar_wave_h

// The wave-equation solution of the paper's Example 2 and the measurement of
// the tip's period and amplitude, shared by the vibrating-bar tests.
//
// A bar on [0, L], fixed at 0, free at L, at rest in its reference shape with
// velocity v0(x) = 100 x. With k_n = (2n - 1) pi / (2 L) and w_n = c k_n:
//   d(x, t) = sum_n b_n / w_n sin(w_n t) sin(k_n x),
//   b_n = (2 / L) int_0^L 100 x sin(k_n x) dx = 200 (-1)^(n+1) / (L k_n^2),
// so the tip moves as d(L, t) = sum_n 200 / (L c k_n^3) sin(w_n t), with
// period 4 L / c and half-period zeros.

#include <dcmpm/simulator/simulator.h>

#include <cmath>
#include <vector>

namespace bar
{
  constexpr double length  = 0.5032;
  constexpr double density = 2.0;
  constexpr double modulus = 1e11;

  inline double
  wave_speed()
  {
    return std::sqrt(modulus / density);
  }

  inline double
  period()
  {
    return 4 * length / wave_speed();
  }

  /// Tip displacement of the wave-equation solution.
  inline double
  tip_displacement(const double t)
  {
    double d = 0;
    for (unsigned int n = 1; n <= 4000; ++n)
      {
        const double k = (2.0 * n - 1) * M_PI / (2 * length);
        d += 200 / (length * wave_speed() * k * k * k) *
             std::sin(wave_speed() * k * t);
      }
    return d;
  }

  /// The largest tip displacement of the wave-equation solution.
  inline double
  amplitude()
  {
    // The maximum is at a quarter period (all modes peak together there).
    return tip_displacement(period() / 4);
  }

  /// Tip displacement history of a run and what it shows.
  struct Record
  {
    std::vector<double> times;
    std::vector<double> displacements;

    /// Period from the zero crossings after t = 0 (half a period apart).
    double
    measured_period() const
    {
      std::vector<double> crossings;
      for (unsigned int k = 2; k < times.size(); ++k)
        if ((displacements[k - 1] > 0) != (displacements[k] > 0))
          {
            const double s =
              displacements[k - 1] / (displacements[k - 1] - displacements[k]);
            crossings.push_back(times[k - 1] + s * (times[k] - times[k - 1]));
          }
      if (crossings.size() < 2)
        return 0;
      return 2 * (crossings.back() - crossings.front()) /
             (crossings.size() - 1);
    }

    double
    measured_amplitude() const
    {
      double largest = 0;
      for (const double d : displacements)
        largest = std::max(largest, std::abs(d));
      return largest;
    }
  };

  /// Run @p simulator to its end, recording the particle with id @p tip_id.
  template <int dim>
  Record
  run_and_record(dcmpm::Simulator<dim> &simulator, const unsigned int tip_id)
  {
    const auto find_tip = [&]() {
      const auto &p = simulator.get_particles();
      for (unsigned int k = 0; k < p.size(); ++k)
        if (p.id[k] == tip_id)
          return p.position[k][0];
      return 0.0;
    };
    const double x0 = find_tip();
    Record       record;
    record.times.push_back(0);
    record.displacements.push_back(0);
    while (!simulator.finished())
      {
        simulator.advance();
        record.times.push_back(simulator.get_time());
        record.displacements.push_back(find_tip() - x0);
      }
    return record;
  }
} // namespace bar

#endif
