#!/bin/bash
# ctest checkpoint/restart: a run stopped by SIGTERM and resumed from its
# checkpoint ends in the same state as the run that was never stopped.
# For each pair, compare_runs.py checks history.csv (every row, every
# column) and the last snapshot's particle table (positions, velocities,
# stresses, ... of every particle, by id) to 1e-12 of each column's size.
#  1. serial: SIGTERM after step 250 of 1000 (raised by the run itself,
#     --stop-after-steps, so that the test does not depend on the build's
#     speed) -> exit 143, one message naming the checkpoint; `dcmpm
#     --resume DIR` -> the uninterrupted run; SIGINT (Ctrl-C) and SIGTERM
#     sent from outside to a long run -> exit 130 and 143 with a
#     checkpoint that resumes;
#     resumed from a copy on 2 processes (the serial mesh's cell records
#     read into p4est's mesh) -> the uninterrupted serial run;
#  2. 2 processes: SIGTERM after step 250 on every process; resumed on 2 and, from copies, on 3
#     and on 1 process (p4est's save read into p4est's mesh, also on one
#     process) -> the uninterrupted 2-process run;
#  3. the newest checkpoint truncated on disk: --resume refuses it (exit 2,
#     one line that names the damaged file and the intact previous one);
#     resuming from checkpoint-previous -> the uninterrupted run;
#  4. 1D (own mesh format): resumed through 'Checkpoint/Resume from' in
#     the parameter file from checkpoint-previous -> the uninterrupted run;
#  5. J2 plasticity (the coarse Taylor impact, axisymmetric, its first
#     20 us): resumed from checkpoint-previous on 1 and on 2 processes ->
#     the uninterrupted run, plastic strain, temperature and plastic work of
#     every particle included;
#  6. heat conduction on the rotating disk (a hot half conducting while it
#     turns): resumed from checkpoint-previous -> the uninterrupted run,
#     total heat, supplied heat and every particle temperature included;
#  7. APIC on the rotating disk: resumed from checkpoint-previous on 2
#     processes -> the uninterrupted serial run (the affine velocities are
#     read from the checkpoint);
#  8. quadratic B-splines and uGIMP on the rotating disk (its mesh
#     unmapped: a uniform box): resumed from checkpoint-previous, the
#     B-splines on 2 processes -> the uninterrupted serial run (the
#     functions keep no state; GIMP's domain comes from v_p / det F_p).
#   restart.sh DCMPM PYTHON SOURCE_DIR
set -u
dcmpm=$1
python=$2
source_dir=$3
here=$source_dir/tests/checkpoint
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cp "$here/rotating_disk.prm" .
source "$source_dir/tests/lib.sh"

# stop_after DIR STEPS COMMAND...: run COMMAND rotating_disk.prm into DIR;
# after step STEPS the run raises SIGTERM itself (--stop-after-steps), so
# where it stops does not depend on the build's speed or the machine's
# load; sets $stopped to its exit status.
signal=TERM
stop_after() {
  local dir=$1 steps=$2
  shift 2
  stopped=0
  "$@" rotating_disk.prm --set "Output/Directory=$dir" --stop-after-steps "$steps" \
    > "$dir.out" 2> "$dir.err" || stopped=$?
}

# interrupt DIR ROWS COMMAND...: a signal from outside: run COMMAND
# rotating_disk.prm with 100 times its end time (a run far longer than the
# polling can miss) into DIR in the background and send it $signal once
# history.csv has ROWS rows; sets $stopped to its exit status.
interrupt() {
  local dir=$1 rows=$2
  shift 2
  "$@" rotating_disk.prm --set "Output/Directory=$dir" --set "Simulation/End time=1000" \
    > "$dir.out" 2> "$dir.err" &
  local pid=$!
  while kill -0 $pid 2> /dev/null; do
    if [ -f "$dir/history.csv" ] && [ "$(wc -l < "$dir/history.csv")" -gt "$rows" ]; then
      kill -$signal $pid
      break
    fi
    sleep 0.05
  done
  stopped=0
  wait $pid || stopped=$?
}

checkpoint_step() { # DIR
  sed -n 's/^step //p' "$1/checkpoint/manifest.txt" 2> /dev/null
}

stopped_halfway() { # DIR [STEPS]: the checkpoint lies between the start and the end
  local step
  step=$(checkpoint_step "$1")
  echo "$1 stopped after step ${step:-none} of ${2:-1000}"
  [ -n "$step" ] && [ "$step" -gt 0 ] && [ "$step" -lt "${2:-1000}" ] \
    && grep -q "stopped by SIG$signal after step $step .*dcmpm --resume $1" "$1.err"
}

