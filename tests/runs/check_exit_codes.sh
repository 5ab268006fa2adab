#!/bin/bash
# ctest runs/exit_codes: every exit code of dcmpm (doc/user_guide.md, "Exit
# codes", and `dcmpm --help`) from a run that takes that path, each with
# its one line on stderr:
#   0 success; 2 bad input; 3 unstable (a blow-up; the same code for a
#   collapse: tests/contact/example_3_collapse); 4 out of memory (under ulimit -v); 5 a
#   particle left the mesh; 6 a consistent-mass CG solve did not converge;
#   143 SIGTERM (also raised by the run itself, --stop-after-steps) and 130
#   SIGINT, each after writing a checkpoint.
#   check_exit_codes.sh DCMPM SOURCE_DIR
set -u
dcmpm=$1
source_dir=$2
bar=$source_dir/prm/vibrating_bar_1d.prm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
source "$source_dir/tests/lib.sh"

# expect LABEL CODE PATTERN COMMAND...: COMMAND exits with CODE and the
# last line of its stderr matches PATTERN (grep -E); an empty PATTERN:
# nothing on stderr. (A run that stops in its time loop may have said
# something before its last line, e.g. particles it removed: not
# check_error's one line.)
expect() {
  local label=$1 code=$2 pattern=$3
  shift 3
  local status=0
  "$@" > out.txt 2> err.txt || status=$?
  if [ "$status" = "$code" ] && { if [ -z "$pattern" ]; then [ ! -s err.txt ];
     else tail -n 1 err.txt | grep -qE -- "$pattern"; fi; }; then
    echo "exit $code, $label: yes"
  else
    echo "exit $code, $label: no (exit $status)"
    cat err.txt
    failures=$((failures + 1))
  fi
  rm -rf results
}

quiet=(--set "Output/Progress=false" --set "Output/Directory=results")

expect "a short run" 0 "" \
  "$dcmpm" "$bar" "${quiet[@]}" --set "Simulation/Maximum number of steps=5"

expect "a misspelt entry" 2 "^dcmpm: error: --set 'Simulation/End tme=1': .*entry <End tme>" \
  "$dcmpm" "$bar" "${quiet[@]}" --set "Simulation/End tme=1"

expect "a blow-up without the distribution coefficients" 3 \
  "^dcmpm: unstable: Unstable at step [0-9]+ .*total energy grew from" \
  "$dcmpm" "$bar" "${quiet[@]}" --set "Algorithm/Small mass algorithm=none" \
  --set "Simulation/Time step mode=fixed" --set "Simulation/Time step=3e-8"

mesh_case() {
  cat << PRM
set Dimension = 3
subsection Mesh
  set Subdivisions = 100
end
subsection Simulation
  set End time = 0.01
  set Time step = 0.005
end
subsection Body 0
  set Region = box
  set Box lower corner = 0, 0, 0
  set Box upper corner = 1, 1, 1
  set Density = 1
end
PRM
}
mesh_case > mesh.prm
expect "out of memory (a 100^3 mesh under 1.2 GB)" 4 \
  "^dcmpm: error: out of memory while building the mesh and the bodies" \
  bash -c "ulimit -v 1200000; exec '$dcmpm' mesh.prm"

expect "a particle left the mesh" 5 \
  "^dcmpm: error: A particle [0-9]+ \(body 0\) left the mesh at step" \
  "$dcmpm" "$bar" "${quiet[@]}" --set "Body 0/Initial velocity=1e5" \
  --set "Boundary conditions/Velocity conditions="

expect "a consistent-mass CG solve that does not converge" 6 \
  "^dcmpm: solver failure: The consistent-mass CG solve .* did not converge" \
  "$dcmpm" "$bar" "${quiet[@]}" --set "Algorithm/Mass matrix=consistent" \
  --set "Consistent mass/Maximum CG iterations=1" --set "Consistent mass/CG tolerance=1e-14"

expect "SIGTERM raised after step 10" 143 \
  "^dcmpm: stopped by SIGTERM after step 10 .*continue with: dcmpm --resume results" \
  "$dcmpm" "$bar" "${quiet[@]}" --stop-after-steps 10

# SIGINT from outside, on a run far longer than the test waits.
status=0
"$dcmpm" "$bar" "${quiet[@]}" --set "Simulation/End time=1" > out.txt 2> err.txt &
pid=$!
while kill -0 $pid 2> /dev/null && [ "$(cat results/history.csv 2> /dev/null | wc -l)" -lt 20 ]; do
  sleep 0.05
done
kill -INT $pid
wait $pid || status=$?
[ "$status" = 130 ] || cat err.txt
verdict "exit 130, SIGINT from outside, with a checkpoint (exit $status)" \
  $([ "$status" = 130 ] && tail -n 1 err.txt | grep -qE "^dcmpm: stopped by SIGINT after step [0-9]+ .*dcmpm --resume results" \
    && [ -f results/checkpoint/manifest.txt ]; echo $?)
exit $failures
