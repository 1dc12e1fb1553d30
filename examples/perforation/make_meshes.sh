#!/usr/bin/env bash
# The four perforation meshes of in.perforation (paper Sec. 5.1, Fig. 7), written by gmsh into the
# current directory (or $1): small (~6.4k tetrahedra, the default example), coarse (~99k; the
# paper's coarse grid has 102 144), fine (~240k; the paper's fine grid has 244 512) and axis (27k, fine
# only near the impact axis).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${1:-.}
mesh() { gmsh -3 "$here/perforation.geo" -v 2 -o "$out/perforation_$1.msh" "${@:2}"; }
mesh small
mesh coarse -setnumber h_fine 0.0009 -setnumber h_coarse 0.005
mesh fine -setnumber h_fine 0.00065 -setnumber h_coarse 0.004
# fine only near the axis (the coarse mesh's 0.9 mm within 6 mm of it, 8 mm at the plate's edges):
# 26 810 tetrahedra, V_R 815.4 m/s (-4.5%; coarse 813.5) with damage paper, 608 s of wall on 2 ranks
# sharing the cores with another run; its crater and M_L are those of the paper law on any mesh
mesh axis -setnumber h_fine 0.0009 -setnumber r_fine 0.006 -setnumber h_coarse 0.008
