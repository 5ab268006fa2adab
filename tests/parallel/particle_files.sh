#!/bin/bash
# ctest parallel/particle_files: bodies read from particle files
# (Region = file) on several processes. Process 0 reads the file in chunks
# and broadcasts them; every process keeps the points of its own cells;
# one reduction decides for every point which process keeps it and
# whether any does. Checked:
#  1. prm/small_mass_time_scale.prm (2D, its particle file), 0.05 s, on 2 and
#     3 processes equals the serial run: every row of history.csv and the
#     last particle table, by id (compare_runs.py, 1e-12);
#  2. a spinning 3D block from a file whose top layer of particles lies 1 %
#     of a cell above a cell face, on 2 and 3 processes, equals the serial
#     run (the same comparison);
#  3. the same file with one point outside the mesh: on 1, 2 and 3
#     processes every process stops with exit 2 and the same one line
#     naming the particle (no hang: the test has a time limit);
#  4. a point whose volume is missing (no column, no 'Particle volume'),
#     which only the process holding its cell used to check: every process
#     stops with the same message.
#   particle_files.sh DCMPM PYTHON SOURCE_DIR
set -u
dcmpm=$1
python=$2
source_dir=$3
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
cd "$work"
source "$source_dir/tests/lib.sh"
table=(--set "Output/Write particle table=true" --set "Output/Write grid=false"
  --set "Output/Write particles=false" --set "Output/Progress=false")

# 1. The 2D example.
example="$source_dir/prm/small_mass_time_scale.prm"
"$dcmpm" "$example" "${table[@]}" --set "Simulation/End time=0.05" \
  --set "Output/Directory=$work/ex1" > ex1.out 2>&1
verdict "2D particle file, serial run" $?
for n in 2 3; do
  timeout 300 mpirun -np $n "$dcmpm" "$example" "${table[@]}" --set "Simulation/End time=0.05" \
    --set "Output/Directory=$work/ex$n" > ex$n.out 2>&1
  verdict "2D particle file on $n processes" $?
  compare_runs "2D, $n processes" ex1 ex$n
done

# 2. A 3D block of 8 x 8 x 8 particles, its top layer 1 % of a cell
# (h = 0.1) above the face z = 0.6.
"$python" - << 'PYTHON'
with open("block.txt", "w") as f:
    f.write("# x y z volume: a 0.4^3 block of 8 x 8 x 8 particles\n")
    for i in range(8):
        for j in range(8):
            for k in range(8):
                z = 0.225 + 0.05 * k + (0.001 if k == 7 else 0.0)
                f.write("%.6f %.6f %.6f 1.25e-4\n" % (0.325 + 0.05 * i, 0.325 + 0.05 * j, z))
PYTHON
cat > block.prm << 'PRM'
set Dimension = 3
subsection Simulation
  set End time = 0.1
  set Time step = 1e-2
end
subsection Mesh
  set Subdivisions = 10
end
subsection Body 0
  set Region = file
  set Particle file = block.txt
  set Density = 1000
  set Initial velocity = -2 * (y - 0.5); 2 * (x - 0.5); 0
  subsection Linear elastic
    set Young's modulus = 1000
    set Poisson's ratio = 0.3
  end
end
subsection Output
  set Output interval = 0.05
end
PRM
"$dcmpm" block.prm "${table[@]}" --set "Output/Directory=$work/block1" > block1.out 2>&1
verdict "3D particle file, serial run" $?
for n in 2 3; do
  timeout 300 mpirun -np $n "$dcmpm" block.prm "${table[@]}" \
    --set "Output/Directory=$work/block$n" > block$n.out 2>&1
  verdict "3D particle file on $n processes" $?
  compare_runs "3D, $n processes" block1 block$n
done

# 3. One point outside the mesh, 4. one point without a volume.
cp block.txt outside.txt
echo "0.5 0.5 1.3 1.25e-4" >> outside.txt
cp block.txt no_volume.txt
echo "0.5 0.5 0.9" >> no_volume.txt
for case in outside no_volume; do
  if [ $case = outside ]; then
    expected="Body 0: particle 512 at (0.5 0.5 1.3) from <./$case.txt> lies outside the mesh."
  else
    expected="Body 0: particle 512 has no volume: give a volume column or 'Particle volume'."
  fi
  for n in 1 2 3; do
    status=0
    if [ $n = 1 ]; then
      timeout 300 "$dcmpm" block.prm --set "Body 0/Particle file=$case.txt" \
        --set "Output/Directory=$work/$case$n" > $case$n.out 2> $case$n.err || status=$?
    else
      timeout 300 mpirun -np $n "$dcmpm" block.prm --set "Body 0/Particle file=$case.txt" \
        --set "Output/Directory=$work/$case$n" > $case$n.out 2> $case$n.err || status=$?
    fi
    lines=$(grep -c "dcmpm: error" $case$n.err)
    same=$(grep "dcmpm: error" $case$n.err | sort -u | wc -l)
    grep "dcmpm: error" $case$n.err | head -1
    verdict "$case on $n process(es): exit 2, one message, '$expected'" \
      $([ "$status" = 2 ] && [ "$lines" = 1 ] && [ "$same" = 1 ] \
        && grep -qF -- "$expected" $case$n.err; echo $?)
  done
done
exit $failures
