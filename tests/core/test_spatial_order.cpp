// Morton order of points: the corners of a cube in Z-order, neighbours in space close in the
// order (the locality crushable/read_mesh creates its atoms for), a flat box, stable ties.
#include "core/spatial_order.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace {
const double kLo[3] = {0.0, 0.0, 0.0};
}

TEST(SpatialOrder, CubeCornersInZOrder)
{
  // corner k = (k & 1, k >> 1 & 1, k >> 2 & 1), given in reverse
  std::vector<double> xyz;
  for (int k = 7; k >= 0; --k) xyz.insert(xyz.end(), {double(k & 1), double(k >> 1 & 1), double(k >> 2 & 1)});
  const double hi[3] = {1.0, 1.0, 1.0};
  const auto order = crushable::morton_order(xyz, kLo, hi);
  ASSERT_EQ(order.size(), 8u);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(order[k], static_cast<std::size_t>(7 - k));
}

TEST(SpatialOrder, NeighboursInSpaceStayCloseInTheOrder)
{
  // a shuffled 16^3 grid: consecutive points of a Z-order curve are on average less than two
  // spacings apart (a random order: about 0.66 x 16 spacings)
  const int n = 16;
  std::vector<int> cells(n * n * n);
  std::iota(cells.begin(), cells.end(), 0);
  std::shuffle(cells.begin(), cells.end(), std::mt19937(7));
  std::vector<double> xyz;
  for (int c : cells) xyz.insert(xyz.end(), {double(c % n), double(c / n % n), double(c / (n * n))});
  const double hi[3] = {n - 1.0, n - 1.0, n - 1.0};
  const auto order = crushable::morton_order(xyz, kLo, hi);
  double sum = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) d2 += std::pow(xyz[3 * order[k] + d] - xyz[3 * order[k - 1] + d], 2);
    sum += std::sqrt(d2);
  }
  EXPECT_LT(sum / (order.size() - 1), 2.0);
  auto sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);    // a permutation
}

TEST(SpatialOrder, FlatBoxAndTiesKeepTheInputOrder)
{
  // all points in the plane z = 0 of a box without height; the two at x = 1 tie
  const std::vector<double> xyz = {1, 0, 0, 0, 0, 0, 1, 0, 0};
  const double hi[3] = {1.0, 0.0, 0.0};
  const auto order = crushable::morton_order(xyz, kLo, hi);
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 0, 2}));
}
