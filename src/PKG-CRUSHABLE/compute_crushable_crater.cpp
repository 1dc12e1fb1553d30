/* ----------------------------------------------------------------------
   crushable: compute ID group crushable/crater fix-ID face-group keyword value ...
     damage Dc       face material with D >= Dc counts as crater (default 0.95, the failure threshold
                     of reading note N8 of doc/paper_notes.md: the paper's "fully or nearly fully
                     damaged")
     centre c1 c2    where the impact axis crosses the face, in the face plane's two coordinates
                     (x, y or z, whichever two span the face, in that order; default 0 0)
     cells n         raster cells along the face's longer side (default 400)
     symmetry n      the model is cut by n symmetry planes through the axis (0, 1 or 2): areas are
                     multiplied by 2^n (default 0)

   The face is the triangles, on the node group face-group, of the group's unconverted elements of
   fix crushable/tet fix-ID, projected along the face's normal (the axis along which the group's
   bounding box is thinnest) onto the group's bounding rectangle, both taken at the first evaluation.
   Global vector (6): 1 hole diameter, 2 crater diameter (m), 3 hole area, 4 crater area (m^2, of
   the whole model), from core/face_coverage.h; 5 the see-through hole's diameter (m) and 6 its
   area: where no element of the group is left at any depth (all their faces projected), the
   perforation seen through the plate.
------------------------------------------------------------------------- */

#include "compute_crushable_crater.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "core/element_material.h"
#include "core/face_coverage.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

ComputeCrushableCrater::ComputeCrushableCrater(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), elements(nullptr), face_bit(0), damage_threshold(0.95), centre{0.0, 0.0},
    cells(400), symmetry_planes(0), normal(-1), axes{1, 2}, window{0.0, 0.0, 0.0, 0.0}
{
  if (narg < 5)
    error->all(FLERR, "compute crushable/crater needs the ID of a fix crushable/tet and a face group "
                      "(a node group of crushable/read_mesh, e.g. the exit face)");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "compute crushable/crater requires 'units si' (the crushable package works in SI units "
                      "throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[3];
  face_group = arg[4];
  for (int iarg = 5; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "damage" && iarg + 1 < narg) {
      damage_threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(damage_threshold > 0.0 && damage_threshold <= 1.0))
        error->all(FLERR, "compute crushable/crater: damage must be in (0, 1], got {}", damage_threshold);
      iarg += 2;
    } else if (key == "centre" && iarg + 2 < narg) {
      centre[0] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      centre[1] = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      iarg += 3;
    } else if (key == "cells" && iarg + 1 < narg) {
      cells = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (cells < 10 || cells > 20000)
        error->all(FLERR, "compute crushable/crater: cells must be between 10 and 20000, got {}", cells);
      iarg += 2;
    } else if (key == "symmetry" && iarg + 1 < narg) {
      symmetry_planes = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (symmetry_planes < 0 || symmetry_planes > 2)
        error->all(FLERR, "compute crushable/crater: symmetry is the number of symmetry planes, 0, 1 or 2; got {}",
                   symmetry_planes);
      iarg += 2;
    } else {
      error->all(FLERR, "compute crushable/crater: unknown or incomplete keyword '{}'; expected 'damage Dc', "
                        "'centre c1 c2', 'cells n' or 'symmetry n'", key);
    }
  }
  vector_flag = 1;
  size_vector = 6;
  extvector = 0;
  vector = new double[size_vector];
}

ComputeCrushableCrater::~ComputeCrushableCrater() { delete[] vector; }

void ComputeCrushableCrater::init()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "compute crushable/crater: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<CrushableElements *>(fix);
  const int igroup = group->find(face_group);
  if (igroup < 0) error->all(FLERR, "compute crushable/crater: face group {} does not exist", face_group);
  face_bit = group->bitmask[igroup];
  // once the window is taken the face may erode away: later runs keep measuring against it
  if (normal < 0 && group->count(igroup) < 3)
    error->all(FLERR, "compute crushable/crater: face group {} has fewer than 3 atoms; give the node group of a "
                      "physical surface of the mesh", face_group);
}

