#include "core/neighbour_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace crushable {

namespace {

constexpr int kLevels = 12;    // reaches below 2^-11 of the largest (and zero) share the last level

// The points of one level in cells of side 2 r_max + skin over their bounding box: dense when the
// box has few cells for its points, hashed otherwise (particles flown far apart).
struct Level {
  std::vector<int> points;
  double rmax = 0.0, cell = 1.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  long n[3] = {1, 1, 1};
  bool dense = true;
  std::vector<int> start;                               // dense: cell c holds sorted[start[c], start[c+1])
  std::unordered_map<std::uint64_t, std::pair<int, int>> hashed;    // hashed: key -> [begin, end)
  std::vector<int> sorted;

  long cell_of(double coordinate, int d) const
  {
    const long c = static_cast<long>(std::floor((coordinate - lo[d]) / cell));
    return std::clamp(c, 0L, n[d] - 1);
  }
  std::uint64_t key(long i, long j, long k) const
  {
    return (static_cast<std::uint64_t>(i) * static_cast<std::uint64_t>(n[1]) + static_cast<std::uint64_t>(j)) *
               static_cast<std::uint64_t>(n[2]) + static_cast<std::uint64_t>(k);
  }

  void bin(const std::vector<Eigen::Vector3d> &x, double skin)
  {
    cell = 2.0 * rmax + skin;
    if (!(cell > 0.0)) cell = 1.0;    // all reaches and the skin zero: only coincident points pair
    Eigen::Vector3d hi = x[points[0]];
    lo = hi;
    for (int p : points) {
      lo = lo.cwiseMin(x[p]);
      hi = hi.cwiseMax(x[p]);
    }
    // at most 1e6 cells along a side (a particle flown kilometres): larger cells, still a superset
    const double extent = (hi - lo).maxCoeff();
    if (extent / cell > 1e6) cell = extent / 1e6;
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) {
      n[d] = static_cast<long>(std::floor((hi[d] - lo[d]) / cell)) + 1;
      cells *= static_cast<double>(n[d]);
    }
    dense = cells <= 8.0 * static_cast<double>(points.size()) + 4096.0;
    std::vector<std::uint64_t> keys(points.size());
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Eigen::Vector3d &xp = x[points[m]];
      keys[m] = key(cell_of(xp[0], 0), cell_of(xp[1], 1), cell_of(xp[2], 2));
    }
    std::vector<int> order(points.size());
    for (std::size_t m = 0; m < order.size(); ++m) order[m] = static_cast<int>(m);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
    sorted.resize(points.size());
    for (std::size_t m = 0; m < order.size(); ++m) sorted[m] = points[order[m]];
    if (dense) {
      start.assign(static_cast<std::size_t>(cells) + 1, 0);
      for (auto k : keys) ++start[k + 1];
      for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    } else {
      hashed.clear();
      for (std::size_t m = 0; m < order.size(); ++m) {
        auto &range = hashed.try_emplace(keys[order[m]], static_cast<int>(m), static_cast<int>(m)).first->second;
        range.second = static_cast<int>(m) + 1;
      }
    }
  }

  // Calls visit(q) for every point q of cells within range of position xp (a superset of the
  // points within range); when the range spans more cells than the level has points, for all.
  template <class Visit> void for_each_near(const Eigen::Vector3d &xp, double range, Visit visit) const
  {
    long c0[3], c1[3];
    double span = 1.0;
    for (int d = 0; d < 3; ++d) {
      c0[d] = cell_of(xp[d] - range, d);
      c1[d] = cell_of(xp[d] + range, d);
      span *= static_cast<double>(c1[d] - c0[d] + 1);
    }
    if (span > static_cast<double>(points.size())) {
      for (int q : sorted) visit(q);
      return;
    }
    for (long i = c0[0]; i <= c1[0]; ++i)
      for (long j = c0[1]; j <= c1[1]; ++j)
        for (long k = c0[2]; k <= c1[2]; ++k) {
          const std::uint64_t c = key(i, j, k);
          int begin, end;
          if (dense) {
            begin = start[c];
            end = start[c + 1];
          } else {
            const auto it = hashed.find(c);
            if (it == hashed.end()) continue;
            begin = it->second.first;
            end = it->second.second;
          }
          for (int m = begin; m < end; ++m) visit(sorted[m]);
        }
  }
};

