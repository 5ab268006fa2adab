#!/bin/bash
# Strong scaling on this machine: bench/strong_scaling_2d.prm (518 400
# particles, 60 steps, Release build) on 1 and 2 MPI processes, three runs
# each (the machine is noisy: the best run counts). Prints the time-loop
# wall time, particle-steps per second and per core, and the speed-up.
#   bench/strong_scaling.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build-release}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# The time loop's wall time ("Finished 60 steps ... in T s") of the best
# of three runs.
best_time() { # np interval
  local best=1e30 t
  for run in 1 2 3; do
    mpirun -np $1 --bind-to core "$build/dcmpm" "$here/strong_scaling_2d.prm" \
      --set "Output/Directory=$out/run" --overwrite \
      --set "Parallel/Load balancing interval=$2" > "$out/log" 2>&1
    t=$(sed -n 's/^Finished .* in \([0-9.e+-]*\) s:.*/\1/p' "$out/log")
    best=$(python3 -c "print(min($best, $t))")
  done
  echo $best
}
t1=$(best_time 1 0)
t2_cells=$(best_time 2 0)
t2_particles=$(best_time 2 100000)
python3 - $t1 $t2_cells $t2_particles $((518400 * 60)) <<'PY'
import sys
t1, tc, tp, n = map(float, sys.argv[1:])
print("| processes | partition | time loop (s) | particle-steps/s | per core | speed-up |")
print("|---|---|---|---|---|---|")
print("| 1 | - | %.2f | %.3g | %.3g | 1.00 |" % (t1, n / t1, n / t1))
for name, t in (("p4est by cells", tc), ("balanced by particles", tp)):
    print("| 2 | %s | %.2f | %.3g | %.3g | %.2f |" % (name, t, n / t, n / t / 2, t1 / t))
PY
