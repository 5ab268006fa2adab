#ifndef dcmpm_simulator_diagnostics_h
#define dcmpm_simulator_diagnostics_h

#include <dcmpm/base/parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class ParticleStore;
  template <int dim>
  struct NodeFields;
  template <int dim>
  class BackgroundGrid;
  class DistributionCoefficients;

  /**
   * The balance quantities of the particle system at one instant: kinetic
   * energy K = sum_p m_p u_p^2 / 2 (eq. 24), strain energy U (eq. 30, the
   * accumulated stress power for elastic models; the elastic energy a model
   * with dissipation stores), the
   * plastic work W_p (the sum of the particle field
   * Material::plastic_work_field_name, where a model declares it), the work
   * W done on the system by body forces since the start, momentum and mass.
   * K + U + W_p - W stays at its initial value up to O(dt^2) (eq. 32);
   * lumping the mass dissipates a little more (eq. 38).
   */
  template <int dim>
  struct EnergyBalance
  {
    double         kinetic       = 0;
    double         strain        = 0;
    double         external_work = 0;
    double         plastic_work  = 0;
    Tensor<1, dim> momentum;
    double         mass = 0;

    /// K + U + W_p - W.
    double
    total() const
    {
      return kinetic + strain + plastic_work - external_work;
    }

    /// U + W_p: the accumulated stress work.
    double
    internal() const
    {
      return strain + plastic_work;
    }

    /// Sum the particle quantities; @p external_work is carried over.
    void
    evaluate(const ParticleStore<dim> &particles,
             const double              work,
             const MPI_Comm            communicator = MPI_COMM_SELF);

    /// For Boost serialization (checkpoints).
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &kinetic &strain &external_work &plastic_work &momentum &mass;
    }
  };

  /**
   * Stops a run that is blowing up or collapsing: a value that is not
   * finite, a total energy K + U + W_p - W that exceeds its initial value
   * by more than the growth tolerance times the largest of K + U + W_p + |W|
   * seen so far, or that falls below it by more than the loss tolerance
   * times that scale, or a strain energy U below minus the loss tolerance
   * times it (StabilityParameters). The message is
   * one line: the step, time, dt, the node with the largest velocity change
   * (where an explicit instability shows first), its mass ratio, and a hint.
   */
  template <int dim>
  class StabilityMonitor
  {
  public:
    explicit StabilityMonitor(const StabilityParameters &parameters);

    /// Remember the initial state.
    void
    initialize(const EnergyBalance<dim> &energies);

    /**
     * Treat an energy growth below the tolerance times @p floor as
     * round-off even while every energy is smaller (a system at rest has
     * zero energy, and round-off motion would otherwise count as growth).
     */
    void
    set_energy_floor(const double floor)
    {
      largest_scale = std::max(largest_scale, floor);
    }

    /// Throw InstabilityError if the step that led to @p energies blew up;
    /// the message ends with @p advice (what the user can change).
    void
    check(const unsigned int              step,
          const double                    time,
          const double                    dt,
          const EnergyBalance<dim>       &energies,
          const NodeFields<dim>          &nodes,
          const BackgroundGrid<dim>      &grid,
          const DistributionCoefficients &coefficients,
          const std::string              &advice);

    /// For Boost serialization (checkpoints).
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &initial_total &largest_scale;
    }

  private:
    double tolerance;
    double loss_tolerance;
    double initial_total = 0;
    double largest_scale = 0;
  };

  /**
   * What a step reports besides the energies: one row of history.csv.
   */
  template <int dim>
  struct StepRecord
  {
    /// Smallest m_l / max_{N(l)} m_j over nodes with mass.
    double smallest_mass_ratio = 1;
    /// Nodes with 0 < m_l < alpha max_{N(l)} m_j.
    unsigned int n_small_nodes = 0;
    unsigned int n_particles   = 0;
    /// The mass-matrix dissipation D of this step (eqs. 36-37 for lumped
    /// mass): 1/2 (du . M du - sum_p m_p |du_p|^2) >= 0.
    double dissipation = 0;
    /// D summed over all steps so far.
    double cumulative_dissipation = 0;
    /// The staggered total energy of the step from t^n to t^{n+1}:
    /// sum_p m_p u_p^n . u_p^{n+1} / 2 + U^n - W^n. The explicit scheme
    /// conserves it (exactly for a linear oscillator, like leapfrog), while
    /// K + U - W at one instant oscillates about it by O(omega dt).
    double staggered_total_energy = 0;
    /// CG iterations of the step (consistent mass) and largest residual.
    unsigned int cg_iterations = 0;
    double       cg_residual   = 0;
    /// Displacement of the probe particle, if there is one.
    Tensor<1, dim> probe_displacement;
    /// The step plugins' history values, recomputed after every step from
    /// the plugins' state (not part of a checkpoint).
    std::vector<double> plugin_values;
    /// The field interaction's history values (a contact law's: the nodes
    /// in contact, the force of the rigid bodies, ...). Values of one
    /// step, recomputed by every step: not part of a checkpoint.
    std::vector<double> interaction_values;

    /// For Boost serialization (checkpoints).
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &smallest_mass_ratio &n_small_nodes &n_particles &dissipation
        &cumulative_dissipation &staggered_total_energy &cg_iterations
          &cg_residual &probe_displacement;
    }
  };

  /**
   * The CSV history, one row per step or per chosen interval. Each row is
   * flushed so that the file stays valid when a run stops early.
   */
  template <int dim>
  class History
  {
  public:
    /// Open @p filename and write the header; with @p probe the columns
    /// probe_displacement_x, ... follow.
    /// In a parallel run only process 0 of @p communicator writes.
    /// With @p resume_at > 0 (a resumed run), the file is cut to that many
    /// bytes (what bytes_written() said at the checkpoint) and continued.
    History(const std::string              &filename,
            const bool                      probe,
            const MPI_Comm                  communicator        = MPI_COMM_SELF,
            const std::uint64_t             resume_at           = 0,
            const std::vector<std::string> &interaction_columns = {},
            const std::vector<std::string> &plugin_columns      = {});

    /// The size of the file so far (on process 0; 0 elsewhere).
    std::uint64_t
    bytes_written();

    /// One row.
    void
    write(const unsigned int        step,
          const double              time,
          const double              dt,
          const EnergyBalance<dim> &energies,
          const StepRecord<dim>    &record);

  private:
    std::ofstream out;
    bool          active;
    bool          probe;
    /// Columns of the field interaction (StepRecord::interaction_values),
    /// before the probe's.
    unsigned int n_interaction_columns;
    /// Columns of the step plugins (StepRecord::plugin_values), last.
    unsigned int n_plugin_columns;
  };
} // namespace dcmpm

#endif
