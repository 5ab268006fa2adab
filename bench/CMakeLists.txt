# The benchmark: dcmpm's step against a hand-written loop and a
# deal.II ParticleHandler implementation (see doc/performance.md). Build it
# in Release: cmake -DCMAKE_BUILD_TYPE=Release.
add_executable(dcmpm_bench ${CMAKE_CURRENT_SOURCE_DIR}/dcmpm_bench.cc)
deal_ii_setup_target(dcmpm_bench)
target_link_libraries(dcmpm_bench dcmpm_lib)
