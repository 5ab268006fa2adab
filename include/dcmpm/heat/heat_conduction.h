#ifndef dcmpm_heat_heat_conduction_h
#define dcmpm_heat_heat_conduction_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/dca/distribution_coefficients.h>
#include <dcmpm/dca/small_node_criterion.h>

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
   */
  template <int dim>
  class HeatConduction
  {
  public:
    /**
     * Declare the particle field "temperature" (if no material model did),
     * the node fields and read the bodies' heat parameters.
     */
    HeatConduction(const Parameters         &parameters,
                   const SmallNodeCriterion &small_nodes,
                   ParticleStore<dim>       &particles,
                   NodeFields<dim>          &nodes,
                   const MPI_Comm            communicator);

    ~HeatConduction();

    /// Set the initial temperature of the particles of every body.
    void
    initialize_particles(ParticleStore<dim> &particles) const;

    /// Find the boundary nodes and the flux loads of the current partition
    /// (after the mesh or its partition changed).
    void
    reinit(const BackgroundGrid<dim> &grid);

    /**
     * The conduction limit min_b rho_b c_b h_min^2 / (2 dim k_b) over the
     * bodies that conduct (infinite if none does), @p densities the
     * bodies' densities: the explicit limit of the lumped lattice with full
     * nodes.
     */
    double
    step_limit(const BackgroundGrid<dim> &grid,
               const std::vector<double> &densities) const;

    /// Step 1: add the particles' heat capacities and thermal energies to
    /// the node fields (P2G sums, exchanged with the mass).
    void
    add_particle_sums(const BackgroundGrid<dim> &grid,
                      const Transfer<dim>       &transfer,
                      const ParticleStore<dim>  &particles,
                      NodeFields<dim>           &nodes) const;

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

    /**
     * Throw InstabilityError if a temperature is not finite or, in a
     * conduction-only run without sources and flux boundaries (where the
     * temperature obeys the maximum principle), lies outside the range of the
     * initial and boundary temperatures by more than @p tolerance times that
     * range.
     */
    void
    check_stability(const ParticleStore<dim> &particles,
                    const unsigned int        step,
                    const double              time,
                    const double              dt,
                    const double              tolerance) const;

    /// Remember the initial temperature range (for check_stability()).
    void
    record_initial_range(const ParticleStore<dim> &particles);

    /// The coefficients of the last step (for output and tests).
    const DistributionCoefficients &
    get_coefficients() const
    {
      return coefficients;
    }

    /// A line for the run header.
    std::string
    description(const BackgroundGrid<dim> &grid,
                const std::vector<double> &densities) const;

    /// For checkpoints.
    template <class Archive>
    void
    serialize(Archive &archive, const unsigned int)
    {
      archive &supplied &lowest &highest &started;
    }

  private:
    /// The fixed nodes' values the particles stand for at the start.
    std::vector<double>
    initial_wall_values(const BackgroundGrid<dim> &grid,
                        const Transfer<dim>       &transfer,
                        const ParticleStore<dim>  &particles,
                        const std::vector<double> &projection) const;

    /// A copy: the parameters the simulator was given may be a temporary.
    const HeatConductionParameters parameters;
    /// The simulator's choice of small nodes, applied to heat capacities.
    const SmallNodeCriterion        small_nodes;
    const MPI_Comm                  communicator;
    const bool                      axisymmetric;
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
    bool         has_sources = false;
    unsigned int temperature_field;
    unsigned int capacity_field;
    unsigned int energy_field;
    unsigned int stiffness_field;
    unsigned int node_temperature_field;
    unsigned int change_field;
    unsigned int flow_field;
    unsigned int ratio_field;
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
