#ifndef dcmpm_multiphase_gas_phase_h
#define dcmpm_multiphase_gas_phase_h

#include <dcmpm/multiphase/dual_mesh.h>
#include <dcmpm/simulator/step_plugin.h>

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  template <int dim, typename RangeNumberType>
  class Function;
}

namespace dcmpm
{
  namespace Multiphase
  {
    /**
     * A gas phase on the mesh coupled with the material points as the
     * paper's section 6 couples its ALE fluid with them (`subsection Gas`,
     * doc/multiphase.md "The coupled step"). All bodies form one
     * material-point phase (the solid); the gas lives on the nodes' control
     * volumes (DualMesh) with its macroscopic density rho_g, material
     * density rho_g^0 and velocity u_g; it is an ideal gas kept on its
     * initial isentrope, P = P_0 (rho_g^0 / rho_0)^gamma (no energy
     * equation: a barotropic gas, enough for the paper's Examples 1 and 2;
     * its shocks are those of the isentropic Euler equations). The initial
     * density, pressure and velocity are functions of position (on one
     * isentrope). A run may have no material points at all (the gas
     * alone). Each step, at the simulator's stages:
     *  - after P2G (6.1): the solid's volume V_pi, fraction theta_s, and
     *    material density at the nodes (eqs. 14-16); the stress
     *    s = sigma + P I of eq. 1 in the internal force (the force of the
     *    P I part, -sum_p v_p P(x_p) grad S_i, is added to the particles'
     *    -sum_p v_p sigma_p grad S_i, before the DCA distributes both);
     *  - after the Lagrangian velocities (6.2, 6.3): eq. 42 for both
     *    macroscopic densities and eq. 43 for the interim material
     *    densities (the solid with the DC-weighted velocity of eq. 29), the
     *    interim gas pressure from its isentrope, the common pressure change
     *    of eq. 45 per node with the mixture velocity of eq. 46 (the target
     *    formed on the same faces), the pressure-gradient acceleration
     *    -grad P dt / rho^0 of eq. 47 for both phases, the pointwise
     *    implicit drag of eq. 48 with a linear exchange coefficient, then
     *    the gas's new state (its momentum carried by the same mass fluxes
     *    as its density: a uniform velocity stays uniform);
     *  - the stress update subtracts ln(rho_s^0L / rho_s^0*) / (dt dim) I
     *    from the velocity gradient (6.4: the solid's share of Delta P);
     *  - after the stress update: the work of the P I part on the particles
     *    into the external work of the energy balance.
     * Lumped mass, planar geometry, no contact (each refused with an
     * InputError); on several processes the node state moves with the
     * cells when the mesh is repartitioned.
     */
    template <int dim>
    class GasPhase : public StepPlugins::Interface<dim>
    {
    public:
      GasPhase();
      ~GasPhase() override;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      initialize(StepPlugins::StepState<dim> &state,
                 const bool                   resumed) override;

      std::string
      description() const override;

      /// The gas's node state as gas.bin: per node its position, rho_g,
      /// rho_g^0 and u_g (written by process 0).
      void
      save_checkpoint(const StepPlugins::StepState<dim> &state,
                      const std::string &directory) const override;

      /// Read gas.bin, each node found by its position (so on any number of
      /// processes).
      void
      load_checkpoint(StepPlugins::StepState<dim> &state,
                      const std::string           &directory) override;

      void
      after_particles_to_grid(StepPlugins::StepState<dim> &state) override;

      void
      after_lagrangian_velocities(StepPlugins::StepState<dim> &state) override;

      const std::vector<double> *
      volumetric_rate_correction() const override;

      void
      after_stress_update(StepPlugins::StepState<dim> &state) override;

      void
      end_of_step(StepPlugins::StepState<dim> &state) override;

      double
      time_step_limit(const StepPlugins::StepState<dim> &state) const override;

      /// The gas alone is a run (no material points needed).
      bool
      runs_without_particles() const override;

      /// The control volumes and fractions are those of the Q1 functions.
      std::string
      linear_shape_functions_only() const override
      {
        return "Gas";
      }

      /// The gas's state at the cell's nodes (rho_g, rho_g^0, u_g).
      unsigned int
      cell_state_size() const override;

      void
      pack_cell(const StepPlugins::StepState<dim> &state,
                const unsigned int                 cell,
                std::vector<char>                 &bytes) const override;

