# deal.II's test harness: each NAME.cc + NAME.output in unit/ is compiled at
# ctest time against dcmpm_lib (verification/ holds the shortened cases of
# doc/verification.md; parallel/ the NAME.mpirun=N.output tests that
# compare runs on N MPI processes with serial runs); each NAME.prm + NAME.output in runs/ runs the
# dcmpm executable. Outputs are compared with numdiff.
set(TEST_LIBRARIES dcmpm_lib)
set(TEST_TARGET dcmpm)
find_program(DCMPM_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(unit)
add_subdirectory(runs)
add_subdirectory(verification)
add_subdirectory(parallel)
add_subdirectory(contact)
add_subdirectory(multiphase)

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

# Checkpoint and restart: runs stopped by SIGTERM or SIGINT and resumed
# (serially, on 2 -> 2, 2 -> 3 and 2 -> 1 processes, in 1D) equal the
# uninterrupted runs; a
# truncated checkpoint is refused and the previous one still works.
add_test(NAME checkpoint/restart
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint/restart.sh
          $<TARGET_FILE:dcmpm> ${DCMPM_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR})
set_tests_properties(checkpoint/restart PROPERTIES TIMEOUT 900)

# checkpoint/restart stops runs with SIGTERM a quarter of the way in; with
# the 3-process runs of parallel/particle_files beside it on two cores its
# polling can fall behind a fast run. The two never run at the same time.
set_tests_properties(checkpoint/restart parallel/particle_files
  PROPERTIES RESOURCE_LOCK mpirun_runs)
