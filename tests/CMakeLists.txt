# deal.II's test harness: each NAME.cc + NAME.output in unit/ is compiled at
# ctest time against dcmpm_lib (verification/ holds the shortened cases of
# doc/verification.md); each NAME.prm + NAME.output in runs/ runs the
# dcmpm executable. Outputs are compared with numdiff.
set(TEST_LIBRARIES dcmpm_lib)
set(TEST_TARGET dcmpm)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(unit)
add_subdirectory(runs)
add_subdirectory(verification)
