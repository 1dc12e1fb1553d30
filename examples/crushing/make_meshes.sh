#!/usr/bin/env bash
# The three impact-crushing meshes of in.crushing (paper Sec. 5.2, Fig. 12(a)), written by gmsh into
# the current directory (or $1): small (~3.1k tetrahedra, the default example), coarse (~36k; the
# paper's coarse grid has 34 272) and fine (~80k; the paper's fine grid has 81 408).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${1:-.}
mesh() { gmsh -3 "$here/crushing.geo" -v 2 -o "$out/crushing_$1.msh" "${@:2}"; }
mesh small
mesh coarse -setnumber h_sphere 0.0043
mesh fine -setnumber h_sphere 0.0032
