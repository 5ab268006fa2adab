#include <dcmpm/base/exceptions.h>
#include <dcmpm/base/shared_libraries.h>

#include <algorithm>
#include <filesystem>

#include <dlfcn.h>

namespace dcmpm
{
  namespace
  {
    std::vector<std::string> &
    loaded()
    {
      static std::vector<std::string> list;
      return list;
    }
  } // namespace



  void
  load_shared_libraries(const std::vector<std::string> &libraries,
                        const std::string              &input_directory)
  {
    namespace fs = std::filesystem;
    DCMPM_CHECK_INPUT(registration_errors().empty(),
                      "dcmpm's plugins: " << registration_errors().front()
                                          << ".");
    for (const std::string &name : libraries)
      {
        fs::path path(name);
        if (path.is_relative())
          path = fs::path(input_directory) / path;
        std::error_code error;
        DCMPM_CHECK_INPUT(fs::is_regular_file(path, error),
                          "Additional shared libraries: <"
                            << name << "> does not exist (looked for <"
                            << path.string() << ">).");
        const std::string absolute = fs::canonical(path, error).string();
        if (std::find(loaded().begin(), loaded().end(), absolute) !=
            loaded().end())
          continue;
        // RTLD_GLOBAL: a plugin library may use the symbols of another one
        // loaded before it. The handle is never closed: the registrations
        // point into the library until the process ends.
        void *handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_GLOBAL);
        if (handle == nullptr)
          {
            const char *reason = dlerror();
            throw InputError(
              "Additional shared libraries: cannot load <" + name +
              ">: " + (reason != nullptr ? reason : "unknown reason"));
          }
        if (!registration_errors().empty())
          {
            const std::string error = registration_errors().front();
            registration_errors().clear();
            throw InputError("Additional shared libraries: <" + name +
                             ">: " + error + ".");
          }
        loaded().push_back(absolute);
      }
  }



  std::vector<std::string> &
  registration_errors()
  {
    static std::vector<std::string> list;
    return list;
  }



  const std::vector<std::string> &
  loaded_shared_libraries()
  {
    return loaded();
  }
} // namespace dcmpm
