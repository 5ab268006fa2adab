#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/base/shared_libraries.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace dcmpm
{
  using namespace dealii;

  namespace
  {
    void
    check_length(const std::vector<double> &values,
                 const unsigned int         dim,
                 const std::string         &name)
    {
      // More values than directions are allowed (and ignored) so that the
      // defaults "0, 0, 0" serve every dimension.
      DCMPM_CHECK_INPUT(values.size() >= dim,
                        "Parameter '" << name << "' has " << values.size()
                                      << " value(s) but Dimension = " << dim
                                      << ": give one value per direction.");
    }

    // What other components registered (ParameterExtensions); function
    // statics, so that registrations from other files' static
    // initializers find them constructed.
    std::vector<std::function<void(ParameterHandler &)>> &
    extra_declarations()
    {
      static std::vector<std::function<void(ParameterHandler &)>> list;
      return list;
    }

    std::vector<std::pair<std::string, std::string>> &
    moved_entries()
    {
      static std::vector<std::pair<std::string, std::string>> list;
      return list;
    }

    // Entries that earlier versions declared and that moved: a file that
    // still uses one is told where it went.
    std::string
    moved_entry_hint(const ExceptionBase &exc)
    {
      std::ostringstream text;
      exc.print_info(text);
      for (const auto &[entry, hint] : moved_entries())
        if (text.str().find("No entry with name <" + entry + ">") !=
            std::string::npos)
          return " " + hint;
      return "";
    }

    // ParameterHandler::parse_input() with deal.II's multi-line errors folded
    // into our one-line InputError.
    void
    parse_text(ParameterHandler  &prm,
               const std::string &text,
               const std::string &filename,
               const bool         skip_undefined)
    {
      std::istringstream in(text);
      try
        {
          prm.parse_input(in, filename, "", skip_undefined);
        }
      catch (const ExceptionBase &exc)
        {
          throw InputError(one_line_message(exc) + moved_entry_hint(exc));
        }
    }
  } // namespace



  namespace
  {
    // Enter subsection @p name, let @p section visit its entries, leave.
    template <typename Section>
    void
    visit_subsection(ParameterVisitor  &visitor,
                     const std::string &name,
                     Section           &section)
    {
      visitor.handler().enter_subsection(name);
      section.visit(visitor);
      visitor.handler().leave_subsection();
    }
  } // namespace



  void
  Parameters::visit(ParameterVisitor &v)
  {
    v.entry("Dimension",
            simulation.dimension,
            Patterns::Integer(1, 3),
            "Space dimension of the run: 1, 2 or 3.");
    v.entry("Input directory",
            input_directory_entry,
            Patterns::Anything(),
            "Directory that relative file names (mesh, particle and "
            "surface files, shared libraries) start from; relative to the "
            "parameter file. Empty: the parameter file's directory. The "
            "parameters.prm of an output directory records it as an "
            "absolute path, so that the run can be repeated from there.");
    v.entry("Additional shared libraries",
            shared_libraries,
            Patterns::Anything(),
            "Comma-separated plugin libraries (material models, step "
            "plugins, contact laws, ... built against an installed dcmpm "
            "with dcmpm_setup_plugin(), doc/user_guide.md), loaded before "
            "the other entries are read, so that their names can be used "
            "in this file.");
    visit_subsection(v, "Simulation", simulation);
    visit_subsection(v, "Mesh", mesh);
    visit_subsection(v, "Algorithm", algorithm);
    visit_subsection(v, "Consistent mass", consistent_mass);
    visit_subsection(v, "Boundary conditions", boundary);
    visit_subsection(v, "Body force", body_force);
    visit_subsection(v, "Contact", contact);

    unsigned int n_bodies = bodies.size();
    v.handler().enter_subsection("Bodies");
    v.entry("Number of bodies",
            n_bodies,
            Patterns::Integer(0, 100),
            "How many subsections 'Body 0', 'Body 1', ... follow; 0 "
            "for a run of a phase on the mesh alone (the gas).");
    v.handler().leave_subsection();
    bodies.resize(n_bodies);
    for (unsigned int b = 0; b < n_bodies; ++b)
      visit_subsection(v, "Body " + std::to_string(b), bodies[b]);

    visit_subsection(v, "Output", output);
    visit_subsection(v, "Stability monitor", stability);
    visit_subsection(v, "Parallel", parallel);
    visit_subsection(v, "Checkpoint", checkpoint);
    visit_subsection(v, "Stable step finder", stable_step);
  }



  void
  Parameters::declare(ParameterHandler &prm, const unsigned int n_bodies)
  {
    // The defaults are the members' initializers.
    Parameters defaults;
    defaults.bodies.resize(n_bodies);
    ParameterVisitor visitor(prm, ParameterVisitor::Mode::declare);
    defaults.visit(visitor);
    // Subsections of components above this layer (the step plugins').
    for (const auto &declare : extra_declarations())
      declare(prm);
  }



  void
  Parameters::parse(ParameterHandler &prm)
  {
    ParameterVisitor visitor(prm, ParameterVisitor::Mode::parse);
    visit(visitor);

    // One number of subdivisions stands for every direction.
    if (mesh.subdivisions.size() == 1)
      mesh.subdivisions.resize(simulation.dimension, mesh.subdivisions[0]);
    if (!checkpoint.resume_from.empty())
      {
        // A resumed run continues in the directory of its checkpoint.
        checkpoint.resume_from =
          std::filesystem::absolute(resolve_path(checkpoint.resume_from))
            .lexically_normal()
            .string();
        while (checkpoint.resume_from.size() > 1 &&
               checkpoint.resume_from.back() == '/')
          checkpoint.resume_from.pop_back();
        output.directory =
          std::filesystem::path(checkpoint.resume_from).parent_path().string();
      }
  }



  void
  Parameters::check() const
  {
    const unsigned int dim = simulation.dimension;
    DCMPM_CHECK_INPUT(simulation.end_time > 0,
                      "Simulation/End time must be positive.");
    if (simulation.time_step_mode == TimeStepMode::fixed)
      DCMPM_CHECK_INPUT(simulation.time_step > 0,
                        "Simulation/Time step must be positive.");
    else
      DCMPM_CHECK_INPUT(simulation.cfl_number > 0 && simulation.cfl_number <= 1,
                        "Simulation/CFL number must lie in (0, 1], not "
                          << simulation.cfl_number << ".");

    DCMPM_CHECK_INPUT(simulation.geometry == Geometry::planar || dim == 2,
                      "Simulation/Geometry = axisymmetric needs Dimension = "
                      "2 (the r-z half plane), not "
                        << dim << ".");
    for (const auto &[id, type] : boundary.conditions)
      DCMPM_CHECK_INPUT(type != BoundaryType::axis ||
                          simulation.geometry == Geometry::axisymmetric,
                        "Boundary conditions: boundary id "
                          << id
                          << " is 'axis' but Simulation/Geometry is not "
                             "axisymmetric.");

    if (mesh.type == "box")
      {
        check_length(mesh.lower_corner, dim, "Mesh/Box lower corner");
        check_length(mesh.upper_corner, dim, "Mesh/Box upper corner");
        DCMPM_CHECK_INPUT(mesh.subdivisions.size() >= dim,
                          "Parameter 'Mesh/Subdivisions' has "
                            << mesh.subdivisions.size()
                            << " values but Dimension = " << dim
                            << ": give one value or one per direction.");
        for (unsigned int d = 0; d < dim; ++d)
          DCMPM_CHECK_INPUT(mesh.upper_corner[d] > mesh.lower_corner[d],
                            "Mesh/Box upper corner must exceed the lower "
                            "corner in every direction (direction "
                              << d << ").");
      }
    else
      DCMPM_CHECK_INPUT(!mesh.gmsh_file.empty(),
                        "Mesh/Type = gmsh needs 'Gmsh file'.");

    for (unsigned int b = 0; b < bodies.size(); ++b)
      {
        const BodyParameters &body = bodies[b];
        const std::string     name = "Body " + std::to_string(b);
        DCMPM_CHECK_INPUT(body.density > 0,
                          name << "/Density must be positive, not "
                               << body.density << ".");
        DCMPM_CHECK_INPUT(body.volume_fraction > 0 && body.volume_fraction <= 1,
                          name << "/Volume fraction must lie in (0, 1], not "
                               << body.volume_fraction << ".");
        switch (body.region)
          {
            case RegionType::box:
              check_length(body.box_lower, dim, name + "/Box lower corner");
              check_length(body.box_upper, dim, name + "/Box upper corner");
              break;
            case RegionType::sphere:
              check_length(body.center, dim, name + "/Center");
              DCMPM_CHECK_INPUT(body.radius > 0,
                                name << "/Radius must be positive.");
              break;
            case RegionType::annulus:
              check_length(body.center, dim, name + "/Center");
              DCMPM_CHECK_INPUT(body.radius > body.inner_radius,
                                name << "/Radius must exceed the inner "
                                        "radius of the annulus.");
              break;
            case RegionType::expression:
              break;
            case RegionType::file:
              DCMPM_CHECK_INPUT(!body.particle_file.empty(),
                                name << "/Region = file needs 'Particle "
                                        "file'.");
              break;
            case RegionType::surface:
              DCMPM_CHECK_INPUT(!body.surface_file.empty(),
                                name << "/Region = surface needs 'Surface "
                                        "file'.");
              DCMPM_CHECK_INPUT(simulation.dimension == 3,
                                name << "/Region = surface fills a closed "
                                        "surface in 3D; this run has "
                                        "Dimension = "
                                     << simulation.dimension << ".");
              break;
            case RegionType::mesh_group:
              break;
          }
      }
  }



  std::string
  Parameters::resolve_path(const std::string &name) const
  {
    if (name.empty() || name[0] == '/')
      return name;
    return input_directory + "/" + name;
  }



  namespace
  {
    // The two passes of Parameters::read_file(): the first reads only the
    // entries that decide what the second declares (the number of body
    // subsections), skipping everything else; the second parses strictly.
    // Set "Subsection/Entry=value" in @p prm, checking the pattern.
    void
    apply_override(ParameterHandler &prm, const std::string &assignment)
    {
      const std::size_t equal = assignment.find('=');
      DCMPM_CHECK_INPUT(equal != std::string::npos,
                        "--set '" << assignment
                                  << "' is not of the form "
                                     "Subsection/Entry=value.");
      std::vector<std::string> path =
        Utilities::split_string_list(assignment.substr(0, equal), '/');
      const std::string value = Utilities::trim(assignment.substr(equal + 1));
      const std::string entry = path.back();
      path.pop_back();
      for (const std::string &section : path)
        prm.enter_subsection(section);
      try
        {
          prm.set(entry, value);
        }
      catch (const ExceptionBase &exc)
        {
          for (unsigned int k = 0; k < path.size(); ++k)
            prm.leave_subsection();
          throw InputError("--set '" + assignment +
                           "': " + one_line_message(exc));
        }
      for (unsigned int k = 0; k < path.size(); ++k)
        prm.leave_subsection();
    }

    // The directory relative file names start from: @p entry (the
    // `Input directory` entry) relative to @p file_directory, or
    // @p file_directory itself (as given, for the messages that name it).
    std::string
    absolute_input_directory(const std::string &file_directory,
                             const std::string &entry)
    {
      namespace fs = std::filesystem;
      fs::path path(file_directory);
      if (!entry.empty())
        path = fs::path(entry).is_absolute() ? fs::path(entry) : path / entry;
      std::error_code error;
      DCMPM_CHECK_INPUT(entry.empty() || fs::is_directory(path, error),
                        "Input directory <" << entry << "> is not a directory"
                                            << " (looked for <" << path.string()
                                            << ">).");
      return path.string();
    }

    Parameters
    read_text(const std::string              &text,
              const std::string              &filename,
              const std::string              &input_directory,
              const std::vector<std::string> &overrides = {})
    {
      // A first pass reads what the declarations depend on: the number of
      // bodies, and the plugin libraries whose registrations add names and
      // subsections.
      unsigned int n_bodies = 1;
      std::string  directory;
      {
        ParameterHandler prm;
        prm.declare_entry("Dimension", "2", Patterns::Integer(1, 3));
        prm.declare_entry("Input directory", "", Patterns::Anything());
        prm.declare_entry("Additional shared libraries",
                          "",
                          Patterns::Anything());
        prm.enter_subsection("Bodies");
        prm.declare_entry("Number of bodies", "1", Patterns::Integer(0, 100));
        prm.leave_subsection();
        parse_text(prm, text, filename, true);
        for (const std::string &assignment : overrides)
          if (assignment.rfind("Input directory=", 0) == 0 ||
              assignment.rfind("Additional shared libraries=", 0) == 0 ||
              assignment.rfind("Bodies/Number of bodies=", 0) == 0)
            apply_override(prm, assignment);
        prm.enter_subsection("Bodies");
        n_bodies = prm.get_integer("Number of bodies");
        prm.leave_subsection();
        directory =
          absolute_input_directory(input_directory, prm.get("Input directory"));
        load_shared_libraries(Utilities::split_string_list(
                                prm.get("Additional shared libraries")),
                              directory);
      }
      const auto prm = std::make_shared<ParameterHandler>();
      Parameters::declare(*prm, n_bodies);
      parse_text(*prm, text, filename, false);
      for (const std::string &assignment : overrides)
        apply_override(*prm, assignment);
      // The record of the run names the directory it resolved, so that
      // the recorded parameters work from anywhere.
      {
        std::error_code error;
        prm->set("Input directory",
                 std::filesystem::absolute(directory, error)
                   .lexically_normal()
                   .string());
      }
      Parameters parameters;
      // (Before parse(): it resolves the checkpoint's path.)
      parameters.input_directory = directory;
      parameters.parse(*prm);
      parameters.handler = prm;
      // A material model's or a step plugin's own entries are checked
      // where they are read, once: when the simulator creates them, before
      // it builds the mesh.
      parameters.check();
      // Every entry, for checkpoints: the run can be set up again from it.
      std::ostringstream all;
      prm->print_parameters(all, ParameterHandler::ShortPRM);
      parameters.text = all.str();
      return parameters;
    }
  } // namespace



  Parameters
  Parameters::read_string(const std::string              &text,
                          const std::string              &input_directory,
                          const std::vector<std::string> &overrides,
                          const std::string              &name)
  {
    return read_text(text, name, input_directory, overrides);
  }



  Parameters
  Parameters::read_file(const std::string &filename)
  {
    return read_file(filename, {});
  }



  Parameters
  Parameters::read_file(const std::string              &filename,
                        const std::vector<std::string> &overrides)
  {
    // A path that is not a readable regular file, or a file that sets
    // nothing, would otherwise run the default case.
    std::error_code error;
    DCMPM_CHECK_INPUT(std::filesystem::exists(filename, error),
                      "The parameter file <" << filename
                                             << "> does not exist.");
    DCMPM_CHECK_INPUT(!std::filesystem::is_directory(filename, error),
                      "<" << filename
                          << "> is a directory, not a parameter file.");
    DCMPM_CHECK_INPUT(std::filesystem::is_regular_file(filename, error),
                      "<" << filename
                          << "> is not a regular file, so not a parameter "
                             "file.");
    std::ifstream in(filename);
    DCMPM_CHECK_INPUT(in.good(),
                      "Cannot open parameter file <" << filename << ">.");
    std::ostringstream text;
    text << in.rdbuf();
    {
      // Does any line set an entry ('set NAME = VALUE')?
      std::istringstream lines(text.str());
      std::string        line;
      bool               sets_entry = false;
      while (!sets_entry && std::getline(lines, line))
        {
          const std::string trimmed = Utilities::trim(line);
          sets_entry =
            (trimmed.rfind("set ", 0) == 0 || trimmed.rfind("set\t", 0) == 0);
        }
      DCMPM_CHECK_INPUT(sets_entry,
                        "The parameter file <"
                          << filename
                          << "> sets no entry; `dcmpm --print-parameters` "
                             "prints every entry with its default, a template "
                             "to start from.");
    }
    const std::size_t slash = filename.find_last_of('/');
    return read_text(text.str(),
                     filename,
                     slash == std::string::npos ? std::string(".") :
                                                  filename.substr(0, slash),
                     overrides);
  }



  void
  print_parameters(std::ostream &out)
  {
    ParameterHandler prm;
    Parameters::declare(prm, 1);
    prm.print_parameters(out, ParameterHandler::Text);
  }


  namespace ParameterExtensions
  {
    void
    add_declarations(std::function<void(ParameterHandler &)> declare)
    {
      extra_declarations().push_back(std::move(declare));
    }



    void
    add_moved_entry(const std::string &entry, const std::string &hint)
    {
      moved_entries().emplace_back(entry, hint);
    }
  } // namespace ParameterExtensions
} // namespace dcmpm
