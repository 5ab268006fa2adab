#ifndef dcmpm_tests_probe_crossings_h
#define dcmpm_tests_probe_crossings_h
// Run a simulation to its end and return the times at which the x
// displacement of its probe particle changes sign (linear interpolation
// between steps): half periods of a vibration.

#include <dcmpm/simulator/simulator.h>

#include <vector>

template <int dim>
std::vector<double>
probe_zero_crossings(dcmpm::Simulator<dim> &simulator)
{
  std::vector<double> crossings;
  double              previous = 0, previous_time = 0;
  while (!simulator.finished())
    {
      simulator.advance();
      const double d = simulator.get_step_record().probe_displacement[0];
      if (previous != 0 && previous * d <= 0)
        crossings.push_back(previous_time +
                            (simulator.get_time() - previous_time) * previous /
                              (previous - d));
      previous      = d;
      previous_time = simulator.get_time();
    }
  return crossings;
}

#endif
