#include <dcmpm/base/exceptions.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/grid/shape_functions.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/shape_functions/interface.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dcmpm
{
  namespace ShapeFunctions
  {
    /**
     * The convected particle domain interpolation (CPDI; Sadeghirad,
     * Brannon and Burghardt 2011, IJNME 86, 1435-1456). A particle's
     * domain is the parallelepiped spanned by r_d = F_p (L_p / 2) e_d about
     * x_p, where L_p = (v_p / det F_p)^(1/dim) is the side of its
     * undeformed cube: the domain stretches, shears and rotates with the
     * material. The grid functions N_i (the Q1 functions of whatever cell
     * holds the point, on any deal.II mesh) are replaced inside the domain
     * by their interpolation through its 2^dim corners x_c, and averaged
     * over it:
     *   S_i(x_p)      = sum_c w_c N_i(x_c),  w_c = 1 / 2^dim,
     *   grad S_i(x_p) = sum_c g_c N_i(x_c),  g_c = R^{-T} s_c / 2^dim,
     * with R = [r_1 ... r_dim] and s_c in {-1, 1}^dim the corner's signs
     * (eqs. 23-25 of the paper, written for any dim: (1/V_p) times the
     * integral of grad M_c over the domain, M_c the domain's own
     * multilinear functions). The S_i sum to one, reproduce linear fields
     * and their gradients exactly, and are non-negative.
     *
     * The node list is the union of the corner cells' nodes with a non-zero
     * value, at most 4^dim (2^dim corners, 2^dim nodes each), padded with
     * zero weights to this step's longest list rounded up to 2^dim, 3^dim
     * or 4^dim (prepare()), so the particle loops run with the shortest
     * fixed stride the domains allow. A
     * corner that leaves the mesh is drawn back to the mesh's edge along
     * the line to the particle (the domain is clipped there, as GIMP's
     * is); on several processes a corner must lie in a cell this process
     * stores (its own or the ghost layer).
     */
    template <int dim>
    class Cpdi : public Interface<dim>
    {
    public:
      void
      initialize(const BackgroundGrid<dim> &grid,
                 const Parameters          &parameters) override
      {
        DCMPM_CHECK_INPUT(parameters.simulation.geometry !=
                            Geometry::axisymmetric,
                          "Algorithm/Shape functions = cpdi is not available "
                          "in axisymmetric runs (a particle's domain is a "
                          "ring there); use 'linear'.");
        // The box around every node of the mesh (all processes): a corner
        // outside it is outside the mesh without a search.
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = std::numeric_limits<double>::max();
            upper[d] = -std::numeric_limits<double>::max();
          }
        for (unsigned int i = 0; i < grid.n_nodes(); ++i)
          for (unsigned int d = 0; d < dim; ++d)
            {
              lower[d] = std::min(lower[d], grid.node_position(i)[d]);
              upper[d] = std::max(upper[d], grid.node_position(i)[d]);
            }
        for (unsigned int d = 0; d < dim; ++d)
          {
            lower[d] = Utilities::MPI::min(lower[d], grid.get_communicator());
            upper[d] = Utilities::MPI::max(upper[d], grid.get_communicator());
          }
      }

      void
      prepare(const BackgroundGrid<dim> &grid,
              const ParticleStore<dim>  &particles) override
      {
        // Locate every corner once, and find the longest node list: the
        // lists are 2^dim long while every domain lies in one cell, 3^dim
        // while none spans more than two cells per direction, else 4^dim.
        const unsigned int n = particles.size();
        corner_cells.resize(n * n_corners);
        corner_points.resize(n * n_corners);
        corner_gradients.resize(n);
        unsigned int longest = 1;
        for (unsigned int p = 0; p < n; ++p)
          {
            const Tensor<2, dim> R = domain(particles, p);
            // g_c = R^{-T} s_c / 2^dim.
            corner_gradients[p] = transpose(invert(R)) / double(n_corners);
            unsigned int ids[1u << (2 * dim)];
            unsigned int count = 0;
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                const Point<dim> corner = particles.position[p] + R * sign(c);
                unsigned int    &cell   = corner_cells[p * n_corners + c];
                Point<dim>      &xi     = corner_points[p * n_corners + c];
                locate_corner(grid, particles, p, corner, cell, xi);
                double N[Q1<dim>::n_nodes];
                Q1<dim>::evaluate_values(xi, N);
                const auto &cell_nodes = grid.cell_nodes(cell);
                for (unsigned int v = 0; v < Q1<dim>::n_nodes; ++v)
                  if (N[v] != 0 &&
                      std::find(ids, ids + count, cell_nodes[v]) == ids + count)
                    ids[count++] = cell_nodes[v];
              }
            longest = std::max(longest, count);
          }
        stride = longest <= Utilities::pow(2, dim) ? Utilities::pow(2, dim) :
                 longest <= Utilities::pow(3, dim) ? Utilities::pow(3, dim) :
                                                     Utilities::pow(4, dim);
      }

      unsigned int
      n_nodes_per_particle() const override
      {
        return stride;
      }

      void
      evaluate(const BackgroundGrid<dim> &grid,
               const ParticleStore<dim>  &particles,
               unsigned int              *nodes,
               double                    *values,
               Tensor<1, dim>            *gradients) const override
      {
        Assert(corner_cells.size() == particles.size() * n_corners,
               ExcInternalError());
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            unsigned int   *list  = nodes + p * stride;
            double         *S     = values + p * stride;
            Tensor<1, dim> *gradS = gradients + p * stride;
            unsigned int    count = 0;
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                double N[Q1<dim>::n_nodes];
                Q1<dim>::evaluate_values(corner_points[p * n_corners + c], N);
                const Tensor<1, dim> g = corner_gradients[p] * sign(c);
                const auto          &cell_nodes =
                  grid.cell_nodes(corner_cells[p * n_corners + c]);
                for (unsigned int v = 0; v < Q1<dim>::n_nodes; ++v)
                  {
                    // The zero values of a corner on a face or a vertex
                    // add nothing (prepare() did not count them).
                    if (N[v] == 0)
                      continue;
                    unsigned int k = 0;
                    while (k < count && list[k] != cell_nodes[v])
                      ++k;
                    if (k == count)
                      {
                        list[k]  = cell_nodes[v];
                        S[k]     = 0;
                        gradS[k] = Tensor<1, dim>();
                        ++count;
                      }
                    S[k] += N[v] / n_corners;
                    gradS[k] += N[v] * g;
                  }
              }
            Assert(count <= stride && count > 0, ExcInternalError());
            for (unsigned int k = count; k < stride; ++k)
              {
                list[k]  = list[0];
                S[k]     = 0;
                gradS[k] = Tensor<1, dim>();
              }
          }
      }

      std::string
      description() const override
      {
        return "CPDI (convected parallelepiped domains)";
      }

    private:
      static constexpr unsigned int n_corners = 1u << dim;

      /// The box around the mesh's nodes.
      Point<dim> lower, upper;
      /// This step's node list length (prepare()).
      unsigned int stride = Utilities::pow(4, dim);
      /// The cell and reference point of corner c of particle p, at
      /// p * 2^dim + c (prepare()).
      std::vector<unsigned int> corner_cells;
      std::vector<Point<dim>>   corner_points;
      /// R^{-T} / 2^dim of particle p, so that g_c = it times s_c.
      std::vector<Tensor<2, dim>> corner_gradients;

      /// The signs s_c of corner @p c: bit d set is +1 in direction d.
      static Tensor<1, dim>
      sign(const unsigned int c)
      {
        Tensor<1, dim> s;
        for (unsigned int d = 0; d < dim; ++d)
          s[d] = ((c >> d) & 1u) ? 1.0 : -1.0;
        return s;
      }

      /// R = F (L/2) I of particle @p p: its domain's half edges r_d as
      /// columns, L the side of its undeformed cube.
      static Tensor<2, dim>
      domain(const ParticleStore<dim> &particles, const unsigned int p)
      {
        const Tensor<2, dim> &F = particles.deformation_gradient[p];
        const double          J = determinant(F);
        DCMPM_CHECK_INPUT(J > 0,
                          "Algorithm/Shape functions = cpdi: particle "
                            << particles.id[p] << " has det F = " << J
                            << " <= 0 (its domain is inverted).");
        const double v0 = particles.volume[p] / J;
        return (0.5 * (dim == 1 ? v0 :
                       dim == 2 ? std::sqrt(v0) :
                                  std::cbrt(v0))) *
               F;
      }

      bool
      in_bounding_box(const Point<dim> &x) const
      {
        // The tolerance of BackgroundGrid::reference_point() (1e-10 of a
        // cell) is smaller than this.
        const double tolerance = 1e-9 * (upper - lower).norm();
        for (unsigned int d = 0; d < dim; ++d)
          if (x[d] < lower[d] - tolerance || x[d] > upper[d] + tolerance)
            return false;
        return true;
      }

      /**
       * The cell and reference point of domain corner @p x of particle
       * @p p: the particle's cell and its neighbours first, then deal.II's
       * search; a corner outside the mesh is moved back along the line to
       * the particle until it is in the mesh (to 1e-6 of the line).
       */
      void
      locate_corner(const BackgroundGrid<dim> &grid,
                    const ParticleStore<dim>  &particles,
                    const unsigned int         p,
                    const Point<dim>          &x,
                    unsigned int              &cell,
                    Point<dim>                &xi) const
      {
        const unsigned int hint = particles.cell[p];
        if (in_bounding_box(x) && grid.locate(x, hint, cell, xi))
          {
            DCMPM_CHECK_INPUT(grid.owner(cell) != numbers::invalid_unsigned_int,
                              "Algorithm/Shape functions = cpdi: the domain "
                              "of particle "
                                << particles.id[p]
                                << " reaches beyond this process's ghost "
                                   "cells (it is stretched over more than "
                                   "one cell); run on fewer processes.");
            return;
          }
        // Bisect on the segment from the particle (inside, t = 0) to the
        // corner (outside, t = 1).
        const Point<dim> &centre = particles.position[p];
        double            inside = 0, outside = 1;
        cell = hint;
        xi   = particles.reference_position[p];
        while (outside - inside > 1e-6)
          {
            const double     t = 0.5 * (inside + outside);
            unsigned int     c;
            Point<dim>       eta;
            const Point<dim> y = centre + t * (x - centre);
            if (in_bounding_box(y) && grid.locate(y, hint, c, eta) &&
                grid.owner(c) != numbers::invalid_unsigned_int)
              {
                inside = t;
                cell   = c;
                xi     = eta;
              }
            else
              outside = t;
          }
      }
    };

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      Cpdi,
      "cpdi",
      "convected particle domain interpolation (Sadeghirad, Brannon and "
      "Burghardt 2011): the grid functions averaged over the particle's "
      "domain, a parallelepiped that follows F; up to 4^dim nodes per "
      "particle; any mesh");
  } // namespace ShapeFunctions
} // namespace dcmpm
