#include <dcmpm/background_grid.h>
#include <dcmpm/diagnostics.h>
#include <dcmpm/distribution_coefficients.h>
#include <dcmpm/exceptions.h>
#include <dcmpm/node_fields.h>
#include <dcmpm/particle_store.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace dcmpm
{
  template <int dim>
  void
  EnergyBalance<dim>::evaluate(const ParticleStore<dim> &particles,
                               const double              work)
  {
    kinetic       = 0;
    strain        = 0;
    mass          = 0;
    momentum      = 0;
    external_work = work;
    for (unsigned int p = 0; p < particles.size(); ++p)
      {
        kinetic +=
          0.5 * particles.mass[p] * particles.velocity[p].norm_square();
        strain += particles.strain_energy[p];
        mass += particles.mass[p];
        momentum += particles.mass[p] * particles.velocity[p];
      }
  }



  template <int dim>
  StabilityMonitor<dim>::StabilityMonitor(const StabilityParameters &parameters)
    : tolerance(parameters.energy_growth_tolerance)
  {}



  template <int dim>
  void
  StabilityMonitor<dim>::initialize(const EnergyBalance<dim> &energies)
  {
    initial_total = energies.total();
    largest_scale =
      energies.kinetic + energies.strain + std::abs(energies.external_work);
  }



  template <int dim>
  void
  StabilityMonitor<dim>::check(const unsigned int              step,
                               const double                    time,
                               const double                    dt,
                               const EnergyBalance<dim>       &energies,
                               const NodeFields<dim>          &nodes,
                               const BackgroundGrid<dim>      &grid,
                               const DistributionCoefficients &coefficients,
                               const bool                      dca_enabled)
  {
    const double scale =
      energies.kinetic + energies.strain + std::abs(energies.external_work);
    const bool finite = std::isfinite(scale) && std::isfinite(energies.total());
    const bool growing = finite && energies.total() - initial_total >
                                     tolerance * std::max(largest_scale, scale);
    if (finite && !growing)
      {
        largest_scale = std::max(largest_scale, scale);
        return;
      }

    // The node with the largest velocity change is where an explicit
    // instability grows fastest.
    unsigned int worst   = 0;
    double       largest = -1;
    for (unsigned int i = 0; i < nodes.mass.size(); ++i)
      {
        const double change =
          (nodes.lagrangian_velocity[i] - nodes.velocity[i]).norm();
        if (!std::isfinite(change) || change > largest)
          {
            worst   = i;
            largest = change;
            if (!std::isfinite(change))
              break;
          }
      }
    std::ostringstream message;
    message << std::setprecision(4) << "Unstable at step " << step
            << " (t = " << time << ", dt = " << dt << "): "
            << (finite ? "total energy grew from " :
                         "non-finite values; total energy went from ")
            << initial_total << " to " << energies.total()
            << "; it started at node " << worst << " at ("
            << grid.node_position(worst) << ") with mass ratio "
            << coefficients.mass_ratio(worst) << " to its largest neighbour. "
            << (dca_enabled ?
                  "Use a smaller time step." :
                  "Set 'Small mass algorithm = distribution coefficients' or "
                  "use a smaller time step.");
    throw InstabilityError(message.str());
  }



  template <int dim>
  History<dim>::History(const std::string &filename, const bool probe)
    : out(filename)
    , probe(probe)
  {
    DCMPM_CHECK_INPUT(out.good(),
                      "Cannot write the history file <" << filename << ">.");
    out << "step,time,dt,kinetic_energy,strain_energy,external_work,"
           "total_energy";
    const char *axes = "xyz";
    for (unsigned int d = 0; d < dim; ++d)
      out << ",momentum_" << axes[d];
    out << ",mass,smallest_mass_ratio,n_small_nodes,n_particles,dissipation,"
           "cumulative_dissipation,cg_iterations,cg_residual,"
           "staggered_total_energy";
    if (probe)
      for (unsigned int d = 0; d < dim; ++d)
        out << ",probe_displacement_" << axes[d];
    out << '\n';
    out << std::setprecision(12);
  }



  template <int dim>
  void
  History<dim>::write(const unsigned int        step,
                      const double              time,
                      const double              dt,
                      const EnergyBalance<dim> &energies,
                      const StepRecord<dim>    &record)
  {
    out << step << ',' << time << ',' << dt << ',' << energies.kinetic << ','
        << energies.strain << ',' << energies.external_work << ','
        << energies.total();
    for (unsigned int d = 0; d < dim; ++d)
      out << ',' << energies.momentum[d];
    out << ',' << energies.mass << ',' << record.smallest_mass_ratio << ','
        << record.n_small_nodes << ',' << record.n_particles << ','
        << record.dissipation << ',' << record.cumulative_dissipation << ','
        << record.cg_iterations << ',' << record.cg_residual << ','
        << record.staggered_total_energy;
    if (probe)
      for (unsigned int d = 0; d < dim; ++d)
        out << ',' << record.probe_displacement[d];
    out << '\n';
    out.flush();
  }



  template struct EnergyBalance<1>;
  template struct EnergyBalance<2>;
  template struct EnergyBalance<3>;
  template class StabilityMonitor<1>;
  template class StabilityMonitor<2>;
  template class StabilityMonitor<3>;
  template struct StepRecord<1>;
  template struct StepRecord<2>;
  template struct StepRecord<3>;
  template class History<1>;
  template class History<2>;
  template class History<3>;
} // namespace dcmpm