// The points p with include(p) sorted into levels of reach, a factor of two apart below the largest,
// and binned; level_of[p] is p's level (-1: left out).
template <class Include>
void make_levels(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach, double skin,
                 Include include, Level (&levels)[kLevels], std::vector<int> &level_of)
{
  const int np = static_cast<int>(x.size());
  double rtop = 0.0;
  for (int p = 0; p < np; ++p)
    if (include(p)) rtop = std::max(rtop, reach[p]);
  level_of.assign(np, -1);
  for (int p = 0; p < np; ++p) {
    if (!include(p)) continue;
    int k = kLevels - 1;
    if (reach[p] > 0.0) k = std::min(kLevels - 1, static_cast<int>(std::floor(std::log2(rtop / reach[p]))));
    level_of[p] = k;
    levels[k].points.push_back(p);
    levels[k].rmax = std::max(levels[k].rmax, reach[p]);
  }
  for (auto &level : levels)
    if (!level.points.empty()) level.bin(x, skin);
}

// The half-list rule of Sides::once: does the separation d = x_q - x_p point "up"?
bool points_up(const Eigen::Vector3d &d)
{
  if (d[2] != 0.0) return d[2] > 0.0;
  if (d[1] != 0.0) return d[1] > 0.0;
  return d[0] > 0.0;
}

// Points p and q in the same group of `apart` (never paired).
bool same_group(const std::vector<int> *apart, int p, int q)
{
  return apart && (*apart)[p] >= 0 && (*apart)[p] == (*apart)[q];
}

}    // namespace

void NeighbourSearch::keep(const std::vector<Eigen::Vector3d> &x, const std::vector<char> &owned, int p, int q,
                           Sides sides)
{
  if (sides == Sides::both) {
    if (owned[p]) found.emplace_back(p, q);
    if (owned[q]) found.emplace_back(q, p);
  } else if (owned[p] && owned[q]) {
    found.emplace_back(p, q);
  } else if (owned[p]) {
    if (points_up(x[q] - x[p])) found.emplace_back(p, q);
  } else if (points_up(x[p] - x[q])) {
    found.emplace_back(q, p);
  }
}

void NeighbourSearch::check(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                            const std::vector<char> &owned, double skin, const std::vector<int> *apart) const
{
  if (reach.size() != x.size() || owned.size() != x.size() || (apart && apart->size() != x.size()) || !(skin >= 0.0))
    throw std::invalid_argument("neighbour search: positions, reaches, owned flags and groups differ in size, or skin < 0");
  for (double r : reach)
    if (!(r >= 0.0) || !std::isfinite(r)) throw std::invalid_argument("neighbour search: a reach is negative or not finite");
  for (const auto &xp : x)
    if (!xp.allFinite()) throw std::invalid_argument("neighbour search: a position is not finite");
}

void NeighbourSearch::build(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                            const std::vector<char> &owned, double skin, Sides sides, const std::vector<int> *apart)
{
  check(x, reach, owned, skin, apart);
  const int np = static_cast<int>(x.size());
  std::vector<int> level_of;
  Level levels[kLevels];
  make_levels(x, reach, skin, [](int) { return true; }, levels, level_of);

  // every pair once, from the point of the larger reach's level (within a level, from the lower
  // index); kept for each side that is owned
  found.clear();
  for (int p = 0; p < np; ++p) {
    const int kp = level_of[p];
    for (int k = kp; k < kLevels; ++k) {
      const Level &level = levels[k];
      if (level.points.empty()) continue;
      level.for_each_near(x[p], reach[p] + level.rmax + skin, [&](int q) {
        if (k == kp && q <= p) return;
        if ((!owned[p] && !owned[q]) || same_group(apart, p, q)) return;
        const double cut = reach[p] + reach[q] + skin;
        if ((x[p] - x[q]).squaredNorm() > cut * cut) return;
        keep(x, owned, p, q, sides);
      });
    }
  }
  offsets.assign(1, 0);
  neighbour.clear();
  make_lists(np);
}

