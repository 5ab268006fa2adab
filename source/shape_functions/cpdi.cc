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
#include <string>
#include <vector>

namespace dcmpm
{
  namespace ShapeFunctions
  {
    /**
     * The convected particle domain interpolations (CPDI and CPDI2): a
     * particle's domain is a parallelepiped or a general quadrilateral /
     * hexahedron with corners x_c that follow the material, and the grid
     * functions N_i (the Q1 functions of whatever cell holds the point, on
     * any deal.II mesh) are replaced inside it by their interpolation
     * through the corners, averaged over it:
     *   S_i(x_p) = sum_c w_c N_i(x_c),  grad S_i(x_p) = sum_c g_c N_i(x_c),
     * w_c the average of the domain's own multilinear function M_c and g_c
     * the average of its gradient (Sadeghirad, Brannon and Burghardt 2011,
     * eqs. 23-25, written for any dim). The S_i sum to one, are
     * non-negative, and sum_i x_i grad S_i^T = I.
     *
     * The node list is the union of the corner cells' nodes with a non-zero
     * value, at most 4^dim (2^dim corners, 2^dim nodes each), padded with
     * zero weights to this step's longest list rounded up to 2^dim, 3^dim
     * or 4^dim (prepare()), so the particle loops run with the shortest
     * fixed stride the domains allow. A corner that leaves the mesh is
     * drawn back to the mesh's edge along the line to the particle (the
     * domain is clipped there, as GIMP's is); on several processes a
     * corner must lie in a cell this process stores (its own or the ghost
     * layer). The two differ in domain(): where the corners come from and
     * their w_c, g_c.
     */
    template <int dim>
    class DomainFunctions : public Interface<dim>
    {
    public:
      /// @p name: the functions' name in messages.
      explicit DomainFunctions(const std::string &name)
        : name(name)
      {}

