#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/simulator/diagnostics.h>
#include <dcmpm/transfer/node_fields.h>

#include <deal.II/base/patterns.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace dcmpm
{
  template <int dim>
  void
  EnergyBalance<dim>::evaluate(const ParticleStore<dim> &particles,
                               const double              work,
                               const MPI_Comm            communicator)
  {
    kinetic       = 0;
    strain        = 0;
    plastic_work  = 0;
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
    // The dissipated part of the stress work, where a model keeps it.
    const unsigned int dissipated =
      particles.field_index(Material::plastic_work_field_name);
    if (dissipated != numbers::invalid_unsigned_int)
      for (const double w : particles.template field<double>(dissipated))
        plastic_work += w;
    if (Utilities::MPI::n_mpi_processes(communicator) > 1)
      {
        // One reduction for all sums over the particles of every process.
        double local[4 + dim] = {kinetic, strain, mass, plastic_work};
        for (unsigned int d = 0; d < dim; ++d)
          local[4 + d] = momentum[d];
        double global[4 + dim];
        Utilities::MPI::sum(ArrayView<const double>(local, 4 + dim),
                            communicator,
                            ArrayView<double>(global, 4 + dim));
        kinetic      = global[0];
        strain       = global[1];
        mass         = global[2];
        plastic_work = global[3];
        for (unsigned int d = 0; d < dim; ++d)
          momentum[d] = global[4 + d];
      }
  }



  template <int dim>
  StabilityMonitor<dim>::StabilityMonitor(const StabilityParameters &parameters)
    : tolerance(parameters.energy_growth_tolerance)
    , loss_tolerance(parameters.energy_loss_tolerance)
  {}



  template <int dim>
  void
  StabilityMonitor<dim>::initialize(const EnergyBalance<dim> &energies)
  {
    initial_total = energies.total();
    largest_scale =
      energies.kinetic + energies.internal() + std::abs(energies.external_work);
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
                               const std::string              &advice)
  {
    const double scale =
      energies.kinetic + energies.internal() + std::abs(energies.external_work);
    const double energy_scale = std::max(largest_scale, scale);
    const bool finite = std::isfinite(scale) && std::isfinite(energies.total());
    const bool growing =
      finite && energies.total() - initial_total > tolerance * energy_scale;
    // A run can also be ruined by collapse instead of growth (an unstable
    // stress update that drives the strain energy far negative while the
    // velocities stay bounded). Energy leaves the balance legitimately
    // (inelastic contact, the lumped mass's dissipation, eq. 37, particles
    // removed at the mesh's edge) but never more than the system ever
    // held, and a strain energy measured from a stress-free state is never
    // negative beyond the round-off of its rate integration.
    const bool collapsing =
      finite && loss_tolerance > 0 &&
      initial_total - energies.total() > loss_tolerance * energy_scale;
    const bool negative_strain =
      finite && loss_tolerance > 0 &&
      energies.strain < -loss_tolerance * energy_scale;
    if (finite && !growing && !collapsing && !negative_strain)
      {
        largest_scale = std::max(largest_scale, scale);
        return;
      }

    // The node with the largest velocity change is where an explicit
    // instability grows fastest: search the owned nodes of every process.
    unsigned int worst   = 0;
    double       largest = -1;
    for (unsigned int i = 0; i < grid.n_owned_nodes(); ++i)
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
    // (change, global index, mass ratio, position) of each process's worst
    std::vector<double> candidate = {std::isfinite(largest) ? largest : 1e300,
                                     double(grid.global_node(worst)),
                                     coefficients.mass_ratio(worst)};
    for (unsigned int d = 0; d < dim; ++d)
      candidate.push_back(grid.node_position(worst)[d]);
    if (grid.n_owned_nodes() == 0)
      candidate[0] = -2;
    for (const auto &other :
         Utilities::MPI::all_gather(grid.get_communicator(), candidate))
      if (other[0] > candidate[0])
        candidate = other;
    Point<dim> position;
    for (unsigned int d = 0; d < dim; ++d)
      position[d] = candidate[3 + d];
    std::ostringstream message;
    message << std::setprecision(4) << "Unstable at step " << step
            << " (t = " << time << ", dt = " << dt << "): "
            << (!finite ? "non-finite values; total energy went from " :
                growing ? "total energy grew from " :
                          "total energy fell from ")
            << initial_total << " to " << energies.total();
    if (finite && !growing)
      message << (negative_strain ? ", the strain energy to " :
                                    ", the strain energy is ")
              << energies.strain << " (largest energy so far " << energy_scale
              << ", 'Energy loss tolerance' " << loss_tolerance << ")";
    message << "; it started at node "
            << static_cast<types::global_dof_index>(candidate[1]) << " at ("
            << position << ") with mass ratio " << candidate[2]
            << " to its largest neighbour. " << advice;
    throw InstabilityError(message.str());
  }



  template <int dim>
  History<dim>::History(const std::string              &filename,
                        const bool                      probe,
                        const MPI_Comm                  communicator,
                        const std::uint64_t             resume_at,
                        const std::vector<std::string> &interaction_columns,
                        const std::vector<std::string> &plugin_columns)
    : active(Utilities::MPI::this_mpi_process(communicator) == 0)
    , probe(probe)
    , n_interaction_columns(interaction_columns.size())
    , n_plugin_columns(plugin_columns.size())
  {
    // Process 0 writes; every process learns whether it could.
    std::string message;
    if (active && resume_at > 0)
      {
        // Drop the rows the interrupted run wrote after its checkpoint.
        std::error_code      error;
        const std::uintmax_t size = std::filesystem::file_size(filename, error);
        if (error || size < resume_at)
          message = "The history file <" + filename +
                    "> is shorter than when the checkpoint was written: it "
                    "was changed or replaced since.";
        else
          {
            std::filesystem::resize_file(filename, resume_at, error);
            out.open(filename, std::ios::app);
          }
      }
    else if (active)
      out.open(filename);
    if (active && message.empty() && !out.good())
      message = "Cannot write the history file <" + filename + ">.";
    message = Utilities::MPI::broadcast(communicator, message, 0);
    DCMPM_CHECK_INPUT(message.empty(), message);
    out << std::setprecision(17);
    if (!active || resume_at > 0)
      return;
    out << "step,time,dt,kinetic_energy,strain_energy,external_work,"
           "total_energy";
    const char *axes = "xyz";
    for (unsigned int d = 0; d < dim; ++d)
      out << ",momentum_" << axes[d];
    out << ",mass,smallest_mass_ratio,n_small_nodes,n_particles,dissipation,"
           "cumulative_dissipation,cg_iterations,cg_residual,"
           "staggered_total_energy,plastic_work";
    for (const std::string &column : interaction_columns)
      out << ',' << column;
    if (probe)
      for (unsigned int d = 0; d < dim; ++d)
        out << ",probe_displacement_" << axes[d];
    for (const std::string &column : plugin_columns)
      out << ',' << column;
    out << '\n';
  }



  template <int dim>
  std::uint64_t
  History<dim>::bytes_written()
  {
    return active ? static_cast<std::uint64_t>(out.tellp()) : 0;
  }



  template <int dim>
  void
  History<dim>::write(const unsigned int        step,
                      const double              time,
                      const double              dt,
                      const EnergyBalance<dim> &energies,
                      const StepRecord<dim>    &record)
  {
    if (!active)
      return;
    out << step << ',' << time << ',' << dt << ',' << energies.kinetic << ','
        << energies.strain << ',' << energies.external_work << ','
        << energies.total();
    for (unsigned int d = 0; d < dim; ++d)
      out << ',' << energies.momentum[d];
    out << ',' << energies.mass << ',' << record.smallest_mass_ratio << ','
        << record.n_small_nodes << ',' << record.n_particles << ','
        << record.dissipation << ',' << record.cumulative_dissipation << ','
        << record.cg_iterations << ',' << record.cg_residual << ','
        << record.staggered_total_energy << ',' << energies.plastic_work;
    Assert(record.interaction_values.size() == n_interaction_columns,
           ExcDimensionMismatch(record.interaction_values.size(),
                                n_interaction_columns));
    for (const double value : record.interaction_values)
      out << ',' << value;
    if (probe)
      for (unsigned int d = 0; d < dim; ++d)
        out << ',' << record.probe_displacement[d];
    Assert(record.plugin_values.size() == n_plugin_columns,
           ExcDimensionMismatch(record.plugin_values.size(), n_plugin_columns));
    for (const double value : record.plugin_values)
      out << ',' << value;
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



  void
  StabilityParameters::visit(ParameterVisitor &v)
  {
    v.entry(
      "Energy growth tolerance",
      energy_growth_tolerance,
      Patterns::Double(0),
      "The run stops as unstable when the total energy (kinetic + strain "
      "+ plastic work - external work) exceeds its initial value by this fraction of the "
      "largest energy seen so far, or when any value is not finite. The "
      "explicit scheme's energy oscillates by O(omega dt) without growing "
      "(a few per cent at CFL 0.3 after a sudden start); a blow-up grows "
      "exponentially, so the default 0.2 separates the two.");
    v.entry(
      "Energy loss tolerance",
      energy_loss_tolerance,
      Patterns::Double(0),
      "The run also stops as unstable when the total energy falls below its "
      "initial value by more than this fraction of the largest energy seen "
      "so far, or the strain energy falls below minus this fraction of it: a "
      "stress update ruined by an instability can drive the strain energy "
      "far negative while the velocities stay bounded. A run loses energy "
      "legitimately (inelastic contact, the lumped mass's dissipation, "
      "particles removed at the mesh's edge), but never more than the "
      "energy it ever held, and a stored energy is not negative: the "
      "default 1 trips only on what no physical run does. 0: not checked.");
  }
} // namespace dcmpm