void NeighbourSearch::add(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                          const std::vector<char> &owned, double skin, int first_new, Sides sides,
                          const std::vector<int> *apart)
{
  check(x, reach, owned, skin, apart);
  const int np = static_cast<int>(x.size());
  if (first_new != points() || first_new > np)
    throw std::invalid_argument("neighbour search: the points to add do not follow the listed ones");
  found.clear();
  for (int p = first_new; p < np; ++p)
    for (int q = 0; q < p; ++q) {
      if ((!owned[p] && !owned[q]) || same_group(apart, p, q)) continue;
      const double cut = reach[p] + reach[q] + skin;
      if ((x[p] - x[q]).squaredNorm() > cut * cut) continue;
      keep(x, owned, p, q, sides);
    }
  make_lists(np);
}

void NeighbourSearch::build_bipartite(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                                      const std::vector<char> &owned, const std::vector<char> &query,
                                      const std::vector<char> &target, double skin, const std::vector<int> *apart)
{
  check(x, reach, owned, skin, apart);
  if (query.size() != x.size() || target.size() != x.size())
    throw std::invalid_argument("neighbour search: query or target flags differ in size from the positions");
  const int np = static_cast<int>(x.size());
  std::vector<int> level_of;
  Level levels[kLevels];
  make_levels(x, reach, skin, [&](int p) { return target[p] != 0; }, levels, level_of);
  found.clear();
  for (int p = 0; p < np; ++p) {
    if (!query[p] || !owned[p]) continue;
    for (const Level &level : levels) {
      if (level.points.empty()) continue;
      level.for_each_near(x[p], reach[p] + level.rmax + skin, [&](int q) {
        const double cut = reach[p] + reach[q] + skin;
        if (q != p && !same_group(apart, p, q) && (x[p] - x[q]).squaredNorm() <= cut * cut) found.emplace_back(p, q);
      });
    }
  }
  offsets.assign(1, 0);
  neighbour.clear();
  make_lists(np);
}

void NeighbourSearch::add_bipartite(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                                    const std::vector<char> &owned, const std::vector<char> &query,
                                    const std::vector<char> &target, double skin, int first_new,
                                    const std::vector<int> &became_queries, const std::vector<int> *apart)
{
  check(x, reach, owned, skin, apart);
  const int np = static_cast<int>(x.size());
  if (first_new != points() || first_new > np || query.size() != x.size() || target.size() != x.size())
    throw std::invalid_argument("neighbour search: the points to add do not follow the listed ones");
  std::vector<char> scanned(np, 0);    // new points and new queries: they search all others
  for (int p = first_new; p < np; ++p) scanned[p] = 1;
  for (int p : became_queries) scanned[p] = 1;
  auto in_range = [&](int p, int q) {
    const double cut = reach[p] + reach[q] + skin;
    return (x[p] - x[q]).squaredNorm() <= cut * cut;
  };
  found.clear();
  for (int p = 0; p < np; ++p) {
    if (!scanned[p]) continue;
    for (int q = 0; q < np; ++q) {
      if (q == p || same_group(apart, p, q) || !in_range(p, q)) continue;
      if (query[p] && owned[p] && target[q]) found.emplace_back(p, q);
      // an old query that the new target p joins (a scanned q finds that pair itself)
      if (p >= first_new && target[p] && query[q] && owned[q] && !scanned[q]) found.emplace_back(q, p);
    }
  }
  make_lists(np);
}

void NeighbourSearch::make_lists(int np)
{
  if (found.size() + neighbour.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::length_error("neighbour search: more than 2^31 neighbours");
  const int kept = points();
  std::vector<int> counts(static_cast<std::size_t>(np) + 1, 0);
  for (int p = 0; p < kept; ++p) counts[p + 1] = offsets[p + 1] - offsets[p];
  for (const auto &pq : found) ++counts[pq.first + 1];
  for (int p = 0; p < np; ++p) counts[p + 1] += counts[p];
  std::vector<int> merged(static_cast<std::size_t>(counts[np]));
  std::vector<int> fill(counts.begin(), counts.end() - 1);
  for (int p = 0; p < kept; ++p)
    for (int k = offsets[p]; k < offsets[p + 1]; ++k) merged[fill[p]++] = neighbour[k];
  for (const auto &pq : found) merged[fill[pq.first]++] = pq.second;
  offsets.swap(counts);
  neighbour.swap(merged);
}

std::size_t NeighbourSearch::memory_bytes() const
{
  return (offsets.capacity() + neighbour.capacity()) * sizeof(int) + found.capacity() * sizeof(std::pair<int, int>);
}

}    // namespace crushable
