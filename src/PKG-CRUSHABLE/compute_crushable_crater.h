/* -*- c++ -*- ----------------------------------------------------------
   crushable: compute crushable/crater, the hole and crater diameters on a target face
   (paper Table 3, reading note N9 of doc/paper_notes.md; doc/compute_crushable_crater.rst).
------------------------------------------------------------------------- */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crushable/crater,ComputeCrushableCrater);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRUSHABLE_CRATER_H
#define LMP_COMPUTE_CRUSHABLE_CRATER_H

#include "compute.h"

#include <string>
#include <vector>

namespace crushable {
struct FaceTriangle;
struct CoverageGrid;
}    // namespace crushable

namespace LAMMPS_NS {

class ComputeCrushableCrater : public Compute {
 public:
  ComputeCrushableCrater(class LAMMPS *, int, char **);
  ~ComputeCrushableCrater() override;
  void init() override;
  void compute_vector() override;

 private:
  // the cells' cover of the triangles of every rank (each cell the strongest)
  std::vector<unsigned char> rasterise_on_all_ranks(const std::vector<crushable::FaceTriangle> &,
                                                    const crushable::CoverageGrid &);
  std::string fix_id, face_group;
  class CrushableElements *elements;    // fix crushable/tet
  int face_bit;
  double damage_threshold;    // D at or above which the face counts as crater
  double centre[2];           // the impact axis in the face plane's two coordinates
  int cells;                  // raster cells along the face's longer side
  int symmetry_planes;        // the face is 1 / 2^n of the whole (half model: 1)
  int normal;                 // axis normal to the face (-1: not yet known)
  int axes[2];                // the two axes of the face plane
  double window[4];           // the face's rectangle at the first evaluation: lo[2], hi[2]
};

}    // namespace LAMMPS_NS

#endif
#endif
