#ifndef dcmpm_loads_absorbing_boundary_h
#define dcmpm_loads_absorbing_boundary_h

#include <dcmpm/simulator/step_plugin.h>

#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace dcmpm
{
  namespace Loads
  {
    /**
     * Lysmer and Kuhlemeyer's viscous boundary (subsection "Absorbing
     * boundary"): dashpots on the faces with the listed boundary ids that
     * take out a plane wave arriving normal to the face, the traction
     * t = -a rho c_p (u . n) n - b rho c_s (u - (u . n) n) with the
     * material's density and wave speeds (entries) and the coefficients a
     * and b (1: the 1D impedance). Lumped at the nodes: f_i = A_i t(u_i)
     * with A_i = int_face S_i dA (2 pi r dA in an axisymmetric run), n_i
     * the direction of int_face S_i n dA, and u_i = p_i / m_i the node's
     * velocity of the step's start (lumped mass). An external force: its
     * (negative) work enters W, so K + U - W stays the energy balance and
     * the energy the boundary took out is part of W. Explicit: at a node
     * of small mass, where A_i rho c dt > m_i would reverse the node's
     * velocity within the step, each dashpot is capped at m_i / dt (dt of
     * the last step), which stops the velocity instead.
     */
    template <int dim>
    class AbsorbingBoundary : public StepPlugins::Interface<dim>
    {
    public:
      /// The entries of subsection "Absorbing boundary".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The checks; each boundary node's A_i and n_i.
      void
      initialize(StepPlugins::StepState<dim> &state,
                 const bool                   resumed) override;


      /// The node numbering changed: A_i and n_i again.
      void
      after_repartition(StepPlugins::StepState<dim> &state) override;

      std::string
      description() const override;

      /// The dashpot forces join the external force.
      void
      after_particles_to_grid(StepPlugins::StepState<dim> &state) override;

      /// dashpot_force_x, _y, _z of the last step.
      std::vector<std::string>
      history_columns() const override;

      std::vector<double>
      history_values(const StepPlugins::StepState<dim> &state) const override;

    private:
      void
      find_nodes(const StepPlugins::StepState<dim> &state);

      std::vector<unsigned int> boundary_ids;
      double                    density           = 0;
      double                    p_wave_speed      = 0;
      double                    s_wave_speed      = 0;
      double                    normal_factor     = 1;
      double                    tangential_factor = 1;
      bool                      axisymmetric      = false;

      /// The boundary's nodes, their areas A_i and unit normals n_i.
      std::vector<unsigned int>   nodes;
      std::vector<double>         areas;
      std::vector<Tensor<1, dim>> normals;
      /// The dashpots' force of the last step, over all processes.
      Tensor<1, dim> total_force;
    };
  } // namespace Loads
} // namespace dcmpm

#endif