      void
      initialize(const BackgroundGrid<dim> &grid,
                 const Parameters          &parameters) override
      {
        DCMPM_CHECK_INPUT(parameters.simulation.geometry !=
                            Geometry::axisymmetric,
                          "Algorithm/Shape functions = "
                            << name
                            << " is not available in axisymmetric runs (a "
                               "particle's domain is a ring there); use "
                               "'linear'.");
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
        corner_weights.resize(n * n_corners);
        corner_gradients.resize(n * n_corners);
        unsigned int longest = 1;
        for (unsigned int p = 0; p < n; ++p)
          {
            Point<dim> corners[n_corners];
            domain(particles,
                   p,
                   corners,
                   &corner_weights[p * n_corners],
                   &corner_gradients[p * n_corners]);
            unsigned int ids[1u << (2 * dim)];
            unsigned int count = 0;
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                const Point<dim> &corner = corners[c];
                unsigned int     &cell   = corner_cells[p * n_corners + c];
                Point<dim>       &xi     = corner_points[p * n_corners + c];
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
                const double          w = corner_weights[p * n_corners + c];
                const Tensor<1, dim> &g = corner_gradients[p * n_corners + c];
                const auto           &cell_nodes =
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
                    S[k] += N[v] * w;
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

    protected:
      static constexpr unsigned int n_corners = 1u << dim;

      /**
       * The corners x_c of particle @p p's domain, and the weights w_c
       * and gradients g_c with S_i = sum_c w_c N_i(x_c) and grad S_i =
       * sum_c g_c N_i(x_c).
       */
      virtual void
      domain(const ParticleStore<dim> &particles,
             const unsigned int        p,
             Point<dim>               *corners,
             double                   *weights,
             Tensor<1, dim>           *gradients) const = 0;

      /// The signs s_c of corner @p c: bit d set is +1 in direction d.
      static Tensor<1, dim>
      sign(const unsigned int c)
      {
        Tensor<1, dim> s;
        for (unsigned int d = 0; d < dim; ++d)
          s[d] = ((c >> d) & 1u) ? 1.0 : -1.0;
        return s;
      }

      /// R = F (L/2) I of particle @p p: the half edges r_d of its
      /// parallelepiped as columns, L the side of its undeformed cube.
      Tensor<2, dim>
      parallelepiped(const ParticleStore<dim> &particles,
                     const unsigned int        p) const
      {
        const Tensor<2, dim> &F = particles.deformation_gradient[p];
        const double          J = determinant(F);
        DCMPM_CHECK_INPUT(J > 0,
                          "Algorithm/Shape functions = "
                            << name << ": particle " << particles.id[p]
                            << " has det F = " << J
                            << " <= 0 (its domain is inverted).");
        const double v0 = particles.volume[p] / J;
        return (0.5 * (dim == 1 ? v0 :
                       dim == 2 ? std::sqrt(v0) :
                                  std::cbrt(v0))) *
               F;
      }

      /// The cell and reference point of corner c of particle p, at
      /// p * 2^dim + c (prepare()).
      std::vector<unsigned int> corner_cells;
      std::vector<Point<dim>>   corner_points;

      const std::string name;

    private:
      /// The box around the mesh's nodes.
      Point<dim> lower, upper;
      /// This step's node list length (prepare()).
      unsigned int stride = Utilities::pow(4, dim);
      /// w_c and g_c of corner c of particle p, at p * 2^dim + c.
      std::vector<double>         corner_weights;
      std::vector<Tensor<1, dim>> corner_gradients;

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
                              "Algorithm/Shape functions = "
                                << name << ": the domain of particle "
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



    /**
     * CPDI (Sadeghirad, Brannon and Burghardt 2011): the domain is the
     * parallelepiped x_p + R s, R = F_p (L_p / 2), whose multilinear
     * interpolation gives w_c = 1 / 2^dim and g_c = R^{-T} s_c / 2^dim.
     */
    template <int dim>
    class Cpdi : public DomainFunctions<dim>
    {
    public:
      Cpdi()
        : DomainFunctions<dim>("cpdi")
      {}

      std::string
      description() const override
      {
        return "CPDI (convected parallelepiped domains)";
      }

    protected:
      using DomainFunctions<dim>::n_corners;

      void
      domain(const ParticleStore<dim> &particles,
             const unsigned int        p,
             Point<dim>               *corners,
             double                   *weights,
             Tensor<1, dim>           *gradients) const override
      {
        const Tensor<2, dim> R = this->parallelepiped(particles, p);
        const Tensor<2, dim> G = transpose(invert(R)) / double(n_corners);
        for (unsigned int c = 0; c < n_corners; ++c)
          {
            corners[c]   = particles.position[p] + R * this->sign(c);
            weights[c]   = 1.0 / n_corners;
            gradients[c] = G * this->sign(c);
          }
      }
    };



    /**
     * CPDI2 (Sadeghirad, Brannon and Guilkey 2013, IJNME 95, 928-952,
     * for quadrilateral and hexahedral domains): the 2^dim corners are
     * points of their own, moved with the grid velocity like the
     * particles (eq. 11: x_c += dt/2 sum_i N_i(x_c) (u_i^n + u_i^L)), so
     * the domain is any quadrilateral or hexahedron, x(xi) = sum_c M_c(xi)
     * x_c on [-1, 1]^dim. With the domain's volume V = int det J:
     *   w_c = int M_c det J / V,  g_c = int J^{-T} grad_xi M_c det J / V,
     * integrated exactly by the 2^dim-point Gauss rule (the integrands
     * are polynomials of degree at most 3 per direction); for a
     * parallelepiped these are CPDI's. A particle starts with CPDI's
     * parallelepiped from F_p; the corners are kept as offsets from x_p
     * in the particle fields domain_corner_c (persistent: they migrate and
     * are in checkpoints; all zero means "not set yet").
     */
    template <int dim>
    class Cpdi2 : public DomainFunctions<dim>
    {
    public:
      Cpdi2()
        : DomainFunctions<dim>("cpdi2")
      {}

      std::string
      description() const override
      {
        return "CPDI2 (convected quadrilateral / hexahedral domains)";
      }

      void
      declare_particle_fields(ParticleStore<dim> &particles) override
      {
        for (unsigned int c = 0; c < n_corners; ++c)
          corner_fields[c] = particles.template declare_field<Tensor<1, dim>>(
            "domain_corner_" + std::to_string(c),
            FieldKind::vector,
            FieldFlags::persistent);
      }

      void
      move_with_material(const BackgroundGrid<dim>         &grid,
                         const std::vector<Tensor<1, dim>> &u_n,
                         const std::vector<Tensor<1, dim>> &u_L,
                         const double                       dt,
                         ParticleStore<dim> &particles) const override
      {
        // The corners of this step's start, their cells and reference
        // points (prepare(), before G2P moved the particles); the new
        // corners are stored relative to the moved particle.
        Assert(this->corner_cells.size() == particles.size() * n_corners,
               ExcInternalError());
        std::vector<Point<dim>> corners(n_corners);
        for (unsigned int p = 0; p < particles.size(); ++p)
          {
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                const unsigned int k = p * n_corners + c;
                double             N[Q1<dim>::n_nodes];
                Q1<dim>::evaluate_values(this->corner_points[k], N);
                const auto &cell_nodes = grid.cell_nodes(this->corner_cells[k]);
                Tensor<1, dim> u;
                for (unsigned int v = 0; v < Q1<dim>::n_nodes; ++v)
                  u += N[v] * (u_n[cell_nodes[v]] + u_L[cell_nodes[v]]);
                corners[c] = start[k] + (0.5 * dt) * u;
              }
            for (unsigned int c = 0; c < n_corners; ++c)
              particles.template field<Tensor<1, dim>>(corner_fields[c])[p] =
                corners[c] - particles.position[p];
          }
      }

    protected:
      using DomainFunctions<dim>::n_corners;

      void
      domain(const ParticleStore<dim> &particles,
             const unsigned int        p,
             Point<dim>               *corners,
             double                   *weights,
             Tensor<1, dim>           *gradients) const override
      {
        bool set = false;
        for (unsigned int c = 0; c < n_corners; ++c)
          {
            const Tensor<1, dim> &offset =
              particles.template field<Tensor<1, dim>>(corner_fields[c])[p];
            corners[c] = particles.position[p] + offset;
            set        = set || offset.norm_square() > 0;
          }
        if (!set)
          {
            const Tensor<2, dim> R = this->parallelepiped(particles, p);
            for (unsigned int c = 0; c < n_corners; ++c)
              corners[c] = particles.position[p] + R * this->sign(c);
          }
        // The corners of this step's start, for move_with_material().
        if (start.size() < (p + 1) * n_corners)
          start.resize(particles.size() * n_corners);
        for (unsigned int c = 0; c < n_corners; ++c)
          start[p * n_corners + c] = corners[c];

        // Gauss points +-1/sqrt(3) per direction, weight 1.
        const double volume_unit = 1.0 / std::sqrt(3.0);
        double       V           = 0;
        for (unsigned int c = 0; c < n_corners; ++c)
          {
            weights[c]   = 0;
            gradients[c] = Tensor<1, dim>();
          }
        for (unsigned int q = 0; q < n_corners; ++q)
          {
            const Tensor<1, dim> xi = volume_unit * this->sign(q);
            // M_c(xi) and grad_xi M_c, and J = sum_c x_c (x) grad M_c.
            double         M[n_corners];
            Tensor<1, dim> dM[n_corners];
            Tensor<2, dim> J;
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                const Tensor<1, dim> s = this->sign(c);
                M[c]                   = 1;
                for (unsigned int d = 0; d < dim; ++d)
                  M[c] *= 0.5 * (1 + s[d] * xi[d]);
                for (unsigned int d = 0; d < dim; ++d)
                  {
                    dM[c][d] = 0.5 * s[d];
                    for (unsigned int e = 0; e < dim; ++e)
                      if (e != d)
                        dM[c][d] *= 0.5 * (1 + s[e] * xi[e]);
                  }
                J += outer_product(Tensor<1, dim>(corners[c]), dM[c]);
              }
            const double det = determinant(J);
            DCMPM_CHECK_INPUT(det > 0,
                              "Algorithm/Shape functions = cpdi2: the domain "
                              "of particle "
                                << particles.id[p]
                                << " is inverted (its corners crossed).");
            const Tensor<2, dim> cofactor = det * transpose(invert(J));
            V += det;
            for (unsigned int c = 0; c < n_corners; ++c)
              {
                weights[c] += M[c] * det;
                gradients[c] += cofactor * dM[c];
              }
          }
        for (unsigned int c = 0; c < n_corners; ++c)
          {
            weights[c] /= V;
            gradients[c] /= V;
          }
      }

    private:
      unsigned int corner_fields[1u << dim];
      /// The corners of the step's start (domain(), called by prepare()).
      mutable std::vector<Point<dim>> start;
    };

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      Cpdi,
      "cpdi",
      "convected particle domain interpolation (Sadeghirad, Brannon and "
      "Burghardt 2011): the grid functions averaged over the particle's "
      "domain, a parallelepiped that follows F; up to 4^dim nodes per "
      "particle; any mesh");

    DCMPM_REGISTER_SHAPE_FUNCTIONS(
      Cpdi2,
      "cpdi2",
      "second-order CPDI (Sadeghirad, Brannon and Guilkey 2013): as cpdi, "
      "with the domain's corners moved with the grid velocity, so that it "
      "is any quadrilateral or hexahedron; up to 4^dim nodes per particle; "
      "any mesh");
  } // namespace ShapeFunctions
} // namespace dcmpm
