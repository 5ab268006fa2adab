# Writes OUTPUT (the library's version.cc) from TEMPLATE with dcmpm's
# version and the source tree's git revision. Run at every build (the
# target dcmpm_version), so that the revision a binary reports is the one
# it was built from. Several builds may run it at once (ctest builds two
# tests at a time, each through the library's targets): the text goes to a
# file of this run's own and replaces OUTPUT by a rename, and only when it
# differs, so that nothing is recompiled while the revision stays the same.
set(DCMPM_GIT_REVISION "unknown (not built from a git checkout)")
find_program(GIT_EXECUTABLE git)
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(
    COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE _revision
    OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _status
    ERROR_QUIET)
  if(_status EQUAL 0 AND _revision)
    set(DCMPM_GIT_REVISION "${_revision}")
  endif()
endif()
file(READ ${TEMPLATE} _template)
string(CONFIGURE "${_template}" _text @ONLY)
set(_old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} _old)
endif()
if(NOT _old STREQUAL _text)
  string(RANDOM LENGTH 12 _suffix)
  file(WRITE ${OUTPUT}.${_suffix} "${_text}")
  file(RENAME ${OUTPUT}.${_suffix} ${OUTPUT})
endif()
