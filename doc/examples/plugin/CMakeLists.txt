# Two dcmpm plugins built out of dcmpm's tree, against an installed dcmpm
# (or a build tree):
#   cmake -S doc/examples/plugin -B plugin-build -Ddcmpm_DIR=PREFIX/lib/cmake/dcmpm
#   cmake --build plugin-build
#   dcmpm doc/examples/plugin/damped_bar.prm   (its 'Additional shared
#                                              libraries' names the result)
cmake_minimum_required(VERSION 3.13.4)
find_package(dcmpm 0.9 REQUIRED HINTS ${DCMPM_DIR} $ENV{DCMPM_DIR})
deal_ii_initialize_cached_variables()
project(dcmpm_example_plugins CXX)

add_library(example_plugins SHARED hookean.cc viscous_damping.cc)
dcmpm_setup_plugin(example_plugins)
