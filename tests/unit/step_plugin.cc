// A step plugin defined in this file, as a user would write one
// (doc/architecture.md, "How to add a step plugin"): two plugins registered
// here ('Stage log' and 'Second log', several registrations in one file),
// each with an entry of its own, selected by `set Enabled = true`, are
// called by the simulator at their stages in the documented order: their
// fields declared before any particle exists, initialize, then every step
// their own P2G sums, after P2G (node mass present, internal force before
// the DCA), after the Lagrangian velocities, before G2P, the stress
// update's volumetric-rate correction, after the stress update, at the end
// of the step and after the stability monitor; every step in that order,
// both plugins in the order of their names. The rate correction is
// applied: a per-node rate r subtracted from the trace of a body in uniform
// translation (no velocity gradient of its own) gives every particle the
// volumetric strain -r dt in its first step (a stress-free elastic body in
// 1D: sigma = -E r dt).
// A disabled plugin is not called, and its entry is still declared.

#include <dcmpm/material/interface.h>
#include <dcmpm/plugins/registry.h>
#include <dcmpm/simulator/simulator.h>
#include <dcmpm/simulator/step_plugin.h>
#include <dcmpm/transfer/node_fields.h>

#include <deal.II/base/parameter_handler.h>

#include <iostream>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dcmpm;

namespace
{
  // What the plugins saw, in order: "Name:stage".
  std::vector<std::string> calls;

  template <int dim>
  class StageLog : public StepPlugins::Interface<dim>
  {
  public:
    static void
    declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Rate", "0", Patterns::Double(0), "A rate.");
    }

    void
    parse_parameters(ParameterHandler &prm) override
    {
      rate = prm.get_double("Rate");
    }

    void
    declare_fields(StepPlugins::StepState<dim> &state) override
    {
      // Before any particle exists.
      calls.push_back(name() + (state.particles.size() == 0 ?
                                  ":fields" :
                                  ":fields with particles"));
    }

    void
    initialize(StepPlugins::StepState<dim> &state, const bool) override
    {
      correction.assign(state.grid.n_nodes(), rate);
      calls.push_back(name() + ":initialize");
    }

    std::string
    description() const override
    {
      return name();
    }

    void
    save_checkpoint(const StepPlugins::StepState<dim> &,
                    const std::string &) const override
    {}

    void
    load_checkpoint(StepPlugins::StepState<dim> &, const std::string &) override
    {}

    void
    add_particle_sums(StepPlugins::StepState<dim> &) override
    {
      calls.push_back(name() + ":sums");
    }

    void
    after_particles_to_grid(StepPlugins::StepState<dim> &state) override
    {
      double mass = 0;
      for (unsigned int i = 0; i < state.grid.n_nodes(); ++i)
        mass += state.nodes.mass[i];
      calls.push_back(name() + (mass > 0 ? ":p2g" : ":p2g without mass"));
    }

    void
    after_lagrangian_velocities(StepPlugins::StepState<dim> &) override
    {
      calls.push_back(name() + ":lagrangian");
    }

    void
    before_grid_to_particles(StepPlugins::StepState<dim> &) override
    {
      calls.push_back(name() + ":g2p");
    }

    const std::vector<double> *
    volumetric_rate_correction() const override
    {
      calls.push_back(name() + ":rate");
      return &correction;
    }

    void
    after_stress_update(StepPlugins::StepState<dim> &) override
    {
      calls.push_back(name() + ":stress");
    }

    void
    end_of_step(StepPlugins::StepState<dim> &) override
    {
      calls.push_back(name() + ":end");
    }

    void
    check_stability(const StepPlugins::StepState<dim> &,
                    const unsigned int) const override
    {
      calls.push_back(name() + ":stability");
    }

  protected:
    virtual std::string
    name() const
    {
      return "Stage log";
    }

