#!/bin/bash
# ctest runs/bad_input_messages: the harness's expect=run tests only check
# that each tests/runs/bad_*.prm fails; this checks why. For each one,
# dcmpm must exit with code 2, print exactly one line on stderr that
# contains the message of bad_NAME.expect=run.output (the text between
# "... " and " ..."), and leave no history.csv or .pvd behind.
#   check_bad_input.sh DCMPM TESTS_RUNS_DIR
set -u
dcmpm=$1
dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
source "$dir/../lib.sh"
for prm in "$dir"/bad_*.prm; do
  name=$(basename "$prm" .prm)
  expected=$(sed -n 's/^dcmpm: error: \.\.\. \(.*\) \.\.\.$/\1/p' \
    "$dir/$name.expect=run.output")
  check_error "$name" 2 "$(fixed_string "$expected")" "$dcmpm" "$prm"
done
exit $failures
