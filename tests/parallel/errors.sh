#!/bin/bash
# Errors under MPI (ctest parallel/errors): on 2 processes, a misspelt
# entry, a blow-up and a particle leaving the mesh must each be reported
# once (one "dcmpm:" line on stderr), end every process with the right exit
# code (2, 3, 5) and never hang (each run has 120 s).
#   errors.sh DCMPM SOURCE_DIR
set -u
dcmpm=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
source "$(dirname "$0")/../lib.sh"

check() { # name expected-exit mpirun-arguments...
  local name=$1 expected=$2
  shift 2
  local status=0
  timeout 120 mpirun -np 2 "$@" > out.txt 2> err.txt || status=$?
  local lines
  lines=$(grep -c '^dcmpm: ' err.txt)
  if [ "$status" = "$expected" ] && [ "$lines" = 1 ]; then
    echo "$name: exit $status, one message: yes"
  else
    echo "$name: exit $status (expected $expected), $lines message lines: no"
    cat err.txt
    failures=$((failures + 1))
  fi
}

printf 'set Dimension = 2\nsubsection Mesh\n  set Subdivisons = 4\nend\n' > typo.prm
check "misspelt entry" 2 "$dcmpm" typo.prm
check "blow-up" 3 "$dcmpm" "$source_dir/prm/paper_example_4_shell.prm" \
  --set "Algorithm/Small mass algorithm=none" --set "Output/Directory=blowup" \
  --set "Output/Write particles=false" --set "Output/Write grid=false"
check "particle leaves the mesh" 5 "$dcmpm" \
  "$source_dir/prm/two_disks_collision.prm" \
  --set "Boundary conditions/Velocity conditions=" \
  --set "Output/Directory=leaving" --set "Output/Progress=false" \
  --set "Output/Write particles=false" --set "Output/Write grid=false"
check "1D on two processes" 2 "$dcmpm" \
  "$source_dir/prm/vibrating_bar_1d.prm"
exit $failures
