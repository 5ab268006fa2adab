#include <dcmpm/exceptions.h>
#include <dcmpm/parameters.h>
#include <dcmpm/step_plugins/interface.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <limits>

namespace dcmpm
{
  namespace StepPlugins
  {
    template <int dim>
    void
    Interface<dim>::after_particles_to_grid(StepState<dim> &)
    {}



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



    namespace
    {
      // A function-local static: plugins register from static initializers
      // of other files, in no defined order.
      std::vector<PluginInfo> &
      registry()
      {
        static std::vector<PluginInfo> plugins;
        return plugins;
      }
    } // namespace



    bool
    register_plugin(const PluginInfo &info)
    {
      std::vector<PluginInfo> &plugins = registry();
      for (const PluginInfo &other : plugins)
        AssertThrow(other.name != info.name,
                    dealii::ExcMessage("Two step plugins are named '" +
                                       info.name + "'."));
      plugins.push_back(info);
      std::sort(plugins.begin(),
                plugins.end(),
                [](const PluginInfo &a, const PluginInfo &b) {
                  return a.name < b.name;
                });
      return true;
    }



    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const PluginInfo &info : registry())
        {
          prm.enter_subsection(info.name);
          prm.declare_entry("Enabled",
                            "false",
                            dealii::Patterns::Bool(),
                            info.description);
          info.declare_parameters(prm);
          prm.leave_subsection();
        }
    }



    template <int dim>
    std::vector<std::unique_ptr<Interface<dim>>>
    create_plugins(const Parameters &parameters)
    {
      std::vector<std::unique_ptr<Interface<dim>>> plugins;
      // Parameters filled in by a program have no handler: no plugin.
      if (parameters.handler == nullptr)
        return plugins;
      dealii::ParameterHandler &prm = *parameters.handler;
      for (const PluginInfo &info : registry())
        {
          prm.enter_subsection(info.name);
          try
            {
              if (prm.get_bool("Enabled"))
                {
                  if constexpr (dim == 1)
                    plugins.push_back(info.create_1d());
                  else if constexpr (dim == 2)
                    plugins.push_back(info.create_2d());
                  else
                    plugins.push_back(info.create_3d());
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
      return plugins;
    }



    namespace
    {
      template <int dim>
      void
      check_plugins(const Parameters &parameters)
      {
        const auto plugins = create_plugins<dim>(parameters);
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
      }
    } // namespace



    void
    check_plugins(const Parameters &parameters)
    {
      switch (parameters.simulation.dimension)
        {
          case 1:
            check_plugins<1>(parameters);
            break;
          case 2:
            check_plugins<2>(parameters);
            break;
          default:
            check_plugins<3>(parameters);
        }
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
    template std::vector<std::unique_ptr<Interface<1>>>
    create_plugins<1>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<2>>>
    create_plugins<2>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<3>>>
    create_plugins<3>(const Parameters &);
  } // namespace StepPlugins
} // namespace dcmpm
