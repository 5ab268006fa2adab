#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/material/interface.h>
#include <dcmpm/particles/particle_store.h>
#include <dcmpm/plugins/registry.templates.h>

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
      std::string list;
      for (const auto &entry : Registry::entries())
        list += " '" + entry.name + "': " + entry.description;
      prm.declare_entry("Material",
                        "linear elastic",
                        dealii::Patterns::Selection(Registry::names()),
                        "The material model of this body; its entries are "
                        "in the subsection of the same name (first letter "
                        "upper case) inside this one. Models:" +
                          list);
      for (const auto &entry : Registry::entries())
        {
          prm.enter_subsection(subsection_name(entry.name));
          entry.declare_parameters(prm);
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
          models.push_back(
            Registry::find(name, "material model").template create<dim>());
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



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
  } // namespace Material

  template class Plugins::Registry<Material::Interface>;

  namespace Material
  {
    template std::vector<std::unique_ptr<Interface<1>>>
    create_models<1>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<2>>>
    create_models<2>(const Parameters &);
    template std::vector<std::unique_ptr<Interface<3>>>
    create_models<3>(const Parameters &);
  } // namespace Material
} // namespace dcmpm
