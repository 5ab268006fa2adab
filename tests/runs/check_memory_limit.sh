#!/bin/bash
# ctest runs/memory_limit: requests that cannot fit, under a memory limit
# (ulimit -v), stop with one line instead of std::bad_alloc after minutes:
#  1. a body of about 5e8 particles (a 40^3 mesh, 20^3 particles per cell)
#     under 4 GB: refused before any particle is made, exit 2, one line
#     naming the body, the particle count and the memory estimate;
#  2. a mesh that does not fit (100^3 cells under 1.2 GB): exit 4 and
#     "out of memory while building the mesh and the bodies".
#   check_memory_limit.sh DCMPM
set -u
dcmpm=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
source "$(dirname "$0")/../lib.sh"
case_file() { # SUBDIVISIONS PARTICLES_PER_DIRECTION
  cat << PRM
set Dimension = 3
subsection Mesh
  set Subdivisions = $1
end
subsection Simulation
  set End time = 0.01
  set Time step = 0.005
end
subsection Body 0
  set Region = box
  set Box lower corner = 0, 0, 0
  set Box upper corner = 1, 1, 1
  set Particles per cell per direction = $2
  set Density = 1
end
PRM
}
check() { # label limit-kB expected-status expected-pattern prm
  check_error "$1" "$3" "$4" bash -c "ulimit -v $2; exec \"$dcmpm\" $5"
}
case_file 40 20 > particles.prm
case_file 100 1 > mesh.prm
check "5e8 particles under 4 GB: refused with the count and the estimate" 4000000 2 \
  "^dcmpm: error: Body 0 asks for about [0-9.e+]+ particles on this process, about [0-9.]+ GB at [0-9]+ bytes each, but the process can use about [0-9.]+ GB" \
  particles.prm
check "a 100^3 mesh under 1.2 GB: out of memory, naming what was built" 1200000 4 \
  "^dcmpm: error: out of memory while building the mesh and the bodies" mesh.prm
exit $failures
