// The neighbour search of the contact and SPH pairs (core/neighbour_search.h) against a search of
// all pairs: the same neighbours, for graded reaches, zero reaches, ghosts and far-flung points.
#include "core/neighbour_search.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <vector>

using Vec3 = Eigen::Vector3d;

namespace {

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> reach;
  std::vector<char> owned;
};

// neighbours of every owned point by testing all pairs (none of the same group of apart)
std::vector<std::set<int>> all_pairs(const Cloud &c, double skin, const std::vector<int> *apart = nullptr)
{
  std::vector<std::set<int>> lists(c.x.size());
  for (std::size_t p = 0; p < c.x.size(); ++p)
    for (std::size_t q = 0; q < c.x.size(); ++q) {
      const double cut = c.reach[p] + c.reach[q] + skin;
      if (apart && (*apart)[p] >= 0 && (*apart)[p] == (*apart)[q]) continue;
      if (p != q && c.owned[p] && (c.x[p] - c.x[q]).squaredNorm() <= cut * cut) lists[p].insert(static_cast<int>(q));
    }
  return lists;
}

void expect_same_lists(const crushable::NeighbourSearch &search, const Cloud &c, double skin,
                       const std::vector<int> *apart = nullptr)
{
  const auto expected = all_pairs(c, skin, apart);
  std::size_t total = 0;
  for (std::size_t p = 0; p < c.x.size(); ++p) {
    const int *list = search.neighbours(static_cast<int>(p));
    std::vector<int> got(list, list + search.count(static_cast<int>(p)));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "point " << p << " lists a neighbour twice";
    EXPECT_EQ(std::set<int>(got.begin(), got.end()), expected[p]) << "point " << p;
    total += expected[p].size();
  }
  EXPECT_EQ(search.pairs(), total);
  EXPECT_GT(total, 0u);    // the cloud is dense enough to have pairs at all
}

void expect_same_lists(const Cloud &c, double skin)
{
  crushable::NeighbourSearch search;
  search.build(c.x, c.reach, c.owned, skin);
  expect_same_lists(search, c, skin);
}

}    // namespace

// A graded cloud as in the perforation mesh: many small reaches (0.3 mm) packed near an axis, few
// large ones (up to 3 mm) around them, one in ten with no pinball at all, a quarter of them ghosts.
TEST(NeighbourSearch, GradedReachesMatchAllPairs)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (int p = 0; p < 3000; ++p) {
    const double radial = 0.05 * u(rng) * u(rng);    // denser near the axis
    c.x.emplace_back(0.025 * u(rng), radial * (2.0 * u(rng) - 1.0), radial * (2.0 * u(rng) - 1.0));
    const double r = 3e-4 * (1.0 + 9.0 * radial / 0.05 * u(rng));
    c.reach.push_back(u(rng) < 0.1 ? 0.0 : r);
    c.owned.push_back(u(rng) < 0.75);
  }
  expect_same_lists(c, 5e-4);
  expect_same_lists(c, 0.0);
}

// Points added after a build (erosion between reneighbourings: new particles, newly exposed
// surface), a few at a time, owned or ghosts, among themselves too: the lists equal one build of
// all of them, with no pair twice.
TEST(NeighbourSearch, AddedPointsMatchAllPairs)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (int p = 0; p < 1200; ++p) {
    c.x.emplace_back(0.02 * u(rng), 0.02 * u(rng), 0.01 * u(rng));
    c.reach.push_back(2e-4 + 8e-4 * u(rng));
    c.owned.push_back(u(rng) < 0.8);
  }
  const double skin = 5e-4;
  crushable::NeighbourSearch search;
  Cloud part = c;
  part.x.resize(900);
  part.reach.resize(900);
  part.owned.resize(900);
  search.build(part.x, part.reach, part.owned, skin);
  for (int batch : {1, 7, 40, 252}) {
    const int first = static_cast<int>(part.x.size());
    for (int p = first; p < first + batch; ++p) {
      part.x.push_back(c.x[p]);
      part.reach.push_back(c.reach[p]);
      part.owned.push_back(c.owned[p]);
    }
    search.add(part.x, part.reach, part.owned, skin, first);
    expect_same_lists(search, part, skin);
  }
  EXPECT_EQ(search.points(), 1200);
  // the added points must follow the listed ones
  EXPECT_THROW(search.add(part.x, part.reach, part.owned, skin, 5), std::invalid_argument);
}

