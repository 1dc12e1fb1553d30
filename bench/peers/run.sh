#!/usr/bin/env bash
# The perforation of bench/perforation with LAMMPS's own MACHDYN (TLSPH, in.tlsph) and PERI (in.peri)
# packages, from the same LAMMPS build, at a few resolutions: the peers of our finite elements on the
# run-time-against-error plot (bench/peers/README.md).
# usage: bench/peers/run.sh [build-dir] [methods] [layers] [extra]
#   methods: any of tlsph peri (default both); layers: particles through the plate's 25.4 mm thickness,
#   i.e. spacing 25.4 mm / layers (default "12 14 16": 2.12, 1.81 and 1.59 mm; on one core of the
#   2-core test machine TLSPH takes 3, 7 and 10 min, PERI 1, 2 and 4 min; 19 layers, 1.34 mm, take
#   25 and 6.5 min); extra: more runs as method:layers:name:lammps-options with ':' for the options'
#   spaces, e.g. "tlsph:12:s0.1:-var:s_dt:0.1".
# One rank each. Each log gets measure.py's Table 3 line appended; logs already holding one are reused.
# Then collect.py turns these logs, and those of bench/perforation/run.sh if its work directory has
# any (and the in.perforation logs listed in $FE_LOGS), into results.csv (a 'method' column) and
# plot.py into results.png.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
methods=${2:-tlsph peri}
layers=${3:-12 14 16}
extra=${4:-}
bench_setup peers "${1:-}"

run_one() {    # method layers name [lammps options]
  local method=$1 n=$2 name=$3
  shift 3
  local tag="$method.n$n$name"
  local log="log.$tag.np1"
  if [ ! -f "$log" ] || ! grep -q "^Table 3: V_R" "$log"; then
    local dx
    dx=$("$python" -c "print(0.0254 / $n)")
    echo "[bench] $tag: spacing $dx m"
    OMP_NUM_THREADS=1 "$build/lmp" -in "$here/in.$method" -var dx "$dx" -var tag "$tag" "$@" \
      -log "$log" -screen none
    "$python" "$here/measure.py" "$method" "peer_${tag}_initial.dump" "peer_${tag}_final.dump" >> "$log"
  fi
  logs+=("$log")
}

logs=()
for method in $methods; do
  for n in $layers; do
    run_one "$method" "$n" ""
  done
done
for e in $extra; do
  IFS=: read -r method n name opts <<< "$e"
  # shellcheck disable=SC2086
  run_one "$method" "$n" ".$name" ${opts//:/ }
done
fe_logs=()
for f in "$build"/bench-perforation/log.*.np* ${FE_LOGS:-}; do
  [ -f "$f" ] && grep -q "^Table 3: V_R" "$f" && fe_logs+=("$f")
done
"$python" "$here/../perforation/collect.py" "${fe_logs[@]}" "${logs[@]}" > results.csv
"$python" "$here/../perforation/plot.py" results.csv results.png
cat results.csv
echo "[bench] $work/results.csv, $work/results.png"
