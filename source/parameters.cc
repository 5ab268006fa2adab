#include <dcmpm/exceptions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/parameters.h>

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
    const std::string list_of_doubles_doc =
      " Give one value per space dimension, separated by commas; values "
      "past the dimension are ignored.";

    void
    declare_body(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Region",
        "box",
        Patterns::Selection("box|sphere|annulus|expression|file"),
        "The region this body fills. 'box' uses the box corners, 'sphere' "
        "the center and radius (a disk in 2D, an interval in 1D), 'annulus' "
        "the center, inner and outer radius (a spherical shell in 3D), "
        "'expression' fills where the region expression is positive, and "
        "'file' reads one particle position per line from the particle "
        "file.");
      prm.declare_entry("Box lower corner",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Lower corner of a box region." + list_of_doubles_doc);
      prm.declare_entry("Box upper corner",
                        "1, 1, 1",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Upper corner of a box region." + list_of_doubles_doc);
      prm.declare_entry("Center",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Center of a sphere or annulus region." +
                          list_of_doubles_doc);
      prm.declare_entry("Radius",
                        "1",
                        Patterns::Double(0),
                        "Radius of a sphere region; outer radius of an "
                        "annulus region.");
      prm.declare_entry("Inner radius",
                        "0",
                        Patterns::Double(0),
                        "Inner radius of an annulus region.");
      prm.declare_entry("Region expression",
                        "1",
                        Patterns::Anything(),
                        "For Region = expression: particles are placed where "
                        "this function of x, y, z is positive.");
      prm.declare_entry(
        "Particle file",
        "",
        Patterns::Anything(),
        "For Region = file: a text file with one particle per line, dim "
        "coordinates optionally followed by the particle's region volume. "
        "Lines starting with # are comments. Relative to the parameter "
        "file's directory.");
      prm.declare_entry("Particle volume",
                        "0",
                        Patterns::Double(0),
                        "For Region = file: the region volume (length in 1D, "
                        "area in 2D) of each particle when the file has no "
                        "volume column.");
      prm.declare_entry(
        "Particles per cell per direction",
        "2",
        Patterns::Integer(1, 20),
        "For box, sphere, annulus and expression regions: each cell is "
        "divided into n^dim sub-cells; a particle sits at every sub-cell "
        "centre that lies inside the region and carries the sub-cell's "
        "volume.");
      prm.declare_entry("Density",
                        "1",
                        Patterns::Double(),
                        "Material density rho^0 (mass per volume). Particle "
                        "mass = density * volume fraction * region volume.");
      prm.declare_entry(
        "Volume fraction",
        "1",
        Patterns::Double(),
        "Fraction theta of the region volume occupied by the material (the "
        "paper's theta). The particle's material volume is theta times its "
        "region volume; the rest is void.");
      prm.declare_entry("Initial velocity",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "Initial velocity, dim components separated by ';', "
                        "as functions of x, y, z (deal.II FunctionParser "
                        "syntax). Extra components are ignored.");
      prm.declare_entry("Constants",
                        "",
                        Patterns::Anything(),
                        "Constants for the expressions of this body, as "
                        "'name=value, name=value'.");
      Material::declare_parameters(prm);
    }

    std::vector<double>
    get_doubles(const ParameterHandler &prm, const std::string &name)
    {
      std::vector<double> values;
      for (const std::string &s :
           Utilities::split_string_list(prm.get(name), ','))
        values.push_back(Utilities::string_to_double(s));
      return values;
    }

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

    // Entries that earlier versions declared and that moved: a file that
    // still uses one is told where it went.
    std::string
    moved_entry_hint(const ExceptionBase &exc)
    {
      std::ostringstream text;
      exc.print_info(text);
      for (const char *entry : {"Young's modulus", "Poisson's ratio"})
        if (text.str().find("No entry with name <" + std::string(entry) +
                            ">") != std::string::npos)
          return std::string(" '") + entry +
                 "' of a body moved into its material's subsection: write "
                 "'set Material = linear elastic' and 'subsection Linear "
                 "elastic / set " +
                 entry + " = ... / end' inside 'subsection Body n'.";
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



  void
  Parameters::declare(ParameterHandler &prm, const unsigned int n_bodies)
  {
    prm.declare_entry("Dimension",
                      "2",
                      Patterns::Integer(1, 3),
                      "Space dimension of the run: 1, 2 or 3.");

    prm.enter_subsection("Simulation");
    {
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0),
                        "The run stops at this simulated time.");
      prm.declare_entry("Time step mode",
                        "fixed",
                        Patterns::Selection("fixed|cfl"),
                        "'fixed' uses 'Time step'; 'cfl' sets every step to "
                        "CFL number * h_min / max_p (c_p + |u_p|) with c_p "
                        "the dilatational wave speed of the particle's "
                        "material.");
      prm.declare_entry("Time step",
                        "1e-3",
                        Patterns::Double(0),
                        "The time step for 'Time step mode = fixed'.");
      prm.declare_entry("CFL number",
                        "0.5",
                        Patterns::Double(0),
                        "The CFL number for 'Time step mode = cfl'.");
      prm.declare_entry("Maximum number of steps",
                        "0",
                        Patterns::Integer(0),
                        "Stop after this many steps even if the end time is "
                        "not reached; 0 means no limit.");
      prm.declare_entry(
        "Geometry",
        "planar",
        Patterns::Selection("planar|axisymmetric"),
        "'planar': Cartesian coordinates (plane strain in 2D). "
        "'axisymmetric' (Dimension = 2 only): the mesh lies in the r-z half "
        "plane, x = r >= 0 and y = z; particle volumes and masses carry 2 pi "
        "r, the hoop strain rate is u_r / r and the radial node force gains "
        "the hoop-stress term. Use the boundary condition 'axis' on r = 0.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Mesh");
    {
      prm.declare_entry("Type",
                        "box",
                        Patterns::Selection("box|gmsh"),
                        "'box': a subdivided box whose boundary ids are 0 "
                        "(x = lower), 1 (x = upper), 2 (y = lower), 3, 4 "
                        "(z = lower), 5. 'gmsh': read 'Gmsh file' with "
                        "deal.II's GridIn; boundary ids are the physical "
                        "tags of the file.");
      prm.declare_entry("Box lower corner",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Lower corner of the box." + list_of_doubles_doc);
      prm.declare_entry("Box upper corner",
                        "1, 1, 1",
                        Patterns::List(Patterns::Double(), 1, 3),
                        "Upper corner of the box." + list_of_doubles_doc);
      prm.declare_entry("Subdivisions",
                        "10",
                        Patterns::List(Patterns::Integer(1), 1, 3),
                        "Cells per direction of the box: one value for all "
                        "directions or one per direction.");
      prm.declare_entry("Gmsh file",
                        "",
                        Patterns::Anything(),
                        "Mesh file (.msh) for 'Type = gmsh', relative to "
                        "the parameter file's directory.");
      prm.declare_entry("Global refinements",
                        "0",
                        Patterns::Integer(0, 12),
                        "Uniform refinements of the mesh.");
      prm.declare_entry("Random distortion",
                        "0",
                        Patterns::Double(0, 0.4),
                        "Move interior vertices randomly by up to this "
                        "fraction of the local cell size (deal.II's "
                        "GridTools::distort_random, fixed seed): makes a "
                        "non-Cartesian mesh for testing the general "
                        "mapping path.");
      prm.declare_entry(
        "Transformation",
        "",
        Patterns::Anything(),
        "Optional map applied to every vertex after refinement: dim "
        "components separated by ';' in x, y, z, e.g. 'x*sin(y); -x*cos(y)' "
        "turns the box [a, b] x [0, pi] into a half annulus in the r-z "
        "plane. The map must keep the orientation. Cells stay bilinear (straight edges). Empty: no map.");
      prm.declare_entry("Transformation constants",
                        "",
                        Patterns::Anything(),
                        "Constants for 'Transformation', 'name=value, ...' "
                        "(pi is predefined).");
    }
    prm.leave_subsection();

    prm.enter_subsection("Algorithm");
    {
      prm.declare_entry(
        "Small mass algorithm",
        "distribution coefficients",
        Patterns::Selection("none|distribution coefficients"),
        "'distribution coefficients' moves the internal force of small-mass "
        "nodes to their neighbours in proportion to sqrt(mass) (the paper's "
        "eqs. 18 and 41) and weights the velocities used for the stress "
        "update the same way (eq. 29). 'none' is the original MPM.");
      prm.declare_entry("Small mass threshold",
                        "0.04",
                        Patterns::Double(0, 1),
                        "The paper's alpha: node l is small when m_l < alpha "
                        "* max_{j in N(l)} m_j, N(l) the nodes sharing a "
                        "cell with l.");
      prm.declare_entry(
        "Mass matrix",
        "lumped",
        Patterns::Selection("lumped|consistent"),
        "The mass matrix of the node equations: 'lumped' (the row-sum "
        "diagonal, eq. 7) or 'consistent' (m_ij = sum_p m_p S_i S_j, eq. 4, "
        "assembled every step into a Trilinos matrix; the velocity "
        "projection, eq. 12, and the Lagrangian update, eq. 19, are solved "
        "by CG). See subsection 'Consistent mass'.");
      prm.declare_entry("Particles leaving the mesh",
                        "error",
                        Patterns::Selection("error|remove"),
                        "'error' stops the run naming the particle; "
                        "'remove' deletes such particles and reports how "
                        "many were removed.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Consistent mass");
    {
      prm.declare_entry("CG tolerance",
                        "1e-12",
                        Patterns::Double(0),
                        "CG stops when the residual is below this fraction of "
                        "the norm of the right-hand side.");
      prm.declare_entry("Maximum CG iterations",
                        "1000",
                        Patterns::Integer(1),
                        "A solve that has not converged after this many "
                        "iterations stops the run with an error.");
      prm.declare_entry(
        "Small mass remedy",
        "lump small nodes",
        Patterns::Selection("lump small nodes|none"),
        "A particle-built consistent matrix is singular or nearly so at "
        "nodes that few particles see. 'lump small nodes' moves every entry "
        "m_lj coupling such a node l (m_l < Remedy threshold * "
        "max_{N(l)} m_j) to the diagonals m_ll and m_jj: the matrix stays "
        "symmetric and its row sums stay the lumped masses, so momentum "
        "stays exact. 'none' uses the matrix as assembled.");
      prm.declare_entry(
        "Remedy threshold",
        "0.3",
        Patterns::Double(0, 1),
        "Mass ratio below which 'lump small nodes' lumps a node. It is larger "
        "than the DCA's 4 %: in 2D the particle-built matrix is too badly "
        "conditioned for a stable explicit step already at nodes with ratios "
        "of 0.05 to 0.2 (doc/mass_matrix.md has the measurements).");
    }
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    {
      prm.declare_entry(
        "Velocity conditions",
        "",
        Patterns::Map(Patterns::Integer(0, 255),
                      Patterns::Selection("fixed|slip|axis|free")),
        "Velocity condition per boundary id, e.g. '0: fixed, 2: slip'. "
        "'fixed' sets the node velocity to zero, 'slip' its component "
        "normal to the boundary, 'axis' its radial (x) component on the "
        "symmetry axis r = 0 of an axisymmetric run, 'free' nothing. Ids not "
        "listed are free.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Body force");
    {
      prm.declare_entry("Expression",
                        "0; 0; 0",
                        Patterns::Anything(),
                        "Specific body force (acceleration), dim components "
                        "separated by ';', as functions of x, y, z and t. "
                        "Applied at the nodes as m_i b(x_i, t) (eq. 6). "
                        "Extra components are ignored.");
      prm.declare_entry("Constants",
                        "",
                        Patterns::Anything(),
                        "Constants for the expression, as 'g=9.81, ...'.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Bodies");
    {
      prm.declare_entry("Number of bodies",
                        "1",
                        Patterns::Integer(1, 100),
                        "How many subsections 'Body 0', 'Body 1', ... "
                        "follow.");
    }
    prm.leave_subsection();

    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        prm.enter_subsection("Body " + std::to_string(b));
        declare_body(prm);
        prm.leave_subsection();
      }

    prm.enter_subsection("Output");
    {
      prm.declare_entry("Directory",
                        "results",
                        Patterns::Anything(),
                        "Directory for VTU/PVD files and history.csv, "
                        "created if missing, relative to the working "
                        "directory.");
      prm.declare_entry("Overwrite",
                        "false",
                        Patterns::Bool(),
                        "A run into a directory that holds an earlier run's "
                        "results (history.csv or a .pvd file) stops with a "
                        "message unless this is true (or the command line "
                        "has --overwrite); then the earlier run's files "
                        "(history.csv, *.pvd, particles-*, grid-*, its "
                        "checkpoints) are deleted first.");
      prm.declare_entry("Output interval",
                        "0",
                        Patterns::Double(0),
                        "Simulated time between particle and grid "
                        "snapshots; 0 writes only the first and last step.");
      prm.declare_entry("Write particles",
                        "true",
                        Patterns::Bool(),
                        "Write particles.pvd and particles-NNNNN.vtu.");
      prm.declare_entry(
        "Write particle table",
        "false",
        Patterns::Bool(),
        "Also write particles-NNNNN.csv at every snapshot: "
        "time, id, body, position, velocity, mass, volume, stress "
        "(and hoop stress in axisymmetric runs), strain "
        "energy; for scripts.");
      prm.declare_entry("Write grid",
                        "true",
                        Patterns::Bool(),
                        "Write grid.pvd and grid-NNNNN.vtu with the node "
                        "mass, velocity and small-node flag.");
      prm.declare_entry("History interval",
                        "1",
                        Patterns::Integer(1),
                        "Steps between rows of history.csv; the last step "
                        "is always written.");
      prm.declare_entry("Progress",
                        "true",
                        Patterns::Bool(),
                        "Print about ten progress lines during the run.");
      prm.declare_entry("Probe particle",
                        "-1",
                        Patterns::Integer(-1),
                        "Id of a particle (its line in a particle file, or "
                        "its order of creation) whose displacement from its "
                        "initial position is written to history.csv as "
                        "probe_displacement_x, ...; -1 for none.");
      prm.declare_entry("Probe point",
                        "",
                        Patterns::List(Patterns::Double(), 0, 3),
                        "Instead of 'Probe particle': the particle nearest "
                        "to this point at the start is the probe. Empty: "
                        "not used.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Stability monitor");
    {
      prm.declare_entry(
        "Energy growth tolerance",
        "0.2",
        Patterns::Double(0),
        "The run stops as unstable when the total energy (kinetic + strain "
        "- external work) exceeds its initial value by this fraction of the "
        "largest energy seen so far, or when any value is not finite. The "
        "explicit scheme's energy oscillates by O(omega dt) without growing "
        "(a few per cent at CFL 0.3 after a sudden start); a blow-up grows "
        "exponentially, so the default 0.2 separates the two.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Parallel");
    {
      prm.declare_entry("Load balancing interval",
                        "100",
                        Patterns::Integer(0),
                        "In runs on several MPI processes: repartition the "
                        "mesh every this many steps so that the cell weights "
                        "(1000 per cell plus 'Particle weight' per particle) "
                        "are balanced, moving the particles with their "
                        "cells; 0 keeps the first partition.");
      prm.declare_entry("Particle weight",
                        "10000",
                        Patterns::Integer(0),
                        "Load of one particle against p4est's 1000 per cell "
                        "in the load balancing: the particle loops dominate "
                        "the cost of a step, so the default balances "
                        "particle counts.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Checkpoint");
    {
      prm.declare_entry(
        "Interval (steps)",
        "0",
        Patterns::Integer(0),
        "Write a checkpoint every this many steps into "
        "OUTPUT/checkpoint (the one before is kept as "
        "OUTPUT/checkpoint-previous until the new one is complete); 0: "
        "never. Continue a run with `dcmpm --resume OUTPUT`.");
      prm.declare_entry("Interval (minutes)",
                        "0",
                        Patterns::Double(0),
                        "Write a checkpoint whenever this many minutes of "
                        "wall-clock time have passed since the start or the "
                        "last checkpoint; 0: never.");
      prm.declare_entry("Write on signal",
                        "true",
                        Patterns::Bool(),
                        "On SIGINT (Ctrl-C) or SIGTERM (a batch system's "
                        "time limit), finish the current step, write a "
                        "checkpoint and stop with exit code 128 + the "
                        "signal number. A second signal stops at once "
                        "(the previous checkpoint stays intact).");
      prm.declare_entry(
        "Resume from",
        "",
        Patterns::Anything(),
        "A checkpoint directory (relative to the parameter file) to "
        "continue instead of creating the bodies; the run then writes into "
        "the directory holding the checkpoint, appending to its "
        "history.csv and .pvd series. The rest of the file must describe "
        "the saved run (`dcmpm --resume DIR` uses the parameters saved in "
        "the checkpoint). Empty: a new run.");
    }
    prm.leave_subsection();

    prm.enter_subsection("Stable step finder");
    {
      prm.declare_entry("Lower bound",
                        "0",
                        Patterns::Double(0),
                        "`dcmpm --find-stable-step` bisects the largest "
                        "fixed time step for which the run stays stable up "
                        "to 'Simulation/End time'. This is the smallest step "
                        "tried; 0 means 1e-3 times the CFL-1 step h_min / "
                        "max_p (c_p + |u_p|).");
      prm.declare_entry("Upper bound",
                        "0",
                        Patterns::Double(0),
                        "The first unstable candidate; doubled while it is "
                        "still stable. 0 means twice the CFL-1 step.");
      prm.declare_entry("Relative tolerance",
                        "0.01",
                        Patterns::Double(1e-6, 1),
                        "Bisection stops when the unstable and the stable "
                        "step differ by less than this fraction.");
      prm.declare_entry("Compare small mass algorithms",
                        "true",
                        Patterns::Bool(),
                        "Search with 'distribution coefficients' and with "
                        "'none' and print both steps and their ratio; false "
                        "searches with the file's algorithm only.");
    }
    prm.leave_subsection();
  }



  void
  Parameters::parse(ParameterHandler &prm)
  {
    simulation.dimension   = prm.get_integer("Dimension");
    const unsigned int dim = simulation.dimension;

    prm.enter_subsection("Simulation");
    {
      simulation.end_time = prm.get_double("End time");
      simulation.time_step_mode =
        (prm.get("Time step mode") == "cfl" ? TimeStepMode::cfl :
                                              TimeStepMode::fixed);
      simulation.time_step  = prm.get_double("Time step");
      simulation.cfl_number = prm.get_double("CFL number");
      simulation.max_steps  = prm.get_integer("Maximum number of steps");
      simulation.geometry =
        (prm.get("Geometry") == "axisymmetric" ? Geometry::axisymmetric :
                                                 Geometry::planar);
    }
    prm.leave_subsection();

    prm.enter_subsection("Mesh");
    {
      mesh.type         = prm.get("Type");
      mesh.lower_corner = get_doubles(prm, "Box lower corner");
      mesh.upper_corner = get_doubles(prm, "Box upper corner");
      mesh.subdivisions.clear();
      for (const double n : get_doubles(prm, "Subdivisions"))
        mesh.subdivisions.push_back(static_cast<unsigned int>(n));
      if (mesh.subdivisions.size() == 1)
        mesh.subdivisions.resize(dim, mesh.subdivisions[0]);
      mesh.gmsh_file                = prm.get("Gmsh file");
      mesh.global_refinements       = prm.get_integer("Global refinements");
      mesh.random_distortion        = prm.get_double("Random distortion");
      mesh.transformation           = prm.get("Transformation");
      mesh.transformation_constants = prm.get("Transformation constants");
    }
    prm.leave_subsection();

    prm.enter_subsection("Algorithm");
    {
      algorithm.small_mass_algorithm =
        (prm.get("Small mass algorithm") == "none" ?
           SmallMassAlgorithm::none :
           SmallMassAlgorithm::distribution_coefficients);
      algorithm.small_mass_threshold = prm.get_double("Small mass threshold");
      algorithm.leaving_policy =
        (prm.get("Particles leaving the mesh") == "remove" ?
           LeavingPolicy::remove :
           LeavingPolicy::error);
      algorithm.mass_matrix =
        (prm.get("Mass matrix") == "consistent" ? MassMatrixType::consistent :
                                                  MassMatrixType::lumped);
    }
    prm.leave_subsection();

    prm.enter_subsection("Consistent mass");
    {
      consistent_mass.tolerance      = prm.get_double("CG tolerance");
      consistent_mass.max_iterations = prm.get_integer("Maximum CG iterations");
      consistent_mass.lump_small_nodes =
        (prm.get("Small mass remedy") == "lump small nodes");
      consistent_mass.remedy_threshold = prm.get_double("Remedy threshold");
    }
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    {
      boundary.conditions.clear();
      for (const std::string &pair :
           Utilities::split_string_list(prm.get("Velocity conditions"), ','))
        {
          const std::vector<std::string> key_value =
            Utilities::split_string_list(pair, ':');
          const unsigned int id   = Utilities::string_to_int(key_value[0]);
          const std::string &type = key_value[1];
          boundary.conditions[id] = (type == "fixed" ? BoundaryType::fixed :
                                     type == "slip"  ? BoundaryType::slip :
                                     type == "axis"  ? BoundaryType::axis :
                                                       BoundaryType::free);
        }
    }
    prm.leave_subsection();

    prm.enter_subsection("Body force");
    {
      body_force.expression = prm.get("Expression");
      body_force.constants  = prm.get("Constants");
    }
    prm.leave_subsection();

    prm.enter_subsection("Bodies");
    const unsigned int n_bodies = prm.get_integer("Number of bodies");
    prm.leave_subsection();

    bodies.resize(n_bodies);
    for (unsigned int b = 0; b < n_bodies; ++b)
      {
        BodyParameters &body = bodies[b];
        prm.enter_subsection("Body " + std::to_string(b));
        const std::string region = prm.get("Region");
        body.region              = (region == "box"     ? RegionType::box :
                                    region == "sphere"  ? RegionType::sphere :
                                    region == "annulus" ? RegionType::annulus :
                                    region == "expression" ? RegionType::expression :
                                                             RegionType::file);
        body.box_lower           = get_doubles(prm, "Box lower corner");
        body.box_upper           = get_doubles(prm, "Box upper corner");
        body.center              = get_doubles(prm, "Center");
        body.radius              = prm.get_double("Radius");
        body.inner_radius        = prm.get_double("Inner radius");
        body.region_expression   = prm.get("Region expression");
        body.particle_file       = prm.get("Particle file");
        body.particle_volume     = prm.get_double("Particle volume");
        body.particles_per_direction =
          prm.get_integer("Particles per cell per direction");
        body.density          = prm.get_double("Density");
        body.volume_fraction  = prm.get_double("Volume fraction");
        body.material         = prm.get("Material");
        body.initial_velocity = prm.get("Initial velocity");
        body.constants        = prm.get("Constants");
        prm.leave_subsection();
      }

    prm.enter_subsection("Output");
    {
      output.directory            = prm.get("Directory");
      output.overwrite            = prm.get_bool("Overwrite");
      output.output_interval      = prm.get_double("Output interval");
      output.write_particles      = prm.get_bool("Write particles");
      output.write_grid           = prm.get_bool("Write grid");
      output.write_particle_table = prm.get_bool("Write particle table");
      output.history_interval     = prm.get_integer("History interval");
      output.progress             = prm.get_bool("Progress");
      output.probe_particle       = prm.get_integer("Probe particle");
      output.probe_point          = get_doubles(prm, "Probe point");
    }
    prm.leave_subsection();

    prm.enter_subsection("Stability monitor");
    stability.energy_growth_tolerance =
      prm.get_double("Energy growth tolerance");
    prm.leave_subsection();

    prm.enter_subsection("Parallel");
    parallel.load_balancing_interval =
      prm.get_integer("Load balancing interval");
    parallel.particle_weight = prm.get_integer("Particle weight");
    prm.leave_subsection();

    prm.enter_subsection("Checkpoint");
    checkpoint.interval_steps   = prm.get_integer("Interval (steps)");
    checkpoint.interval_minutes = prm.get_double("Interval (minutes)");
    checkpoint.write_on_signal  = prm.get_bool("Write on signal");
    checkpoint.resume_from      = prm.get("Resume from");
    prm.leave_subsection();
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

    prm.enter_subsection("Stable step finder");
    stable_step.lower_bound        = prm.get_double("Lower bound");
    stable_step.upper_bound        = prm.get_double("Upper bound");
    stable_step.relative_tolerance = prm.get_double("Relative tolerance");
    stable_step.compare_small_mass_algorithms =
      prm.get_bool("Compare small mass algorithms");
    prm.leave_subsection();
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

    Parameters
    read_text(const std::string              &text,
              const std::string              &filename,
              const std::string              &input_directory,
              const std::vector<std::string> &overrides = {})
    {
      unsigned int n_bodies = 1;
      {
        ParameterHandler prm;
        prm.declare_entry("Dimension", "2", Patterns::Integer(1, 3));
        prm.enter_subsection("Bodies");
        prm.declare_entry("Number of bodies", "1", Patterns::Integer(1, 100));
        prm.leave_subsection();
        parse_text(prm, text, filename, true);
        prm.enter_subsection("Bodies");
        n_bodies = prm.get_integer("Number of bodies");
        prm.leave_subsection();
      }
      const auto prm = std::make_shared<ParameterHandler>();
      Parameters::declare(*prm, n_bodies);
      parse_text(*prm, text, filename, false);
      for (const std::string &assignment : overrides)
        apply_override(*prm, assignment);
      Parameters parameters;
      parameters.input_directory = input_directory;
      parameters.parse(*prm);
      parameters.handler = prm;
      parameters.check();
      Material::check_models(parameters);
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
    std::ifstream in(filename);
    DCMPM_CHECK_INPUT(in.good(),
                      "Cannot open parameter file <" << filename << ">.");
    std::ostringstream text;
    text << in.rdbuf();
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
} // namespace dcmpm
