#ifndef dcmpm_base_version_h
#define dcmpm_base_version_h

namespace dcmpm
{
  /// dcmpm's version, e.g. "0.9.0" (the `project()` version in CMakeLists.txt).
  const char *
  version();

  /**
   * The git revision the library was built from (`git describe --always
   * --dirty`: the commit, with "-dirty" for uncommitted changes), or a note
   * that it was not built from a git checkout.
   */
  const char *
  git_revision();
} // namespace dcmpm

#endif
