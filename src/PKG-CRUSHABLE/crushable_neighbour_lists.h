/* -*- c++ -*- ----------------------------------------------------------
   crushable: neighbour lists of the pairs over only the atoms that interact (surface elements and
   particles for contact: full lists; particles for SPH: half lists, each pair once over all ranks),
   by core/neighbour_search.h; rebuilt after every
   reneighbouring of LAMMPS (neighbor->ncalls), so ghosts and indices are always this build's, and
   extended between reneighbourings by the atoms that erosion has just given a reach (new particles,
   newly exposed surface), so that a conversion needs no reneighbouring.
   The pairs request no list from LAMMPS: its binned lists scan every node and interior element
   in each stencil, which on the 99k-element perforation mesh cost 2 s per build.
------------------------------------------------------------------------- */
#ifndef LMP_CRUSHABLE_NEIGHBOUR_LISTS_H
#define LMP_CRUSHABLE_NEIGHBOUR_LISTS_H

#include "core/neighbour_search.h"

#include "lmptype.h"

#include <cstddef>
#include <vector>

namespace LAMMPS_NS {
class LAMMPS;

// The positions of the atoms of `atoms` (indices), into x.
void gather_atom_positions(LAMMPS *lmp, const std::vector<int> &atoms, std::vector<Eigen::Vector3d> &x);

// Lists of local atoms over local and ghost atoms, as atom indices in CSR form: what both pairs'
// list classes (this file's and crushable_surface_lists.h) hand to their loops.
class CrushableAtomLists {
 public:
  // the local atoms with a list, and each one's neighbours as atom indices
  int inum() const { return static_cast<int>(ilist.size()); }
  int atom(int ii) const { return ilist[ii]; }
  int count(int ii) const { return offsets[ii + 1] - offsets[ii]; }
  const int *neighbours(int ii) const { return jatoms.data() + offsets[ii]; }

 protected:
  std::vector<int> ilist;             // local atoms with lists
  std::vector<int> offsets, jatoms;   // neighbours as atom indices, CSR over ilist
  // the lists of the searched points p (atom atoms[p]) for which has_list(p), from the search
  template <class HasList>
  void fill_lists(const std::vector<int> &atoms, const crushable::NeighbourSearch &search, HasList has_list)
  {
    ilist.clear();
    offsets.assign(1, 0);
    jatoms.clear();
    for (std::size_t p = 0; p < atoms.size(); ++p) {
      if (!has_list(p)) continue;
      ilist.push_back(atoms[p]);
      const int *q = search.neighbours(static_cast<int>(p));
      for (int k = 0; k < search.count(static_cast<int>(p)); ++k) jatoms.push_back(atoms[q[k]]);
      offsets.push_back(static_cast<int>(jatoms.size()));
    }
  }
  std::size_t lists_bytes() const
  {
    return (ilist.capacity() + offsets.capacity() + jatoms.capacity()) * sizeof(int);
  }
};

class CrushableNeighbourLists : public CrushableAtomLists {
 public:
  // full lists (every pair on each local side) or half lists (each pair once over all ranks)
  explicit CrushableNeighbourLists(crushable::Sides sides = crushable::Sides::both) : sides(sides) {}
  // Lists of the local atoms i with reach[i] >= 0 (others: reach < 0, left out) over local and ghost
  // atoms j of reach[j] >= 0, j listed when |x_i - x_j| <= reach_i + reach_j + skin (neighbor->skin),
  // built when LAMMPS has reneighboured since the last call; otherwise atoms that have newly got a
  // reach are added (within reach_i + reach_j + 2 skin). reach has nlocal + nghost entries. With
  // apart (nlocal + nghost entries), atoms of the same group apart[i] == apart[j] >= 0 are never
  // paired; an atom's group must not change while it is listed (a change rebuilds the lists).
  void update(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart = nullptr);
  void invalidate() { built_at = -1; }
  // (the lists of CrushableAtomLists: ii is not i's rank among the locals once atoms were added)
  double memory_usage() const;

 private:
  crushable::Sides sides;
  bigint built_at = -1;              // neighbor->ncalls of the last build
  std::vector<int> atoms;            // the atom of each searched point
  std::vector<int> listed;           // per atom: its point + 1, 0 if not searched
  std::vector<Eigen::Vector3d> x;    // the points' positions, reaches, owned flags
  std::vector<double> r;
  std::vector<char> owned;
  bool grouped = false;              // built with apart
  std::vector<int> group;            // the points' groups of apart (empty without)
  crushable::NeighbourSearch search;
  void build(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart);
  void add(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart,
           const std::vector<int> &fresh);
  void gather_positions(LAMMPS *lmp);
  void make_atom_lists(int nall);
};

}    // namespace LAMMPS_NS

#endif
