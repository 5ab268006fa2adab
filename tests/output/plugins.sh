#!/bin/bash
# ctest output/plugins: plugins built out of tree against an installed
# dcmpm and loaded by 'Additional shared libraries'.
#  - `cmake --install` of the build into a fresh prefix; the example
#    plugins of doc/examples/plugin/ (a material model `hookean`, a step
#    plugin `Viscous damping`) configured with find_package(dcmpm) from
#    that prefix and built;
#  - the installed dcmpm runs doc/examples/plugin/damped_block.prm with
#    them: a freely moving block keeps v_0 (1 - c dt)^n, so
#    K_n / K_0 = (1 - c dt)^(2n) (to 1e-12), and K + U - W stays at its
#    initial value (1e-12); run.json lists the library;
#  - `hookean` on the paper's 1D vibrating bar equals dcmpm's own
#    `linear elastic` (in 1D both are sigma' = E eps'), to 1e-12;
#  - a library that does not exist, and a second copy of the library
#    (its names registered twice): exit 2 with one line each.
#   plugins.sh DCMPM_BUILD_DIR SOURCE_DIR PYTHON
set -u
build_dir=$1
source_dir=$2
python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$source_dir/tests/lib.sh"
cd "$work"

cmake --install "$build_dir" --prefix "$work/prefix" > install.log 2>&1
verdict "cmake --install into a fresh prefix" $?
dcmpm=$work/prefix/bin/dcmpm
[ -x "$dcmpm" ] && [ -f "$work/prefix/lib/cmake/dcmpm/dcmpmConfig.cmake" ] \
  && [ -f "$work/prefix/include/dcmpm/material/interface.h" ]
verdict "the prefix holds bin/dcmpm, the headers and the CMake package" $?
cmake -S "$source_dir/doc/examples/plugin" -B plugin-build \
  -Ddcmpm_DIR="$work/prefix/lib/cmake/dcmpm" > configure.log 2>&1 \
  && cmake --build plugin-build -j2 > build.log 2>&1
status=$?
[ $status = 0 ] || tail -20 configure.log build.log
verdict "the example plugins build with find_package(dcmpm)" $status
library=$work/plugin-build/libexample_plugins.so

"$dcmpm" "$source_dir/doc/examples/plugin/damped_block.prm" \
  --set "Additional shared libraries=$library" --set "Output/Directory=$work/damped" > out.txt 2> err.txt
status=$?
[ $status = 0 ] || cat err.txt
verdict "the installed dcmpm runs the plugins' example" $status
"$python" - "$work/damped" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/history.csv")))
k0, e0 = float(rows[0]["kinetic_energy"]), float(rows[0]["total_energy"])
worst_k = worst_e = 0
for r in rows[1:]:
    n = int(r["step"])
    exact = (1 - 2 * 1e-3) ** (2 * n)
    worst_k = max(worst_k, abs(float(r["kinetic_energy"]) / k0 - exact) / exact)
    worst_e = max(worst_e, abs(float(r["total_energy"]) - e0) / e0)
print("K_n / K_0 against (1 - c dt)^(2n): %.2e; K + U - W: %.2e" % (worst_k, worst_e))
sys.exit(0 if worst_k < 1e-12 and worst_e < 1e-12 and int(rows[-1]["step"]) == 500 else 1)
PY
verdict "Viscous damping: K_n / K_0 = (1 - c dt)^(2n) and K + U - W kept (1e-12)" $?
"$python" -c 'import json, sys
run = json.load(open(sys.argv[1] + "/run.json"))["runs"][-1]
sys.exit(0 if run["shared_libraries"] == sys.argv[2] else 1)' "$work/damped" "$(readlink -f "$library")"
verdict "run.json lists the library" $?

bar=$source_dir/prm/vibrating_bar_1d.prm
"$dcmpm" "$bar" --set "Output/Write particle table=true" --set "Output/Directory=$work/bar" > out.txt 2> err.txt \
  && "$dcmpm" "$bar" --set "Additional shared libraries=$library" \
       --set "Body 0/Material=hookean" --set "Body 0/Hookean/Young's modulus=1e11" \
       --set "Output/Write particle table=true" --set "Output/Directory=$work/bar_hookean" > out.txt 2> err.txt
status=$?
[ $status = 0 ] || cat err.txt
verdict "the vibrating bar with linear elastic and with hookean" $status
echo -n "hookean against linear elastic: "
"$python" "$source_dir/tests/checkpoint/compare_runs.py" "$work/bar" "$work/bar_hookean"
verdict "hookean equals linear elastic in 1D (1e-12)" $?

check_error "a library that does not exist" 2 \
  "^dcmpm: error: Additional shared libraries: <no_such_library\.so> does not exist" \
  "$dcmpm" "$bar" --set "Additional shared libraries=no_such_library.so"
cp "$library" "$work/second_copy.so"
check_error "the plugins registered twice" 2 \
  "^dcmpm: error: Additional shared libraries: <.*second_copy\.so>: a second plugin of one kind is named '(Viscous damping|hookean)'" \
  "$dcmpm" "$bar" --set "Additional shared libraries=$library, $work/second_copy.so"
exit $failures
