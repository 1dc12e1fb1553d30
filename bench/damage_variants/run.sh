#!/usr/bin/env bash
# Sensitivity of the small perforation (examples/perforation/in.perforation, 150 us, 1 rank) to the
# damage law's published constants and parts: each variant is a copy of a concrete file with one
# line changed (or a fix crushable/tet option), and collect.py prints one row per run with the exit
# face's opening. The mean-stress cut-off is run only with isotropic cracks.
# usage: bench/damage_variants/run.sh [build-dir] [base]   base: the concrete file the variants copy
#   (default SAC7_oriented_cracks_friction.crushable, the examples' default; SAC7_crack_band.crushable
#   for isotropic cracks, SAC7.crushable for damage paper). About 5 minutes on one core. Logs with a
#   Table 3 line are reused.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/../common.sh"
base=${2:-SAC7_oriented_cracks_friction.crushable}
bench_setup "damage-variants-${base%.crushable}" "${1:-}"
examples="$here/../../examples/perforation"
[ -f perforation_small.msh ] || gmsh -3 "$examples/perforation.geo" -v 2 -o perforation_small.msh > /dev/null

# NAME|KEY|LINE|OPTIONS: the base file with the line of KEY replaced by LINE (none: unchanged),
# and lmp options; every line keeps its source in its comment
variants=(
  "shipped|none||"
  "plastic_off|EFMIN|EFMIN 1e6 1 variant: no plastic failure strain within reach (the plastic part off)|"
  "tensile_off|T_bar|T_bar 10 1 variant: T = 480 MPa, no tensile cracking (the tensile part off)|"
  "gf_mc1990|G_F|G_F 78 N/m CEB-FIP Model Code 1990: G_F = G_F0 (f_cm/10 MPa)^0.7 with G_F0 = 26 N/m (9.5 mm aggregate)|"
  "dif_unbounded|dif_rate_max|dif_rate_max 1e4 1/s variant: the Malvar-Ross DIF not held above 157 /s|"
  "cutoff_mean|tension_cutoff|tension_cutoff mean variant: HJC's cut-off on the mean stress|"
  "nodal|none||-var volumetric nodal"
)
logs=()
for v in "${variants[@]}"; do
  IFS='|' read -r name key line options <<< "$v"
  file="$name.crushable"
  # oriented cracks need the principal-stress cut-off (each crack has a normal)
  [ "$name" = cutoff_mean ] && grep -q "^cracks *oriented" "$here/../../potentials/$base" && continue
  if [ "$key" = none ]; then
    cp "$here/../../potentials/$base" "$file"
  else
    # a law without this constant (damage paper has no EFMIN, G_F or DIF) skips the variant
    grep -q "^$key " "$here/../../potentials/$base" || { echo "[bench] $base has no $key: $name skipped"; continue; }
    sed "s|^$key .*|$line|" "$here/../../potentials/$base" > "$file"
  fi
  log="log.$name"
  if [ ! -f "$log" ] || ! grep -q "^Table 3: V_R" "$log"; then
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=1 "$build/bin/lmp" -in "$examples/in.perforation" -var mesh perforation_small.msh \
      -var concrete "$file" -var tag "$name" $options -log "$log" -screen none || true
  fi
  logs+=("$log")
done
"$python" "$here/collect.py" "${logs[@]}" | tee results.csv
echo "[bench] $work/results.csv"
