cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
# Must precede project(): it selects deal.II's compiler and flags.
deal_ii_initialize_cached_variables()

project(dcmpm CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Debug CACHE STRING "Debug or Release" FORCE)
endif()

# Debug builds keep deal.II's flags (every Assert, DEBUG defined) but
# optimize with -Og instead of its -O0: GCC's level for debugging, with the
# variables and the line numbers intact, at which the particle loops and
# deal.II's inline Tensor code run several times faster, which is most of
# the test suite's time. -DDCMPM_DEBUG_OPTIMIZATION=-O0 for deal.II's own.
set(DCMPM_DEBUG_OPTIMIZATION "-Og" CACHE STRING
  "Optimization of Debug builds (replaces deal.II's -O0)")
string(REPLACE "-O0" "${DCMPM_DEBUG_OPTIMIZATION}" DEAL_II_CXX_FLAGS_DEBUG
  "${DEAL_II_CXX_FLAGS_DEBUG}")

# AddressSanitizer and UndefinedBehaviorSanitizer for everything built here
# (library, executable, tests); deal.II itself stays uninstrumented. .ci/run
# runs the unit tests in such a build.
option(DCMPM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DCMPM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Release builds are compiled for the machine that builds them (AVX2/AVX-512
# where it has them: wider vector registers for the particle loops).
# -ffp-contract=off keeps a * b + c from becoming a fused multiply-add, so
# the results stay bitwise those of a portable (or Debug) build. Turn off
# for binaries that must run on other machines.
option(DCMPM_NATIVE "Release: compile with -march=native" ON)
if(DCMPM_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native DCMPM_HAVE_MARCH_NATIVE)
  if(DCMPM_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()

# The library: everything but main.cc, so that tests and benchmarks link it.
file(GLOB_RECURSE DCMPM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM DCMPM_SOURCES ${CMAKE_SOURCE_DIR}/source/app/main.cc)
add_library(dcmpm_lib SHARED ${DCMPM_SOURCES})
target_include_directories(dcmpm_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(dcmpm_lib)

add_executable(dcmpm ${CMAKE_SOURCE_DIR}/source/app/main.cc)
deal_ii_setup_target(dcmpm)
target_link_libraries(dcmpm dcmpm_lib)

option(DCMPM_BUILD_BENCH "Build the benchmark in bench/" ON)
if(DCMPM_BUILD_BENCH)
  add_subdirectory(bench)
endif()

option(DCMPM_BUILD_TESTS "Set up the deal.II test harness in tests/" ON)
if(DCMPM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
