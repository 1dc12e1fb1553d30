#!/usr/bin/env bash
# The project's main examples, run by `scripts/crushable example`: (1) the small perforation mesh of
# the paper's Sec. 5.1, written by gmsh and read into LAMMPS; (2) spall of a SAC-7 bar, the most
# complete dynamic example so far (elements, concrete model, tensile failure, energy balance); (3) a
# tungsten sphere through a thin concrete plate (contact, erosion, particles); (4) the paper's
# perforation run on the small mesh (examples/perforation/in.perforation, Table 3); (5) the paper's
# impact crushing on the small mesh (examples/crushing/in.crushing, Fig. 13); (6) the Taylor test of
# a 4340 steel cylinder against Johnson and Cook's experiment (examples/taylor_bar).
# Output goes to ${CRUSHABLE_OUTPUT:-build/examples}.
set -euo pipefail
lmp=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out="${CRUSHABLE_OUTPUT:-$(dirname "$(dirname "$lmp")")/examples}"
mkdir -p "$out"
cd "$out"
gmsh -3 "$here/perforation/perforation.geo" -o perforation_small.msh -v 2 > gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/perforation/in.perforation_mesh" -var mesh perforation_small.msh -log log.perforation_mesh
gmsh -3 "$here/spall/bar.geo" -o spall_bar.msh -v 2 >> gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/spall/in.spall" -var mesh spall_bar.msh -log log.spall | grep -E "^(spall|energy|SPALL|ENERGY)"
gmsh -3 "$here/thin_plate/thin_plate.geo" -o thin_plate.msh -v 2 >> gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/thin_plate/in.thin_plate" -var mesh thin_plate.msh -log log.thin_plate | grep -E "^(thin|conservation|.*CHECK FAILED)"
# the paper's perforation (Sec. 5.1) on the small mesh, to 150 us: the Table 3 row and the checks
gmsh -3 "$here/perforation/perforation.geo" -o perforation_small.msh -v 2 >> gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/perforation/in.perforation" -var mesh perforation_small.msh -log log.perforation_small \
  | grep -E "^(perforation|Table|fragments|conservation|result|.*CHECK FAILED)"
# the paper's impact crushing (Sec. 5.2) on the small mesh, to 5 ms: Fig. 13's sieve classes
gmsh -3 "$here/crushing/crushing.geo" -o crushing_small.msh -v 2 >> gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/crushing/in.crushing" -var mesh crushing_small.msh -log log.crushing_small \
  | grep -E "^(crushing|whole|conservation|Fig|result|.*CHECK FAILED)"
# Johnson and Cook's (1983) Taylor test of 4340 steel at 208 m/s: final length and impact-face diameter
gmsh -3 "$here/taylor_bar/taylor_bar.geo" -o taylor_bar.msh -v 2 >> gmsh.log 2>&1 || { cat gmsh.log; exit 1; }
"$lmp" -in "$here/taylor_bar/in.taylor_bar" -var mesh taylor_bar.msh -log log.taylor_bar | grep -E "^(taylor|.*CHECK FAILED)"
echo "[crushable] example output in $out"
