#!/usr/bin/env bash
# What sets the time step of the coarse perforation (issue 30), and what a better mesh buys: for each
# Gmsh quality threshold asked, the coarse mesh of examples/perforation/make_meshes.sh remeshed with
# Mesh.OptimizeThreshold set to it (Gmsh's default is 0.3, the examples' mesh), its stable steps at
# rest by body (altitudes.py), then examples/perforation/in.perforation on it to t_end, and the
# steps, the mean step, the loop time and the Table 3 row. LAMMPS's examples/peri/in.peri.pmb runs
# before and after, as the yardstick of this machine's speed in the same minutes.
# usage: bench/timestep/run.sh [build-dir] [thresholds] [t_end_us] [ranks]
#   defaults: "0.3 0.5", 150, 2 (each coarse run takes 8-10 min on 2 ranks of the 2-core test machine)
# Logs already in the work directory (log.thTH.TEND.npRANKS with a Table 3 line) are reused.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
thresholds=${2:-0.3 0.5}
t_end=${3:-150}
ranks=${4:-2}
bench_setup timestep "${1:-}"
examples="$here/../../examples/perforation"
cp "$here/../../potentials/"*.crushable .

# seconds of LAMMPS's own PERI example (bench/common.sh)
time_yardstick() { yardstick | cut -d' ' -f1; }

echo "[bench] yardstick before: $(time_yardstick) s"
rows=()
for th in $thresholds; do
  mesh="perforation_coarse_th$th.msh"
  [ -f "$mesh" ] || gmsh "$examples/perforation.geo" -3 -v 2 -o "$mesh" -setnumber h_fine 0.0009 \
    -setnumber h_coarse 0.005 -string "Mesh.OptimizeThreshold=$th;" > /dev/null
  "$python" "$here/altitudes.py" "$mesh" | tee "altitudes.th$th.txt"
  log="log.th$th.$t_end.np$ranks"
  if [ ! -f "$log" ] || ! grep -q "^Table 3: V_R" "$log"; then
    OMP_NUM_THREADS=1 mpirun $mpi_root -np "$ranks" "$build/bin/lmp" -in "$examples/in.perforation" \
      -var mesh "$mesh" -var t_end "$t_end" -var tag "th$th" -log "$log" -screen none
  fi
  rows+=("$th $mesh $log")
done
echo "[bench] yardstick after: $(time_yardstick) s"
echo "threshold tetrahedra min_l/c_ns steps loop_s mean_dt_ns table3"
for row in "${rows[@]}"; do
  read -r th mesh log <<< "$row"
  "$python" - "$th" "$log" "altitudes.th$th.txt" <<'PY'
import re, sys
th, log, alt = sys.argv[1:4]
text = open(log).read()
loops = [(int(n), float(t)) for t, n in re.findall(r"Loop time of ([0-9.e+-]+) on \d+ procs for (\d+) steps", text)]
steps, loop = max(loops)
t_us = float(re.findall(r"perforation \S+ at ([0-9.]+) us", text)[-1])
tets = sum(int(m) for m in re.findall(r"(\d+) tetrahedra", open(alt).read()))
lc = re.search(r"smallest l/c ([0-9.]+) ns", open(alt).read()).group(1)
row = re.search(r"^Table 3: (.*)$", text, re.M).group(1)
print(f"{th} {tets} {lc} {steps} {loop:.1f} {1e3 * t_us / steps:.2f} | {row}")
PY
done
