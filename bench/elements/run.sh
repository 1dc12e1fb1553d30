#!/usr/bin/env bash
# Element-steps per second of fix crushable/tet, best of 3 runs (the test VM's speed varies by up
# to 40% from run to run; the least disturbed run is the one that measures the code):
#  - per material (SAC-7 concrete intact and elastic, 4340 steel) on a ~111k-element block on 1 and
#    2 MPI ranks (strong scaling), with LAMMPS's timer breakdown in the logs; SAC-7 in plastic flow
#    and SAC-7 failed on one rank;
#  - SAC-7 on blocks of ~14k, ~111k and ~890k elements on one rank (weak scaling of the cost with
#    the element count over a factor of 64) with the peak resident memory of each one-rank run.
# usage: bench/elements/run.sh [build-dir]   (writes bench/elements/results.csv)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
bench_setup elements "${1:-}"
repeats=3
csv="$here/results.csv"
echo "case,h_m,ranks,elements,steps,best_loop_seconds,element_steps_per_second,ns_per_element_step,peak_rss_mb" > "$csv"

# run MATERIAL H RANKS STEPS [RATE PRERUN LABEL]: best of $repeats, one CSV row
run() {
  local material=$1 h=$2 np=$3 steps=$4 rate=${5:--100.0} prerun=${6:-0} label=${7:-$1} mesh="block_$2.msh" best="" rss=0
  [ -f "$mesh" ] || gmsh -3 "$here/block.geo" -setnumber h "$h" -o "$mesh" -v 2 > /dev/null
  for k in $(seq "$repeats"); do
    local log="log.$label.h$h.np$np.$k"
    local args=(-in "$here/in.bench" -log "$log" -screen none -var mesh "$mesh" -var material "$material.crushable"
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
  elements=$(grep -oP '(?<=nodes and )[0-9]+(?= tetrahedra)' "log.$label.h$h.np$np.1" | head -1)
  "$python" -c "
e, s, t, rss = $elements, $steps, $best, float('$rss')
print(f'$label,$h,$np,{e},{s},{t},{e * s / t:.4g},{1e9 * t * $np / (e * s):.0f},{rss / 1024:.1f}')" | tee -a "$csv"
}

for material in SAC7 steel_4340; do
  for np in 1 2; do run "$material" 0.0022 "$np" 100; done
done
# concrete in plastic flow with crushing: after 100 steps of compression at 2000 /s the mean
# plastic strain grows from 0.3% to 0.8% over the timed steps (c_plastic in the log), 1-2% failed
run SAC7 0.0022 1 100 -2000.0 100 SAC7_plastic
# failed concrete: D = 1 everywhere after 100 steps of tension at 1000 /s (c_failed = 1 in the log)
run SAC7 0.0022 1 100 1000.0 100 SAC7_failed
run SAC7 0.0044 1 400
run SAC7 0.0011 1 20
echo "[bench] $csv"
