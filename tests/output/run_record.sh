#!/bin/bash
# ctest output/run_record: what an output directory records about its run.
#  - parameters.prm and run.json are written; run.json names the command
#    line, the working directory, the version `dcmpm --version` prints, one
#    MPI process, start and end times and the status "finished" with the
#    last step;
#  - a rerun from the recorded parameters.prm, started from another
#    working directory (the case reads a particle file by a relative name:
#    the record's absolute `Input directory` finds it), writes a
#    history.csv equal byte for byte to the first run's;
#  - the progress lines give the step rate and the time left;
#  - `Output/Progress = false` prints nothing on stdout;
#  - a run stopped by --stop-after-steps records "stopped by SIGTERM";
#    resumed, run.json holds both starts, the last one "finished";
#  - a parameters.prm that dcmpm did not write in the output directory is
#    not replaced: exit 2 with one line.
#   run_record.sh DCMPM SOURCE_DIR
set -u
dcmpm=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$source_dir/tests/lib.sh"
case_file=$source_dir/prm/vibrating_bar_1d.prm
short="Simulation/End time=4e-6"
python=/usr/bin/python3

# field DIR KEY [INDEX]: run.json's KEY of run INDEX (default: the last).
field() {
  "$python" -c 'import json, sys
runs = json.load(open(sys.argv[1] + "/run.json"))["runs"]
print(runs[int(sys.argv[3])][sys.argv[2]] if len(sys.argv) > 3 else runs[-1][sys.argv[2]])' "$@"
}

mkdir "$work/first" "$work/elsewhere"
cd "$work/first"
"$dcmpm" "$case_file" --set "$short" --set "Output/Directory=$work/a" > out.txt
verdict "the run succeeds" $?
[ "$(grep -c '^step .* steps/s  left ~[0-9.]* s$' out.txt)" -ge 8 ]
verdict "progress lines with the step rate and the time left" $?
[ -s "$work/a/parameters.prm" ] && [ -s "$work/a/run.json" ]
verdict "parameters.prm and run.json are written" $?
[ "$(field "$work/a" status)" = finished ] && [ "$(field "$work/a" last_step)" = 134 ]
verdict "run.json: finished after step 134 (4e-6 / 3e-8)" $?
version=$("$dcmpm" --version)
[ "$version" = "dcmpm $(field "$work/a" dcmpm_version) (git $(field "$work/a" dcmpm_git_revision)), deal.II $(field "$work/a" deal_ii_version)" ]
verdict "run.json: the version of 'dcmpm --version' ($version)" $?
[ "$(field "$work/a" mpi_processes)" = 1 ] && [ "$(field "$work/a" working_directory)" = "$work/first" ] \
  && [ -n "$(field "$work/a" start_time)" ] && [ -n "$(field "$work/a" end_time)" ]
verdict "run.json: 1 process, the working directory, start and end times" $?
case "$(field "$work/a" command_line)" in
  "dcmpm $case_file --set '$short' --set Output/Directory=$work/a") status=0 ;;
  *) status=1 ;;
esac
verdict "run.json: the command line ($(field "$work/a" command_line))" $status
grep -q "^set Input directory *= $source_dir/prm" "$work/a/parameters.prm"
verdict "parameters.prm: the absolute input directory" $?

cd "$work/elsewhere"
"$dcmpm" "$work/a/parameters.prm" --set "Output/Directory=$work/b" > out.txt
verdict "a rerun from parameters.prm in another directory succeeds" $?
cmp -s "$work/a/history.csv" "$work/b/history.csv"
verdict "its history.csv equals the first run's, byte for byte" $?

"$dcmpm" "$case_file" --set "$short" --set "Output/Directory=$work/quiet" \
  --set "Output/Progress=false" > out.txt 2> err.txt
[ $? = 0 ] && [ ! -s out.txt ] && [ ! -s err.txt ]
verdict "Output/Progress = false: nothing printed" $?

status=0
"$dcmpm" "$case_file" --set "$short" --set "Output/Directory=$work/c" \
  --stop-after-steps 50 > out.txt 2> err.txt || status=$?
[ $status = 143 ] && [ "$(field "$work/c" status 0)" != finished ] \
  && field "$work/c" status 0 | grep -q "stopped by SIGTERM after step 50"
verdict "a run stopped after step 50: recorded as stopped" $?
"$dcmpm" --resume "$work/c" > out.txt 2> err.txt
[ $? = 0 ] && [ "$(field "$work/c" status 1)" = finished ] \
  && [ "$(field "$work/c" last_step 0)" = 50 ] && [ "$(field "$work/c" last_step 1)" = 134 ]
verdict "resumed: run.json holds both starts (steps 50 and 134)" $?
cmp -s "$work/a/history.csv" "$work/c/history.csv"
verdict "the resumed run's history.csv equals the uninterrupted run's" $?

mkdir "$work/own"
printf 'set Dimension = 1\n' > "$work/own/parameters.prm"
check_error "a parameters.prm of the user's in the output directory: refused" 2 \
  "holds a parameters\.prm that dcmpm did not write" \
  "$dcmpm" "$case_file" --set "$short" --set "Output/Directory=$work/own"
grep -q "^set Dimension = 1$" "$work/own/parameters.prm"
verdict "... and left as it was" $?
exit $failures
