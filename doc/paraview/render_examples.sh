#!/bin/bash
# The examples' figures rendered by ParaView from their outputs:
#   doc/paraview/render_examples.sh BUILD_DIR [OUTPUT_DIR [NAME...]]
# runs each example of the table below (or the NAMEs given) with BUILD_DIR/dcmpm (a Release
# build) into OUTPUT_DIR/NAME (default: paraview-examples) and renders its
# last snapshot with doc/paraview/render.py (pvbatch under xvfb-run:
# Debian's paraview and xvfb packages) into OUTPUT_DIR/NAME.png, the
# particles coloured by the field named in the table. A doc script, not
# part of CI (the runs take a few minutes).
set -eu
build=$(cd "$1" && pwd)
out=${2:-paraview-examples}
shift $(($# < 2 ? $# : 2))
only=" $* "
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
# name | case file | field | entries set for the render run
examples="
vibrating_bar|prm/vibrating_bar_1d.prm|velocity|
two_disks|prm/two_disks_collision.prm|stress|
radial_disk|prm/radial_disk_2d.prm|velocity|
shell|prm/paper_example_4_shell.prm|velocity|
column_collapse|prm/granular_column_collapse.prm|plastic_strain|
taylor_bar|prm/taylor_impact_copper.prm|plastic_strain|
"
echo "$examples" | while IFS='|' read -r name prm field entries; do
  [ -n "$name" ] || continue
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || continue
  echo "== $name: $prm, coloured by $field"
  "$build/dcmpm" "$source_dir/$prm" --overwrite --set "Output/Directory=$out/$name" \
    --set "Output/Progress=false" ${entries:+--set "$entries"}
  xvfb-run -a pvbatch "$source_dir/doc/paraview/render.py" "$out/$name" "$field" \
    "$out/$name.png" "$name" > /dev/null
  echo "   $out/$name.png"
done
