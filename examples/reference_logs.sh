#!/usr/bin/env bash
# Writes the examples' reference logs anew (examples/*/log.reference.NAME.npN), on 1 and 2 MPI
# ranks, after a change that moves their numbers: each example as run_example.sh runs it, in a
# scratch directory, with the machine's paths replaced by <build> and <repo>.
# usage: examples/reference_logs.sh [build-dir]    (default: build/ at the top of the repository)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(dirname "$here")
build=$(cd "${1:-$repo/build}" && pwd)
lmp="$build/bin/lmp"
mpi_root=""
[ "$(id -u)" = 0 ] && mpi_root="--allow-run-as-root"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# NAME DIR GEO INPUT MESH: the mesh from DIR/GEO, then DIR/INPUT on it on 1 and 2 ranks
reference() {
  local name=$1 dir=$2 geo=$3 input=$4 mesh=$5
  gmsh -3 "$here/$dir/$geo" -o "$mesh" -v 2 > /dev/null
  for np in 1 2; do
    local run=(env -u OMP_NUM_THREADS "$lmp")
    [ "$np" = 2 ] && run=(env -u OMP_NUM_THREADS mpirun $mpi_root -np 2 "$lmp")
    "${run[@]}" -in "$here/$dir/$input" -var mesh "$mesh" -log "log.$name.np$np" -screen none
    sed -e "s|$build|<build>|g" -e "s|$repo|<repo>|g" -e "s|$work/||g" "log.$name.np$np" \
      > "$here/$dir/log.reference.$name.np$np"
    echo "[reference] $dir/log.reference.$name.np$np: $(grep -m1 -oP '(?<=Total wall time: ).*' "log.$name.np$np")"
  done
}

reference perforation_mesh perforation perforation.geo in.perforation_mesh perforation_small.msh
reference spall spall bar.geo in.spall spall_bar.msh
reference thin_plate thin_plate thin_plate.geo in.thin_plate thin_plate.msh
reference perforation_small perforation perforation.geo in.perforation perforation_small.msh
reference crushing_small crushing crushing.geo in.crushing crushing_small.msh
reference taylor_bar taylor_bar taylor_bar.geo in.taylor_bar taylor_bar.msh
reference template template scene.geo in.template scene.msh
