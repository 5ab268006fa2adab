#!/bin/bash
# The speed of two dcmpm builds side by side: OLD_BENCH and NEW_BENCH (two
# dcmpm_bench executables, e.g. the previous main's and this one's, both
# Release) run `dcmpm_bench 2d 3d plastic` in turns, ROUNDS times each
# (default 3), in one run of this script, so that the machine's drift (30-40 %
# within minutes on a shared machine) falls on both alike. Prints, for the
# 2D and 3D Cartesian problems, the elastic step with the DCA ('auto'), with
# heat conduction and with two contact fields, and the J2 + Johnson-Cook
# step, the median particle-steps per second of each build and their ratio
# new / old (1.00: the same speed; above 1: the new build is faster).
#
#   bench/compare_speed.sh OLD_BENCH NEW_BENCH [ROUNDS]
#
# OLD_BENCH may be an executable of another checkout: run it with
# OLD_LD_LIBRARY_PATH set to the directory of its libdcmpm_lib.so (default:
# the executable's directory). For instruction counts, which do not drift,
# see bench/compare_instructions.sh.
set -eu
old=$(readlink -f "$1")
new=$(readlink -f "$2")
rounds=${3:-3}
old_lib=${OLD_LD_LIBRARY_PATH:-$(dirname "$old")}
new_lib=${NEW_LD_LIBRARY_PATH:-$(dirname "$new")}
for exe in "$old" "$new"; do
  [ -x "$exe" ] || { echo "compare_speed.sh: $exe is not an executable" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for r in $(seq "$rounds"); do
  for build in old new; do
    exe=$old lib=$old_lib
    [ "$build" = new ] && exe=$new lib=$new_lib
    (cd "$work" && LD_LIBRARY_PATH="$lib" "$exe" 2d 3d plastic) > "$work/$build-$r.txt"
  done
done
python3 - "$work" "$rounds" <<'PY'
import re, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
cases = [("dcmpm (DCA on, auto)", "elastic, DCA (auto)"),
         ("dcmpm (DCA, conduction)", "with heat conduction"),
         ("dcmpm (DCA, contact)", "with two contact fields"),
         ("J2 + Johnson-Cook", "J2 + Johnson-Cook")]
def rates(path):
    found, problem = {}, None
    for line in open(path):
        m = re.match(r"^(2D|3D) Cartesian", line)
        if m:
            problem = m.group(1)
        for key, label in cases:
            if line.strip().startswith(key):
                value = float(re.search(r"([0-9.]+e[+-][0-9]+) particle-steps/s", line).group(1))
                found[(problem, label)] = value
    return found
runs = {b: [rates("%s/%s-%d.txt" % (work, b, r)) for r in range(1, rounds + 1)] for b in ("old", "new")}
print("median particle-steps/s of %d runs each, alternated" % rounds)
print("%-3s %-26s %12s %12s %9s" % ("", "case", "old", "new", "new/old"))
for problem in ("2D", "3D"):
    for _, label in cases:
        key = (problem, label)
        o = [x[key] for x in runs["old"] if key in x]
        n = [x[key] for x in runs["new"] if key in x]
        if o and n:
            mo, mn = statistics.median(o), statistics.median(n)
            print("%-3s %-26s %12.4g %12.4g %9.3f" % (problem, label, mo, mn, mn / mo))
PY
