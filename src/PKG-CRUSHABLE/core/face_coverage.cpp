#include "face_coverage.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace crushable {

CoverageGrid CoverageGrid::around(const double lo[2], const double hi[2], int cells_longest)
{
  CoverageGrid g;
  const double w0 = hi[0] - lo[0], w1 = hi[1] - lo[1];
  const double cell = std::max(w0, w1) / std::max(cells_longest, 1);
  for (int d = 0; d < 2; ++d) {
    g.lo[d] = lo[d];
    g.hi[d] = hi[d];
    g.n[d] = std::max(1, static_cast<int>(std::lround((hi[d] - lo[d]) / cell)));
  }
  return g;
}

namespace {
double edge(const double *p, const double *q, double x, double y)
{
  return (q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]);
}
}    // namespace

void rasterise(const std::vector<FaceTriangle> &triangles, const CoverageGrid &grid, std::vector<unsigned char> &cells)
{
  cells.resize(static_cast<std::size_t>(grid.n[0]) * grid.n[1], static_cast<unsigned char>(Cover::Open));
  const double d0 = (grid.hi[0] - grid.lo[0]) / grid.n[0], d1 = (grid.hi[1] - grid.lo[1]) / grid.n[1];
  for (const auto &t : triangles) {
    const double area2 = edge(t.a, t.b, t.c[0], t.c[1]);
    if (area2 == 0.0) continue;    // seen edge-on: covers nothing
    const double s = area2 > 0.0 ? 1.0 : -1.0;
    // cells whose centres lie in the triangle's bounding box
    auto first = [&](double x, double lo, double d) { return static_cast<int>(std::ceil((x - lo) / d - 0.5)); };
    auto last = [&](double x, double lo, double d) { return static_cast<int>(std::floor((x - lo) / d - 0.5)); };
    const int i0 = std::max(0, first(std::min({t.a[0], t.b[0], t.c[0]}), grid.lo[0], d0));
    const int i1 = std::min(grid.n[0] - 1, last(std::max({t.a[0], t.b[0], t.c[0]}), grid.lo[0], d0));
    const int j0 = std::max(0, first(std::min({t.a[1], t.b[1], t.c[1]}), grid.lo[1], d1));
    const int j1 = std::min(grid.n[1] - 1, last(std::max({t.a[1], t.b[1], t.c[1]}), grid.lo[1], d1));
    const auto cover = static_cast<unsigned char>(t.cover);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = grid.lo[0] + (i + 0.5) * d0, y = grid.lo[1] + (j + 0.5) * d1;
        // inside or on an edge (a centre on a shared edge is covered by both triangles)
        if (s * edge(t.a, t.b, x, y) < 0.0 || s * edge(t.b, t.c, x, y) < 0.0 || s * edge(t.c, t.a, x, y) < 0.0)
          continue;
        auto &cell = cells[i + static_cast<std::size_t>(grid.n[0]) * j];
        cell = std::max(cell, cover);
      }
  }
}

namespace {
// Number of cells connected to `start` through cell edges, all of cover at most passable_max.
std::size_t connected_count(const std::vector<unsigned char> &cells, const CoverageGrid &grid, int start,
                            unsigned char passable_max)
{
  if (cells[start] > passable_max) return 0;
  std::vector<char> seen(cells.size(), 0);
  std::vector<int> stack{start};
  seen[start] = 1;
  std::size_t count = 0;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    ++count;
    const int i = c % grid.n[0], j = c / grid.n[0];
    const int next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
    for (const auto &q : next) {
      if (q[0] < 0 || q[0] >= grid.n[0] || q[1] < 0 || q[1] >= grid.n[1]) continue;
      const int k = q[0] + grid.n[0] * q[1];
      if (seen[k] || cells[k] > passable_max) continue;
      seen[k] = 1;
      stack.push_back(k);
    }
  }
  return count;
}
}    // namespace

HoleAndCrater hole_and_crater(const std::vector<unsigned char> &cells, const CoverageGrid &grid, const double centre[2])
{
  HoleAndCrater r;
  if (cells.empty()) return r;
  int ij[2];
  for (int d = 0; d < 2; ++d) {
    const double cell = (grid.hi[d] - grid.lo[d]) / grid.n[d];
    ij[d] = std::clamp(static_cast<int>(std::floor((centre[d] - grid.lo[d]) / cell)), 0, grid.n[d] - 1);
  }
  const int start = ij[0] + grid.n[0] * ij[1];
  r.hole_area = connected_count(cells, grid, start, static_cast<unsigned char>(Cover::Open)) * grid.cell_area();
  r.crater_area = connected_count(cells, grid, start, static_cast<unsigned char>(Cover::Damaged)) * grid.cell_area();
  return r;
}

double equivalent_diameter(double area) { return 2.0 * std::sqrt(std::max(area, 0.0) / M_PI); }

}    // namespace crushable