  private:
    double              rate = 0;
    std::vector<double> correction;
  };

  template <int dim>
  class SecondLog : public StageLog<dim>
  {
  protected:
    std::string
    name() const override
    {
      return "Second log";
    }
  };

  DCMPM_REGISTER_STEP_PLUGIN(StageLog, "Stage log", "Logs its stages (test).")
  DCMPM_REGISTER_STEP_PLUGIN(SecondLog,
                             "Second log",
                             "Logs its stages too (test).")

  const std::string case_text = "set Dimension = 1\n"
                                "subsection Mesh\n"
                                "  set Box lower corner = 0\n"
                                "  set Box upper corner = 1\n"
                                "  set Subdivisions = 10\n"
                                "end\n"
                                "subsection Simulation\n"
                                "  set End time = 2e-3\n"
                                "  set Time step = 1e-3\n"
                                "end\n"
                                "subsection Body 0\n"
                                "  set Region = box\n"
                                "  set Box lower corner = 0.2\n"
                                "  set Box upper corner = 0.8\n"
                                "  set Density = 1\n"
                                "  set Initial velocity = 1\n"
                                "  subsection Linear elastic\n"
                                "    set Young's modulus = 100\n"
                                "    set Poisson's ratio = 0\n"
                                "  end\n"
                                "end\n"
                                "subsection Output\n"
                                "  set Progress = false\n"
                                "end\n";
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  initlog();

  bool both_registered = false;
  {
    unsigned int found = 0;
    for (const auto &entry : StepPlugins::Registry::entries())
      found += (entry.name == "Stage log" || entry.name == "Second log");
    both_registered = (found == 2);
  }
  deallog << "two plugins registered in one file: " << yes_no(both_registered)
          << std::endl;

  // Only 'Stage log' enabled, with a rate: two steps.
  {
    calls.clear();
    Simulator<1> simulator(Parameters::read_string(
      case_text +
      "subsection Stage log\n  set Enabled = true\n  set Rate = 0.01\nend\n"));
    simulator.advance();
    const std::vector<std::string> one_step = {"Stage log:fields",
                                               "Stage log:initialize",
                                               "Stage log:sums",
                                               "Stage log:p2g",
                                               "Stage log:lagrangian",
                                               "Stage log:g2p",
                                               "Stage log:rate",
                                               "Stage log:stress",
                                               "Stage log:end",
                                               "Stage log:stability"};
    std::cout << "calls of the first step:";
    for (const std::string &call : calls)
      std::cout << ' ' << call;
    std::cout << std::endl;
    deallog << "fields before the particles, initialize; first step: sums, "
               "after P2G (with node mass), after u^L, before G2P, rate "
               "correction, after the stress update, end, stability: "
            << yes_no(calls == one_step) << std::endl;
    // sigma = E * (volumetric strain) = -E r dt in 1D with nu = 0.
    const double expected  = -100 * 0.01 * 1e-3;
    double       worst     = 0;
    const auto  &particles = simulator.get_particles();
    for (unsigned int p = 0; p < particles.size(); ++p)
      worst = std::max(worst,
                       std::abs(particles.stress[p][0][0] - expected) /
                         std::abs(expected));
    std::cout << "stress after one step, largest relative error " << worst
              << std::endl;
    deallog << "the rate correction gives sigma = -E r dt (1e-10): "
            << yes_no(worst < 1e-10) << std::endl;
    calls.clear();
    simulator.advance();
    deallog << "second step: the same stages in the same order: "
            << yes_no(calls == std::vector<std::string>(one_step.begin() + 2,
                                                        one_step.end()))
            << std::endl;
  }

  // Both enabled: each stage calls them in the order of their names.
  {
    calls.clear();
    Simulator<1> simulator(Parameters::read_string(
      case_text + "subsection Stage log\n  set Enabled = true\n"
                  "end\nsubsection Second log\n  set Enabled = "
                  "true\nend\n"));
    calls.clear();
    simulator.advance();
    bool ordered = calls.size() == 16;
    for (unsigned int k = 0; ordered && k < calls.size(); k += 2)
      ordered = calls[k].rfind("Second log:", 0) == 0 &&
                calls[k + 1].rfind("Stage log:", 0) == 0 &&
                calls[k].substr(11) == calls[k + 1].substr(10);
    deallog << "two plugins: each stage calls both, by name: "
            << yes_no(ordered) << std::endl;
  }

  // Neither enabled: no call.
  {
    calls.clear();
    Simulator<1> simulator(Parameters::read_string(case_text));
    simulator.advance();
    deallog << "a plugin not enabled is not called: " << yes_no(calls.empty())
            << std::endl;
  }
}
