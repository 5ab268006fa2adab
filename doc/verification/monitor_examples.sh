#!/bin/bash
# Every example in prm/ under the default stability monitor (growth and
# collapse checks, doc/user_guide.md "The stability monitor"): each runs to
# its end time (exit 0). Printed from its history.csv, with E = K + U + W_p
# - W and S the largest K + U + W_p + |W| of the run (the monitor's scale):
# (E - E_0) / S at the end, its lowest and highest value over the run (the
# monitor stops below -1 and above 0.2), the lowest U / S (it stops below
# -1); then the paper's Example 3 at 1.5 km/s without the DCA at the
# CFL-0.5 step, which the monitor must stop (exit 3).
#   doc/verification/monitor_examples.sh [BUILD_DIR]   (default build-release)
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
dcmpm=${1:-$root/build-release}/dcmpm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
quiet=(--set "Output/Write grid=false" --set "Output/Write particles=false"
  --set "Output/Write particle table=false" --set "Output/Progress=false")
printf '| case | exit | (E - E_0) / S at the end | lowest | highest | lowest U / S |\n'
printf '|---|---|---|---|---|---|\n'
# case NAME EXPECTED-EXIT PRM ARGUMENTS...
case_run() {
  local name=$1 expected=$2 prm=$3
  shift 3
  local status=0
  (cd "$(dirname "$prm")" && "$dcmpm" "$prm" "${quiet[@]}" --set "Output/Directory=$work/$name" "$@") \
    > "$work/$name.out" 2> "$work/$name.err" || status=$?
  local measures
  measures=$(/usr/bin/python3 - "$work/$name/history.csv" << 'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def f(r, key): return float(r.get(key) or 0)
# The monitor's scale S: the largest K + U + W_p + |W| so far (U, W_p
# counted where positive), over the whole run.
scale = max(f(r, "kinetic_energy") + max(f(r, "strain_energy"), 0)
            + max(f(r, "plastic_work"), 0) + abs(f(r, "external_work"))
            for r in rows)
scale = max(scale, 1e-300)
e0 = f(rows[0], "total_energy")
changes = [(f(r, "total_energy") - e0) / scale for r in rows]
low = min(f(r, "strain_energy") for r in rows) / scale
print("%.3g | %.3g | %.3g | %.3g" % (changes[-1], min(changes), max(changes), low))
PY
)
  printf '| %s | %s | %s |\n' "$name" "$status" "$measures"
  if [ "$status" != "$expected" ]; then
    failures=$((failures + 1))
    tail -n 1 "$work/$name.err"
  fi
}
for prm in "$root"/prm/*.prm; do
  case_run "$(basename "$prm" .prm)" 0 "$prm"
done
case_run paper_example_3_rod_1500_without_dca 3 "$root/prm/paper_example_3_rod.prm" \
  --set "Body 0/Initial velocity=0; -1500" --set "Algorithm/Small mass algorithm=none"
tail -n 1 "$work/paper_example_3_rod_1500_without_dca.err"
exit $failures
