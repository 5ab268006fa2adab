#ifndef dcmpm_loads_particle_traction_h
#define dcmpm_loads_particle_traction_h

#include <dcmpm/simulator/step_plugin.h>

#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  template <int dim, typename Number>
  class Function;
} // namespace dealii

namespace dcmpm
{
  /**
   * Loads on the material: boundary and surface loads as step plugins
   * (doc/loads.md).
   */
  namespace Loads
  {
    /**
     * A traction (force per area) on the particles of a body's surface, as
     * CB-Geo's `particle_surface_traction` and Uintah's pressure boundary
     * condition apply it: subsection "Particle traction". The particles of
     * the listed bodies where the `Surface` expression is positive at the
     * start carry the area A_p (`Area per particle`, or V_p^((dim-1)/dim),
     * the side of a square or cubic particle domain; 2 pi r_p times it in
     * an axisymmetric run) and the force f_p = t(x_p, t) A_p, with t the
     * `Traction` expression at the particle's current position and the
     * step's start time. P2G spreads it to the nodes as an external force,
     * f_i = sum_p S_i(x_p) f_p, next to the body force: it is not
     * distributed by the DCA, and its work enters W of the energy balance
     * as the body force's does (eq. 32, third term). A_p is the area of the
     * start (a nominal traction).
     */
    template <int dim>
    class ParticleTraction : public StepPlugins::Interface<dim>
    {
    public:
      ParticleTraction();

      ~ParticleTraction() override;

      /// The entries of subsection "Particle traction".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The particle field "traction_area" (A_p, 0 off the surface) and
      /// the node field of the traction forces.
      void
      declare_fields(StepPlugins::StepState<dim> &state) override;

      /// A new run: which particles carry the traction, and their areas;
      /// the checks of what the run asks.
      void
      initialize(StepPlugins::StepState<dim> &state,
                 const bool                   resumed) override;


      std::string
      description() const override;

      /// f_i = sum_p S_i(x_p) t(x_p, t) A_p into the plugin's node field
      /// (summed over the processes with the node mass).
      void
      add_particle_sums(StepPlugins::StepState<dim> &state) override;

      /// The summed forces join the nodes' external force.
      void
      after_particles_to_grid(StepPlugins::StepState<dim> &state) override;

      /// traction_force_x, _y, _z: the total force sum_p f_p of the step.
      std::vector<std::string>
      history_columns() const override;

      std::vector<double>
      history_values(const StepPlugins::StepState<dim> &state) const override;

    private:
      std::vector<unsigned int> bodies;
      std::string               surface;
      std::string               traction;
      std::string               constants;
      double                    area_per_particle = 0;

      std::unique_ptr<dealii::Function<dim, double>> traction_function;
      unsigned int                                   area_field  = 0;
      unsigned int                                   force_field = 0;
      /// sum_p f_p of the last step, over all processes.
      Tensor<1, dim> total_force;
    };
  } // namespace Loads
} // namespace dcmpm

#endif
