#!/bin/bash
# Runs every verification case of doc/verification.md at full size with the
# Release build, then regenerates its tables, its figures and the page.
#
#   doc/verification/run_all.sh [BUILD_DIR]
#
# BUILD_DIR defaults to build-release (configured and built if missing).
# Results go to doc/verification/results/ (not committed); the figures to
# doc/verification/figures/. Needs Debian's python3-matplotlib. About six
# minutes on two cores.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-release}
if [ ! -x "$build/dcmpm" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDCMPM_BUILD_BENCH=OFF
  cmake --build "$build" -j2
fi
dcmpm=$build/dcmpm
python=/usr/bin/python3
[ -x $python ] || python=python3
out=$here/results
rm -rf "$out"
mkdir -p "$out"
prm=$root/prm
no_vtu=(--set "Output/Write particles=false" --set "Output/Write grid=false")

# run NAME FILE.prm [--set ...]: one run into results/NAME, its screen
# output in NAME.log and its exit code in NAME.status (unstable runs exit 3
# on purpose in some cases).
run() {
  local name=$1 file=$2
  shift 2
  local status=0
  "$dcmpm" "$file" --set "Output/Directory=$out/$name" "$@" \
    > "$out/$name.log" 2>&1 || status=$?
  echo $status > "$out/$name.status"
  printf '  %-28s exit %s\n' "$name" "$status"
}

# stable NAME FILE.prm [--set ...]: the stable-step finder.
stable() {
  local name=$1 file=$2
  shift 2
  "$dcmpm" --find-stable-step "$file" \
    --set "Output/Directory=$out/$name" "$@" > "$out/$name.txt" 2>&1
  printf '  %-28s %s\n' "$name" "$(tail -1 "$out/$name.txt")"
}

echo "1. Paper Example 1 (four particles translating)"
run example_1 "$prm/paper_example_1.prm" "${no_vtu[@]}" \
  --set "Output/Write particle table=true"

echo "2. Paper Example 2 (vibrating bar)"
run bar_dca "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}"
run bar_none_3.0e-9 "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}" \
  --set "Algorithm/Small mass algorithm=none" --set "Simulation/Time step=3.0e-9"
run bar_none_3.2e-9 "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}" \
  --set "Algorithm/Small mass algorithm=none" --set "Simulation/Time step=3.2e-9"
run bar_none_3.2e-9_long "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}" \
  --set "Algorithm/Small mass algorithm=none" --set "Simulation/Time step=3.2e-9" \
  --set "Simulation/End time=4e-4" --set "Output/History interval=100"
stable bar_stable_step "$prm/vibrating_bar_1d.prm"

echo "3. Paper Example 4 (thin spherical shell, axisymmetric)"
for dt in 1e-8 1e-9; do
  run shell_dca_$dt "$prm/paper_example_4_shell.prm" "${no_vtu[@]}" \
    --set "Simulation/Time step=$dt"
  run shell_none_$dt "$prm/paper_example_4_shell.prm" "${no_vtu[@]}" \
    --set "Simulation/Time step=$dt" --set "Algorithm/Small mass algorithm=none"
done

echo "4. Paper Example 5 (radial vibration of a disk)"
run disk_dca "$prm/paper_example_5_disk.prm" "${no_vtu[@]}"
run disk_none "$prm/paper_example_5_disk.prm" "${no_vtu[@]}" \
  --set "Algorithm/Small mass algorithm=none"

echo "5. Two colliding disks"
run two_disks "$prm/two_disks_collision.prm" "${no_vtu[@]}" \
  --set "Output/Write particle table=true"
run two_disks_none "$prm/two_disks_collision.prm" "${no_vtu[@]}" \
  --set "Algorithm/Small mass algorithm=none"

echo "6. Largest stable step against the small-node distance delta"
for ratio in 0.5 0.2 0.1 0.05 0.02 0.01 0.005 0.002 0.001; do
  $python "$here/time_scale_block.py" $ratio "$out/time_scale_$ratio.particles"
  stable time_scale_$ratio "$prm/small_mass_time_scale.prm" \
    --set "Body 0/Particle file=$out/time_scale_$ratio.particles"
  stable time_scale_auto_$ratio "$prm/small_mass_time_scale.prm" \
    --set "Body 0/Particle file=$out/time_scale_$ratio.particles" \
    --set "Algorithm/Small mass threshold=auto" \
    --set "Stable step finder/Compare small mass algorithms=false"
done

echo "7. The automatic threshold against alpha = 0.04"
auto=(--set "Algorithm/Small mass threshold=auto")
run bar_auto "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}" "${auto[@]}"
run disk_auto "$prm/paper_example_5_disk.prm" "${no_vtu[@]}" "${auto[@]}"
for threshold in auto 0.04; do
  run taylor_coarse_$threshold "$prm/taylor_impact_copper.prm" "${no_vtu[@]}" \
    --set "Mesh/Subdivisions=24, 84" --set "Output/Write particle table=false" \
    --set "Algorithm/Small mass threshold=$threshold"
done
cfl=(--set "Simulation/Time step mode=cfl" --set "Simulation/CFL number=0.5")
for s in 0.001 0.02 0.1 0.25; do
  # The paper's bar with every particle moved so that the last one sits s
  # of a cell past the node x = 0.5.
  $python -c "import sys; s = float(sys.argv[1]); print('\n'.join(
    '%.17g' % ((s + n / 2) * 0.0125) for n in range(81)))" $s \
    > "$out/bar_shift_$s.particles"
  for threshold in auto 0.04; do
    run bar_shift_${s}_$threshold "$prm/vibrating_bar_1d.prm" "${no_vtu[@]}" \
      "${cfl[@]}" --set "Body 0/Particle file=$out/bar_shift_$s.particles" \
      --set "Algorithm/Small mass threshold=$threshold"
  done
done

echo "8. Largest stable conduction step against delta"
for ratio in 0.25 0.1 0.05 0.02 0.01 0.005 0.002 0.001; do
  $python -c "import sys; d = float(sys.argv[1]); print('\n'.join(
    '%.17g' % ((d + n / 2) / 16) for n in range(17)))" $ratio \
    > "$out/heat_bar_$ratio.particles"
  stable heat_time_scale_$ratio "$prm/heat_small_capacity.prm" \
    --set "Body 0/Particle file=$out/heat_bar_$ratio.particles"
  # The same with the gradient carried by the particles and updated from
  # the updated node temperatures (the analogue of the stress update).
  stable heat_updated_$ratio "$prm/heat_small_capacity.prm" \
    --set "Body 0/Particle file=$out/heat_bar_$ratio.particles" \
    --set "Heat conduction/Temperature gradient=updated"
done

echo "Report"
$python "$here/report.py" "$out" "$here/figures" "$root/doc/verification.md"
