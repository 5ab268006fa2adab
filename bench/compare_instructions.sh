#!/bin/bash
# Instructions executed by Simulator<dim>::advance() (valgrind's callgrind,
# repeatable where wall-clock times on this machine vary by 30-40 %), for
# two dcmpm executables on the same cases: a 2D box of 100 x 100 cells and a
# 3D box of 24^3 cells, the middle half filled with 2^dim particles per
# cell, 10 steps, lumped mass, DCA on (auto threshold). The cases are
# dcmpm_bench's: CASES (default "elastic j2 heat contact") picks them:
#   elastic  the default material (linear elastic, E = 1, nu = 0);
#   j2       J2 plasticity with Johnson-Cook hardening (E = 1e6, density
#            1000, dt = 1e-4), most particles yielding;
#   heat     elastic, with heat conduction (conductivity 1e-6, T = x);
#   contact  elastic, the block as two bodies meeting at x = 0.5, a
#            velocity field each, frictionless contact.
# Build both executables without -march=native (cmake -DDCMPM_NATIVE=OFF):
# valgrind does not know every AVX-512 instruction.
#   bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
#   CASES="elastic j2" bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
# With TOP=N in the environment it also lists, for the 2D elastic case, the
# N functions with the most instructions of their own (the profile of the
# step; inlined code counts for the function it was inlined into).
#   TOP=12 bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
set -eu
CASES=${CASES:-elastic j2 heat contact}
# absolute paths: the cases run in a temporary directory
old=$(readlink -f "$1")
new=$(readlink -f "$2")
for exe in "$old" "$new"; do
  [ -x "$exe" ] || { echo "compare_instructions.sh: $exe is not an executable" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
write_case() {  # dim cells variant (elastic, j2, heat or contact)
  local dim=$1 cells=$2 variant=$3 upper lower center material heat="" last="0.75"
  local density=1 dt=1e-3
  [ "$variant" = contact ] && last="0.5"
  if [ "$dim" = 2 ]; then lower="0.25, 0.25"; upper="$last, 0.75"; else lower="0.25, 0.25, 0.25"; upper="$last, 0.75, 0.75"; fi
  material=""
  # as dcmpm_bench's J2 case: Johnson-Cook constants scaled to the
  # problem's stresses, so that most particles yield
  [ "$variant" = j2 ] && density=1000 && dt=1e-4 && material="
  set Material = j2 plasticity
  subsection J2 plasticity
    set Young's modulus = 1e6
    set Poisson's ratio = 0.3
    set Specific heat = 1e3
    set Hardening law = johnson cook
    subsection Johnson-Cook
      set A = 1
      set B = 10
      set n = 0.31
      set C = 0.025
      set m = 1.09
      set Reference strain rate = 1e-3
      set Melting temperature = 1356
    end
  end"
  [ "$variant" = heat ] && heat="
  subsection Heat
    set Conductivity = 1e-6
    set Initial temperature = x
  end"
  cat > case$dim$variant.prm <<PRM
set Dimension = $dim
subsection Mesh
  set Subdivisions = $cells
end
subsection Simulation
  set End time = 1e9
  set Time step = $dt
  set Maximum number of steps = 10
end
subsection Body 0
  set Region = box
  set Box lower corner = $lower
  set Box upper corner = $upper
  set Particles per cell per direction = 2
  set Density = $density
  set Initial velocity = 0.1 * sin(3.14 * x); 0; 0$heat$material
end
subsection Output
  set Write particles = false
  set Write grid = false
  set Progress = false
  set Overwrite = true
end
PRM
  [ "$variant" = heat ] && printf 'subsection Heat conduction\n  set Enabled = true\nend\n' >> case$dim$variant.prm
  if [ "$variant" = contact ]; then
    # the same block as two bodies meeting at x = 0.5, a velocity field
    # each, frictionless contact
    if [ "$dim" = 2 ]; then lower="0.5, 0.25"; upper="0.75, 0.75"; else lower="0.5, 0.25, 0.25"; upper="0.75, 0.75, 0.75"; fi
    cat >> case$dim$variant.prm <<PRM
subsection Contact
  set Model = frictionless
end
subsection Bodies
  set Number of bodies = 2
end
subsection Body 1
  set Region = box
  set Box lower corner = $lower
  set Box upper corner = $upper
  set Particles per cell per direction = 2
  set Density = 1
  set Initial velocity = 0.1 * sin(3.14 * x); 0; 0
end
PRM
  fi
  return 0
}
count() {  # executable dim variant
  rm -f cg.out
  valgrind --tool=callgrind --callgrind-out-file=cg.out \
    "--toggle-collect=dcmpm::Simulator<$2>::advance()" "$1" case$2$3.prm \
    > /dev/null 2>&1
  callgrind_annotate cg.out 2>/dev/null | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,
}
profile() {  # executable label
  rm -f cg.out
  valgrind --tool=callgrind --callgrind-out-file=cg.out \
    "--toggle-collect=dcmpm::Simulator<2>::advance()" "$1" case2elastic.prm \
    > /dev/null 2>&1
  echo "$2: the $TOP functions with the most instructions of their own (2D, 10 steps)"
  # the function summary of callgrind_annotate, summed by function name
  cat > aggregate.py <<'PY'
import re, sys, collections
top = int(sys.argv[1]); total = 0; cost = collections.Counter(); section = False
for line in sys.stdin:
    m = re.match(r"^ *([0-9,]+) .*PROGRAM TOTALS", line)
    if m:
        total = int(m.group(1).replace(",", "")); continue
    if "file:function" in line:
        section = True; continue
    if section and line.startswith("-- "):
        break
    m = re.match(r"^ *([0-9,]+) \([ 0-9.]+%\)  [^:]*:(.*)$", line)
    if section and m:
        name = re.sub(r"\(.*", "", m.group(2))
        cost[name] += int(m.group(1).replace(",", ""))
for name, c in cost.most_common(top):
    print("  %11d  %5.1f %%  %s" % (c, 100.0 * c / total, name[:110]))
print("  %11d  total" % total)
PY
  callgrind_annotate cg.out 2>/dev/null | python3 aggregate.py "$TOP"
}
for variant in $CASES; do
  for dim in 2 3; do
    cells=100
    [ $dim = 3 ] && cells=24
    write_case $dim $cells "$variant"
    a=$(count "$old" $dim "$variant")
    b=$(count "$new" $dim "$variant")
    python3 -c "import sys; a, b = int(sys.argv[1]), int(sys.argv[2]); print('%dD %-8s advance(), 10 steps: old %.4g, new %.4g instructions; new / old = %.4f' % (int(sys.argv[3]), sys.argv[4], a, b, b / a))" "$a" "$b" "$dim" "$variant"
  done
done
if [ -n "${TOP:-}" ]; then
  profile "$old" old
  profile "$new" new
fi
