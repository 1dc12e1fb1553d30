#!/usr/bin/env bash
# Contact against Hertz as the contact mesh is refined: an elastic steel sphere on a rigid block at
# 5 m/s from 0.15 mm above it, elements of 0.4, 0.2 and 0.1 mm within 1.2 mm of the contact point,
# the bodies meeting pinball on pinball (the default) and node on face ('bodies faces'), penalty
# 10 E* (and 1 E* on the two coarser meshes). About 90 minutes on one core.
# usage: bench/contact_hertz/run.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../common.sh"
bench_setup contact_hertz "${1:-}"
repo=$(cd "$here/../.." && pwd)
# the 4340 file with its yield stress A out of reach: the sphere stays elastic (Hertz's peak
# pressure here is 11 GPa)
sed 's/^A  .*/A           1e6       MPa        raised out of reach: an elastic sphere for the contact study/' \
  "$repo/potentials/steel_4340.crushable" > steel_elastic.crushable
for h in 0.0004 0.0002 0.0001; do
  gmsh -3 "$repo/tests/data/sphere_on_plate.geo" -setnumber h_fine $h -setnumber fine_radius 0.0012 \
    -setnumber gap 0.00015 -o "hertz_$h.msh" -v 2
  for bodies in pinball faces; do
    "$build/bin/lmp" -in "$here/in.hertz" -var mesh "hertz_$h.msh" -var bodies $bodies \
      -log "log.hertz_${h}_${bodies}_k10" -screen none
  done
done
for h in 0.0004 0.0002; do
  for bodies in pinball faces; do
    "$build/bin/lmp" -in "$here/in.hertz" -var mesh "hertz_$h.msh" -var bodies $bodies -var k 1 \
      -log "log.hertz_${h}_${bodies}_k1" -screen none
  done
done
$python "$here/collect.py" log.hertz_*
