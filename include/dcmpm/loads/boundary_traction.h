#ifndef dcmpm_loads_boundary_traction_h
#define dcmpm_loads_boundary_traction_h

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
  template <int dim>
  class BoundaryFaces;

  namespace Loads
  {
    /**
     * A traction or a pressure on faces of the mesh's boundary (subsection
     * "Boundary traction"), for a body that fills the cells at those faces:
     * the Neumann load integrated with the Q1 functions, f_i = int_face S_i
     * t(x, t) dA (2 pi r dA in an axisymmetric run), on the faces with the
     * listed boundary ids, with t = `Traction` - `Pressure` n (n the outward
     * normal). The nodes' sums over the processes' owned faces are
     * exchanged with the node mass; the load joins the external force
     * after P2G, where a node with material gets it (a node with no mass
     * has no velocity to change). Its work enters W as the body force's.
     */
    template <int dim>
    class BoundaryTraction : public StepPlugins::Interface<dim>
    {
    public:
      BoundaryTraction();

      ~BoundaryTraction() override;

      /// The entries of subsection "Boundary traction".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      /// The node field of the loads.
      void
      declare_fields(StepPlugins::StepState<dim> &state) override;

      /// The checks of the ids; the faces.
      void
      initialize(StepPlugins::StepState<dim> &state,
                 const bool                   resumed) override;


      std::string
      description() const override;

      /// The face integrals of this process's owned faces into the node
      /// field (summed over the processes with the node mass).
      void
      add_particle_sums(StepPlugins::StepState<dim> &state) override;

      /// The loads of nodes with material join their external force.
      void
      after_particles_to_grid(StepPlugins::StepState<dim> &state) override;

      /// boundary_force_x, _y, _z: the load on the nodes with material.
      std::vector<std::string>
      history_columns() const override;

      std::vector<double>
      history_values(const StepPlugins::StepState<dim> &state) const override;

      /// The mesh's numbering changed: its faces again.
      void
      after_repartition(StepPlugins::StepState<dim> &state) override;

    private:
      std::vector<unsigned int> boundary_ids;
      std::string               traction;
      std::string               pressure;
      std::string               constants;

      std::unique_ptr<dealii::Function<dim, double>> traction_function;
      std::unique_ptr<dealii::Function<dim, double>> pressure_function;
      /// The loaded faces with their quadrature (built again after a
      /// repartition).
      std::unique_ptr<BoundaryFaces<dim>> faces;
      unsigned int                        force_field  = 0;
      bool                                axisymmetric = false;
      /// The load of the last step on the nodes with material, over all
      /// processes.
      Tensor<1, dim> total_force;
    };
  } // namespace Loads
} // namespace dcmpm

#endif
