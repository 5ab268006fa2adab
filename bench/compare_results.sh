#!/bin/bash
# Byte-for-byte comparison of two dcmpm executables' results: history.csv,
# the particle and grid VTU files (first and last snapshot) and the
# particle tables, for the paper's examples (1, 1 in air, 2, 2 in air, 4,
# 5; 2 and 5 also with the consistent mass matrix), the two Taylor bars,
# the first 20 us of Example 3, the two disks (velocity correction and
# penalty), the incline and the heat plate, each cut to a few hundred
# steps, on 1 process and (the 2D cases) on 2.
#
#   bench/compare_results.sh OLD_DCMPM NEW_DCMPM
#
# A restructuring that leaves the arithmetic alone must print "identical"
# for every case. Where a change reorders a sum on purpose, the script
# prints the largest relative difference of history.csv instead (with the
# column), so that it can be checked against the 1e-13 such a change may
# cost. OLD_DCMPM may be an executable of another checkout: run it with
# LD_LIBRARY_PATH set to the directory of its libdcmpm_lib.so, and, where
# an entry of the parameter files moved since, with OLD_PRM_DIR set to that
# checkout's prm/ directory. A history.csv whose columns are the same
# with the same values in another order (a column group that moved) counts
# as identical and is reported as reordered.
# Exit code: the number of cases that differ.
set -u
old=$(readlink -f "$1")
new=$(readlink -f "$2")
old_lib=${OLD_LD_LIBRARY_PATH:-$(dirname "$old")}
new_lib=${NEW_LD_LIBRARY_PATH:-$(dirname "$new")}
for exe in "$old" "$new"; do
  [ -x "$exe" ] || { echo "compare_results.sh: $exe is not an executable" >&2; exit 2; }
done
prm_dir=$(cd "$(dirname "$0")/../prm" && pwd)
old_prm_dir=$(cd "${OLD_PRM_DIR:-$prm_dir}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

# name  prm file  dimension  overrides (';'-separated S/E=V)
cases=(
  "example_1|paper_example_1.prm|1|Simulation/Maximum number of steps=400"
  "example_1_air|paper_example_1_air.prm|1|Simulation/Maximum number of steps=400"
  "example_2|vibrating_bar_1d.prm|1|Simulation/Maximum number of steps=300"
  "example_2_air|vibrating_bar_1d_air.prm|1|Simulation/Maximum number of steps=300"
  "example_2_consistent|vibrating_bar_1d.prm|1|Simulation/Maximum number of steps=300;Algorithm/Mass matrix=consistent"
  "example_5_consistent|paper_example_5_disk.prm|2|Simulation/Maximum number of steps=150;Algorithm/Mass matrix=consistent"
  "example_4|paper_example_4_shell.prm|2|Simulation/Maximum number of steps=150"
  "example_5|paper_example_5_disk.prm|2|Simulation/Maximum number of steps=150"
  "taylor_bar|taylor_impact_copper.prm|2|Simulation/Maximum number of steps=150"
  "taylor_bar_johnson_cook|taylor_impact_johnson_cook.prm|2|Simulation/Maximum number of steps=150"
  "example_3_20us|paper_example_3_rod.prm|2|Simulation/End time=2e-5"
  "two_disks_correction|contact_two_disks.prm|2|Simulation/Maximum number of steps=150;Contact/Normal contact=velocity correction"
  "two_disks_penalty|contact_two_disks.prm|2|Simulation/Maximum number of steps=150;Contact/Normal contact=penalty"
  "incline|contact_inclined_block.prm|2|Simulation/Maximum number of steps=150"
  "heat_plate|heat_plate_2d.prm|2|Simulation/Maximum number of steps=150"
)

run() {  # exe lib dir np prm overrides prm_dir
  local exe=$1 lib=$2 dir=$3 np=$4 prm=$5 overrides=$6 prms=$7
  local args=(--set "Output/Directory=$dir" --set "Output/Output interval=0"
              --set "Output/Write grid=true" --set "Output/Progress=false")
  local IFS=';'
  for o in $overrides; do args+=(--set "$o"); done
  unset IFS
  (cd "$prms" && LD_LIBRARY_PATH="$lib" mpirun -np "$np" "$exe" "$prm" "${args[@]}" \
     > "$dir.log" 2>&1)
}

# the largest relative difference of two history.csv files, per column
# scaled by the column's largest magnitude
history_difference() {
  python3 - "$1" "$2" <<'PY'
import csv, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
if a[0] != b[0] or len(a) != len(b):
    print("different columns or rows"); sys.exit()
worst, column = 0.0, ""
for j, name in enumerate(a[0]):
    x = [float(r[j]) for r in a[1:]]
    y = [float(r[j]) for r in b[1:]]
    scale = max([abs(v) for v in x] + [1e-300])
    d = max([abs(p - q) for p, q in zip(x, y)] + [0.0]) / scale
    if d > worst:
        worst, column = d, name
print("history.csv differs by %.2e relative (column %s)" % (worst, column))
PY
}

# whether two history.csv files have the same columns with the same values
# (as written), in another order
reordered() {
  python3 - "$1" "$2" <<'PY'
import csv, sys
a = list(csv.reader(open(sys.argv[1])))
b = list(csv.reader(open(sys.argv[2])))
if sorted(a[0]) != sorted(b[0]) or len(a) != len(b):
    sys.exit(1)
columns = lambda rows: {name: [r[j] for r in rows[1:]] for j, name in enumerate(rows[0])}
sys.exit(0 if columns(a) == columns(b) else 1)
PY
}

differing=0
for np in 1 2; do
  for entry in "${cases[@]}"; do
    IFS='|' read -r name prm dim overrides <<< "$entry"
    [ "$np" = 2 ] && [ "$dim" = 1 ] && continue
    label="$name on $np process$([ "$np" = 2 ] && echo es)"
    a="$work/old-$name-$np" b="$work/new-$name-$np"
    run "$old" "$old_lib" "$a" "$np" "$prm" "$overrides" "$old_prm_dir"; sa=$?
    run "$new" "$new_lib" "$b" "$np" "$prm" "$overrides" "$prm_dir"; sb=$?
    if [ "$sa" != 0 ] || [ "$sb" != 0 ]; then
      echo "$label: a run failed (exit $sa / $sb)"; tail -n 3 "$a.log" "$b.log"
      differing=$((differing + 1)); continue
    fi
    files=$(cd "$a" && find . -type f \( -name '*.csv' -o -name '*.vtu' -o -name '*.pvtu' -o -name '*.pvd' \) | sort)
    files_b=$(cd "$b" && find . -type f \( -name '*.csv' -o -name '*.vtu' -o -name '*.pvtu' -o -name '*.pvd' \) | sort)
    if [ "$files" != "$files_b" ]; then
      echo "$label: different files written"; differing=$((differing + 1)); continue
    fi
    same=1 note=""
    # deal.II's VTU writer stamps the wall-clock time into a comment line
    for f in $files; do
      cmp -s <(grep -v '^#This file was generated' "$a/$f") \
             <(grep -v '^#This file was generated' "$b/$f") && continue
      if [ "$(basename "$f")" = history.csv ] && reordered "$a/$f" "$b/$f"; then
        note=", history.csv columns reordered"; continue
      fi
      same=0; break
    done
    if [ "$same" = 1 ]; then
      echo "$label: identical ($(echo "$files" | wc -l) files, $(($(wc -l < "$a/history.csv") - 1)) history rows$note)"
    else
      echo "$label: $f differs; $(history_difference "$a/history.csv" "$b/history.csv")"
      differing=$((differing + 1))
    fi
  done
done
exit $differing
