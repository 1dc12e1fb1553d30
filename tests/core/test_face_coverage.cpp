// Hole and crater of a face (core/face_coverage.h): on a regularly triangulated square face with
// triangles removed or damaged, the measured areas are those of the removed and damaged triangles,
// to within the raster's resolution (the region's perimeter times a cell's side).
#include "core/face_coverage.h"

#include "gtest/gtest.h"

#include <cmath>
#include <functional>
#include <vector>

using crushable::Cover;
using crushable::CoverageGrid;
using crushable::FaceTriangle;

namespace {
// The unit square in n x n squares of two triangles each; cover_of(centroid) says each one's cover.
std::vector<FaceTriangle> square_face(int n, const std::function<Cover(double, double)> &cover_of,
                                      double &open_area, double &damaged_area)
{
  std::vector<FaceTriangle> out;
  open_area = damaged_area = 0.0;
  const double h = 1.0 / n, tri = 0.5 * h * h;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i * h, y = j * h;
      const double corners[2][3][2] = {{{x, y}, {x + h, y}, {x + h, y + h}}, {{x, y}, {x + h, y + h}, {x, y + h}}};
      for (const auto &c : corners) {
        FaceTriangle t{{c[0][0], c[0][1]}, {c[1][0], c[1][1]}, {c[2][0], c[2][1]}, Cover::Intact};
        t.cover = cover_of((c[0][0] + c[1][0] + c[2][0]) / 3.0, (c[0][1] + c[1][1] + c[2][1]) / 3.0);
        if (t.cover == Cover::Open) {
          open_area += tri;
          continue;    // eroded: not on the face any more
        }
        if (t.cover == Cover::Damaged) damaged_area += tri;
        out.push_back(t);
      }
    }
  return out;
}
const double lo[2] = {0.0, 0.0}, hi[2] = {1.0, 1.0};
}    // namespace

TEST(FaceCoverage, HoleAndCraterAreasOfACentralPerforation)
{
  // hole: r < 0.15 around (0.5, 0.5); crater ring to r = 0.3; a damaged patch at a corner that
  // touches neither counts for nothing
  auto cover_of = [](double x, double y) {
    const double r = std::hypot(x - 0.5, y - 0.5);
    if (r < 0.15) return Cover::Open;
    if (r < 0.3 || (x < 0.1 && y < 0.1)) return Cover::Damaged;
    return Cover::Intact;
  };
  double open = 0.0, damaged = 0.0;
  const auto tris = square_face(40, cover_of, open, damaged);
  double corner_damage = 0.0;
  for (const auto &t : tris)
    if (t.cover == Cover::Damaged && t.a[0] < 0.1 && t.a[1] < 0.1) corner_damage += 0.5 / (40.0 * 40.0);
  const CoverageGrid grid = CoverageGrid::around(lo, hi, 800);
  std::vector<unsigned char> cells;
  crushable::rasterise(tris, grid, cells);
  const double centre[2] = {0.5, 0.5};
  const auto r = crushable::hole_and_crater(cells, grid, centre);
  const double cell = 1.0 / 800;
  // resolution bound: perimeter (~2 pi r, with the staircase of the triangles ~ x 1.5) times a cell
  EXPECT_NEAR(r.hole_area, open, 1.5 * 2 * M_PI * 0.15 * cell);
  EXPECT_NEAR(r.crater_area, open + damaged - corner_damage, 1.5 * 2 * M_PI * (0.15 + 0.3) * cell);
  EXPECT_GT(corner_damage, 0.0);
  // and the equivalent diameters are near those of the circles the triangles approximate
  EXPECT_NEAR(crushable::equivalent_diameter(r.hole_area), 0.30, 0.02);
  EXPECT_NEAR(crushable::equivalent_diameter(r.crater_area), 0.60, 0.02);
}

TEST(FaceCoverage, WithoutHoleTheCentreIsCoveredAndBothAreasVanish)
{
  double open = 0.0, damaged = 0.0;
  const auto tris = square_face(10, [](double, double) { return Cover::Intact; }, open, damaged);
  const CoverageGrid grid = CoverageGrid::around(lo, hi, 200);
  std::vector<unsigned char> cells;
  crushable::rasterise(tris, grid, cells);
  for (auto c : cells) EXPECT_EQ(c, static_cast<unsigned char>(Cover::Intact));    // the face is tiled
  const double centre[2] = {0.5, 0.5};
  const auto r = crushable::hole_and_crater(cells, grid, centre);
  EXPECT_EQ(r.hole_area, 0.0);
  EXPECT_EQ(r.crater_area, 0.0);
}

TEST(FaceCoverage, IntactMaterialFoldedOverTheHoleHidesIt)
{
  // a half model: the hole is a half disc on the symmetry edge y = 0, centre (0.5, 0)
  auto cover_of = [](double x, double y) { return std::hypot(x - 0.5, y) < 0.2 ? Cover::Open : Cover::Intact; };
  double open = 0.0, damaged = 0.0;
  auto tris = square_face(40, cover_of, open, damaged);
  const CoverageGrid grid = CoverageGrid::around(lo, hi, 800);
  std::vector<unsigned char> cells;
  crushable::rasterise(tris, grid, cells);
  const double centre[2] = {0.4, 0.0};    // off the lip's corner
  const double whole = crushable::hole_and_crater(cells, grid, centre).hole_area;
  EXPECT_NEAR(whole, open, 1.5 * M_PI * 0.2 / 800 + 2 * 0.2 / 800);
  // a lip of intact material bent over the hole, seen from outside, closes a quarter of it
  FaceTriangle lip{{0.5, 0.0}, {0.8, 0.0}, {0.5, 0.3}, Cover::Intact};
  crushable::rasterise({lip}, grid, cells);
  const double lipped = crushable::hole_and_crater(cells, grid, centre).hole_area;
  EXPECT_NEAR(whole - lipped, 0.25 * M_PI * 0.2 * 0.2, 0.1 * 0.25 * M_PI * 0.04);
}

TEST(FaceCoverage, GridOfEqualCellsAlongTheLongerSide)
{
  const double l[2] = {-0.051, 0.0}, h[2] = {0.051, 0.051};
  const CoverageGrid g = CoverageGrid::around(l, h, 400);
  EXPECT_EQ(g.n[0], 400);
  EXPECT_EQ(g.n[1], 200);
  EXPECT_NEAR(g.cell_area(), (0.102 / 400) * (0.051 / 200), 1e-18);
  EXPECT_DOUBLE_EQ(crushable::equivalent_diameter(M_PI), 2.0);
}
