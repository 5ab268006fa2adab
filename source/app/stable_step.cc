#include <dcmpm/app/stable_step.h>
#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/plugins/registry.h>
#include <dcmpm/simulator/simulator.h>

#include <deal.II/base/patterns.h>
#include <deal.II/base/table_handler.h>

#include <cmath>
#include <ostream>

namespace dcmpm
{
  namespace
  {
    // The parameters of one quiet trial run with the fixed step dt.
    Parameters
    trial_parameters(const Parameters &parameters, const double dt)
    {
      Parameters trial                = parameters;
      trial.simulation.time_step_mode = TimeStepMode::fixed;
      trial.simulation.time_step      = dt;
      trial.simulation.max_steps      = 0;
      trial.output.write_particles    = false;
      trial.output.write_grid         = false;
      trial.output.progress           = false;
      // The case's own policy for particles leaving the mesh: with 'error'
      // (the default) a trial whose particles leave counts as unstable (a
      // blow-up throws particles out before the energy test sees it); a
      // case whose particles leave on purpose (the paper's Example 1) says
      // 'remove', and its trials then stop on the energy test only.
      return trial;
    }



    template <int dim>
    bool
    run_is_stable(const Parameters &parameters)
    {
      Simulator<dim> simulator(parameters);
      try
        {
          while (!simulator.finished())
            simulator.advance();
        }
      catch (const InstabilityError &)
        {
          return false;
        }
      catch (const ParticleLeftMeshError &)
        {
          // A blow-up throws particles out of the mesh before the energy
          // test sees it.
          return false;
        }
      return true;
    }



    template <int dim>
    double
    initial_cfl_step(const Parameters &parameters)
    {
      return Simulator<dim>(parameters).cfl_limit();
    }



    double
    cfl_step(const Parameters &parameters)
    {
      return Plugins::with_dimension(parameters.simulation.dimension,
                                     [&](const auto dim) {
                                       return initial_cfl_step<dim>(parameters);
                                     });
    }
  } // namespace



  bool
  is_stable(const Parameters &parameters, const double dt)
  {
    const Parameters trial = trial_parameters(parameters, dt);
    return Plugins::with_dimension(parameters.simulation.dimension,
                                   [&](const auto dim) {
                                     return run_is_stable<dim>(trial);
                                   });
  }



  StableStepResult
  find_largest_stable_step(const Parameters &parameters)
  {
    const StableStepParameters &options = parameters.stable_step;
    StableStepResult            result;
    result.cfl_step = cfl_step(trial_parameters(parameters, 1.0));

    double stable =
      (options.lower_bound > 0 ? options.lower_bound : 1e-3 * result.cfl_step);
    double unstable =
      (options.upper_bound > 0 ? options.upper_bound : 2 * result.cfl_step);
    DCMPM_CHECK_INPUT(unstable > stable,
                      "Stable step finder: the upper bound "
                        << unstable << " must exceed the lower bound " << stable
                        << ".");

    ++result.n_runs;
    DCMPM_CHECK_INPUT(is_stable(parameters, stable),
                      "Stable step finder: the case is unstable already at "
                      "the lower bound dt = "
                        << stable << "; give a smaller 'Lower bound'.");
    // Make sure the upper end is unstable; a stable one becomes the new
    // lower end.
    unsigned int n_doublings = 0;
    while (true)
      {
        ++result.n_runs;
        if (!is_stable(parameters, unstable))
          break;
        stable = unstable;
        unstable *= 2;
        if (++n_doublings == 4)
          {
            result.bracketed = false;
            break;
          }
      }
    if (result.bracketed)
      while (unstable / stable - 1 > options.relative_tolerance)
        {
          const double middle = std::sqrt(stable * unstable);
          // A tolerance below the resolution of double (say 1e-300) would
          // bisect for ever once the bounds are neighbours.
          if (!(middle > stable && middle < unstable))
            break;
          ++result.n_runs;
          if (is_stable(parameters, middle))
            stable = middle;
          else
            unstable = middle;
        }
    result.largest_stable    = stable;
    result.smallest_unstable = unstable;
    return result;
  }



  void
  report_stable_steps(const Parameters &parameters, std::ostream &out)
  {
    std::vector<std::pair<std::string, SmallMassAlgorithm>> variants;
    if (parameters.stable_step.compare_small_mass_algorithms)
      variants = {{"distribution coefficients",
                   SmallMassAlgorithm::distribution_coefficients},
                  {"none", SmallMassAlgorithm::none}};
    else
      variants = {
        {parameters.algorithm.small_mass_algorithm == SmallMassAlgorithm::none ?
           "none" :
           "distribution coefficients",
         parameters.algorithm.small_mass_algorithm}};

    out << "dcmpm: largest stable fixed time step up to t = "
        << parameters.simulation.end_time << " (relative tolerance "
        << parameters.stable_step.relative_tolerance << ")" << std::endl;
    TableHandler        table;
    std::vector<double> steps;
    for (const auto &[name, algorithm] : variants)
      {
        Parameters variant                     = parameters;
        variant.algorithm.small_mass_algorithm = algorithm;
        const StableStepResult result = find_largest_stable_step(variant);
        steps.push_back(result.largest_stable);
        table.add_value("small mass algorithm", name);
        table.add_value("largest stable dt", result.largest_stable);
        table.add_value("smallest unstable dt",
                        result.bracketed ? result.smallest_unstable : NAN);
        table.add_value("CFL number", result.largest_stable / result.cfl_step);
        table.add_value("runs", result.n_runs);
        for (const char *column :
             {"largest stable dt", "smallest unstable dt", "CFL number"})
          {
            table.set_scientific(column, true);
            table.set_precision(column, 4);
          }
        if (!result.bracketed)
          out << "dcmpm: warning: with '" << name
              << "' even dt = " << result.largest_stable
              << " was stable; the value is a lower bound." << std::endl;
      }
    table.write_text(out, TableHandler::org_mode_table);
    if (steps.size() == 2)
      out << "ratio (distribution coefficients / none): " << steps[0] / steps[1]
          << std::endl;
  }



  void
  StableStepParameters::visit(ParameterVisitor &v)
  {
    v.entry("Lower bound",
            lower_bound,
            Patterns::Double(0),
            "`dcmpm --find-stable-step` bisects the largest "
            "fixed time step for which the run stays stable up "
            "to 'Simulation/End time'. This is the smallest step "
            "tried; 0 means 1e-3 times the CFL-1 step h_min / "
            "max_p (c_p + |u_p|).");
    v.entry("Upper bound",
            upper_bound,
            Patterns::Double(0),
            "The first unstable candidate; doubled while it is "
            "still stable. 0 means twice the CFL-1 step.");
    v.entry("Relative tolerance",
            relative_tolerance,
            Patterns::Double(1e-6, 1),
            "Bisection stops when the unstable and the stable "
            "step differ by less than this fraction.");
    v.entry("Compare small mass algorithms",
            compare_small_mass_algorithms,
            "Search with 'distribution coefficients' and with "
            "'none' and print both steps and their ratio; false "
            "searches with the file's algorithm only.");
  }
} // namespace dcmpm
