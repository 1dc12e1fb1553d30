// Neighbour lists of points of very different reach (pinballs of 0.3 mm beside 3 mm, smoothed
// particles), over only the points that interact: j is a neighbour of i when
//     |x_i - x_j| <= r_i + r_j + skin.
// LAMMPS's binned lists scan every atom of the neighbourhood, and in a graded mesh almost all of
// them (nodes, interior elements) carry no pinball; on the 99k-element perforation mesh one build
// cost 2 s. Here the points are split into levels of reach (each a factor of two below the one
// above), each level hashed into cells of 2 r_max + skin, and every pair is found once, from its
// point of larger reach, so small points never scan the wide stencils large ones need. No LAMMPS.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace crushable {

// Which sides of a pair list it. both: each owned side (full lists). once: one side over all ranks
// (half lists, for pairs that apply both forces of a pair, as LAMMPS's newton-on half lists): a pair
// of two owned points on one of them; an owned point and a ghost on the owned one only when the
// ghost lies above it (x_ghost - x_owned first nonzero in z, y, x positive). The rank that owns the
// ghost sees the same pair the other way round, with the opposite separation, and leaves it out.
enum class Sides { both, once };

class NeighbourSearch {
 public:
  // Lists for the owned points (owned[p] != 0); their neighbours may be owned or not (ghosts).
  // reach[p] >= 0; skin >= 0. Every pair within range is listed on the sides `sides` says, except
  // pairs of points in the same group, apart[p] == apart[q] >= 0 (no apart: every pair).
  void build(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
             const std::vector<char> &owned, double skin, Sides sides = Sides::both,
             const std::vector<int> *apart = nullptr);
  // Points that joined since the last build (they are points first_new .. x.size()-1; the earlier
  // ones are the same points as then, at the positions of x): their pairs with every point, and
  // with each other, are added to the lists, by a direct scan (cheap for a few points; the erosion
  // of a few elements per step would otherwise rebuild everything every step).
  void add(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
           const std::vector<char> &owned, double skin, int first_new, Sides sides = Sides::both,
           const std::vector<int> *apart = nullptr);
  // Bipartite lists: for each owned query point (query[p] != 0), the target points (target[q] != 0)
  // within range, except those of its own group of `apart` (as in build), and nothing else (a
  // point may be both: not its own neighbour). Queries that are not targets are never scanned
  // for, so only the targets are binned.
  void build_bipartite(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                       const std::vector<char> &owned, const std::vector<char> &query,
                       const std::vector<char> &target, double skin, const std::vector<int> *apart = nullptr);
  // Points first_new .. x.size()-1 joined since the last bipartite build, and the earlier points
  // `became_queries` turned into queries: their pairs are added, by a direct scan.
  void add_bipartite(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
                     const std::vector<char> &owned, const std::vector<char> &query,
                     const std::vector<char> &target, double skin, int first_new,
                     const std::vector<int> &became_queries, const std::vector<int> *apart = nullptr);
  int points() const { return static_cast<int>(offsets.size()) - 1; }
  int count(int p) const { return offsets[p + 1] - offsets[p]; }
  const int *neighbours(int p) const { return neighbour.data() + offsets[p]; }
  std::size_t pairs() const { return neighbour.size(); }
  std::size_t memory_bytes() const;

 private:
  std::vector<int> offsets = std::vector<int>(1, 0);    // CSR over all points (not-owned: none)
  std::vector<int> neighbour;
  std::vector<std::pair<int, int>> found;    // scratch: each pair once, (larger reach, other)
  void check(const std::vector<Eigen::Vector3d> &x, const std::vector<double> &reach,
             const std::vector<char> &owned, double skin, const std::vector<int> *apart = nullptr) const;
  void make_lists(int np);    // CSR of `found`, appended to the lists kept in offsets/neighbour
  // the pair p, q (in range, at least one owned) into `found` on the sides `sides` says
  void keep(const std::vector<Eigen::Vector3d> &x, const std::vector<char> &owned, int p, int q, Sides sides);
};

}    // namespace crushable
