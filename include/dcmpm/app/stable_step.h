#ifndef dcmpm_app_stable_step_h
#define dcmpm_app_stable_step_h

#include <dcmpm/base/parameters.h>

#include <iosfwd>

namespace dcmpm
{
  /// What the stable-step search found for one small mass algorithm.
  struct StableStepResult
  {
    /// The largest step tried that stayed stable to the end time.
    double largest_stable = 0;
    /// The smallest step tried that became unstable.
    double smallest_unstable = 0;
    /// The CFL-1 step h_min / max_p (c_p + |u_p|) of the initial state.
    double cfl_step = 0;
    /// Number of runs the search made.
    unsigned int n_runs = 0;
    /// Whether the upper end was found: false if even 16 times the upper
    /// bound was stable.
    bool bracketed = true;
  };

  /**
   * Whether the case of @p parameters, run with the fixed step @p dt up to
   * its end time without writing files, stays stable: the stability monitor
   * does not stop it and no particle flies out of the mesh.
   */
  bool
  is_stable(const Parameters &parameters, const double dt);

  /**
   * Bisect (geometrically) the largest fixed time step for which the case
   * stays stable up to 'Simulation/End time', between the bounds of
   * 'Stable step finder'. Throws InputError if even the lower bound is
   * unstable.
   */
  StableStepResult
  find_largest_stable_step(const Parameters &parameters);

  /**
   * What `dcmpm --find-stable-step` does: search with the distribution
   * coefficients and without (or with the file's algorithm only), and print
   * a table of the steps, their CFL numbers and the ratio to @p out.
   */
  void
  report_stable_steps(const Parameters &parameters, std::ostream &out);
} // namespace dcmpm

#endif
