#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>


namespace dcmpm
{
  namespace ShapeFunctions
  {
    /**
     * The paper's shape functions: the Q1 functions of the particle's cell
     * (on any deal.II mesh; closed form on Cartesian cells, the Q1 map
     * otherwise), 2^dim nodes per particle.
     */
    template <int dim>
    class Linear : public Interface<dim>
    {
    public:
      void
      initialize(const BackgroundGrid<dim> &, const Parameters &) override
      {}

      unsigned int
      n_nodes_per_particle() const override
      {
        return Q1<dim>::n_nodes;
      }

      bool
      uses_cell_nodes() const override
      {
        return true;
      }

      void
      evaluate(const BackgroundGrid<dim> &grid,
               const ParticleStore<dim>  &particles,
               unsigned int *,
               double         *values,
               Tensor<1, dim> *gradients) const override
      {
        grid.shape_values_and_gradients(particles.cell.data(),
                                        particles.reference_position.data(),
                                        particles.size(),
                                        values,
                                        gradients);
      }

      std::string
      description() const override
      {
        return "linear (the cell's Q1 functions)";
      }
    };

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      Linear,
      "linear",
      "the Q1 functions of the particle's cell (the paper's; any mesh), "
      "2^dim nodes per particle");
  } // namespace ShapeFunctions
} // namespace dcmpm
