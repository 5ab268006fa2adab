#ifndef dcmpm_base_shared_libraries_h
#define dcmpm_base_shared_libraries_h

#include <string>
#include <vector>

namespace dcmpm
{
  /**
   * Load the user's plugin libraries named by the top-level entry
   * `Additional shared libraries` (relative names start in
   * @p input_directory), so that the registrations in their static
   * initializers (DCMPM_REGISTER_MATERIAL_MODEL, DCMPM_REGISTER_STEP_PLUGIN,
   * ...) take effect before the parameters are declared. A library is
   * loaded once per process, however often a file names it. Throws an
   * InputError naming the library and the loader's reason when one cannot
   * be loaded, or the name a library registers a second time (also for
   * dcmpm's own plugins: checked on every call).
   */
  void
  load_shared_libraries(const std::vector<std::string> &libraries,
                        const std::string              &input_directory);

  /**
   * Registrations that failed (a second plugin of one name), for
   * load_shared_libraries() to report: the registries add to it from
   * static initializers, which cannot throw.
   */
  std::vector<std::string> &
  registration_errors();

  /// The libraries load_shared_libraries() has loaded, as absolute paths.
  const std::vector<std::string> &
  loaded_shared_libraries();
} // namespace dcmpm

#endif
