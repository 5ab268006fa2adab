#ifndef dcmpm_plugins_registry_templates_h
#define dcmpm_plugins_registry_templates_h

// The members of Plugins::Registry, for the one .cc file of each plugin
// family that instantiates its registry (`template class
// Plugins::Registry<Family>;`).

#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/shared_libraries.h>
#include <dcmpm/plugins/registry.h>

#include <deal.II/base/exceptions.h>

namespace dcmpm
{
  namespace Plugins
  {
    template <template <int> class InterfaceT>
    std::vector<Entry<InterfaceT>> &
    Registry<InterfaceT>::storage()
    {
      static std::vector<Entry<InterfaceT>> registered;
      return registered;
    }



    template <template <int> class InterfaceT>
    bool
    Registry<InterfaceT>::add(const Entry<InterfaceT> &entry)
    {
      std::vector<Entry<InterfaceT>> &registered = storage();
      // A second plugin of a name (from a user's library, most likely) is
      // not registered; the error is reported when the libraries have been
      // loaded (a static initializer cannot throw).
      for (const Entry<InterfaceT> &other : registered)
        if (other.name == entry.name)
          {
            registration_errors().push_back(
              "a second plugin of one kind is named '" + entry.name +
              "' (the names of a kind must differ)");
            return false;
          }
      registered.push_back(entry);
      std::sort(registered.begin(),
                registered.end(),
                [](const Entry<InterfaceT> &a, const Entry<InterfaceT> &b) {
                  return a.name < b.name;
                });
      return true;
    }



    template <template <int> class InterfaceT>
    const std::vector<Entry<InterfaceT>> &
    Registry<InterfaceT>::entries()
    {
      return storage();
    }



    template <template <int> class InterfaceT>
    const Entry<InterfaceT> &
    Registry<InterfaceT>::find(const std::string &name, const std::string &kind)
    {
      for (const Entry<InterfaceT> &entry : storage())
        if (entry.name == name)
          return entry;
      // The entries' patterns list the registered names, so this is reached
      // only by a program that set the name itself.
      throw InputError("No " + kind + " named '" + name +
                       "' (known: " + names(", ") + ").");
    }



    template <template <int> class InterfaceT>
    std::string
    Registry<InterfaceT>::names(const std::string &separator)
    {
      std::string joined;
      for (const Entry<InterfaceT> &entry : storage())
        joined += (joined.empty() ? "" : separator) + entry.name;
      return joined;
    }
  } // namespace Plugins
} // namespace dcmpm

#endif
