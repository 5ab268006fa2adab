#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/plugins/registry.templates.h>
#include <dcmpm/simulator/step_plugin.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <limits>

namespace dcmpm
{
  namespace StepPlugins
  {
    template <int dim>
    void
    Interface<dim>::declare_fields(StepState<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::add_particle_sums(StepState<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::after_particles_to_grid(StepState<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::before_grid_to_particles(StepState<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::check_stability(const StepState<dim> &,
                                    const unsigned int) const
    {}



    template <int dim>
    double
    Interface<dim>::cfl_limit(const StepState<dim> &) const
    {
      return std::numeric_limits<double>::infinity();
    }



    template <int dim>
    std::string
    Interface<dim>::progress_text(const StepState<dim> &) const
    {
      return "";
    }



    template <int dim>
    void
    Interface<dim>::after_lagrangian_velocities(StepState<dim> &)
    {}



    template <int dim>
    const std::vector<double> *
    Interface<dim>::volumetric_rate_correction() const
    {
      return nullptr;
    }



    template <int dim>
    void
    Interface<dim>::after_stress_update(StepState<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::end_of_step(StepState<dim> &)
    {}



    template <int dim>
    double
    Interface<dim>::time_step_limit(const StepState<dim> &) const
    {
      return std::numeric_limits<double>::infinity();
    }



    template <int dim>
    unsigned int
    Interface<dim>::cell_state_size() const
    {
      return 0;
    }



    template <int dim>
    void
    Interface<dim>::pack_cell(const StepState<dim> &,
                              const unsigned int,
                              std::vector<char> &) const
    {}



    template <int dim>
    void
    Interface<dim>::unpack_cell(StepState<dim> &,
                                const unsigned int,
                                const char *)
    {}



    template <int dim>
    void
    Interface<dim>::save_checkpoint(const StepState<dim> &,
                                    const std::string &) const
    {}



    template <int dim>
    void
    Interface<dim>::load_checkpoint(StepState<dim> &, const std::string &)
    {}



    template <int dim>
    void
    Interface<dim>::after_repartition(StepState<dim> &)
    {}



    template <int dim>
    double
    Interface<dim>::energy_scale(const StepState<dim> &) const
    {
      return 0;
    }



    template <int dim>
    bool
    Interface<dim>::runs_without_particles() const
    {
      return false;
    }



    template <int dim>
    std::vector<std::string>
    Interface<dim>::history_columns() const
    {
      return {};
    }



    template <int dim>
    std::vector<double>
    Interface<dim>::history_values(const StepState<dim> &) const
    {
      return {};
    }



    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const auto &entry : Registry::entries())
        {
          prm.enter_subsection(entry.name);
          prm.declare_entry("Enabled",
                            "false",
                            dealii::Patterns::Bool(),
                            entry.description);
          entry.declare_parameters(prm);
          prm.leave_subsection();
        }
    }



    namespace
    {
      // Every file's parameters have the plugins' subsections.
      const bool declared = []() {
        ParameterExtensions::add_declarations(&declare_parameters);
        return true;
      }();
    } // namespace



    template <int dim>
    std::vector<std::unique_ptr<Interface<dim>>>
    create_plugins(const Parameters &parameters)
    {
      std::vector<std::unique_ptr<Interface<dim>>> plugins;
      // Parameters filled in by a program have no handler: no plugin.
      if (parameters.handler == nullptr)
        return plugins;
      dealii::ParameterHandler &prm = *parameters.handler;
      for (const auto &entry : Registry::entries())
        {
          prm.enter_subsection(entry.name);
          try
            {
              if (prm.get_bool("Enabled"))
                {
                  plugins.push_back(entry.template create<dim>());
                  plugins.back()->parse_parameters(prm);
                }
            }
          catch (...)
            {
              prm.leave_subsection();
              throw;
            }
          prm.leave_subsection();
        }
      DCMPM_CHECK_INPUT(
        !parameters.bodies.empty() ||
          std::any_of(plugins.begin(),
                      plugins.end(),
                      [](const auto &plugin) {
                        return plugin->runs_without_particles();
                      }),
        "Bodies/Number of bodies = 0 leaves nothing to simulate: give a "
        "body, or enable a phase that lives on the mesh ('subsection Gas / "
        "set Enabled = true').");
      return plugins;
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
  } // namespace StepPlugins

  template class Plugins::Registry<StepPlugins::Interface>;

  namespace StepPlugins
  {
    template std::vector<std::unique_ptr<Interface<1>>>
    create_plugins<1>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<2>>>
    create_plugins<2>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<3>>>
    create_plugins<3>(const Parameters &);
  } // namespace StepPlugins
} // namespace dcmpm
