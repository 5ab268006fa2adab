#ifndef dcmpm_bench_bench_result_h
#define dcmpm_bench_bench_result_h
// What one benchmark run measures (dcmpm_bench.cc and its references).

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace bench
{
  // Timings: this machine is shared, so every step is timed on its own and
  // the rate is taken from the median step, which ignores the steps that
  // another process interrupted.
  struct Result
  {
    std::vector<double> step_seconds;
    double              particles = 0;
    /// Of the J2 runs: the fraction of particles with eps_p > 0 at the end.
    double                        yielded_fraction = 0;
    std::map<std::string, double> phases;
    /// Of the hand-written loops: sum_p |x_p| + |u_p| after the last step.
    double checksum = 0;
    /// Wall time from the parameter text to a simulator ready to step
    /// (mesh, DoFs, the grid's caches, the particles).
    double setup_seconds = 0;

    void
    add_step(const double seconds, const double n_particles)
    {
      step_seconds.push_back(seconds);
      particles = n_particles;
    }

    double
    rate() const
    {
      std::vector<double> sorted = step_seconds;
      std::sort(sorted.begin(), sorted.end());
      return particles / sorted[sorted.size() / 2];
    }
  };
} // namespace bench

#endif
