#!/usr/bin/env bash
# Particle-steps per second of pair crushable/sph + crushable/contact on ~50k particles, and the share
# of the run time in neighbour search, on 1 and 2 MPI ranks.
# usage: bench/particles/run.sh [build-dir]   (writes bench/particles/results.csv)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
bench_setup particles "${1:-}"
[ -f cube.msh ] || gmsh -3 "$here/cube.geo" -o cube.msh -v 2 > /dev/null
steps=100
read -r yard_s yard_rate <<< "$(yardstick)"
echo "[bench] yardstick before: $yard_s s, $yard_rate particle-steps/s"
echo "ranks,particles,steps,loop_seconds,particle_steps_per_second,pair_percent,neigh_percent,modify_percent,neighbour_builds,sph_pairs,sph_ns_per_pair,contact_face_tests,yardstick_particle_steps_per_second,ratio_to_yardstick" > "$here/results.csv"
for np in 1 2; do
  log="log.np$np"
  OMP_NUM_THREADS=1 mpirun $mpi_root -np "$np" "$build/bin/lmp" -in "$here/in.bench" -log "$log" -screen none \
    -var mesh cube.msh -var steps "$steps"
  particles=$(grep -oP '(?<=^particles: )[0-9]+' "$log" | head -1)
  loop=$(grep -oP '(?<=Loop time of )[0-9.e+-]+' "$log" | tail -1)
  share() { grep -P "^$1 +\|" "$log" | tail -1 | awk -F'|' '{gsub(/ /, "", $6); print $6}'; }
  builds=$(grep -oP '(?<=Neighbor list builds = )[0-9]+' "$log" | tail -1)
  rate=$("$python" -c "print(f'{$particles * $steps / $loop:.4g}')")
  # the SPH pairs within the support and their CPU seconds (all ranks) over the timed run: ns a pair
  counters=$("$python" - "$log" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
def counters(which):
    m = re.search(rf"^counters {which}: sph (\S+) s (\S+) pairs contact (\S+) s (\S+) face tests", text, re.M)
    return [float(g) for g in m.groups()]
b, a = counters("before"), counters("after")
pairs, tests = a[1] - b[1], a[3] - b[3]
print(f"{pairs:.4g},{1e9 * (a[0] - b[0]) / pairs:.1f},{tests:.4g}")
PY
)
  echo "$np,$particles,$steps,$loop,$rate,$(share Pair),$(share Neigh),$(share Modify),$builds,$counters,$yard_rate,$("$python" -c "print(f'{$rate / $yard_rate:.3g}')")" | tee -a "$here/results.csv"
done
read -r yard_s2 yard_rate2 <<< "$(yardstick)"
echo "[bench] yardstick after: $yard_s2 s, $yard_rate2 particle-steps/s (the ratio column uses the one before)"
