#include <dcmpm/base/exceptions.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>

#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>

#include "lattice.h"

namespace dcmpm
{
  namespace ShapeFunctions
  {
    namespace
    {
      /// The integral of the hat function of a node at 0 from -infinity to
      /// u (cell units).
      inline double
      hat_integral(const double u)
      {
        if (u <= -1)
          return 0;
        if (u <= 0)
          return 0.5 * (1 + u) * (1 + u);
        if (u <= 1)
          return 1 - 0.5 * (1 - u) * (1 - u);
        return 1;
      }

      inline double
      hat(const double u)
      {
        return std::max(0.0, 1 - std::abs(u));
      }

      /**
       * The 1D GIMP weights of the three nodes from @p first on: the hat
       * functions averaged over the particle's domain [s - l, s + l]
       * clipped to the mesh [0, n] (cell units), S_i = (H_i(b) - H_i(a)) /
       * (b - a), and the average of their derivatives over the same domain,
       * (N_i(b) - N_i(a)) / (b - a) (GIMP's gradient, eq. 15 of Bardenhagen
       * and Kober: the internal force integrates the stress, constant on
       * the domain, against grad N_i over the domain). Away from the edges
       * that is also dS_i/ds; both sum to one and to zero over the nodes.
       */
      inline unsigned int
      weights(const double       s,
              const double       l,
              const unsigned int n,
              double (&value)[3],
              double (&derivative)[3])
      {
        const double       a       = std::max(s - l, 0.0);
        const double       b       = std::min(s + l, double(n));
        const double       length  = b - a;
        const int          floor_a = static_cast<int>(std::floor(a));
        const unsigned int first =
          std::min<int>(std::max(floor_a, 0), static_cast<int>(n) - 2);
        for (unsigned int r = 0; r < 3; ++r)
          {
            const double x_i = first + r;
            value[r] = (hat_integral(b - x_i) - hat_integral(a - x_i)) / length;
            derivative[r] = (hat(b - x_i) - hat(a - x_i)) / length;
          }
        return first;
      }
    } // namespace



    /**
     * The uniform GIMP functions (Bardenhagen and Kober 2004, CMES 5,
     * 477-495): the hat functions of the nodes averaged over the
     * particle's domain, a box of side L_p = (v_p / det F_p)^(1/dim) (its
     * undeformed volume, taken as a cube) centred on the particle, which
     * moves with the particle and keeps its size (uGIMP). 3^dim nodes per
     * particle; C^1 across cell faces as long as the domain lies in the
     * mesh, and clipped at the mesh's edges (the weights still sum to one).
     * On a uniform box mesh, with L_p no larger than a cell.
     */
    template <int dim>
    class Gimp : public Interface<dim>
    {
    public:
      void
      initialize(const BackgroundGrid<dim> &grid,
                 const Parameters          &parameters) override
      {
        DCMPM_CHECK_INPUT(parameters.simulation.geometry !=
                            Geometry::axisymmetric,
                          "Algorithm/Shape functions = gimp is not available "
                          "in axisymmetric runs (a particle's domain is a "
                          "ring there); use 'linear'.");
        lattice.build(grid, "gimp", 2);
      }

      unsigned int
      n_nodes_per_particle() const override
      {
        return Utilities::pow(3, dim);
      }

      void
      evaluate(const BackgroundGrid<dim> &,
               const ParticleStore<dim> &particles,
               unsigned int             *nodes,
               double                   *values,
               Tensor<1, dim>           *gradients) const override
      {
        const unsigned int stride = n_nodes_per_particle();
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            const double undeformed =
              particles.volume[p] /
              determinant(particles.deformation_gradient[p]);
            const double half_side = 0.5 * std::pow(undeformed, 1.0 / dim);
            double       value[dim][3], derivative[dim][3];
            std::array<unsigned int, dim> first;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const double l = half_side * lattice.inverse_h[d];
                DCMPM_CHECK_INPUT(l <= 0.5 + 1e-12,
                                  "Algorithm/Shape functions = gimp: particle "
                                    << particles.id[p]
                                    << " is larger than a cell (its side is "
                                    << 2 * half_side
                                    << "); fill the bodies with at least one "
                                       "particle per cell and direction.");
                first[d] =
                  weights((particles.position[p][d] - lattice.origin[d]) *
                            lattice.inverse_h[d],
                          l,
                          lattice.n_cells[d],
                          value[d],
                          derivative[d]);
              }
            tensor_product<dim, 3>(lattice,
                                   first,
                                   value,
                                   derivative,
                                   nodes + p * stride,
                                   values + p * stride,
                                   gradients + p * stride);
          }
      }

      std::string
      description() const override
      {
        return "uGIMP";
      }

    private:
      Lattice<dim> lattice;
    };

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      Gimp,
      "gimp",
      "uniform GIMP (Bardenhagen and Kober 2004): the hat functions "
      "averaged over the particle's undeformed domain, 3^dim nodes per "
      "particle; on a uniform box mesh only");
  } // namespace ShapeFunctions
} // namespace dcmpm
