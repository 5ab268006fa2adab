#!/bin/bash
# Instructions executed by Simulator<dim>::advance() (valgrind's callgrind,
# repeatable where wall-clock times on this machine vary by 30-40 %), for
# two dcmpm executables on the same cases: a 2D box of 100 x 100 cells and a
# 3D box of 24^3 cells, the middle half filled with 2^dim particles per
# cell, 10 steps, lumped mass, DCA on; the default material (linear elastic,
# E = 1, nu = 0), so the same file runs on versions with other material
# syntax.
#   bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
set -eu
old=$1
new=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
write_case() {  # dim cells
  local dim=$1 cells=$2 upper lower center
  if [ "$dim" = 2 ]; then lower="0.25, 0.25"; upper="0.75, 0.75"; else lower="0.25, 0.25, 0.25"; upper="0.75, 0.75, 0.75"; fi
  cat > case$dim.prm <<PRM
set Dimension = $dim
subsection Mesh
  set Subdivisions = $cells
end
subsection Simulation
  set End time = 1e9
  set Time step = 1e-3
  set Maximum number of steps = 10
end
subsection Body 0
  set Region = box
  set Box lower corner = $lower
  set Box upper corner = $upper
  set Particles per cell per direction = 2
  set Density = 1
  set Initial velocity = 0.1 * sin(3.14 * x); 0; 0
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
  set Overwrite = true
end
PRM
}
count() {  # executable dim
  valgrind --tool=callgrind --callgrind-out-file=cg.out \
    "--toggle-collect=dcmpm::Simulator<$2>::advance()" "$1" case$2.prm \
    > /dev/null 2>&1
  callgrind_annotate cg.out 2>/dev/null | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,
}
write_case 2 100
write_case 3 24
for dim in 2 3; do
  a=$(count "$old" $dim)
  b=$(count "$new" $dim)
  python3 -c "import sys; a, b = int(sys.argv[1]), int(sys.argv[2]); print('%dD advance(), 10 steps: old %.4g, new %.4g instructions; new / old = %.4f' % (int(sys.argv[3]), a, b, b / a))" "$a" "$b" "$dim"
done
