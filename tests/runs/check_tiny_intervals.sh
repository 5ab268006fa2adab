#!/bin/bash
# ctest runs/tiny_intervals: no schedule of "the next time" can loop for
# ever. Every interval a user can give is tried at 1e-300 (below the
# floating-point resolution of any t), each run under a watchdog
# (timeout 60 s; each takes about a second):
#  - Output/Output interval on the paper's bar, 5 steps: exit 0 and one
#    snapshot per step at most (6 entries in particles.pvd: steps 0 to 5);
#  - the same on a run with a gas phase (prm/gas_drag_slug_1d.prm);
#  - Checkpoint/Interval (minutes): a checkpoint after every step, exit 0;
#  - Simulation/End time (the progress lines come every tenth of it);
#  - Stable step finder/Relative tolerance: refused (exit 2, one line);
#  - Output/History interval = 0 (a count of steps): refused likewise.
#   check_tiny_intervals.sh DCMPM SOURCE_DIR
set -u
dcmpm=$1
source_dir=$2
bar=$source_dir/prm/vibrating_bar_1d.prm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
source "$source_dir/tests/lib.sh"
# run LABEL EXPECTED-EXIT PRM ARGUMENTS...: under the watchdog
run() {
  local label=$1 code=$2
  shift 2
  local status=0
  rm -rf results
  timeout 60 "$dcmpm" "$@" --set "Output/Directory=results" --set "Output/Progress=false" \
    > out.txt 2> err.txt || status=$?
  [ "$status" = 124 ] && echo "$label: still running after 60 s"
  [ "$status" != 0 ] && cat err.txt
  verdict "$label: exit $code" $([ "$status" = "$code" ]; echo $?)
}
snapshots() { grep -c "<DataSet" results/particles.pvd 2> /dev/null || echo 0; }

run "Output interval = 1e-300, 5 steps" 0 "$bar" --set "Output/Output interval=1e-300" \
  --set "Simulation/Maximum number of steps=5"
verdict "  a snapshot per step, no more ($(snapshots) of 6)" $([ "$(snapshots)" = 6 ]; echo $?)

run "Output interval = 1e-300 with a gas phase, 3 steps" 0 "$source_dir/prm/gas_drag_slug_1d.prm" \
  --set "Output/Output interval=1e-300" --set "Simulation/Maximum number of steps=3"
verdict "  a snapshot per step, no more ($(snapshots) of 4)" $([ "$(snapshots)" = 4 ]; echo $?)

run "Checkpoint interval of 1e-300 minutes, 5 steps" 0 "$bar" \
  --set "Checkpoint/Interval (minutes)=1e-300" --set "Simulation/Maximum number of steps=5"
verdict "  the last checkpoint is of step 4" \
  $([ "$(sed -n 's/^step //p' results/checkpoint/manifest.txt 2> /dev/null)" = 4 ]; echo $?)

run "End time = 1e-300 (progress every tenth of it)" 0 "$bar" --set "Simulation/End time=1e-300" \
  --set "Output/Progress=true"

rm -rf results # (check_error asks that a refused run leaves no results)
check_error "Stable step finder/Relative tolerance = 1e-300 refused in one line (exit 2)" 2 \
  "Relative tolerance=1e-300': The string <1e-300> does not match" \
  timeout 60 "$dcmpm" --find-stable-step "$bar" --set "Stable step finder/Relative tolerance=1e-300"
check_error "Output/History interval = 0 refused in one line (exit 2)" 2 \
  "History interval=0': The string <0> does not match" \
  timeout 60 "$dcmpm" "$bar" --set "Output/History interval=0"
exit $failures
