// Hole and crater of a target face (paper Sec. 5.1, Table 3, reading note N9 of
// doc/paper_notes.md), measured as a reader of Fig. 8 would: look at the face along its normal and
// see where material is gone (the hole) and where what is left is fully or nearly fully damaged
// (the crater, D ~ 1). The face's triangles, projected on the face plane, are rasterised onto a
// grid of cells; each cell takes the strongest cover of the triangles that contain its centre. The
// hole is the connected open region around the impact axis, the crater the connected
// open-or-damaged region around it; each is reported as the diameter of the circle of equal area.
// No LAMMPS here.
#pragma once

#include <vector>

namespace crushable {

enum class Cover : unsigned char { Open = 0, Damaged = 1, Intact = 2 };

// A face triangle projected on the face plane, with the cover its element gives.
struct FaceTriangle {
  double a[2], b[2], c[2];
  Cover cover = Cover::Intact;
};

// The rectangle [lo, hi] of the face plane, cut into n[0] x n[1] cells.
struct CoverageGrid {
  double lo[2] = {0.0, 0.0}, hi[2] = {0.0, 0.0};
  int n[2] = {0, 0};
  double cell_area() const { return (hi[0] - lo[0]) / n[0] * (hi[1] - lo[1]) / n[1]; }
  // The grid with cells of about equal sides, cells_longest along the longer side.
  static CoverageGrid around(const double lo[2], const double hi[2], int cells_longest);
};

// Cell (i, j) is cells[i + n[0] * j]: the strongest cover of the triangles containing its centre.
// Cells start Open; rasterising several lists into the same vector (and taking the maximum over MPI
// ranks) gives the cover of their union.
void rasterise(const std::vector<FaceTriangle> &triangles, const CoverageGrid &grid, std::vector<unsigned char> &cells);

struct HoleAndCrater {
  double hole_area = 0.0;      // the connected Open region around the centre
  double crater_area = 0.0;    // the connected Open-or-Damaged region around it (includes the hole)
};
// Areas of the regions connected (through cell edges) to the cell containing centre; a centre
// outside the grid is moved to the nearest cell.
HoleAndCrater hole_and_crater(const std::vector<unsigned char> &cells, const CoverageGrid &grid, const double centre[2]);

// Diameter of the circle of area a.
double equivalent_diameter(double area);

}    // namespace crushable
