#!/bin/bash
# ctest runs/input_paths: what dcmpm is given instead of a parameter file.
# Each case must exit with code 2, print one line on stderr that names the
# cause, and write no results directory:
#  - a directory (`dcmpm prm`), also with --find-stable-step;
#  - a path that does not exist;
#  - an empty file, and a file with only comments and blank lines (it sets
#    no entry: the message points to --print-parameters);
#  - --resume with a directory that does not exist, and with a file.
#   check_input_paths.sh DCMPM
set -u
dcmpm=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir case_directory
: > empty.prm
printf '# only a comment\n\n   # and another\n' > comments.prm
echo "set Dimension = 2" > not_a_checkpoint.txt
source "$(dirname "$0")/../lib.sh"
check() { # label expected-message command...: exit 2, that one line
  local label=$1 expected=$2
  shift 2
  check_error "$label" 2 "$(fixed_string "$expected")" "$@"
}

check "a directory" "<case_directory> is a directory, not a parameter file." \
  "$dcmpm" case_directory
check "a directory with --find-stable-step" "<case_directory> is a directory, not a parameter file." \
  "$dcmpm" --find-stable-step case_directory
check "a missing file" "The parameter file <missing.prm> does not exist." \
  "$dcmpm" missing.prm
check "an empty file" "The parameter file <empty.prm> sets no entry; \`dcmpm --print-parameters\`" \
  "$dcmpm" empty.prm
check "a file of comments" "The parameter file <comments.prm> sets no entry" \
  "$dcmpm" comments.prm
check "--resume of a missing directory" "--resume no_such_run: the directory <$work/no_such_run> does not exist." \
  "$dcmpm" --resume no_such_run
check "--resume of a file" "is not a directory" \
  "$dcmpm" --resume not_a_checkpoint.txt
exit $failures
