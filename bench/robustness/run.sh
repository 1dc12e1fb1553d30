#!/usr/bin/env bash
# Robustness of the paper's perforation (examples/perforation/in.perforation) with the examples'
# default damage law, on the small mesh unless said: an impact-speed sweep to 100 us (1 rank), a
# strongly graded mesh to 100 us (2 ranks), the small mesh without Gmsh's optimiser (slivers; 1
# rank, 150 us), and the three processor grids of 2 ranks (150 us). collect.py prints one row per
# run; the time-step sweep is bench/perforation/run.sh "" small "0.1 0.25 0.5 0.75 1.0".
# usage: bench/robustness/run.sh [build-dir] [parts]   parts: any of speeds graded slivers grids
#   (default all; about 15 minutes on the 2-core test machine). Logs with a Table 3 line are reused.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
parts=${2:-speeds graded slivers grids}
bench_setup robustness "${1:-}"
examples="$here/../../examples/perforation"
geo="$examples/perforation.geo"

# run LOG RANKS [lmp arguments]: the perforation input, unless LOG already holds a finished run
run() {
  local log=$1 ranks=$2
  shift 2
  grep -q "^Table 3: V_R" "$log" 2> /dev/null && return 0
  OMP_NUM_THREADS=1 mpirun $mpi_root -np "$ranks" "$build/bin/lmp" "$@" -log "$log" -screen none || true
}

logs=()
for part in $parts; do
  case $part in
    speeds)
      [ -f perforation_small.msh ] || gmsh -3 "$geo" -v 2 -o perforation_small.msh > /dev/null
      for v in 50 300 1120 2000 3000; do
        run log.speed.v$v 1 -in "$examples/in.perforation" -var mesh perforation_small.msh -var v0 $v \
          -var t_end 100 -var tag speed.v$v
        logs+=(log.speed.v$v)
      done ;;
    graded)
      [ -f perforation_graded.msh ] || gmsh -3 "$geo" -v 2 -setnumber h_fine 0.0012 -setnumber h_coarse 0.02 \
        -o perforation_graded.msh > /dev/null
      run log.graded 2 -in "$examples/in.perforation" -var mesh perforation_graded.msh -var t_end 100 -var tag graded
      logs+=(log.graded) ;;
    slivers)
      [ -f perforation_raw.msh ] || gmsh -3 "$geo" -v 2 -string "Mesh.Optimize=0;" -o perforation_raw.msh > /dev/null
      run log.slivers 1 -in "$examples/in.perforation" -var mesh perforation_raw.msh -var tag slivers
      logs+=(log.slivers) ;;
    grids)
      [ -f perforation_small.msh ] || gmsh -3 "$geo" -v 2 -o perforation_small.msh > /dev/null
      for grid in "2 1 1" "1 2 1" "1 1 2"; do
        set -- $grid
        name=log.grid.$1$2$3
        run "$name" 2 -in "$here/in.processors" -var grid_x "$1" -var grid_y "$2" -var grid_z "$3" \
          -var perforation "$examples/in.perforation" -var mesh perforation_small.msh -var tag grid.$1$2$3
        logs+=("$name")
      done ;;
    *) echo "unknown part $part (speeds graded slivers grids)" >&2; exit 2 ;;
  esac
done
"$python" "$here/collect.py" "${logs[@]}" | tee results.csv
echo "[bench] $work/results.csv"
