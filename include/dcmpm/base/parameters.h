#ifndef dcmpm_base_parameters_h
#define dcmpm_base_parameters_h

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace dcmpm
{
  class ParameterVisitor;

  /**
   * How the explicit time step is chosen.
   */
  enum class TimeStepMode
  {
    /// The value of "Time step" is used throughout.
    fixed,
    /// dt = CFL * h_min / max_p (c_p + |u_p|), evaluated every step.
    cfl
  };

  /// The small-mass-node treatment (paper section 3).
  enum class SmallMassAlgorithm
  {
    /// C_li = delta_li: the original MPM.
    none,
    /// The distribution coefficients of the paper's eq. (41).
    distribution_coefficients
  };

  /// The geometry the 2D (or 1D/3D) equations describe.
  enum class Geometry
  {
    /// Cartesian: plane strain in 2D.
    planar,
    /// Axisymmetric (r, z) in 2D: x is the radius r >= 0, y the axis z.
    /// Volumes carry 2 pi r, the hoop strain rate is u_r / r and the radial
    /// force gains -v_p sigma_thetatheta S_i / r_p.
    axisymmetric
  };

  /// What happens to a particle whose new position lies outside the mesh.
  enum class LeavingPolicy
  {
    /// Stop the run with a message naming the particle.
    error,
    /// Delete it, count it and report it.
    remove
  };

  /// Velocity condition on a boundary id.
  enum class BoundaryType
  {
    /// No constraint.
    free,
    /// All velocity components are zero.
    fixed,
    /// The velocity component normal to the boundary is zero.
    slip,
    /// The symmetry axis r = 0 of an axisymmetric run: the radial velocity
    /// is zero. The faces must lie on r = 0.
    axis
  };

  /// The shape of the region a body fills with particles.
  enum class RegionType
  {
    box,
    sphere,
    annulus,
    expression,
    file,
    /// The inside of a closed triangulated surface (3D).
    surface,
    /// The cells of a Gmsh physical group (their material id).
    mesh_group
  };

  /// Subsection "Simulation".
  struct SimulationParameters
  {
    /// Space dimension of the run: 1, 2 or 3.
    unsigned int dimension = 2;
    /// The run stops at this time.
    double end_time = 1.0;
    /// Fixed step or CFL-controlled step.
    TimeStepMode time_step_mode = TimeStepMode::fixed;
    /// The step for TimeStepMode::fixed.
    double time_step = 1e-3;
    /// The CFL number for TimeStepMode::cfl.
    double cfl_number = 0.5;
    /// Stop after this many steps even before the end time (0: no limit).
    unsigned int max_steps = 0;
    /// Planar or axisymmetric (dimension 2 only).
    Geometry geometry = Geometry::planar;
    /// false: no mechanical step (a conduction problem).
    bool mechanics = true;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/simulator/simulator.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Mesh".
  struct MeshParameters
  {
    /// "box" or "gmsh".
    std::string type = "box";
    /// Box corners, one value per space dimension.
    std::vector<double> lower_corner = {0, 0, 0};
    std::vector<double> upper_corner = {1, 1, 1};
    /// Cells per direction of the box (one value per dimension, or one for
    /// all).
    std::vector<unsigned int> subdivisions = {10};
    /// Gmsh file, relative to the parameter file's directory.
    std::string gmsh_file;
    /// Uniform refinements applied after creating or reading the mesh.
    unsigned int global_refinements = 0;
    /// Random vertex displacement as a fraction of the local cell size.
    double random_distortion = 0.0;
    /// dim components separated by ';' mapping each vertex (x, y, z) of the
    /// box or Gmsh mesh to its final position; empty: the identity.
    std::string transformation;
    /// Constants for the transformation, "name=value, ...".
    std::string transformation_constants;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/grid/background_grid.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Algorithm".
  struct AlgorithmParameters
  {
    SmallMassAlgorithm small_mass_algorithm =
      SmallMassAlgorithm::distribution_coefficients;
    /**
     * 'Small mass threshold = auto' (the default): a node is small when its
     * own stable step, 2 sqrt(m_l / K_l) with K_l a bound on the stiffness
     * its particles give it, is below the step taken (NodeTimeSteps).
     */
    bool automatic_small_mass_threshold = true;
    /// The paper's alpha (a number given for 'Small mass threshold'): a
    /// node is small when m_l < alpha max_{N(l)} m_j.
    double        small_mass_threshold = 0.04;
    LeavingPolicy leaving_policy       = LeavingPolicy::error;
    /// The name of a registered mass matrix (MassMatrix::Registry).
    std::string mass_matrix = "lumped";
    /// alpha of the G2P velocity update, FLIP blended with PIC
    /// (Transfer::set_flip_fraction()): 1 is FLIP, the paper's update.
    double flip_fraction = 1;
    /// 'flip' (with flip_fraction) or 'apic' (Transfer::set_affine_field()).
    std::string velocity_transfer = "flip";
    /// The name of registered shape functions (ShapeFunctions::Registry).
    std::string shape_functions = "linear";
    /// When the stresses are updated: 'usl' (the paper's, after G2P from
    /// the Lagrangian node velocities), 'musl' (after G2P from the node
    /// velocities remapped from the updated particle momenta) or 'usf'
    /// (after P2G, from its node velocities).
    std::string stress_update = "usl";

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/simulator/simulator.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Consistent mass".
  struct ConsistentMassParameters
  {
    /// CG stops when the residual is below this fraction of the right side
    /// (1e-6: five orders of magnitude below the step's own error on the
    /// radial disk, doc/mass_matrix.md).
    double tolerance = 1e-6;
    /// CG gives up (and the run stops with an error) after this many steps.
    unsigned int max_iterations = 1000;
    /// Lump the rows and columns of small-mass nodes into the diagonal.
    bool lump_small_nodes = true;
    /// Nodes with m_l < threshold * max_{N(l)} m_j are lumped.
    double remedy_threshold = 0.3;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/mass_matrix/consistent.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Boundary conditions".
  struct BoundaryParameters
  {
    /// Boundary id -> condition; ids not listed are free.
    std::map<unsigned int, BoundaryType> conditions;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/boundaries/boundary_conditions.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Body force".
  struct BodyForceParameters
  {
    /// dim components separated by ';', in x, y, z and t.
    std::string expression = "0; 0; 0";
    /// Constants for the expression, "name=value, ...".
    std::string constants;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/simulator/simulator.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Body <n>/Heat".
  struct HeatBodyParameters
  {
    /// Thermal conductivity k.
    double conductivity = 0.0;
    /// Empty (isotropic: k), or the dim x dim conductivity tensor row by
    /// row (symmetric, positive semi-definite).
    std::vector<double> conductivity_tensor;
    /// Specific heat c.
    double specific_heat = 1.0;
    /// A number, or empty: the material model's (else 0).
    std::string initial_temperature;
    /// Heat source per unit volume, in x, y, z, t.
    std::string source = "0";
    /// Constants for the source expression.
    std::string constants;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/heat/heat_conduction.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// How the velocity fields of the bodies interact (subsection "Contact").
  enum class ContactModel
  {
    /// One velocity field for all bodies: bodies that share nodes stick.
    none,
    /// A field per body (or group); fields slide freely and separate.
    frictionless,
    /// As frictionless, with Coulomb friction.
    friction
  };

  /// Subsection "Contact" (entries in source/contact/interface.cc).
  struct ContactParameters
  {
    ContactModel model = ContactModel::none;
    /// Coulomb coefficient mu ('friction' only).
    double friction_coefficient = 0.0;
    /// Separation below which two fields at a node touch, in cell sizes.
    double contact_distance = 0;
    /// The contact law: a name of FieldInteraction::Registry.
    std::string normal = "velocity correction";
    /// The penalty modulus in units of the stiffer field's rho c^2.
    double penalty_factor = 0.25;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/contact/interface.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Body <n>/Contact".
  struct ContactBodyParameters
  {
    /// Empty: a field of its own; else bodies with the same name share one.
    std::string group;
    /// A rigid body: its particles move with the prescribed velocity.
    bool rigid = false;
    /// The rigid velocity, dim components separated by ';', in t.
    std::string velocity = "0; 0; 0";

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/fields/velocity_fields.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Body <n>".
  struct BodyParameters
  {
    RegionType          region       = RegionType::box;
    std::vector<double> box_lower    = {0, 0, 0};
    std::vector<double> box_upper    = {1, 1, 1};
    std::vector<double> center       = {0, 0, 0};
    double              radius       = 1.0;
    double              inner_radius = 0.0;
    /// Inside where the expression (in x, y, z) is positive.
    std::string region_expression = "1";
    /// Positions, one particle per line, relative to the parameter file.
    std::string particle_file;
    /// For RegionType::surface: the closed surface (STL, OBJ, ...).
    std::string surface_file;
    /// For RegionType::mesh_group: the physical group (material id).
    unsigned int mesh_group = 0;
    /// Region volume of each particle from a file (before volume fraction).
    double       particle_volume         = 0.0;
    unsigned int particles_per_direction = 2;
    double       density                 = 1.0;
    double       volume_fraction         = 1.0;
    /// The name of the body's material model (see Material::Interface);
    /// its entries are read by the model from Parameters::handler.
    std::string material = "linear elastic";
    /// dim components separated by ';', in x, y, z.
    std::string initial_velocity = "0; 0; 0";
    std::string constants;
    /// Subsection "Heat": what heat conduction needs of the body.
    HeatBodyParameters heat;
    /// Subsection "Contact": the body's velocity field.
    ContactBodyParameters contact;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/bodies/bodies.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Output".
  /// The file format of the particle and grid snapshots.
  enum class OutputFormat
  {
    /// VTU pieces per process, PVTU records and PVD series.
    vtu,
    /// One HDF5 file per snapshot and an XDMF series.
    hdf5
  };

  struct OutputParameters
  {
    std::string directory = "results";
    /// VTU (the default) or HDF5/XDMF snapshots.
    OutputFormat format = OutputFormat::vtu;
    /// Replace an earlier run's results in the directory.
    bool overwrite = false;
    /// Simulated time between VTU snapshots; 0 writes the first and last.
    double output_interval = 0.0;
    bool   write_particles = true;
    bool   write_grid      = true;
    /// particles-NNNNN.csv at every snapshot.
    bool write_particle_table = false;
    /// Steps between CSV history rows; the last step is always written.
    unsigned int history_interval = 1;
    /// Progress lines on screen during the run (about ten).
    bool progress = true;
    /// Id of a particle whose displacement goes into the history; -1: none.
    int probe_particle = -1;
    /// If not empty: the particle nearest to this point is the probe.
    std::vector<double> probe_point;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/output/output_writer.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Stability monitor".
  struct StabilityParameters
  {
    /// Relative growth of the total energy that counts as a blow-up.
    double energy_growth_tolerance = 0.2;
    /// Fall of the total energy, and negative strain energy, as a fraction
    /// of the largest energy seen, that counts as a collapse; 0: not
    /// checked.
    double energy_loss_tolerance = 1;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/simulator/diagnostics.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Parallel".
  struct ParallelParameters
  {
    /// Steps between repartitionings by particle count; 0: never.
    unsigned int load_balancing_interval = 100;
    /// Weight of one particle against p4est's 1000 per cell.
    unsigned int particle_weight = 10000;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/simulator/parallel.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Checkpoint".
  struct CheckpointParameters
  {
    /// Steps between checkpoints; 0: none.
    unsigned int interval_steps = 0;
    /// Wall-clock minutes between checkpoints; 0: none.
    double interval_minutes = 0;
    /// Checkpoint and stop on SIGINT and SIGTERM.
    bool write_on_signal = true;
    /// Seconds after a signal until a run stuck inside a step is ended
    /// (0: never).
    unsigned int signal_grace_period = 120;
    /// After this step the run raises SIGTERM itself (`dcmpm
    /// --stop-after-steps N`; not an entry of the parameter file); 0: never.
    unsigned int stop_after_steps = 0;
    /// Absolute path of the checkpoint to continue; empty: a new run.
    std::string resume_from;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/output/checkpoint_directory.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /// Subsection "Stable step finder" (used by `dcmpm --find-stable-step`).
  struct StableStepParameters
  {
    /// Smallest step tried; 0: 1e-3 times the CFL-1 step h_min / c.
    double lower_bound = 0;
    /// Largest step tried first; 0: twice the CFL-1 step.
    double upper_bound = 0;
    /// Bisection stops when upper / lower - 1 is below this.
    double relative_tolerance = 0.01;
    /// Search with the distribution coefficients and without, and print
    /// the ratio; false: only with the file's small mass algorithm.
    bool compare_small_mass_algorithms = true;

    /// Declare or read the entries of this subsection (in the component's
    /// own file, source/app/stable_step.cc).
    void
    visit(ParameterVisitor &visitor);
  };

  /**
   * Everything a run needs, read from a parameter file. One struct per
   * subsection so that each part of the code sees only what it uses.
   */
  struct Parameters
  {
    SimulationParameters        simulation;
    MeshParameters              mesh;
    AlgorithmParameters         algorithm;
    ConsistentMassParameters    consistent_mass;
    BoundaryParameters          boundary;
    ContactParameters           contact;
    BodyForceParameters         body_force;
    std::vector<BodyParameters> bodies;
    OutputParameters            output;
    StabilityParameters         stability;
    StableStepParameters        stable_step;
    ParallelParameters          parallel;
    CheckpointParameters        checkpoint;

    /**
     * The handler the values were read from. Plugins (the material models)
     * read their own subsections from it when the simulator creates them;
     * null for parameters filled in by a program (the plugins then take
     * their defaults).
     */
    std::shared_ptr<dealii::ParameterHandler> handler;

    /**
     * Where relative file names start: the top-level entry `Input
     * directory` if set (relative to the parameter file), else the
     * directory of the parameter file.
     */
    std::string input_directory = ".";

    /// The top-level entry `Input directory` as written (empty: not set).
    std::string input_directory_entry;

    /**
     * The top-level entry `Additional shared libraries`: the user's plugin
     * libraries, loaded (load_shared_libraries()) before the other entries
     * are declared.
     */
    std::string shared_libraries;

    /// The command line that started the run (for the run record).
    std::vector<std::string> command_line;

    /**
     * Declare every entry with its default and documentation, with
     * @p n_bodies subsections "Body 0", "Body 1", ...
     */
    static void
    declare(dealii::ParameterHandler &prm, const unsigned int n_bodies);

    /// Copy the values out of a handler filled by declare() and parsing.
    void
    parse(dealii::ParameterHandler &prm);

    /**
     * Declare or read every subsection: each component's struct visits its
     * own entries (XParameters::visit() in the component's file); this
     * only assembles them.
     */
    void
    visit(ParameterVisitor &visitor);

    /**
     * Read a parameter file: a first pass finds the number of bodies, the
     * second declares everything and parses strictly. A misspelt entry or a
     * value that fails its pattern throws an InputError naming the line.
     */
    static Parameters
    read_file(const std::string &filename);

    /**
     * Like read_file(), then set the entries given as "Subsection/Entry=value"
     * (as `dcmpm case.prm --set ...` does); each is checked against its
     * pattern.
     */
    static Parameters
    read_file(const std::string              &filename,
              const std::vector<std::string> &overrides);

    /// Same as read_file() but from a string (named @p name in messages).
    static Parameters
    read_string(const std::string              &text,
                const std::string              &input_directory = ".",
                const std::vector<std::string> &overrides       = {},
                const std::string              &name = "parameter string");

    /// Every entry with its value in the .prm format (ParameterHandler's
    /// ShortPRM), as read: checkpoints keep it to set the run up again.
    std::string text;

    /**
     * Check what the patterns cannot and that spans subsections: list
     * lengths against the dimension, positive densities and volume
     * fractions, a consistent time step, the bodies' regions (a material
     * model checks its own constants). Throws InputError with a one-line
     * message.
     */
    void
    check() const;

    /// Resolve a file name given in the parameter file.
    std::string
    resolve_path(const std::string &name) const;
  };

  /// Print every entry with documentation and defaults (one body).
  void
  print_parameters(std::ostream &out);

  /**
   * What components above this layer add to the reading of a parameter
   * file, registered from their own .cc files at start-up (so that
   * Parameters knows none of them): subsections of their own, and hints
   * for entries that moved into them.
   */
  namespace ParameterExtensions
  {
    /**
     * Call @p declare from Parameters::declare(), after the structs'
     * entries, with the handler at the top level (e.g. the step plugins'
     * subsections).
     */
    void
    add_declarations(std::function<void(dealii::ParameterHandler &)> declare);

    /**
     * A file that sets @p entry where it is no longer declared (at a
     * body's top level) gets @p hint appended to the error message.
     */
    void
    add_moved_entry(const std::string &entry, const std::string &hint);
  } // namespace ParameterExtensions
} // namespace dcmpm

#endif
