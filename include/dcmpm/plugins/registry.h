#ifndef dcmpm_plugins_registry_h
#define dcmpm_plugins_registry_h

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace dcmpm
{
  /**
   * The one registry pattern of dcmpm's plugins (material models, step
   * plugins, mass matrices, ...): a plugin family is an interface class
   * template over dim; each implementation registers itself by name from
   * its own .cc file with DCMPM_REGISTER_PLUGIN, and the code that uses the
   * family looks implementations up by name, lists them for the parameter
   * file, declares their entries and creates them for the run's dimension.
   */
  namespace Plugins
  {
    /// One registered implementation of the family InterfaceT.
    template <template <int> class InterfaceT>
    struct Entry
    {
      /// The name the parameter file selects it by.
      std::string name;
      /// One or two sentences for `dcmpm --print-parameters`.
      std::string description;
      /// Declare its entries (the handler has entered its subsection).
      std::function<void(dealii::ParameterHandler &)> declare_parameters;
      std::function<std::unique_ptr<InterfaceT<1>>()> create_1d;
      std::function<std::unique_ptr<InterfaceT<2>>()> create_2d;
      std::function<std::unique_ptr<InterfaceT<3>>()> create_3d;

      /// A new object of the implementation for dimension @p dim.
      template <int dim>
      std::unique_ptr<InterfaceT<dim>>
      create() const
      {
        if constexpr (dim == 1)
          return create_1d();
        else if constexpr (dim == 2)
          return create_2d();
        else
          return create_3d();
      }
    };

    /// Whether @p Class has a static `declare_parameters(ParameterHandler &)`.
    template <typename Class, typename = void>
    struct DeclaresParameters : std::false_type
    {};

    template <typename Class>
    struct DeclaresParameters<Class,
                              std::void_t<decltype(Class::declare_parameters(
                                std::declval<dealii::ParameterHandler &>()))>>
      : std::true_type
    {};

    /// The entry of class template @p Class under @p name; its entries are
    /// those of its static `declare_parameters(ParameterHandler &)`, or
    /// none if it has no such function.
    template <template <int> class InterfaceT, template <int> class Class>
    Entry<InterfaceT>
    make_entry(const std::string &name, const std::string &description)
    {
      Entry<InterfaceT> entry;
      entry.name        = name;
      entry.description = description;
      if constexpr (DeclaresParameters<Class<2>>::value)
        entry.declare_parameters = &Class<2>::declare_parameters;
      else
        entry.declare_parameters = [](dealii::ParameterHandler &) {};
      entry.create_1d = [] {
        return std::unique_ptr<InterfaceT<1>>(std::make_unique<Class<1>>());
      };
      entry.create_2d = [] {
        return std::unique_ptr<InterfaceT<2>>(std::make_unique<Class<2>>());
      };
      entry.create_3d = [] {
        return std::unique_ptr<InterfaceT<3>>(std::make_unique<Class<3>>());
      };
      return entry;
    }

    /**
     * The implementations of the family InterfaceT, sorted by name. The
     * storage is a function-local static: plugins register from static
     * initializers of other files, in no defined order. A family's .cc
     * file instantiates its registry explicitly (`template class
     * Registry<...>`), so that the library holds one.
     */
    template <template <int> class InterfaceT>
    class Registry
    {
    public:
      /**
       * Add @p entry (DCMPM_REGISTER_PLUGIN calls this). A second entry of
       * one name is not added: it is listed in registration_errors(), which
       * load_shared_libraries() reports, and false is returned; else true
       * (the macro keeps the result in a static).
       */
      static bool
      add(const Entry<InterfaceT> &entry);

      /// Every entry, sorted by name.
      static const std::vector<Entry<InterfaceT>> &
      entries();

      /// The entry named @p name; throws InputError naming @p kind ("material
      /// model") if there is none.
      static const Entry<InterfaceT> &
      find(const std::string &name, const std::string &kind);

      /// The names joined by @p separator ("a|b" for Patterns::Selection).
      static std::string
      names(const std::string &separator = "|");

    private:
      static std::vector<Entry<InterfaceT>> &
      storage();
    };



    /**
     * Call `function(std::integral_constant<int, dim>())` for @p dimension
     * (1, 2 or 3): the one place where a run's dimension becomes a template
     * argument.
     */
    template <typename Function>
    decltype(auto)
    with_dimension(const unsigned int dimension, Function &&function)
    {
      switch (dimension)
        {
          case 1:
            return function(std::integral_constant<int, 1>());
          case 2:
            return function(std::integral_constant<int, 2>());
          default:
            return function(std::integral_constant<int, 3>());
        }
    }
  } // namespace Plugins
} // namespace dcmpm

#define DCMPM_PLUGIN_CONCATENATE_(a, b) a##b
#define DCMPM_PLUGIN_CONCATENATE(a, b) DCMPM_PLUGIN_CONCATENATE_(a, b)

/**
 * Register class template @p Class (over dim, derived from
 * @p InterfaceT<dim>, with a static `declare_parameters(ParameterHandler
 * &)` if it has entries of its own) as an implementation of the family @p
 * InterfaceT under @p name, with
 * @p description for the parameter documentation. Use at namespace scope of
 * the class's .cc file; a file may register several classes.
 */
#define DCMPM_REGISTER_PLUGIN(InterfaceT, Class, name, description)          \
  namespace                                                                  \
  {                                                                          \
    const bool DCMPM_PLUGIN_CONCATENATE(dcmpm_plugin_registered_,            \
                                        __COUNTER__) =                       \
      ::dcmpm::Plugins::Registry<InterfaceT>::add(                           \
        ::dcmpm::Plugins::make_entry<InterfaceT, Class>(name, description)); \
  }

#endif
