# Writes OUTPUT (the library's version.cc) from TEMPLATE with dcmpm's
# version and the source tree's git revision. Run at every build (the
# target dcmpm_version), so that the revision a binary reports is the one
# it was built from; configure_file() leaves the file untouched, and
# nothing is recompiled, while the revision stays the same.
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
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
