#!/usr/bin/env bash
# The three perforation meshes of in.perforation (paper Sec. 5.1, Fig. 7), written by gmsh into the
# current directory (or $1): small (~6.4k tetrahedra, the default example), coarse (~99k; the
# paper's coarse grid has 102 144) and fine (~240k; the paper's fine grid has 244 512).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${1:-.}
mesh() { gmsh -3 "$here/perforation.geo" -v 2 -o "$out/perforation_$1.msh" "${@:2}"; }
mesh small
mesh coarse -setnumber h_fine 0.0009 -setnumber h_coarse 0.005
mesh fine -setnumber h_fine 0.00065 -setnumber h_coarse 0.004
