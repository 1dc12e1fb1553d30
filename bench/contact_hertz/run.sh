#!/usr/bin/env bash
# Pinball contact against Hertz as the contact mesh is refined: an elastic steel sphere on a rigid
# block at 5 m/s from 0.15 mm above it, elements of 0.6, 0.3 and 0.15 mm at the contact, penalty
# 10 E* (and 1 E* on the two coarser meshes). About 20 minutes on one core. usage: bench/contact_hertz/run.sh [build-dir]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../common.sh"
bench_setup contact_hertz "${1:-}"
repo=$(cd "$here/../.." && pwd)
# the 4340 file with its yield stress A out of reach: the sphere stays elastic (Hertz's peak
# pressure here is 11 GPa)
sed 's/^A  .*/A           1e6       MPa        raised out of reach: an elastic sphere for the contact study/' \
  "$repo/potentials/steel_4340.crushable" > steel_elastic.crushable
for h in 0.0006 0.0003 0.00015; do
  gmsh -3 "$repo/tests/data/sphere_on_plate.geo" -setnumber h_fine $h -setnumber gap 0.00015 -o "hertz_$h.msh" -v 2
  "$build/bin/lmp" -in "$here/in.hertz" -var mesh "hertz_$h.msh" -log "log.hertz_${h}_k10" -screen none
done
for h in 0.0006 0.0003; do
  "$build/bin/lmp" -in "$here/in.hertz" -var mesh "hertz_$h.msh" -var k 1 -log "log.hertz_${h}_k1" -screen none
done
$python "$here/collect.py" log.hertz_*
