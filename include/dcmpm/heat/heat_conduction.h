#ifndef dcmpm_heat_heat_conduction_h
#define dcmpm_heat_heat_conduction_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/dca/small_node_criterion.h>
#include <dcmpm/simulator/step_plugin.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <mpi.h>

namespace dealii
{
  template <int dim, typename Number>
  class Function;
}

namespace dcmpm
{
  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class NodeFields;
  template <int dim>
  class ParticleStore;
  template <int dim>
  class Transfer;

  /// Where the temperature gradient of a conduction step comes from.
  enum class TemperatureGradient
  {
    /// From the node temperatures projected from the particles this step.
    projected,
    /// Carried by the particles, updated at the end of a step from the
    /// updated node temperatures T + dT (as the stress is updated from the
    /// updated velocities).
    updated
  };

  /// How the node temperatures are projected from the particles.
  enum class TemperatureProjection
  {
    /// T_i = sum_p m_p c_p T_p S_i / H_i (the form of eq. 13).
    lumped,
    /// The value at the node of the S_i-weighted linear least-squares fit
    /// to the particles around it: exact for linear fields on any mesh.
    linear
  };

  /// The entries of subsection "Heat conduction" (its `Enabled` is the
  /// step plugins' switch; the mechanics switch is `Simulation/Mechanics`).
  struct HeatConductionParameters
  {
    /// Boundary id -> temperature held at the nodes of its faces.
    std::map<unsigned int, double> fixed_temperature;
    /// Boundary id -> heat flux into the body per unit area.
    std::map<unsigned int, double> heat_flux;
    /// Where the gradient that gives the heat flow comes from.
    TemperatureGradient temperature_gradient = TemperatureGradient::projected;
    /// How the node temperatures come from the particles.
    TemperatureProjection temperature_projection =
      TemperatureProjection::linear;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/heat/heat_conduction.cc).
    void
    visit(ParameterVisitor &visitor);
  };


  /**
   * Heat conduction on the particles with the distribution coefficients
   * carried over to nodes of small heat capacity (doc/heat_conduction.md).
   *
   * Each step, with the shape functions at x_p^n:
   *  1. P2G: the lumped node heat capacity H_i = sum_p m_p c_p S_i(x_p) and
   *     the thermal energy sum_p m_p c_p T_p S_i(x_p), so T_i = that / H_i
   *     (the projection of eq. 13 with m c for m);
   *  2. small nodes by the node heat capacities (the algorithm's threshold:
   *     'auto', a node's own stable step 2 H_l / K_l below dt, or the ratio
   *     H_l < alpha max H_j), coefficients C_li from sqrt(H_i) (eq. 41);
   *  3. the C-weighted node temperatures T_hat = C T (as eq. 29 weights the
   *     velocities), the particle gradients grad T_p = sum_i T_hat_i
   *     grad S_i(x_p) and the heat flow q_i = -sum_p v_p k_p grad T_p .
   *     grad S_i(x_p) + sum_p v_p s_p S_i(x_p) + the boundary flux; then
   *     q_i <- sum_l C_li q_l (eq. 18 for heat);
   *  4. the node temperature change dT_i = dt q_i / H_i, or T_bc - T_i at
   *     nodes of fixed-temperature boundaries;
   *  5. G2P: T_p += sum_i dT_i S_i(x_p) (as eq. 10 updates the velocity).
   * With `Temperature gradient = updated` the particles carry grad T_p: step
   * 3 uses it and step 5 replaces it by sum_i T_hat^L_i grad S_i(x_p), the
   * C-weighted updated node temperatures T^L = T + dT, as the stress is
   * updated from the C-weighted updated velocities (eq. 28/29). That form
   * has the small-node instability of the mechanical step without the DCA;
   * the projected one does not (doc/heat_conduction.md).
   * Because the S_i sum to one and the rows of C sum to one, sum_i q_i is
   * the heat put in through sources and flux boundaries only: with insulated
   * boundaries the total heat sum_p m_p c_p T_p is conserved to round-off.
   *
   * The particle temperature is the particle field "temperature", shared
   * with a material model that declares it (J2 plasticity heats it by its
   * plastic work).
   *
   * A step plugin (`subsection Heat conduction / set Enabled = true`): step
   * 1 at the stage add_particle_sums(), steps 2 to 5 at
   * before_grid_to_particles() (also without mechanics); the conduction
   * limit is its cfl_limit(), the total heat and the heat supplied its
   * history columns, its state beyond the particles' temperatures a file
   * of its own in each checkpoint.
   */
  template <int dim>
  class HeatConduction : public StepPlugins::Interface<dim>
  {
  public:
    ~HeatConduction() override;

    /// The entries of subsection "Heat conduction".
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

    /**
     * Read the bodies' `Heat` subsections, declare the particle field
     * "temperature" (if no material model did) and the node fields.
     */
    void
    declare_fields(StepPlugins::StepState<dim> &state) override;

    /// A new run: the particles' initial temperatures and their range;
    /// both: the boundary nodes and flux loads of the mesh.
    void
    initialize(StepPlugins::StepState<dim> &state, const bool resumed) override;

    /// heat_conduction.bin: the heat supplied, the initial temperature
    /// range and whether a step was taken.
    void
    save_checkpoint(const StepPlugins::StepState<dim> &state,
                    const std::string &directory) const override;

    void
    load_checkpoint(StepPlugins::StepState<dim> &state,
                    const std::string           &directory) override;

    /// The boundary nodes and flux loads of the new partition.
    void
    after_repartition(StepPlugins::StepState<dim> &state) override;

    /// A part of the run header's line.
    std::string
    description() const override;

    /// Step 1: the particles' heat capacities and thermal energies at the
    /// nodes (P2G sums, exchanged with the mass).
    void
    add_particle_sums(StepPlugins::StepState<dim> &state) override;

    /// Steps 2 to 5 below (after the node solves, before G2P).
    void
    before_grid_to_particles(StepPlugins::StepState<dim> &state) override;

    /// The conduction limit (below), which the CFL number scales.
    double
    cfl_limit(const StepPlugins::StepState<dim> &state) const override;

    /**
     * Throw InstabilityError if a temperature is not finite or, in a
     * conduction-only run without sources and flux boundaries (where the
     * temperature obeys the maximum principle), lies outside the range of
     * the initial and boundary temperatures by more than
     * `Stability/Energy growth tolerance` times that range.
     */
    void
    check_stability(const StepPlugins::StepState<dim> &state,
                    const unsigned int                 step) const override;

    /// total_heat (sum_p m_p c_p T_p) and heat_supplied (through boundaries
    /// and sources since the start).
    std::vector<std::string>
    history_columns() const override;

    std::vector<double>
    history_values(const StepPlugins::StepState<dim> &state) const override;

    /// "  total heat = ...".
    std::string
    progress_text(const StepPlugins::StepState<dim> &state) const override;

    /**
     * The conduction limit min_b rho_b c_b h_min^2 / (2 dim k_b) over the
     * bodies that conduct (infinite if none does), @p densities the
     * bodies' densities: the explicit limit of the lumped lattice with full
     * nodes.
     */
    double
    step_limit(const BackgroundGrid<dim> &grid,
               const std::vector<double> &densities) const;

    /// Total heat sum_p m_p c_p T_p over all processes.
    double
    total_heat(const ParticleStore<dim> &particles) const;

    /// Heat put in since the start through boundaries and sources, over
    /// all processes.
    double
    heat_supplied() const
    {
      return supplied;
    }

    /// The coefficients of the last step (for output and tests).
    const DistributionCoefficients &
    get_coefficients() const
    {
      return coefficients;
    }

  private:
    /// Set the initial temperature of the particles of every body.
    void
    initialize_particles(ParticleStore<dim> &particles) const;

    /// Find the boundary nodes and the flux loads of the current partition
    /// (after the mesh or its partition changed).
    void
    reinit(const BackgroundGrid<dim> &grid);

    /// Steps 2 to 4 over the step @p dt from @p time.
    void
    compute_temperature_change(const double               dt,
                               const double               time,
                               const BackgroundGrid<dim> &grid,
                               const Transfer<dim>       &transfer,
                               const ParticleStore<dim>  &particles,
                               NodeFields<dim>           &nodes);

    /// Step 5: T_p += sum_i dT_i S_i(x_p).
    void
    update_particles(const BackgroundGrid<dim> &grid,
                     const Transfer<dim>       &transfer,
                     const NodeFields<dim>     &nodes,
                     ParticleStore<dim>        &particles) const;

    /// Remember the initial temperature range (for check_stability()).
    void
    record_initial_range(const ParticleStore<dim> &particles);

    /// The fixed nodes' values the particles stand for at the start.
    std::vector<double>
    initial_wall_values(const BackgroundGrid<dim> &grid,
                        const Transfer<dim>       &transfer,
                        const ParticleStore<dim>  &particles,
                        const std::vector<double> &projection) const;

    HeatConductionParameters parameters;
    /// The simulator's choice of small nodes, applied to heat capacities.
    const SmallNodeCriterion *small_nodes  = nullptr;
    MPI_Comm                  communicator = MPI_COMM_SELF;
    bool                      axisymmetric = false;
    /// `Simulation/Mechanics`.
    bool mechanics = true;
    /// The mesh and the bodies' densities (the run header's limit).
    const BackgroundGrid<dim>      *grid = nullptr;
    std::vector<double>             densities;
    std::vector<HeatBodyParameters> bodies;
    /// Per body, its specific heat c (for the linear fit's weights).
    std::vector<double> specific_heats;
    /// Per body: the conductivity tensor (row by row), whether it is k I,
    /// and its largest eigenvalue (for the step limit and the auto
    /// threshold).
    std::vector<Tensor<2, dim>> conductivity_tensors;
    std::vector<bool>           isotropic;
    std::vector<double>         max_conductivity;
    /// Per body, the source expression (null where it is zero).
    std::vector<std::unique_ptr<dealii::Function<dim, double>>> sources;
    bool         has_sources            = false;
    unsigned int temperature_field      = numbers::invalid_unsigned_int;
    unsigned int capacity_field         = numbers::invalid_unsigned_int;
    unsigned int energy_field           = numbers::invalid_unsigned_int;
    unsigned int stiffness_field        = numbers::invalid_unsigned_int;
    unsigned int node_temperature_field = numbers::invalid_unsigned_int;
    unsigned int change_field           = numbers::invalid_unsigned_int;
    unsigned int flow_field             = numbers::invalid_unsigned_int;
    unsigned int ratio_field            = numbers::invalid_unsigned_int;
    /// With TemperatureGradient::updated: the particles' grad T and the
    /// C-weighted updated node temperatures it is computed from.
    unsigned int             gradient_field = numbers::invalid_unsigned_int;
    unsigned int             updated_field  = numbers::invalid_unsigned_int;
    DistributionCoefficients coefficients;
    /// Nodes of fixed-temperature boundaries and their temperatures.
    std::vector<unsigned int> fixed_nodes;
    std::vector<double>       fixed_values;
    /// Per node, int q_bar S_i dA over the owned boundary faces.
    std::vector<double> flux_load;
    bool                has_flux = false;
    double              supplied = 0;
    /// Whether a step was taken (the first one sets the wall values).
    bool   started = false;
    double lowest = 0, highest = 0;
  };
} // namespace dcmpm

#endif
