#!/usr/bin/env bash
# The saving of each skip of issue 8: the element benchmark's block (~111k elements, one rank, 100
# steps, best of 3) with each optional feature off (the default) and on, and with the contact and
# SPH pair styles defined in a scene that has nothing for them (one body, no particle).
# usage: bench/skips/run.sh [build-dir]   (writes bench/skips/results.csv)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
bench_setup skips "${1:-}"
mesh="$build/bench-elements/block_0.0022.msh"
[ -f "$mesh" ] || gmsh -3 "$here/../elements/block.geo" -setnumber h 0.0022 -o "$mesh" -v 2 > /dev/null
steps=100
csv="$here/results.csv"
echo "case,fixopts,pairs,best_loop_seconds,pair_seconds,modify_seconds,ns_per_element_step" > "$csv"

# case NAME FIXOPTS PAIRS
case_run() {
  local best="" bestlog=""
  for k in 1 2 3; do
    local log="log.$1.$k"
    OMP_NUM_THREADS=1 "$build/bin/lmp" -in "$here/in.skips" -log "$log" -screen none -var mesh "$mesh" \
      -var steps "$steps" -var fixopts "$2" -var pairs "$3"
    local loop
    loop=$(grep -oP '(?<=Loop time of )[0-9.e+-]+' "$log" | tail -1)
    if [ -z "$best" ] || "$python" -c "import sys; sys.exit(0 if $loop < $best else 1)"; then best=$loop; bestlog=$log; fi
  done
  section() { grep -P "^$1 +\|" "$bestlog" | tail -1 | awk -F'|' '{gsub(/ /, "", $3); print $3}'; }
  local elements
  elements=$(grep -oP '(?<=nodes and )[0-9]+(?= tetrahedra)' "$bestlog" | head -1)
  "$python" -c "print(f'$1,$2,$3,$best,$(section Pair),$(section Modify),{1e9 * $best / ($elements * $steps):.0f}')" | tee -a "$csv"
}

case_run default "temperature 294" 0
case_run pairs_idle "temperature 294" 1
case_run no_erosion "erosion none" 0
case_run conduction "conduction yes" 0
case_run nodal_dilatation "volumetric nodal" 0
echo "[bench] $csv"