# 1. Serial.
"$dcmpm" rotating_disk.prm --set Output/Directory=serial > serial.out 2>&1
verdict "serial reference run" $?
stop_after stopped 250 "$dcmpm"
verdict "serial run stopped by SIGTERM after step 250 with exit 143" $([ "$stopped" = 143 ]; echo $?)
stopped_halfway stopped
verdict "its checkpoint is of step 250" $([ "$(checkpoint_step stopped)" = 250 ]; echo $?)
verdict "it wrote a checkpoint half way and said how to continue" $?
cp -r stopped damaged
cp -r stopped stopped_on2
"$dcmpm" --resume stopped > resumed.out 2>&1
verdict "dcmpm --resume stopped" $?
compare_runs "serial, resumed" serial stopped
# The serial run's mesh is saved as cell records, not by p4est: resumed
# on 2 processes, each takes the records of its cells by CellId.
mpirun -np 2 "$dcmpm" --resume stopped_on2 > resumed_on2.out 2>&1
verdict "serial checkpoint resumed on 2 processes" $?
compare_runs "1 -> 2 processes" serial stopped_on2

# Signals from outside, SIGINT (Ctrl-C) and SIGTERM, on a long run: exit
# code, a checkpoint, the message (where it stops depends on the machine,
# so these runs are not compared); the checkpoint resumes.
for signal in INT TERM; do
  interrupt interrupted_$signal 250 "$dcmpm"
  code=$([ $signal = INT ] && echo 130 || echo 143)
  verdict "serial run stopped by SIG$signal from outside with exit $code" $([ "$stopped" = $code ]; echo $?)
  stopped_halfway interrupted_$signal 100000
  verdict "it wrote a checkpoint and said how to continue" $?
done
signal=TERM
"$dcmpm" --resume interrupted_INT --set "Simulation/End time=$(awk "BEGIN { print 0.01 * ($(checkpoint_step interrupted_INT) + 10) }")" \
  > interrupted_resumed.out 2>&1
verdict "the SIGINT run resumed for 10 more steps" $?

# 2. Two processes, resumed on two, three and one.
mpirun -np 2 "$dcmpm" rotating_disk.prm --set Output/Directory=parallel > parallel.out 2>&1
verdict "2-process reference run" $?
stop_after stopped2 250 mpirun -np 2 "$dcmpm"
stopped_halfway stopped2
verdict "2-process run stopped by SIGTERM half way with a checkpoint" $?
cp -r stopped2 stopped3
cp -r stopped2 stopped1
mpirun -np 2 "$dcmpm" --resume stopped2 > resumed2.out 2>&1
verdict "resumed on 2 processes" $?
compare_runs "2 -> 2 processes" parallel stopped2
mpirun -np 3 "$dcmpm" --resume stopped3 > resumed3.out 2>&1
verdict "resumed on 3 processes" $?
compare_runs "2 -> 3 processes" parallel stopped3
"$dcmpm" --resume stopped1 > resumed1.out 2>&1
verdict "resumed on 1 process" $?
compare_runs "2 -> 1 process" parallel stopped1

# 3. A truncated checkpoint.
file=damaged/checkpoint/mesh
truncate -s $(($(stat -c %s $file) / 2)) $file
status=0
"$dcmpm" --resume damaged > damaged.out 2> damaged.err || status=$?
cat damaged.err
verdict "truncated checkpoint refused with exit 2 and one line naming it" \
  $([ "$status" = 2 ] && [ "$(wc -l < damaged.err)" = 1 ] \
    && grep -q "is damaged: mesh has" damaged.err \
    && grep -q "the previous one is intact: dcmpm --resume .*damaged/checkpoint-previous" damaged.err; echo $?)
"$dcmpm" --resume damaged/checkpoint-previous > previous.out 2>&1
verdict "resumed from checkpoint-previous" $?
compare_runs "resumed from the previous checkpoint" serial damaged

# 4. 1D, through the parameter file.
bar="$source_dir/prm/vibrating_bar_1d.prm"
settings=(--set "Checkpoint/Interval (steps)=200" --set "Output/Write particle table=true"
  --set "Output/Progress=false")
"$dcmpm" "$bar" "${settings[@]}" --set "Output/Directory=$work/bar" > bar.out 2>&1
verdict "1D reference run" $?
cp -r bar bar_resumed
forget_end bar_resumed
"$dcmpm" "$bar" "${settings[@]}" --set "Checkpoint/Resume from=$work/bar_resumed/checkpoint-previous" > bar_resumed.out 2>&1
status=$?
verdict "1D run resumed through 'Checkpoint/Resume from' (step $(sed -n 's/^step //p' bar/checkpoint-previous/manifest.txt))" $status
compare_runs "1D, resumed" bar bar_resumed

