/* -*- c++ -*- ----------------------------------------------------------
   crushable: the lists of pair crushable/contact's particle - surface contact: for each local
   particle, the surface elements (local and ghost) whose faces it may touch, by the bipartite search
   of core/neighbour_search.h (only the targets are binned, and no element - element pair is ever
   looked at; before the first particle there is nothing to search). Rebuilt after every
   reneighbouring of LAMMPS, extended between them: new particles and newly exposed elements join,
   and an element that became a particle gets a list of its own (it stays in the others' lists
   until the next build; the pair passes over it there).
------------------------------------------------------------------------- */
#ifndef LMP_CRUSHABLE_SURFACE_LISTS_H
#define LMP_CRUSHABLE_SURFACE_LISTS_H

#include "crushable_neighbour_lists.h"

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {
class LAMMPS;

class CrushableSurfaceLists : public CrushableAtomLists {
 public:
  // Atoms with reach[i] >= 0 are points; query[i]: a local one gets a list; target[i]: it may be in
  // the lists, j listed for i when |x_i - x_j| <= reach_i + reach_j + skin, unless
  // apart[i] == apart[j] >= 0 (a node is not listed with its own body's elements). All have
  // nlocal + nghost entries. A listed atom must not ask for a larger reach than it was listed with,
  // nor become a target, before LAMMPS reneighbours (that rebuilds).
  void update(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<char> &query,
              const std::vector<char> &target, const std::vector<int> &apart);
  void invalidate() { built_at = -1; }
  bool stale(LAMMPS *lmp) const;
  double listed_reach(int i) const { return i < static_cast<int>(listed.size()) && listed[i] ? r[listed[i] - 1] : -1.0; }
  // the list of local atom i (-1: none); the lists themselves are CrushableAtomLists'
  int list_of(int i) const { return i < static_cast<int>(list_index.size()) ? list_index[i] : -1; }
  double memory_usage() const;

 private:
  bigint built_at = -1;
  std::vector<int> atoms, listed, list_index;
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  std::vector<char> owned, is_query, is_target;
  std::vector<int> group;    // apart of each listed point
  crushable::NeighbourSearch search;
  void build(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<char> &query,
             const std::vector<char> &target, const std::vector<int> &apart);
  void gather_positions(LAMMPS *lmp);
  void make_atom_lists(int nall);
};

}    // namespace LAMMPS_NS

#endif
