# deal.II's test harness: each NAME.cc + NAME.output in unit/ is compiled at
# ctest time against dcmpm_lib (verification/ holds the shortened cases of
# doc/verification.md; parallel/ the NAME.mpirun=N.output tests that
# compare runs on N MPI processes with serial runs); each NAME.prm + NAME.output in runs/ runs the
# dcmpm executable. Outputs are compared with numdiff.
set(TEST_LIBRARIES dcmpm_lib)
set(TEST_TARGET dcmpm)
find_program(DCMPM_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

# The test programs of one directory share one precompiled header of the
# deal.II and dcmpm headers most of them include: compiling them is a
# third of the suite's time otherwise. The header is compiled with the
# tests' own flags and definitions (deal.II's harness sets SOURCE_DIR per
# directory), by a target of `all`, so that it exists before ctest builds
# the tests (two at a time) from it. Called in each directory after
# DEAL_II_PICKUP_TESTS().
option(DCMPM_PRECOMPILED_TEST_HEADERS
  "Compile the tests of a directory against one precompiled header" ON)
function(dcmpm_share_precompiled_headers)
  if(NOT DCMPM_PRECOMPILED_TEST_HEADERS)
    return()
  endif()
  get_filename_component(_category ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _build)
  string(TOLOWER "${CMAKE_BUILD_TYPE}" _suffix)
  get_property(_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  set(_tests)
  foreach(_target ${_targets})
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "EXECUTABLE" AND _target MATCHES "^${_category}\\..*\\.${_suffix}$")
      list(APPEND _tests ${_target})
    endif()
  endforeach()
  if(NOT _tests)
    return()
  endif()
  set(_base ${_category}.precompiled_headers)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/precompiled_headers.cc
    "// The precompiled header of the tests in ${_category}/.\n")
  add_library(${_base} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/precompiled_headers.cc)
  deal_ii_setup_target(${_base} ${_build})
  target_link_libraries(${_base} ${TEST_LIBRARIES})
  set_property(TARGET ${_base} APPEND PROPERTY COMPILE_DEFINITIONS
    SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    TESTING_ENVIRONMENT=${TESTING_ENVIRONMENT})
  target_precompile_headers(${_base} PRIVATE
    <cmath> <fstream> <iomanip> <iostream> <string> <vector>
    <deal.II/base/logstream.h> <deal.II/base/mpi.h>
    <dcmpm/simulator/simulator.h>)
  foreach(_target ${_tests})
    target_precompile_headers(${_target} REUSE_FROM ${_base})
    # The harness's empty guard file needs no header (loading it costs
    # more than compiling the file).
    get_target_property(_output ${_target} OUTPUT_NAME)
    set_source_files_properties(
      ${CMAKE_CURRENT_BINARY_DIR}/${_output}/interrupt_guard.cc
      PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endforeach()
endfunction()

add_subdirectory(unit)
add_subdirectory(runs)
add_subdirectory(verification)
add_subdirectory(parallel)
add_subdirectory(contact)
add_subdirectory(multiphase)
add_subdirectory(loads)
add_subdirectory(transfer)

# Errors under MPI: reported once, the right exit code on every process, no
# hang (a script, since the harness compares output files only).
add_test(NAME parallel/errors
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/errors.sh
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})
set_tests_properties(parallel/errors PROPERTIES TIMEOUT 600)

# Bodies from particle files on 1, 2 and 3 processes: equal to the serial
# runs; a point outside the mesh or without a volume stops every process
# with the same line.
add_test(NAME parallel/particle_files
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallel/particle_files.sh
          $<TARGET_FILE:dcmpm> ${DCMPM_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR})
set_tests_properties(parallel/particle_files PROPERTIES TIMEOUT 900)

# Why each tests/runs/bad_*.prm fails: exit code 2, one line naming the
# cause, no result files.
add_test(NAME runs/bad_input_messages
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_bad_input.sh
          $<TARGET_FILE:dcmpm> ${CMAKE_CURRENT_SOURCE_DIR}/runs)

