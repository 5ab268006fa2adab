#ifndef dcmpm_heat_temperature_fit_h
#define dcmpm_heat_temperature_fit_h

#include <vector>

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;
  template <int dim>
  class Transfer;

  /**
   * The node temperatures of 'Heat conduction/Temperature projection =
   * linear' (doc/heat_conduction.md): replace the lumped projections @p T
   * (sum_p m_p c_p T_p S_i / H_i, H_i = @p capacity) by the values at the
   * nodes of the S_i-weighted linear least-squares fits to the particles
   * around them, T_i - G_i . (x_bar_i - x_i) with x_bar_i the particles'
   * weighted centroid and G_i the fitted gradient: exact for linear fields
   * on any mesh. Where the particles around a node do not span dim
   * directions the lumped value stays (blended towards it as the cloud
   * flattens), and far extrapolation is limited by the node's leverage.
   * @p particle_temperatures are the T_p, @p specific_heats the c of each
   * body. The moments are summed over processes; @p T must hold the
   * lumped values at all local nodes (owned and ghost).
   */
  template <int dim>
  void
  fit_linear_temperatures(const BackgroundGrid<dim> &grid,
                          const Transfer<dim>       &transfer,
                          const ParticleStore<dim>  &particles,
                          const std::vector<double> &particle_temperatures,
                          const std::vector<double> &specific_heats,
                          const std::vector<double> &capacity,
                          std::vector<double>       &T);
} // namespace dcmpm

#endif
