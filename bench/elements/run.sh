#!/usr/bin/env bash
# Element-steps per second of fix crushable/tet, best of 3 runs (the test VM's speed varies by up
# to 40% from run to run; the least disturbed run is the one that measures the code):
#  - per material (SAC-7 concrete intact and elastic, 4340 steel) on a ~111k-element block on 1 and
#    2 MPI ranks (strong scaling), with LAMMPS's timer breakdown in the logs; SAC-7 in plastic flow
#    and SAC-7 failed on one rank;
#  - SAC-7 on blocks of ~14k, ~111k and ~890k elements on one rank (weak scaling of the cost with
#    the element count over a factor of 64) with the peak resident memory of each one-rank run;
#  - the same materials on the coarse perforation mesh (99 132 graded tetrahedra, the scene of
#    issue 8's figures): SAC-7 intact on 1 and 2 ranks, failing and failed, the tungsten alloy
#    (Johnson-Cook) elastic and in plastic flow.
# usage: bench/elements/run.sh [build-dir]   (writes bench/elements/results.csv)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
bench_setup elements "${1:-}"
repeats=3
csv="$here/results.csv"
echo "case,mesh,ranks,elements,steps,best_loop_seconds,element_steps_per_second,ns_per_element_step,peak_rss_mb" > "$csv"

# run INPUT MESH MATERIAL RANKS STEPS [RATE PRERUN LABEL]: best of $repeats, one CSV row (MESH.msh)
run() {
  local input=$1 mesh=$2 material=$3 np=$4 steps=$5 rate=${6:--100.0} prerun=${7:-0} label=${8:-$3} best="" rss=0
  for k in $(seq "$repeats"); do
    local log="log.$label.$mesh.np$np.$k"
    local args=(-in "$input" -log "$log" -screen none -var mesh "$mesh.msh" -var material "$material.crushable"
      -var steps "$steps" -var rate "$rate" -var prerun "$prerun")
    if [ "$np" = 1 ]; then    # without mpirun, so that time's peak is that of lmp itself
      /usr/bin/time -f "%M" -o "rss.$k" env OMP_NUM_THREADS=1 "$build/bin/lmp" "${args[@]}"
    else
      echo nan > "rss.$k"
      OMP_NUM_THREADS=1 mpirun $mpi_root -np "$np" "$build/bin/lmp" "${args[@]}"
    fi
    local loop
    loop=$(grep -oP '(?<=Loop time of )[0-9.e+-]+' "$log" | tail -1)
    if [ -z "$best" ] || "$python" -c "import sys; sys.exit(0 if $loop < $best else 1)"; then best=$loop; fi
    rss=$(cat "rss.$k")    # kB; nan on 2 ranks
  done
  local elements
  elements=$(grep -oP '(?<=nodes and )[0-9]+(?= tetrahedra)' "log.$label.$mesh.np$np.1" | head -1)
  "$python" -c "
e, s, t, rss = $elements, $steps, $best, float('$rss')
print(f'$label,$mesh,$np,{e},{s},{t},{e * s / t:.4g},{1e9 * t * $np / (e * s):.0f},{rss / 1024:.1f}')" | tee -a "$csv"
}

# block H MATERIAL RANKS STEPS [RATE PRERUN LABEL]: in.bench on a block of element size H
block() {
  local h=$1
  shift
  [ -f "block_$h.msh" ] || gmsh -3 "$here/block.geo" -setnumber h "$h" -o "block_$h.msh" -v 2 > /dev/null
  run "$here/in.bench" "block_$h" "$@"
}

# perforation MATERIAL RANKS STEPS [RATE PRERUN LABEL]: in.perforation_mesh on the coarse
# perforation mesh (make_meshes.sh's coarse: 99 132 tetrahedra), both bodies of MATERIAL
perforation() {
  [ -f perforation_coarse.msh ] || gmsh -3 "$here/../../examples/perforation/perforation.geo" -v 2 \
    -setnumber h_fine 0.0009 -setnumber h_coarse 0.005 -o perforation_coarse.msh > /dev/null
  run "$here/in.perforation_mesh" perforation_coarse "$@"
}

for material in SAC7 steel_4340; do
  for np in 1 2; do block 0.0022 "$material" "$np" 100; done
done
# concrete in plastic flow with crushing: after 100 steps of compression at 2000 /s the mean
# plastic strain grows from 0.3% to 0.8% over the timed steps (c_plastic in the log), 1-2% failed
block 0.0022 SAC7 1 100 -2000.0 100 SAC7_plastic
# failed concrete: D = 1 everywhere after 100 steps of tension at 1000 /s (c_failed = 1 in the log)
block 0.0022 SAC7 1 100 1000.0 100 SAC7_failed
block 0.0044 SAC7 1 400
block 0.0011 SAC7 1 20
# the same on the coarse perforation mesh (issue 8 asks for its figures), with the scene's
# Johnson-Cook material, elastic and in plastic flow (at 20 000 /s the mean plastic strain grows
# from 1.7% to 3.4% over the timed steps); SAC7_failing is the concrete between steps 150 and 250
# of compression at 2000 /s, where it goes from 1% to 25% failed: a mix of states element by element
for np in 1 2; do perforation SAC7 "$np" 100; done
perforation SAC7 1 100 -2000.0 150 SAC7_failing
perforation SAC7 1 100 1000.0 100 SAC7_failed
perforation tungsten_alloy 1 100
perforation tungsten_alloy 1 100 -20000.0 100 tungsten_alloy_plastic
echo "[bench] $csv"
