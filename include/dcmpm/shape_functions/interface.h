#ifndef dcmpm_shape_functions_interface_h
#define dcmpm_shape_functions_interface_h

#include <dcmpm/base/parameters.h>
#include <dcmpm/plugins/registry.h>

#include <deal.II/base/tensor.h>

#include <memory>
#include <string>
#include <vector>

namespace dcmpm
{
  using namespace dealii;

  template <int dim>
  class BackgroundGrid;
  template <int dim>
  class ParticleStore;

  /**
   * The shape functions S_i(x_p) of P2G and G2P, chosen by `Algorithm/Shape
   * functions`: the cell's Q1 functions (`linear`, the paper's), or ones
   * whose support reaches into the neighbouring cells (GIMP, B-splines).
   *
   * Every particle has the same number of nodes,
   * n_nodes_per_particle(): its node list, values and real-space gradients
   * are what Transfer caches once per step and every particle loop reads
   * (P2G, G2P, the stress update, the node stiffness bounds, the loads).
   * A node may have the value zero for a particle (its support ends
   * there); the lists are never ragged, so the loops keep one stride.
   */
  namespace ShapeFunctions
  {
    template <int dim>
    class Interface
    {
    public:
      virtual ~Interface() = default;

      /**
       * Check that the functions are defined on @p grid with the run's
       * @p parameters and set up what evaluate() needs; throws InputError
       * naming what is not supported (a B-spline on a mesh that is not a
       * uniform box). Called once, and again after the mesh's node
       * numbering changed (load balancing, a checkpoint read).
       */
      virtual void
      initialize(const BackgroundGrid<dim> &grid,
                 const Parameters          &parameters) = 0;

      /**
       * Called in every step before evaluate(), with the same particles:
       * functions whose node lists have no fixed length (CPDI's, which
       * depend on how far each domain reaches) find it here, so that
       * n_nodes_per_particle() may change from step to step. Nothing by
       * default.
       */
      virtual void
      prepare(const BackgroundGrid<dim> &grid,
              const ParticleStore<dim>  &particles)
      {
        (void)grid;
        (void)particles;
      }

      /**
       * Declare the particle fields the functions keep (CPDI2's domain
       * corners), before any particle exists. Nothing by default.
       */
      virtual void
      declare_particle_fields(ParticleStore<dim> &particles)
      {
        (void)particles;
      }

      /**
       * After G2P, with the step's node velocities @p u_n and @p u_L (u^n
       * and u^L): move what the functions keep with the material (CPDI2's
       * corners, like the particles by eq. 11, with the functions of the
       * step's start). Nothing by default.
       */
      virtual void
      move_with_material(const BackgroundGrid<dim>         &grid,
                         const std::vector<Tensor<1, dim>> &u_n,
                         const std::vector<Tensor<1, dim>> &u_L,
                         const double                       dt,
                         ParticleStore<dim>                &particles) const
      {
        (void)grid;
        (void)u_n;
        (void)u_L;
        (void)dt;
        (void)particles;
      }

      /// The length of every particle's node list (in this step: see
      /// prepare()).
      virtual unsigned int
      n_nodes_per_particle() const = 0;

      /**
       * For the particles of @p particles: their node lists
       * @p nodes[p * n_nodes_per_particle() + k] (unless
       * uses_cell_nodes()), the values
       * S_k(x_p) and the real-space gradients at the same place. The
       * particles' cells and reference points are current (relocation has
       * run).
       */
      virtual void
      evaluate(const BackgroundGrid<dim> &grid,
               const ParticleStore<dim>  &particles,
               unsigned int              *nodes,
               double                    *values,
               Tensor<1, dim>            *gradients) const = 0;

      /**
       * Whether every particle's node list is the nodes of its cell in the
       * Q1 order (the linear functions): evaluate() then leaves @p nodes
       * alone, and the particle loops read the grid's one copy per cell
       * (less memory traffic than a list per particle).
       */
      virtual bool
      uses_cell_nodes() const
      {
        return false;
      }

      /// How the run header names them ("linear (Q1)", ...).
      virtual std::string
      description() const = 0;
    };

    /// The registry of shape functions (`Algorithm/Shape functions`).
    using Registry = Plugins::Registry<Interface>;

    /// The functions that `Algorithm/Shape functions` selects, initialized.
    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const BackgroundGrid<dim> &grid, const Parameters &parameters);
  } // namespace ShapeFunctions

  // One registry, in source/shape_functions/interface.cc.
  extern template class Plugins::Registry<ShapeFunctions::Interface>;
} // namespace dcmpm

/**
 * Register shape functions @p Class (a template over dim) under the name
 * @p name of `Algorithm/Shape functions`, with the description @p text, in
 * its .cc file.
 */
#define DCMPM_REGISTER_SHAPE_FUNCTIONS(Class, name, text) \
  DCMPM_REGISTER_PLUGIN(::dcmpm::ShapeFunctions::Interface, Class, name, text)

#endif
