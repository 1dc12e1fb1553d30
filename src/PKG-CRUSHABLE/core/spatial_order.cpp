#include "spatial_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace crushable {
namespace {

// The 21 low bits of v spread to every third bit (bit k -> bit 3k).
std::uint64_t spread_bits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}    // namespace

std::vector<std::size_t> morton_order(const std::vector<double> &xyz, const double lo[3], const double hi[3])
{
  const std::size_t n = xyz.size() / 3;
  constexpr double kCells = 2097151.0;    // 2^21 - 1
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = 0;
    for (int d = 0; d < 3; ++d) {
      const double span = hi[d] - lo[d];
      const double u = span > 0.0 ? (xyz[3 * i + d] - lo[d]) / span : 0.0;
      const auto cell = static_cast<std::uint64_t>(std::clamp(u, 0.0, 1.0) * kCells);
      k |= spread_bits(cell) << d;
    }
    key[i] = k;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

}    // namespace crushable