# 5. J2 plasticity.
taylor="$source_dir/prm/taylor_impact_copper.prm"
settings=(--set "Mesh/Subdivisions=24, 84" --set "Simulation/End time=2e-5"
  --set "Checkpoint/Interval (steps)=200" --set "Output/Output interval=1e-5"
  --set "Output/Write grid=false" --set "Output/Write particles=false"
  --set "Output/Progress=false")
"$dcmpm" "$taylor" "${settings[@]}" --set "Output/Directory=$work/taylor" > taylor.out 2>&1
verdict "J2 reference run" $?
cp -r taylor taylor_resumed
forget_end taylor_resumed
cp -r taylor taylor_resumed2
forget_end taylor_resumed2
"$dcmpm" "$taylor" "${settings[@]}" --set "Checkpoint/Resume from=$work/taylor_resumed/checkpoint-previous" > taylor_resumed.out 2>&1
status=$?
verdict "J2 run resumed (step $(sed -n 's/^step //p' taylor/checkpoint-previous/manifest.txt))" $status
compare_runs "J2, resumed" taylor taylor_resumed
mpirun -np 2 "$dcmpm" "$taylor" "${settings[@]}" --set "Checkpoint/Resume from=$work/taylor_resumed2/checkpoint-previous" > taylor_resumed2.out 2>&1
verdict "J2 run resumed on 2 processes" $?
compare_runs "J2, resumed on 2 processes" taylor taylor_resumed2

# 6. Heat conduction.
settings=(--set "Heat conduction/Enabled=true" --set "Body 0/Heat/Conductivity=1"
  --set "Body 0/Heat/Initial temperature=x > 0.513 ? 2 : 1"
  --set "Simulation/End time=5" --set "Output/Progress=false")
"$dcmpm" rotating_disk.prm "${settings[@]}" --set "Output/Directory=$work/heat" > heat.out 2>&1
verdict "heat conduction reference run" $?
cp -r heat heat_resumed
forget_end heat_resumed
"$dcmpm" rotating_disk.prm "${settings[@]}" --set "Checkpoint/Resume from=$work/heat_resumed/checkpoint-previous" > heat_resumed.out 2>&1
status=$?
verdict "heat conduction run resumed (step $(sed -n 's/^step //p' heat/checkpoint-previous/manifest.txt))" $status
compare_runs "heat conduction, resumed" heat heat_resumed

# 7. APIC: the affine velocity C_p is a particle field of the checkpoint.
settings=(--set "Algorithm/Velocity transfer=apic" --set "Simulation/End time=5"
  --set "Output/Progress=false")
"$dcmpm" rotating_disk.prm "${settings[@]}" --set "Output/Directory=$work/apic" > apic.out 2>&1
verdict "APIC reference run" $?
cp -r apic apic_resumed
forget_end apic_resumed
mpirun -np 2 "$dcmpm" rotating_disk.prm "${settings[@]}" --set "Checkpoint/Resume from=$work/apic_resumed/checkpoint-previous" > apic_resumed.out 2>&1
status=$?
verdict "APIC run resumed on 2 processes (step $(sed -n 's/^step //p' apic/checkpoint-previous/manifest.txt))" $status
compare_runs "APIC, resumed on 2 processes" apic apic_resumed

# 8. Shape functions: nothing of theirs is in the checkpoint, the node
# lists are rebuilt from the lattice of the mesh that is read back (CPDI's
# from the particles' F, CPDI2's from its corners, particle fields of the
# checkpoint, on the mapped mesh).
for functions in "quadratic b-spline" gimp cpdi cpdi2; do
  name=${functions// /_}
  launcher=()
  processes=1
  if [ "$functions" != gimp ]; then launcher=(mpirun -np 2); processes=2; fi
  settings=(--set "Algorithm/Shape functions=$functions"
    --set "Simulation/End time=5" --set "Output/Progress=false")
  case $functions in cpdi*) ;; *) settings+=(--set "Mesh/Transformation=x; y") ;; esac
  "$dcmpm" rotating_disk.prm "${settings[@]}" --set "Output/Directory=$work/$name" > $name.out 2>&1
  verdict "$functions reference run" $?
  cp -r $name ${name}_resumed
  forget_end ${name}_resumed
  "${launcher[@]}" "$dcmpm" rotating_disk.prm "${settings[@]}" --set "Checkpoint/Resume from=$work/${name}_resumed/checkpoint-previous" > ${name}_resumed.out 2>&1
  status=$?
  verdict "$functions run resumed on $processes process(es) (step $(sed -n 's/^step //p' $name/checkpoint-previous/manifest.txt))" $status
  compare_runs "$functions, resumed" $name ${name}_resumed
done

exit $failures
