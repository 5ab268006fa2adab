#include <dcmpm/background_grid.h>
#include <dcmpm/bodies.h>
#include <dcmpm/exceptions.h>
#include <dcmpm/expressions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/parameter_visitor.h>
#include <dcmpm/parameters.h>
#include <dcmpm/particle_store.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <deal.II/lac/vector.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace dcmpm
{
  namespace
  {
    template <int dim>
    Point<dim>
    to_point(const std::vector<double> &values)
    {
      Point<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = values[d];
      return p;
    }

    // The inside test of a region given by its shape.
    template <int dim>
    std::function<bool(const Point<dim> &)>
    region_test(const BodyParameters &body, const std::string &name)
    {
      switch (body.region)
        {
          case RegionType::box:
            {
              const Point<dim> lower = to_point<dim>(body.box_lower);
              const Point<dim> upper = to_point<dim>(body.box_upper);
              return [lower, upper](const Point<dim> &x) {
                for (unsigned int d = 0; d < dim; ++d)
                  if (x[d] < lower[d] || x[d] > upper[d])
                    return false;
                return true;
              };
            }
          case RegionType::sphere:
            {
              const Point<dim> center = to_point<dim>(body.center);
              const double     radius = body.radius;
              return [center, radius](const Point<dim> &x) {
                return x.distance(center) <= radius;
              };
            }
          case RegionType::annulus:
            {
              const Point<dim> center = to_point<dim>(body.center);
              const double     inner = body.inner_radius, outer = body.radius;
              return [center, inner, outer](const Point<dim> &x) {
                const double r = x.distance(center);
                return r >= inner && r <= outer;
              };
            }
          case RegionType::expression:
            {
              std::shared_ptr<Function<dim>> f =
                parse_expression<dim>(body.region_expression,
                                      body.constants,
                                      1,
                                      false,
                                      name + "/Region expression");
              return [f](const Point<dim> &x) { return f->value(x) > 0; };
            }
          case RegionType::file:
            break;
        }
      return {};
    }



    // Positions (and optional volumes) from a text file.
    template <int dim>
    void
    read_particle_file(const std::string       &filename,
                       const std::string       &name,
                       std::vector<Point<dim>> &positions,
                       std::vector<double>     &volumes)
    {
      std::ifstream in(filename);
      DCMPM_CHECK_INPUT(in.good(),
                        "Cannot open the particle file <"
                          << filename << "> (" << name << "/Particle file).");
      std::string  line;
      unsigned int line_number = 0;
      while (std::getline(in, line))
        {
          ++line_number;
          const std::size_t start = line.find_first_not_of(" \t");
          if (start == std::string::npos || line[start] == '#')
            continue;
          std::istringstream  fields(line);
          std::vector<double> values;
          double              value;
          while (fields >> value)
            values.push_back(value);
          DCMPM_CHECK_INPUT(fields.eof() && (values.size() == dim ||
                                             values.size() == dim + 1),
                            "Line " << line_number << " of particle file <"
                                    << filename << ">: expected " << dim
                                    << " coordinates and optionally a "
                                       "volume.");
          positions.push_back(to_point<dim>(values));
          volumes.push_back(values.size() == dim + 1 ? values[dim] : -1.0);
        }
    }
  } // namespace



  template <int dim>
  void
  create_particles(const Parameters          &parameters,
                   const BackgroundGrid<dim> &grid,
                   ParticleStore<dim>        &particles)
  {
    for (unsigned int b = 0; b < parameters.bodies.size(); ++b)
      {
        const BodyParameters                &body = parameters.bodies[b];
        const std::string                    name = "Body " + std::to_string(b);
        const unsigned int                   n_before = particles.size();
        const std::unique_ptr<Function<dim>> initial_velocity =
          parse_expression<dim>(body.initial_velocity,
                                body.constants,
                                dim,
                                false,
                                name + "/Initial velocity");
        Vector<double> u_values(dim);
        std::string    bad_velocity;
        const auto     add = [&](const Point<dim>  &x,
                             const Point<dim>  &xi,
                             const unsigned int c,
                             const double       region_volume) {
          initial_velocity->vector_value(x, u_values);
          Tensor<1, dim> u;
          for (unsigned int d = 0; d < dim; ++d)
            u[d] = u_values[d];
          if (!std::isfinite(u.norm()))
            {
              // Reported after the body, by every process alike.
              if (bad_velocity.empty())
                {
                  std::ostringstream message;
                  message << name << "/Initial velocity = '"
                          << body.initial_velocity
                          << "' is not a finite number at (" << x << ").";
                  bad_velocity = message.str();
                }
              return;
            }
          // An axisymmetric particle is a ring: its volume is its area in
          // the r-z plane times 2 pi r.
          const double ring =
            (parameters.simulation.geometry == Geometry::axisymmetric ?
                   2 * numbers::PI * x[0] :
                   1.0);
          const double v = body.volume_fraction * region_volume * ring;
          particles.add(x, xi, c, u, body.density * v, v, b);
        };

        if (body.region == RegionType::file)
          {
            const std::string filename =
              parameters.resolve_path(body.particle_file);
            std::vector<Point<dim>> positions;
            std::vector<double>     volumes;
            read_particle_file(filename, name, positions, volumes);
            DCMPM_CHECK_INPUT(!positions.empty(),
                              name << ": the particle file <" << filename
                                   << "> holds no particle.");
            for (unsigned int k = 0; k < positions.size(); ++k)
              {
                unsigned int c;
                Point<dim>   xi;
                DCMPM_CHECK_INPUT(grid.locate(positions[k],
                                              numbers::invalid_unsigned_int,
                                              c,
                                              xi),
                                  name << ": particle " << k << " at ("
                                       << positions[k] << ") from <" << filename
                                       << "> lies outside the mesh.");
                // Each process keeps the particles of its own cells.
                if (!grid.is_locally_owned(c))
                  continue;
                const double volume =
                  (volumes[k] >= 0 ? volumes[k] : body.particle_volume);
                DCMPM_CHECK_INPUT(volume > 0,
                                  name << ": particle " << k
                                       << " has no volume: give a volume "
                                          "column or 'Particle volume'.");
                add(positions[k], xi, c, volume);
              }
          }
        else
          {
            const auto         inside = region_test<dim>(body, name);
            const unsigned int n      = body.particles_per_direction;
            const unsigned int n_sub  = Utilities::fixed_power<dim>(n);
            double             values[Q1<dim>::n_nodes];
            Tensor<1, dim>     gradients[Q1<dim>::n_nodes];
            for (unsigned int c = 0; c < grid.n_cells(); ++c)
              if (grid.is_locally_owned(c))
                for (unsigned int k = 0; k < n_sub; ++k)
                  {
                    Point<dim>   xi;
                    unsigned int rest = k;
                    for (unsigned int d = 0; d < dim; ++d)
                      {
                        xi[d] = (rest % n + 0.5) / n;
                        rest /= n;
                      }
                    const Point<dim> x = grid.map_to_real(c, xi);
                    if (!inside(x))
                      continue;
                    const double jacobian =
                      grid.shape_values_and_gradients(c, xi, values, gradients);
                    add(x, xi, c, std::abs(jacobian) / n_sub);
                  }
          }
        for (const std::string &message :
             Utilities::MPI::all_gather(grid.get_communicator(), bad_velocity))
          DCMPM_CHECK_INPUT(message.empty(), message);
        DCMPM_CHECK_INPUT(Utilities::MPI::sum(particles.size() - n_before,
                                              grid.get_communicator()) > 0,
                          name << " holds no particle: its region does not "
                                  "overlap the mesh.");
      }
    // Ids: the creation order, numbered across the processes in rank order
    // (on one process, the order of the lines of a particle file and of
    // the cells).
    unsigned int       offset = 0;
    const unsigned int n      = particles.size();
    MPI_Exscan(&n, &offset, 1, MPI_UNSIGNED, MPI_SUM, grid.get_communicator());
    if (Utilities::MPI::this_mpi_process(grid.get_communicator()) == 0)
      offset = 0;
    for (unsigned int p = 0; p < particles.size(); ++p)
      particles.id[p] += offset;
    particles.sort_by_cell(grid.n_cells());
  }



  template void
  create_particles<1>(const Parameters &,
                      const BackgroundGrid<1> &,
                      ParticleStore<1> &);
  template void
  create_particles<2>(const Parameters &,
                      const BackgroundGrid<2> &,
                      ParticleStore<2> &);
  template void
  create_particles<3>(const Parameters &,
                      const BackgroundGrid<3> &,
                      ParticleStore<3> &);



  void
  BodyParameters::visit(ParameterVisitor &v)
  {
    v.selection(
      "Region",
      region,
      {{"box", RegionType::box},
       {"sphere", RegionType::sphere},
       {"annulus", RegionType::annulus},
       {"expression", RegionType::expression},
       {"file", RegionType::file}},
      "The region this body fills. 'box' uses the box corners, 'sphere' "
      "the center and radius (a disk in 2D, an interval in 1D), 'annulus' "
      "the center, inner and outer radius (a spherical shell in 3D), "
      "'expression' fills where the region expression is positive, and "
      "'file' reads one particle position per line from the particle "
      "file.");
    v.entry("Box lower corner",
            box_lower,
            Patterns::List(Patterns::Double(), 1, 3),
            "Lower corner of a box region." +
              ParameterVisitor::per_dimension_note);
    v.entry("Box upper corner",
            box_upper,
            Patterns::List(Patterns::Double(), 1, 3),
            "Upper corner of a box region." +
              ParameterVisitor::per_dimension_note);
    v.entry("Center",
            center,
            Patterns::List(Patterns::Double(), 1, 3),
            "Center of a sphere or annulus region." +
              ParameterVisitor::per_dimension_note);
    v.entry("Radius",
            radius,
            Patterns::Double(0),
            "Radius of a sphere region; outer radius of an "
            "annulus region.");
    v.entry("Inner radius",
            inner_radius,
            Patterns::Double(0),
            "Inner radius of an annulus region.");
    v.entry("Region expression",
            region_expression,
            Patterns::Anything(),
            "For Region = expression: particles are placed where "
            "this function of x, y, z is positive.");
    v.entry("Particle file",
            particle_file,
            Patterns::Anything(),
            "For Region = file: a text file with one particle per line, dim "
            "coordinates optionally followed by the particle's region volume. "
            "Lines starting with # are comments. Relative to the parameter "
            "file's directory.");
    v.entry("Particle volume",
            particle_volume,
            Patterns::Double(0),
            "For Region = file: the region volume (length in 1D, "
            "area in 2D) of each particle when the file has no "
            "volume column.");
    v.entry("Particles per cell per direction",
            particles_per_direction,
            Patterns::Integer(1, 20),
            "For box, sphere, annulus and expression regions: each cell is "
            "divided into n^dim sub-cells; a particle sits at every sub-cell "
            "centre that lies inside the region and carries the sub-cell's "
            "volume.");
    v.entry("Density",
            density,
            Patterns::Double(),
            "Material density rho^0 (mass per volume). Particle "
            "mass = density * volume fraction * region volume.");
    v.entry("Volume fraction",
            volume_fraction,
            Patterns::Double(),
            "Fraction theta of the region volume occupied by the material (the "
            "paper's theta). The particle's material volume is theta times its "
            "region volume; the rest is void.");
    v.entry("Initial velocity",
            initial_velocity,
            Patterns::Anything(),
            "Initial velocity, dim components separated by ';', "
            "as functions of x, y, z (deal.II FunctionParser "
            "syntax). Extra components are ignored.");
    v.entry("Constants",
            constants,
            Patterns::Anything(),
            "Constants for the expressions of this body, as "
            "'name=value, name=value'.");
    if (v.declaring())
      Material::declare_parameters(v.handler());
    else
      material = v.handler().get("Material");
  }
} // namespace dcmpm