// Reaches spanning more than the levels (1e-9 to 1e-2 m) and particles flown metres and kilometres apart, which
// the search must hash rather than bin densely.
TEST(NeighbourSearch, ExtremeRatiosAndFarPointsMatchAllPairs)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  for (int p = 0; p < 1500; ++p) {
    const bool far = p % 50 == 0;
    const double s = far ? 20.0 : 0.02;
    c.x.emplace_back(s * u(rng), s * u(rng), s * u(rng));
    c.reach.push_back(std::pow(10.0, -9.0 + 7.0 * u(rng)));
    c.owned.push_back(p % 3 != 0);
  }
  // a tight pair far out, so the hashed case has pairs too
  c.x.emplace_back(3e4, 3e4, 3e4);
  c.x.emplace_back(3e4, 3e4, 3e4 + 0.001);
  for (int k = 0; k < 2; ++k) {
    c.reach.push_back(1e-3);
    c.owned.push_back(1);
  }
  expect_same_lists(c, 1e-4);
}

// Coincident points (reach zero, skin zero) are neighbours: the distance 0 is within 0 + 0 + 0.
TEST(NeighbourSearch, CoincidentPointsAndBadInput)
{
  Cloud c;
  c.x = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)};
  c.reach = {0.0, 0.0, 0.0};
  c.owned = {1, 1, 1};
  expect_same_lists(c, 0.0);
  crushable::NeighbourSearch search;
  c.reach[1] = -1.0;
  EXPECT_THROW(search.build(c.x, c.reach, c.owned, 0.0), std::invalid_argument);
  c.reach[1] = 0.0;
  c.x[2] = Vec3(std::nan(""), 0, 0);
  EXPECT_THROW(search.build(c.x, c.reach, c.owned, 0.0), std::invalid_argument);
}

// The particle - surface lists: each owned query point lists exactly the target points in range
// (a point both query and target not itself), after a build and after points joined and earlier
// targets turned into queries (elements converted into particles), against all pairs.
TEST(NeighbourSearch, BipartiteListsMatchAllPairs)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 2000;
  Cloud c;
  std::vector<char> query(n), target(n);
  for (int p = 0; p < n; ++p) {
    c.x.emplace_back(0.02 * u(rng), 0.02 * u(rng), 0.01 * u(rng));
    const bool is_target = u(rng) < 0.6;    // surface elements with their extents, or particles
    c.reach.push_back(is_target ? 4e-4 + 1.2e-3 * u(rng) : 2e-4 + 3e-4 * u(rng));
    c.owned.push_back(u(rng) < 0.8);
    target[p] = is_target;
    query[p] = !is_target || u(rng) < 0.05;
  }
  const double skin = 5e-4;
  auto expect_bipartite = [&](const crushable::NeighbourSearch &search, int np, double cut_skin,
                              const std::vector<int> *apart = nullptr) {
    std::size_t total = 0;
    for (int p = 0; p < np; ++p) {
      std::set<int> expected;
      for (int q = 0; q < np; ++q) {
        const double cut = c.reach[p] + c.reach[q] + cut_skin;
        const bool same = apart && (*apart)[p] >= 0 && (*apart)[p] == (*apart)[q];
        if (q != p && !same && query[p] && c.owned[p] && target[q] && (c.x[p] - c.x[q]).squaredNorm() <= cut * cut)
          expected.insert(q);
      }
      const int *list = search.neighbours(p);
      std::vector<int> got(list, list + search.count(p));
      std::sort(got.begin(), got.end());
      EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "point " << p << " twice";
      EXPECT_EQ(std::set<int>(got.begin(), got.end()), expected) << "point " << p;
      total += expected.size();
    }
    EXPECT_GT(total, 0u);
  };
  crushable::NeighbourSearch search;
  const int first = 1700;
  std::vector<Vec3> x(c.x.begin(), c.x.begin() + first);
  std::vector<double> reach(c.reach.begin(), c.reach.begin() + first);
  std::vector<char> owned(c.owned.begin(), c.owned.begin() + first), q(query.begin(), query.begin() + first),
      t(target.begin(), target.begin() + first);
  search.build_bipartite(x, reach, owned, q, t, skin);
  expect_bipartite(search, first, skin);
  // 300 join; 40 earlier targets become queries too (with the larger skin of an extension)
  std::vector<int> became;
  for (int p = 0; p < first && became.size() < 40; ++p)
    if (target[p] && !query[p] && c.owned[p]) {
      query[p] = 1;
      became.push_back(p);
    }
  search.add_bipartite(c.x, c.reach, c.owned, query, target, skin, first, became);
  // the new pairs are those within the skin given to the extension (the same here)
  expect_bipartite(search, n, skin);

  // groups kept apart (a node is not listed with its own body's elements; -1 meets every group),
  // in a build and in an extension
  std::vector<int> group(n);
  for (int p = 0; p < n; ++p) group[p] = static_cast<int>(3.0 * u(rng)) - 1;
  std::vector<int> first_groups(group.begin(), group.begin() + first);
  crushable::NeighbourSearch apart;
  for (int p : became) q[p] = 1;
  apart.build_bipartite(x, reach, owned, q, t, skin, &first_groups);
  expect_bipartite(apart, first, skin, &group);
  apart.add_bipartite(c.x, c.reach, c.owned, query, target, skin, first, {}, &group);
  expect_bipartite(apart, n, skin, &group);
}