void ComputeCrushableCrater::compute_vector()
{
  invoked_vector = update->ntimestep;
  // the face plane (normal along the thinnest extent of the face's nodes) and the window of the
  // raster, both taken at the first evaluation: later the face may have lost all its nodes
  if (normal < 0) {
    double box[6];
    group->bounds(group->find(face_group), box);
    normal = 0;
    for (int d = 1; d < 3; ++d)
      if (box[2 * d + 1] - box[2 * d] < box[2 * normal + 1] - box[2 * normal]) normal = d;
    axes[0] = normal == 0 ? 1 : 0;
    axes[1] = normal == 2 ? 1 : 2;
    for (int k = 0; k < 2; ++k) {
      window[k] = box[2 * axes[k]];
      window[2 + k] = box[2 * axes[k] + 1];
    }
  }
  const int u = axes[0], w = axes[1];
  const double lo[2] = {window[0], window[1]}, hi[2] = {window[2], window[3]};
  const auto grid = crushable::CoverageGrid::around(lo, hi, cells);

  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  const int elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  double **x = atom->x;
  std::vector<crushable::FaceTriangle> faces, body;    // the face's; all four of every element's
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || !(atom->mask[i] & elements_bit)) continue;
    int node[4];
    bool found = true;
    for (int k = 0; k < 4; ++k) {
      node[k] = atom->map(atom->iarray[conn.nodes][i][k]);
      if (node[k] < 0) found = false;
      else node[k] = domain->closest_image(i, node[k]);
    }
    if (!found) continue;    // cannot happen for an element of fix crushable/tet (it checks every step)
    const auto cover = elements->carrier_scalars(i).damage >= damage_threshold ? crushable::Cover::Damaged
                                                                                : crushable::Cover::Intact;
    for (int k = 0; k < 4; ++k) {    // the face opposite node k
      int f[3], n = 0;
      for (int m = 0; m < 4; ++m)
        if (m != k) f[n++] = node[m];
      crushable::FaceTriangle t;
      t.a[0] = x[f[0]][u], t.a[1] = x[f[0]][w];
      t.b[0] = x[f[1]][u], t.b[1] = x[f[1]][w];
      t.c[0] = x[f[2]][u], t.c[1] = x[f[2]][w];
      body.push_back(t);    // a tetrahedron's shadow is the union of its faces' projections
      if (!(atom->mask[f[0]] & face_bit) || !(atom->mask[f[1]] & face_bit) || !(atom->mask[f[2]] & face_bit)) continue;
      t.cover = cover;
      faces.push_back(t);
    }
  }
  const double whole = std::pow(2.0, symmetry_planes);
  const auto face = crushable::hole_and_crater(rasterise_on_all_ranks(faces, grid), grid, centre);
  vector[2] = whole * face.hole_area;
  vector[3] = whole * face.crater_area;
  vector[0] = crushable::equivalent_diameter(vector[2]);
  vector[1] = crushable::equivalent_diameter(vector[3]);
  // the see-through hole: the open region of the whole group's shadow (its crater is not used)
  const auto through = crushable::hole_and_crater(rasterise_on_all_ranks(body, grid), grid, centre);
  vector[5] = whole * through.hole_area;
  vector[4] = crushable::equivalent_diameter(vector[5]);
}

std::vector<unsigned char> ComputeCrushableCrater::rasterise_on_all_ranks(const std::vector<crushable::FaceTriangle> &t,
                                                                          const crushable::CoverageGrid &grid)
{
  std::vector<unsigned char> mine, all;
  crushable::rasterise(t, grid, mine);
  all.resize(mine.size());
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_UNSIGNED_CHAR, MPI_MAX, world);
  return all;
}
