#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/expressions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/bodies/bodies.h>
#include <dcmpm/bodies/surface_region.h>
#include <dcmpm/grid/background_grid.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/particles/particle_store.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <deal.II/grid/tria.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <set>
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
    region_test(const BodyParameters &body,
                const std::string    &name,
                const Parameters     &parameters)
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
          case RegionType::surface:
            if constexpr (dim == 3)
              {
                const auto surface =
                  std::make_shared<SurfaceRegion>(parameters.resolve_path(
                                                    body.surface_file),
                                                  name);
                return
                  [surface](const Point<dim> &x) { return surface->inside(x); };
              }
            break;
          case RegionType::file:
          case RegionType::mesh_group:
            break;
        }
      return [](const Point<dim> &) { return true; };
    }



    // The cell test of a region: a Gmsh physical group's cells, or every
    // cell. Refuses a group without any cell.
    template <int dim>
    std::vector<char>
    cells_of_region(const BodyParameters      &body,
                    const std::string         &name,
                    const BackgroundGrid<dim> &grid)
    {
      std::vector<char> in_region(grid.n_cells(), 1);
      if (body.region != RegionType::mesh_group)
        return in_region;
      std::set<unsigned int> groups;
      unsigned int           n_in_group = 0;
      for (const auto &cell : grid.get_triangulation().active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const unsigned int group = cell->material_id();
            groups.insert(group);
            in_region[cell->active_cell_index()] = (group == body.mesh_group);
            n_in_group += (group == body.mesh_group);
          }
      const MPI_Comm communicator = grid.get_communicator();
      if (Utilities::MPI::sum(n_in_group, communicator) == 0)
        {
          std::set<unsigned int> all;
          for (const auto &part : Utilities::MPI::all_gather(
                 communicator,
                 std::vector<unsigned int>(groups.begin(), groups.end())))
            all.insert(part.begin(), part.end());
          std::ostringstream list;
          for (const unsigned int group : all)
            list << (list.tellp() > 0 ? ", " : "") << group;
          throw InputError(name +
                           "/Mesh group = " + std::to_string(body.mesh_group) +
                           ": no cell of the mesh is in that physical group "
                           "(the mesh's groups: " +
                           list.str() + ").");
        }
      return in_region;
    }



    /// The processes of @p communicator that share this machine's memory.
    unsigned int
    processes_on_this_node(const MPI_Comm communicator)
    {
      MPI_Comm node;
      MPI_Comm_split_type(communicator,
                          MPI_COMM_TYPE_SHARED,
                          0,
                          MPI_INFO_NULL,
                          &node);
      const unsigned int n = Utilities::MPI::n_mpi_processes(node);
      MPI_Comm_free(&node);
      return n;
    }

    /// The memory check's message: empty when @p n_particles fit;
    /// @p estimated: the count is extrapolated (or, for a file, more
    /// follows).
    std::string
    memory_message(const std::string &name,
                   const double       n_particles,
                   const bool         estimated,
                   const double       bytes_per_particle,
                   const double       available)
    {
      if (n_particles * bytes_per_particle <= available)
        return "";
      std::ostringstream message;
      message << std::setprecision(3) << name << " asks for "
              << (estimated ? "about " : "") << n_particles
              << " particles on this process, about "
              << n_particles * bytes_per_particle / 1e9 << " GB at "
              << std::setprecision(4) << bytes_per_particle
              << " bytes each, but the process can use about "
              << std::setprecision(3) << available / 1e9
              << " GB (the free memory and its ulimit): use fewer particles "
                 "per cell, a coarser mesh or more processes.";
      return message.str();
    }

    /// Throw on every process the first non-empty @p message of any.
    void
    check_collectively(const std::string &message, const MPI_Comm communicator)
    {
      for (const std::string &m :
           Utilities::MPI::all_gather(communicator, message))
        DCMPM_CHECK_INPUT(m.empty(), m);
    }

    /**
     * A particle file read on process 0 in chunks of at most @p chunk_size
     * particles, each broadcast to every process: the file is parsed once,
     * and no process holds more than a chunk of it (a file of 1e9 particles
     * is 24 GB of coordinates in 3D). Every process then keeps the points
     * of its own cells (see create_particles()). A read error is broadcast
     * with the chunk, so that every process stops with the same message.
     */
    template <int dim>
    class ParticleFileChunks
    {
    public:
      ParticleFileChunks(const std::string &filename,
                         const std::string &name,
                         const MPI_Comm     communicator)
        : filename(filename)
        , name(name)
        , communicator(communicator)
        , root(Utilities::MPI::this_mpi_process(communicator) == 0)
      {
        if (root)
          in.open(filename);
        std::string message;
        if (root && !in.good())
          message = "Cannot open the particle file <" + filename + "> (" +
                    name + "/Particle file).";
        message = Utilities::MPI::broadcast(communicator, message, 0);
        DCMPM_CHECK_INPUT(message.empty(), message);
      }

      /**
       * The next chunk: positions and volumes (-1 where the line has
       * none); false when the file is exhausted.
       */
      bool
      next(std::vector<Point<dim>> &positions,
           std::vector<double>     &volumes,
           const unsigned int       chunk_size = 1u << 20)
      {
        // dim coordinates and the volume per particle, flattened, then the
        // error message (empty if none) and whether the file has more.
        std::vector<double> values;
        std::string         message;
        bool                more = false;
        if (root)
          {
            std::string line;
            while (values.size() < (dim + 1) * std::size_t(chunk_size) &&
                   std::getline(in, line))
              {
                ++line_number;
                const std::size_t start = line.find_first_not_of(" \t");
                if (start == std::string::npos || line[start] == '#')
                  continue;
                std::istringstream  fields(line);
                std::vector<double> numbers;
                double              value;
                while (fields >> value)
                  numbers.push_back(value);
                if (!fields.eof() ||
                    (numbers.size() != dim && numbers.size() != dim + 1))
                  {
                    std::ostringstream error;
                    error << "Line " << line_number << " of particle file <"
                          << filename << ">: expected " << dim
                          << " coordinates and optionally a volume.";
                    message = error.str();
                    break;
                  }
                numbers.resize(dim + 1, -1.0);
                values.insert(values.end(), numbers.begin(), numbers.end());
              }
            more = message.empty() && in.good();
          }
        message = Utilities::MPI::broadcast(communicator, message, 0);
        DCMPM_CHECK_INPUT(message.empty(), message);
        values   = Utilities::MPI::broadcast(communicator, values, 0);
        more     = Utilities::MPI::broadcast(communicator, more, 0);
        has_more = more;
        positions.resize(values.size() / (dim + 1));
        volumes.resize(positions.size());
        for (std::size_t k = 0; k < positions.size(); ++k)
          {
            for (unsigned int d = 0; d < dim; ++d)
              positions[k][d] = values[(dim + 1) * k + d];
            volumes[k] = values[(dim + 1) * k + dim];
          }
        return more || !positions.empty();
      }

      /// Whether the last chunk was followed by more of the file.
      bool
      more() const
      {
        return has_more;
      }

    private:
      const std::string filename;
      const std::string name;
      const MPI_Comm    communicator;
      const bool        root;
      std::ifstream     in;
      unsigned int      line_number = 0;
      bool              has_more    = false;
    };

    /**
     * The centre of sub-cell @p k of the n^dim equal sub-cells of the
     * reference cell (index k = k_0 + n k_1 + n^2 k_2): where a cell's k-th
     * particle is seeded.
     */
    template <int dim>
    Point<dim>
    sub_cell_center(unsigned int k, const unsigned int n)
    {
      Point<dim> xi;
      for (unsigned int d = 0; d < dim; ++d)
        {
          xi[d] = (k % n + 0.5) / n;
          k /= n;
        }
      return xi;
    }
  } // namespace



  template <int dim>
  void
  create_particles(const Parameters          &parameters,
                   const BackgroundGrid<dim> &grid,
                   ParticleStore<dim>        &particles)
  {
    // The memory check: what a particle costs (its fields, the cached
    // shape functions of a step, the buffer of one field while sorting)
    // against what this process may allocate.
    const MPI_Comm communicator_ = grid.get_communicator();
    const double   bytes_per_particle =
      particles.bytes_per_particle() +
      Utilities::fixed_power<dim>(2) * (1 + dim) * sizeof(double) +
      sizeof(Tensor<2, dim>);
    const double available =
      available_memory(processes_on_this_node(communicator_));
    unsigned int first_id = 0;
    for (unsigned int b = 0; b < parameters.bodies.size(); ++b)
      {
        const BodyParameters &body = parameters.bodies[b];
        const std::string     name = "Body " + std::to_string(b);
        const ActivityScope   activity("creating the particles of " + name);
        const unsigned int    n_before = particles.size();
        const std::unique_ptr<Function<dim>> initial_velocity =
          parse_expression<dim>(body.initial_velocity,
                                body.constants,
                                dim,
                                false,
                                name + "/Initial velocity");
        Vector<double> u_values(dim);
        std::string    bad_velocity;
        // For a particle file: the line order of each particle kept here.
        std::vector<std::size_t> file_index;
        const auto               add = [&](const Point<dim>  &x,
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
            // Every process reads each chunk of the file (broadcast by
            // process 0) and looks its points up; one reduction decides,
            // for every point, the lowest-ranked process that owns a cell
            // holding it (a point on a face between two processes' cells
            // goes to one of them) and whether any process does: a point
            // outside the mesh stops every process with the same message,
            // never only the one that looked.
            const std::string filename =
              parameters.resolve_path(body.particle_file);
            const MPI_Comm     communicator = grid.get_communicator();
            const unsigned int rank =
              Utilities::MPI::this_mpi_process(communicator);
            const unsigned int n_processes =
              Utilities::MPI::n_mpi_processes(communicator);
            ParticleFileChunks<dim>   chunks(filename, name, communicator);
            std::vector<Point<dim>>   positions;
            std::vector<double>       volumes;
            std::vector<unsigned int> owner;
            std::vector<unsigned int> cells;
            std::vector<Point<dim>>   references;
            std::size_t               n_read = 0;
            unsigned int              hint   = numbers::invalid_unsigned_int;
            while (chunks.next(positions, volumes))
              {
                const std::size_t n = positions.size();
                owner.assign(n, n_processes);
                cells.resize(n);
                references.resize(n);
                for (std::size_t k = 0; k < n; ++k)
                  {
                    const double volume =
                      (volumes[k] >= 0 ? volumes[k] : body.particle_volume);
                    // The same data on every process: the same verdict.
                    DCMPM_CHECK_INPUT(volume > 0,
                                      name << ": particle " << n_read + k
                                           << " has no volume: give a volume "
                                              "column or 'Particle volume'.");
                    volumes[k] = volume;
                    if (grid.locate(positions[k],
                                    hint,
                                    cells[k],
                                    references[k]))
                      {
                        hint = cells[k];
                        if (grid.is_locally_owned(cells[k]))
                          owner[k] = rank;
                      }
                  }
                if (n_processes > 1)
                  MPI_Allreduce(MPI_IN_PLACE,
                                owner.data(),
                                n,
                                MPI_UNSIGNED,
                                MPI_MIN,
                                communicator);
                for (std::size_t k = 0; k < n; ++k)
                  DCMPM_CHECK_INPUT(owner[k] < n_processes,
                                    name << ": particle " << n_read + k
                                         << " at (" << positions[k]
                                         << ") from <" << filename
                                         << "> lies outside the mesh.");
                std::size_t n_mine = 0;
                for (std::size_t k = 0; k < n; ++k)
                  n_mine += (owner[k] == rank);
                check_collectively(
                  memory_message(name,
                                 particles.size() - n_before + n_mine,
                                 chunks.more(),
                                 bytes_per_particle,
                                 available - n_before * bytes_per_particle),
                  communicator);
                for (std::size_t k = 0; k < n; ++k)
                  if (owner[k] == rank)
                    {
                      add(positions[k], references[k], cells[k], volumes[k]);
                      // Ids in the order of the file's lines, as serially.
                      file_index.push_back(n_read + k);
                    }
                n_read += n;
              }
            DCMPM_CHECK_INPUT(n_read > 0,
                              name << ": the particle file <" << filename
                                   << "> holds no particle.");
          }
        else
          {
            const auto inside = region_test<dim>(body, name, parameters);
            const std::vector<char> in_region =
              cells_of_region(body, name, grid);
            const unsigned int n     = body.particles_per_direction;
            const unsigned int n_sub = Utilities::fixed_power<dim>(n);
            double             values[Q1<dim>::n_nodes];
            Tensor<1, dim>     gradients[Q1<dim>::n_nodes];
            {
              // Count first (the region test only), and stop counting once
              // the particles could not fit: a request for 1e9 particles
              // is refused in a second, not after filling the memory.
              const double room =
                available - particles.size() * bytes_per_particle;
              const double limit = room / bytes_per_particle;
              double       count = 0, n_counted = 0, n_owned = 0;
              for (unsigned int c = 0; c < grid.n_cells(); ++c)
                n_owned += grid.is_locally_owned(c);
              for (unsigned int c = 0; c < grid.n_cells() && count <= limit;
                   ++c)
                if (grid.is_locally_owned(c) && ++n_counted > 0 && in_region[c])
                  for (unsigned int k = 0; k < n_sub; ++k)
                    count +=
                      inside(grid.map_to_real(c, sub_cell_center<dim>(k, n)));
              // Stopped early: the whole request, extrapolated from the
              // cells counted.
              if (count > limit)
                count *= n_owned / n_counted;
              check_collectively(memory_message(name,
                                                count,
                                                n_counted < n_owned,
                                                bytes_per_particle,
                                                room),
                                 communicator_);
            }
            for (unsigned int c = 0; c < grid.n_cells(); ++c)
              if (grid.is_locally_owned(c) && in_region[c])
                for (unsigned int k = 0; k < n_sub; ++k)
                  {
                    const Point<dim> xi = sub_cell_center<dim>(k, n);
                    const Point<dim> x  = grid.map_to_real(c, xi);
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
        const unsigned int n_local = particles.size() - n_before;
        const unsigned int n_body =
          Utilities::MPI::sum(n_local, grid.get_communicator());
        DCMPM_CHECK_INPUT(n_body > 0,
                          name << " holds no particle: its region does not "
                                  "overlap the mesh.");
        // Ids: body by body; within a body the order of a particle file's
        // lines (on any number of processes), or the creation order
        // numbered across the processes in rank order.
        unsigned int offset = 0;
        MPI_Exscan(&n_local,
                   &offset,
                   1,
                   MPI_UNSIGNED,
                   MPI_SUM,
                   grid.get_communicator());
        if (Utilities::MPI::this_mpi_process(grid.get_communicator()) == 0)
          offset = 0;
        for (unsigned int i = 0; i < n_local; ++i)
          particles.id[n_before + i] =
            first_id + (body.region == RegionType::file ?
                          static_cast<unsigned int>(file_index[i]) :
                          offset + i);
        first_id += n_body;
      }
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
       {"file", RegionType::file},
       {"surface", RegionType::surface},
       {"mesh group", RegionType::mesh_group}},
      "The region this body fills. 'box' uses the box corners, 'sphere' "
      "the center and radius (a disk in 2D, an interval in 1D), 'annulus' "
      "the center, inner and outer radius (a spherical shell in 3D), "
      "'expression' fills where the region expression is positive, "
      "'file' reads one particle position per line from the particle "
      "file, 'surface' fills the inside of the closed triangulated surface "
      "of 'Surface file' (3D), and 'mesh group' fills the cells of the "
      "mesh's physical group 'Mesh group' (Gmsh meshes).");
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
    v.entry("Surface file",
            surface_file,
            Patterns::Anything(),
            "For Region = surface: a closed triangulated surface in a format "
            "the Assimp library reads (STL, ASCII or binary; OBJ; PLY; OFF; "
            "...), in the mesh's coordinates; particles fill its inside as "
            "for a box region. Relative to the parameter file's directory.");
    v.entry("Mesh group",
            mesh_group,
            Patterns::Integer(0),
            "For Region = mesh group: the number of a physical group of the "
            "Gmsh mesh (deal.II's material id of its cells; 0 for every cell "
            "of a box mesh); particles fill its cells as for a box region.");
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
    v.handler().enter_subsection("Heat");
    heat.visit(v);
    v.handler().leave_subsection();
    v.handler().enter_subsection("Contact");
    contact.visit(v);
    v.handler().leave_subsection();
    if (v.declaring())
      Material::declare_parameters(v.handler());
    else
      material = v.handler().get("Material");
  }
} // namespace dcmpm