      void
      unpack_cell(StepPlugins::StepState<dim> &state,
                  const unsigned int           cell,
                  const char                  *bytes) override;

      /// The control volumes and boundary data of the new partition.
      void
      after_repartition(StepPlugins::StepState<dim> &state) override;

      /// P_0 times the volume of the mesh.
      double
      energy_scale(const StepPlugins::StepState<dim> &state) const override;

      std::vector<std::string>
      history_columns() const override;

      std::vector<double>
      history_values(const StepPlugins::StepState<dim> &state) const override;

      /// The gas pressure on its isentrope at material density @p rho0.
      double
      pressure(const double rho0) const;

      /// rho_g (macroscopic) at the nodes.
      const std::vector<double> &
      density() const
      {
        return gas_density;
      }

      /// rho_g^0 at the nodes.
      const std::vector<double> &
      material_density() const
      {
        return gas_material_density;
      }

      /// u_g at the nodes.
      const std::vector<Tensor<1, dim>> &
      velocity() const
      {
        return gas_velocity;
      }

      /// The solid's theta_s at the nodes at the start of the last step.
      const std::vector<double> &
      solid_volume_fraction() const
      {
        return solid_fraction;
      }

      /// The common pressure change of the last step at the nodes.
      const std::vector<double> &
      pressure_change() const
      {
        return delta_p;
      }

    private:
      enum class BoundaryType
      {
        wall,
        inflow,
        pressure_outlet
      };

      // Parameters. With a uniform initial state initial_density and
      // initial_pressure are its values; with Density and Pressure given
      // as functions of position they are the reference point of the one
      // isentrope both lie on (the node of largest density).
      double         gamma            = 1.4;
      double         initial_density  = 0;
      double         initial_pressure = 0;
      Tensor<1, dim> initial_velocity;
      /// The entries as written, for messages.
      std::string density_text, pressure_text, velocity_text;
      /// Density and pressure as functions of position (both null for a
      /// uniform state), the velocity (null for a constant one).
      std::unique_ptr<dealii::Function<dim, double>> density_function,
        pressure_function, velocity_function;
      std::map<types::boundary_id, BoundaryType> boundary_types;
      double                                     inflow_density = 0;
      Tensor<1, dim>                             inflow_velocity;
      double                                     outlet_pressure  = 0;
      double                                     drag_coefficient = 0;
      double                                     courant_number   = 0.5;

      std::unique_ptr<DualMesh<dim>> dual;
      /// Whether the gas fractions were set from the first P2G.
      bool fractions_set = false;
      /// Boundary id -> inflow value, per quantity (Multiphase::divergence).
      std::map<types::boundary_id, double> inflow_gas_density,
        inflow_gas_material_density, inflow_solid, inflow_fraction_sum;

      /// Per node: sum of n n^T over its wall faces, and whether it lies
      /// on an inflow boundary (over all processes).
      std::vector<SymmetricTensor<2, dim>> wall_normals;
      std::vector<char>                    inflow_node;
      // The gas's state at the nodes.
      std::vector<double>         gas_density, gas_material_density;
      std::vector<Tensor<1, dim>> gas_velocity;
      // The solid at the nodes (from the step's P2G).
      std::vector<double> solid_volume, solid_fraction, solid_compliance;
      std::vector<double> delta_p, correction;
      // Per particle: v_p^n and P(x_p^n), for the work of the P I part.
      std::vector<double> particle_volume, particle_pressure;
      // The output fields in the simulator's NodeFields.
      unsigned int density_field = 0, pressure_field = 0, velocity_field = 0,
                   gas_fraction_field = 0, solid_fraction_field = 0,
                   pressure_change_field = 0;

      /// Whether unpack_cell() has started filling the new partition.
      bool receiving = false;

      /// The control volumes, and per node its wall normals and inflow flag,
      /// of the current mesh partition; sizes delta_p and correction.
      void
      set_up_mesh_data(const StepPlugins::StepState<dim> &state);

      /// The initial state at the nodes from the functions of position;
      /// checks that it is admissible and on one isentrope, and sets its
      /// reference point.
      void
      set_initial_state(const StepPlugins::StepState<dim> &state);

      /// Copy the gas state into the output fields.
      void
      fill_output(NodeFields<dim> &nodes) const;
    };
  } // namespace Multiphase
} // namespace dcmpm

#endif
