#!/bin/bash
# Instructions executed by Simulator<dim>::advance() (valgrind's callgrind,
# repeatable where wall-clock times on this machine vary by 30-40 %), for
# two dcmpm executables on the same cases: a 2D box of 100 x 100 cells and a
# 3D box of 24^3 cells, the middle half filled with 2^dim particles per
# cell, 10 steps, lumped mass, DCA on; the default material (linear elastic,
# E = 1, nu = 0), so the same file runs on versions with other material
# syntax.
#   bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
# With TOP=N in the environment it also lists, for the 2D case, the N
# functions with the most instructions of their own (the profile of the
# step; inlined code counts for the function it was inlined into).
#   TOP=12 bench/compare_instructions.sh OLD_DCMPM NEW_DCMPM
set -eu
# absolute paths: the cases run in a temporary directory
old=$(readlink -f "$1")
new=$(readlink -f "$2")
for exe in "$old" "$new"; do
  [ -x "$exe" ] || { echo "compare_instructions.sh: $exe is not an executable" >&2; exit 1; }
done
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
  rm -f cg.out
  valgrind --tool=callgrind --callgrind-out-file=cg.out \
    "--toggle-collect=dcmpm::Simulator<$2>::advance()" "$1" case$2.prm \
    > /dev/null 2>&1
  callgrind_annotate cg.out 2>/dev/null | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,
}
profile() {  # executable label
  rm -f cg.out
  valgrind --tool=callgrind --callgrind-out-file=cg.out \
    "--toggle-collect=dcmpm::Simulator<2>::advance()" "$1" case2.prm \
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
write_case 2 100
write_case 3 24
for dim in 2 3; do
  a=$(count "$old" $dim)
  b=$(count "$new" $dim)
  python3 -c "import sys; a, b = int(sys.argv[1]), int(sys.argv[2]); print('%dD advance(), 10 steps: old %.4g, new %.4g instructions; new / old = %.4f' % (int(sys.argv[3]), a, b, b / a))" "$a" "$b" "$dim"
done
if [ -n "${TOP:-}" ]; then
  profile "$old" old
  profile "$new" new
fi