# A directory, a missing or empty file instead of a parameter file, and
# --resume of a directory that does not exist: exit 2 with one line.
add_test(NAME runs/input_paths
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_input_paths.sh
          $<TARGET_FILE:dcmpm>)

# Every interval at 1e-300 under a watchdog: no schedule loops for ever.
add_test(NAME runs/tiny_intervals
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_tiny_intervals.sh
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})
set_tests_properties(runs/tiny_intervals PROPERTIES TIMEOUT 600)

# Every exit code of the user guide's table from a run that takes its path.
add_test(NAME runs/exit_codes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_exit_codes.sh
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})
set_tests_properties(runs/exit_codes PROPERTIES TIMEOUT 600)

# Requests that cannot fit under a memory limit: a one-line refusal.
add_test(NAME runs/memory_limit
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_memory_limit.sh
          $<TARGET_FILE:dcmpm>)

# The VTU/PVTU/PVD files read back with VTK's own readers (Debian's
# python3-vtk9), against history.csv, serially and on 2 processes.
add_test(NAME output/vtk_readback
  COMMAND ${DCMPM_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/output/vtk_readback.py
          $<TARGET_FILE:dcmpm>)

# parameters.prm and run.json in the output directory; a rerun from the
# record equals the run; progress lines; Output/Progress = false.
add_test(NAME output/run_record
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output/run_record.sh
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})

# The example plugins of doc/examples/plugin/ built against the installed
# dcmpm (cmake --install, find_package(dcmpm)) and loaded with
# 'Additional shared libraries'.
add_test(NAME output/plugins
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output/plugins.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${DCMPM_SYSTEM_PYTHON})
set_tests_properties(output/plugins PROPERTIES TIMEOUT 900)

# The Python package python/dcmpm/ reads a serial and a 2-process run
# (history, tables, VTU/PVTU snapshots, run record) and plots them.
add_test(NAME output/python_package
  COMMAND ${DCMPM_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/output/python_package.py
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})

# Output/Format = hdf5: the HDF5 files and XDMF series read back with h5py
# and VTK's XDMF reader against the VTU output, serially, on 2 processes
# and across a restart.
add_test(NAME output/hdf5_readback
  COMMAND ${DCMPM_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/output/hdf5_readback.py
          $<TARGET_FILE:dcmpm> ${CMAKE_SOURCE_DIR})

# Checkpoint and restart: runs stopped by SIGTERM or SIGINT and resumed
# (serially, on 2 -> 2, 2 -> 3 and 2 -> 1 processes, in 1D) equal the
# uninterrupted runs; a
# truncated checkpoint is refused and the previous one still works.
add_test(NAME checkpoint/restart
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint/restart.sh
          $<TARGET_FILE:dcmpm> ${DCMPM_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR})
set_tests_properties(checkpoint/restart PROPERTIES TIMEOUT 900)

# The load and boundary cases of prm/benchmarks/ resumed from a checkpoint
# partway through equal the uninterrupted runs.
add_test(NAME checkpoint/restart_loads
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint/restart_loads.sh
          $<TARGET_FILE:dcmpm> ${DCMPM_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR})

# checkpoint/restart stops runs with SIGTERM a quarter of the way in; with
# the 3-process runs of parallel/particle_files beside it on two cores its
# polling can fall behind a fast run. The two never run at the same time.
set_tests_properties(checkpoint/restart parallel/particle_files
  PROPERTIES RESOURCE_LOCK mpirun_runs)

# Bodies from a closed STL surface (a sphere, a torus) and from a Gmsh
# physical group, against their closed-form volumes; the refusals.
add_test(NAME runs/geometry_regions
  COMMAND ${DCMPM_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/runs/geometry_regions.py
          $<TARGET_FILE:dcmpm>)

add_test(NAME runs/layout
  COMMAND ${DCMPM_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/runs/check_layout.py ${CMAKE_SOURCE_DIR})
