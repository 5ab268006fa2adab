#ifndef dcmpm_multiphase_gas_dynamics_h
#define dcmpm_multiphase_gas_dynamics_h

#include <dcmpm/grid/background_grid.h>
#include <dcmpm/multiphase/dual_mesh.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>

#include <array>
#include <functional>
#include <map>
#include <vector>

namespace dcmpm
{
  namespace Multiphase
  {
    /**
     * A compressible ideal gas on the nodes' control volumes (DualMesh):
     * the Euler equations in conservation form, first-order Godunov finite
     * volumes with the HLLC approximate Riemann solver (Toro, "Riemann
     * Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., Springer
     * 2009, section 10.4, wave speeds of Davis' estimate, eq. 10.48) and
     * forward Euler in time. This is the Eulerian phase of the paper's
     * section 6 without its coupling to the material points, which is not
     * implemented yet (doc/multiphase.md says what is missing).
     *
     * State per node: the density rho, the momentum rho u and the total
     * energy rho E = p / (gamma - 1) + rho |u|^2 / 2, stored node by node
     * (dim + 2 numbers per node) in the grid's local node numbering.
     */
    template <int dim>
    class GasDynamics
    {
    public:
      /// Number of conserved quantities per node.
      static constexpr unsigned int n_components = dim + 2;

      /// The primitive state.
      struct State
      {
        double         density = 1;
        Tensor<1, dim> velocity;
        double         pressure = 1;
      };

      /// A condition on the boundary faces of one boundary id.
      struct BoundaryCondition
      {
        enum class Type
        {
          /// Zero gradient: the outside state is the node's.
          transmissive,
          /// Slip wall: the node's state with the normal velocity reversed.
          wall,
          /// Given density and velocity, the node's pressure (subsonic
          /// inflow).
          inflow,
          /// Given pressure, the node's density and velocity (subsonic
          /// outflow).
          pressure_outlet
        };
        Type  type = Type::wall;
        State outside;
      };

      /**
       * A gas with adiabatic exponent @p gamma on @p dual (built on @p grid);
       * boundary ids not in @p boundaries are walls. @p order 1: the
       * first-order Godunov scheme with forward Euler; 2: MUSCL (van Leer
       * limited reconstruction of the primitive variables from
       * Green-Gauss node gradients) with Heun's two-stage Runge-Kutta.
       */
      GasDynamics(
        const BackgroundGrid<dim>                             &grid,
        const DualMesh<dim>                                   &dual,
        const double                                           gamma,
        const std::map<types::boundary_id, BoundaryCondition> &boundaries,
        const unsigned int                                     order = 1);

      /// Set every node's state from @p state(x).
      void
      set_state(const std::function<State(const Point<dim> &)> &state);

      /**
       * The largest stable step times @p courant: V_i / sum over the node's
       * faces of |A| times the largest wave speed |u.n| + c of the face's
       * two states, smallest over all nodes and processes.
       */
      double
      stable_time_step(const double courant) const;

      /**
       * Advance by @p dt. Throws InstabilityError naming the node where the
       * density or the pressure became non-positive or not finite (a step
       * beyond the stable one, or a state no ideal gas has).
       */
      void
      advance(const double dt);

      /// The primitive state at local node @p i.
      State
      state(const unsigned int i) const;

      /**
       * Mass, momentum (dim components) and total energy of the gas: the
       * sums of V_i times the conserved quantities over the owned nodes of
       * all processes.
       */
      std::array<double, n_components>
      totals() const;

      /// The adiabatic exponent.
      double
      adiabatic_exponent() const
      {
        return gamma;
      }

    private:
      const BackgroundGrid<dim> &grid;
      const DualMesh<dim>       &dual;
      const double               gamma;
      /// 1 or 2 (the constructor's @p order).
      const unsigned int                                    order;
      const std::map<types::boundary_id, BoundaryCondition> boundaries;
      /// n_components numbers per local node.
      std::vector<double> conserved;
      /// The flux sums of advance(), the same layout.
      std::vector<double> residual;

      /// The flux sums R(@p state) into @p result (updates @p state's
      /// ghost nodes first).
      void
      compute_residual(std::vector<double> &state,
                       std::vector<double> &result) const;

      /// @p state = @p base + dt R / V with the residual of the last
      /// compute_residual(); throws InstabilityError on a non-physical
      /// state.
      void
      update(const std::vector<double> &base,
             const double               dt,
             std::vector<double>       &state) const;
    };
  } // namespace Multiphase
} // namespace dcmpm

#endif
