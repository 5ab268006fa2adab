#include <dcmpm/base/parameter_visitor.h>
#include <dcmpm/base/parameters.h>
#include <dcmpm/contact/interface.h>
#include <dcmpm/plugins/registry.templates.h>

#include <deal.II/base/patterns.h>

namespace dcmpm
{
  namespace FieldInteraction
  {
    template <int dim>
    bool
    Interface<dim>::needs_wave_speeds() const
    {
      return false;
    }



    template <int dim>
    void
    Interface<dim>::add_particle_sums(VelocityFields<dim> &,
                                      const BackgroundGrid<dim> &,
                                      const Transfer<dim> &,
                                      const ParticleStore<dim> &,
                                      const std::vector<double> &,
                                      const std::vector<unsigned char> &)
    {}



    template <int dim>
    void
    Interface<dim>::add_forces(VelocityFields<dim> &)
    {}



    template <int dim>
    void
    Interface<dim>::write_output_fields(NodeFields<dim> &) const
    {}



    template <int dim>
    std::vector<std::string>
    Interface<dim>::history_columns() const
    {
      return {};
    }



    template <int dim>
    std::vector<double>
    Interface<dim>::history_values(const MPI_Comm) const
    {
      return {};
    }



    template <int dim>
    std::unique_ptr<Interface<dim>>
    create(const Parameters    &parameters,
           VelocityFields<dim> &fields,
           NodeFields<dim>     &total)
    {
      if (parameters.contact.model == ContactModel::none)
        return nullptr;
      std::unique_ptr<Interface<dim>> law =
        Registry::find(parameters.contact.normal, "contact law")
          .template create<dim>();
      law->initialize(parameters, fields, total);
      return law;
    }



    template class Interface<1>;
    template class Interface<2>;
    template class Interface<3>;
#define DCMPM_INSTANTIATE(dim)                                                \
  template std::unique_ptr<Interface<dim>> create<dim>(const Parameters &,    \
                                                       VelocityFields<dim> &, \
                                                       NodeFields<dim> &);
    DCMPM_INSTANTIATE(1)
    DCMPM_INSTANTIATE(2)
    DCMPM_INSTANTIATE(3)
#undef DCMPM_INSTANTIATE
  } // namespace FieldInteraction

  template class Plugins::Registry<FieldInteraction::Interface>;



  void
  ContactParameters::visit(ParameterVisitor &v)
  {
    v.selection(
      "Model",
      model,
      {{"none", ContactModel::none},
       {"frictionless", ContactModel::frictionless},
       {"friction", ContactModel::friction}},
      "'none': one velocity field for all bodies, so that bodies that share "
      "nodes move together (they stick). 'frictionless' and 'friction': a "
      "velocity field per body (or per 'Body n/Contact/Group'); where two "
      "fields meet, the approaching normal velocity is removed "
      "(Bardenhagen et al. 2001), the tangential one is free "
      "('frictionless') or limited by Coulomb friction, and the fields "
      "separate freely. Needs the lumped mass matrix. See doc/contact.md.");
    v.entry("Contact distance",
            contact_distance,
            Patterns::Double(),
            "0 (the default): every node where two fields have mass is a "
            "contact node, so bodies meet up to about a cell apart. A value "
            "d > 0: two fields at a node are in contact only when their "
            "particle centroids about the node (weighted by the shape "
            "function) lie closer along the normal than d cell sizes (the "
            "smallest cell of the mesh); touching bodies give 0.67 to 0.76, "
            "so d = 0.8 lets bodies touch instead of meeting a cell apart "
            "(a separation test as in NairnMPM's contact). It costs energy "
            "where nodes enter and leave contact (doc/contact.md).");
    std::string laws;
    for (const auto &entry : FieldInteraction::Registry::entries())
      laws += " '" + entry.name + "': " + entry.description + ".";
    v.entry("Normal contact",
            normal,
            Patterns::Selection(FieldInteraction::Registry::names()),
            "How two fields that meet at a node are kept apart (the contact "
            "law):" +
              laws + " See doc/contact.md.");
    v.entry("Penalty factor",
            penalty_factor,
            Patterns::Double(),
            "'Normal contact = penalty': the penalty modulus K in units of "
            "the stiffer body's rho c^2 (c its fastest wave speed, updated "
            "every step). 1 keeps the step of the CFL condition stable at "
            "nodes of full mass (the DCA treats the light ones); larger "
            "values let the bodies overlap less and need a smaller step.");
    v.entry("Friction coefficient",
            friction_coefficient,
            Patterns::Double(0),
            "Coulomb coefficient mu of Model = friction: the tangential "
            "velocity change at a contact node is at most mu times the "
            "normal one.");
  }
} // namespace dcmpm
