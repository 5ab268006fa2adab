#include <dcmpm/exceptions.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/parameters.h>
#include <dcmpm/particle_store.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace dcmpm
{
  namespace Material
  {
    template <int dim>
    void
    Interface<dim>::declare_particle_fields(ParticleStore<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::initialize_particles(ParticleStore<dim> &,
                                         const unsigned int) const
    {}



    template <int dim>
    double
    Interface<dim>::max_wave_speed(const ParticleStore<dim> &particles,
                                   const unsigned int        body) const
    {
      return max_signal_speed(particles, body);
    }



    double
    get_required_double(dealii::ParameterHandler &prm,
                        const std::string        &entry,
                        const std::string        &section,
                        const std::string        &why)
    {
      const std::string text = prm.get(entry);
      DCMPM_CHECK_INPUT(text.find_first_not_of(" \t") != std::string::npos,
                        section << "/" << entry << " must be given"
                                << (why.empty() ? "" : " ") << why
                                << " (it has no default).");
      std::size_t end   = 0;
      double      value = 0;
      try
        {
          value = std::stod(text, &end);
        }
      catch (...)
        {
          end = 0;
        }
      DCMPM_CHECK_INPUT(
        end > 0 && text.find_first_not_of(" \t", end) == std::string::npos &&
          std::isfinite(value),
        section << "/" << entry << " must be a number, not '" << text << "'.");
      return value;
    }



    namespace
    {
      // A function-local static: models register themselves from static
      // initializers of other files, in no defined order.
      std::vector<ModelInfo> &
      registry()
      {
        static std::vector<ModelInfo> models;
        return models;
      }

      template <int dim>
      std::unique_ptr<Interface<dim>>
      create(const ModelInfo &info)
      {
        if constexpr (dim == 1)
          return info.create_1d();
        else if constexpr (dim == 2)
          return info.create_2d();
        else
          return info.create_3d();
      }

      const ModelInfo &
      find(const std::string &name)
      {
        for (const ModelInfo &info : registry())
          if (info.name == name)
            return info;
        // The entry's pattern lists the registered names, so this is
        // reached only by a program that set the name itself.
        throw InputError("No material model named '" + name + "'.");
      }
    } // namespace



    std::pair<double, double>
    get_elastic_constants(dealii::ParameterHandler &prm,
                          const std::string        &section)
    {
      const double E  = get_required_double(prm, "Young's modulus", section);
      const double nu = get_required_double(prm, "Poisson's ratio", section);
      DCMPM_CHECK_INPUT(E > 0,
                        section << "/Young's modulus must be positive, not "
                                << E << ".");
      DCMPM_CHECK_INPUT(nu >= 0 && nu < 0.5,
                        section << "/Poisson's ratio must lie in [0, 0.5), not "
                                << nu << ".");
      return {E, nu};
    }



    bool
    register_model(const ModelInfo &info)
    {
      std::vector<ModelInfo> &models = registry();
      for (const ModelInfo &other : models)
        AssertThrow(other.name != info.name,
                    dealii::ExcMessage("Two material models are named '" +
                                       info.name + "'."));
      models.push_back(info);
      std::sort(models.begin(),
                models.end(),
                [](const ModelInfo &a, const ModelInfo &b) {
                  return a.name < b.name;
                });
      return true;
    }



    const std::vector<ModelInfo> &
    registered_models()
    {
      return registry();
    }



    std::string
    subsection_name(const std::string &name)
    {
      std::string section = name;
      if (!section.empty())
        section[0] = std::toupper(static_cast<unsigned char>(section.front()));
      return section;
    }



    void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      std::string names, list;
      for (const ModelInfo &info : registry())
        {
          names += (names.empty() ? "" : "|") + info.name;
          list += " '" + info.name + "': " + info.description;
        }
      prm.declare_entry("Material",
                        "linear elastic",
                        dealii::Patterns::Selection(names),
                        "The material model of this body; its entries are "
                        "in the subsection of the same name (first letter "
                        "upper case) inside this one. Models:" +
                          list);
      for (const ModelInfo &info : registry())
        {
          prm.enter_subsection(subsection_name(info.name));
          info.declare_parameters(prm);
          prm.leave_subsection();
        }
    }



    template <int dim>
    std::vector<std::unique_ptr<Interface<dim>>>
    create_models(const Parameters &parameters)
    {
      std::shared_ptr<dealii::ParameterHandler> prm = parameters.handler;
      if (prm == nullptr)
        {
          // Parameters filled in by a program: the models' defaults.
          prm = std::make_shared<dealii::ParameterHandler>();
          Parameters::declare(*prm, parameters.bodies.size());
        }
      std::vector<std::unique_ptr<Interface<dim>>> models;
      for (unsigned int b = 0; b < parameters.bodies.size(); ++b)
        {
          const std::string &name    = parameters.bodies[b].material;
          const std::string  body    = "Body " + std::to_string(b);
          const std::string  section = subsection_name(name);
          models.push_back(create<dim>(find(name)));
          prm->enter_subsection(body);
          prm->enter_subsection(section);
          try
            {
              models.back()->parse_parameters(*prm,
                                              parameters.bodies[b].density,
                                              body + "/" + section);
            }
          catch (...)
            {
              prm->leave_subsection();
              prm->leave_subsection();
              throw;
            }
          prm->leave_subsection();
          prm->leave_subsection();
        }
      return models;
    }



    void
    check_models(const Parameters &parameters)
    {
      switch (parameters.simulation.dimension)
        {
          case 1:
            create_models<1>(parameters);
            break;
          case 2:
            create_models<2>(parameters);
            break;
          default:
            create_models<3>(parameters);
        }
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
    template std::vector<std::unique_ptr<Interface<1>>>
    create_models<1>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<2>>>
    create_models<2>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<3>>>
    create_models<3>(const Parameters &);
  } // namespace Material
} // namespace dcmpm
