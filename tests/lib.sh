# The checks the ctest scripts share (sourced, not run). Each prints one
# "LABEL: yes" or "LABEL: no (...)" line and counts failures in $failures;
# a script ends with `exit $failures`.
#
#   source "$source_dir/tests/lib.sh"   # needs $source_dir; compare_runs
#                                       # also $python

failures=0

# verdict TEXT STATUS: "TEXT: yes" when STATUS is 0.
verdict() {
  if [ "$2" = 0 ]; then
    echo "$1: yes"
  else
    echo "$1: no"
    failures=$((failures + 1))
  fi
}

# compare_runs LABEL REFERENCE RUN: the output directories' history.csv
# (every row and column) and last particle tables (by id) agree to 1e-12
# of each column's size (tests/checkpoint/compare_runs.py).
compare_runs() {
  local status=0
  echo -n "$1: "
  "$python" "$source_dir/tests/checkpoint/compare_runs.py" "$2" "$3" || status=$?
  verdict "$1 equals the reference run (1e-12)" $status
}

# forget_end DIR: drop the last history row and the last particle table
# of a copied output directory, so that a resumed run that does not reach
# the end cannot compare equal to the run it was copied from.
forget_end() {
  sed -i '$d' "$1/history.csv"
  local last
  last=$(ls "$1"/particles-*.csv 2> /dev/null | sed 's/.*particles-\([0-9]*\).*/\1/' | sort -n | tail -1)
  [ -n "$last" ] && rm -f "$1"/particles-"$last"*.csv
  return 0
}

# check_error LABEL CODE PATTERN COMMAND...: COMMAND fails with exit code
# CODE, prints exactly one line on stderr, that line matches the extended
# regular expression PATTERN, and leaves no results behind (no
# results/history.csv, no results/*.pvd). Its output is in out.txt and
# err.txt.
check_error() {
  local label=$1 code=$2 pattern=$3
  shift 3
  local status=0
  "$@" > out.txt 2> err.txt || status=$?
  local lines
  lines=$(wc -l < err.txt)
  if [ "$status" = "$code" ] && [ "$lines" = 1 ] && grep -qE -- "$pattern" err.txt \
     && [ ! -e results/history.csv ] && ! ls results/*.pvd > /dev/null 2>&1; then
    echo "$label: yes"
  else
    echo "$label: no (exit $status, expected $code; $lines lines, expected /$pattern/)"
    cat err.txt
    failures=$((failures + 1))
  fi
  rm -rf results
}

# fixed_string TEXT: TEXT as an extended regular expression that matches
# itself only (for check_error with a literal message).
fixed_string() {
  printf '%s' "$1" | sed -e 's/[][\.*^$+?(){}|/]/\\&/g'
}