// Half lists (Sides::once) on two "ranks" that each own half of a cloud and see the other half as
// ghosts: every pair within range is listed exactly once over both ranks, before and after points
// join, and a pair of two owned points on the rank that owns both.
TEST(NeighbourSearch, HalfListsListEveryPairOnceOverRanks)
{
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 1500, first_added = 1400;
  std::vector<Vec3> x;
  std::vector<double> reach;
  for (int p = 0; p < n; ++p) {
    // a lattice plane z = const for some, so that the rule's tie-breaks on y and x are exercised
    const double z = p % 5 == 0 ? 0.005 : 0.01 * u(rng);
    x.emplace_back(0.02 * u(rng), 0.02 * u(rng), z);
    reach.push_back(2e-4 + 6e-4 * u(rng));
  }
  const double skin = 3e-4;
  std::set<std::pair<int, int>> expected;
  for (int p = 0; p < n; ++p)
    for (int q = p + 1; q < n; ++q) {
      const double cut = reach[p] + reach[q] + skin;
      if ((x[p] - x[q]).squaredNorm() <= cut * cut) expected.emplace(p, q);
    }
  ASSERT_GT(expected.size(), 1000u);
  auto listed_once = [&](int np) {
    std::map<std::pair<int, int>, int> seen;
    for (int rank = 0; rank < 2; ++rank) {
      std::vector<char> owned(np);
      for (int p = 0; p < np; ++p) owned[p] = (x[p][0] < 0.01) == (rank == 0);
      crushable::NeighbourSearch search;
      std::vector<Vec3> xs(x.begin(), x.begin() + first_added);
      std::vector<double> rs(reach.begin(), reach.begin() + first_added);
      std::vector<char> os(owned.begin(), owned.begin() + first_added);
      search.build(xs, rs, os, skin, crushable::Sides::once);
      if (np > first_added) {
        xs.assign(x.begin(), x.begin() + np);
        rs.assign(reach.begin(), reach.begin() + np);
        os = owned;
        search.add(xs, rs, os, skin, first_added, crushable::Sides::once);
      }
      for (int p = 0; p < np; ++p)
        for (int k = 0; k < search.count(p); ++k) {
          const int q = search.neighbours(p)[k];
          EXPECT_TRUE(owned[p]) << "a ghost has a list";
          ++seen[{std::min(p, q), std::max(p, q)}];
        }
    }
    std::size_t count = 0;
    for (const auto &pq : expected) {
      if (pq.second >= np) continue;
      ++count;
      EXPECT_EQ(seen[pq], 1) << "pair " << pq.first << " " << pq.second;
    }
    EXPECT_EQ(seen.size(), count);    // and nothing out of range
  };
  listed_once(first_added);
  listed_once(n);
}

// Groups kept apart (the bodies, for the contact with SPH): no pair of one group is listed, pairs of
// two groups and of a point in no group (-1) are, after a build and after points joined.
TEST(NeighbourSearch, GroupsKeptApartMatchAllPairs)
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cloud c;
  std::vector<int> apart;
  for (int p = 0; p < 1500; ++p) {
    c.x.emplace_back(0.02 * u(rng), 0.02 * u(rng), 0.01 * u(rng));
    c.reach.push_back(2e-4 + 8e-4 * u(rng));
    c.owned.push_back(u(rng) < 0.8);
    apart.push_back(static_cast<int>(3.0 * u(rng)) - 1);    // -1, 0 or 1
  }
  const double skin = 3e-4;
  crushable::NeighbourSearch search;
  search.build(c.x, c.reach, c.owned, skin, crushable::Sides::both, &apart);
  expect_same_lists(search, c, skin, &apart);
  // points joining in two batches
  Cloud part = c;
  std::vector<int> part_apart(apart.begin(), apart.begin() + 1400);
  part.x.resize(1400);
  part.reach.resize(1400);
  part.owned.resize(1400);
  search.build(part.x, part.reach, part.owned, skin, crushable::Sides::both, &part_apart);
  for (int p = 1400; p < 1500; ++p) {
    part.x.push_back(c.x[p]);
    part.reach.push_back(c.reach[p]);
    part.owned.push_back(c.owned[p]);
    part_apart.push_back(apart[p]);
  }
  search.add(part.x, part.reach, part.owned, skin, 1400, crushable::Sides::both, &part_apart);
  expect_same_lists(search, part, skin, &part_apart);
  apart.pop_back();
  EXPECT_THROW(search.build(c.x, c.reach, c.owned, skin, crushable::Sides::both, &apart), std::invalid_argument);
}
