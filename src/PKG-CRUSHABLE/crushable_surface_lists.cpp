#include "crushable_surface_lists.h"

#include "crushable_neighbour_lists.h"

#include "atom.h"
#include "error.h"
#include "lammps.h"
#include "neighbor.h"

#include <algorithm>
#include <stdexcept>

using namespace LAMMPS_NS;

namespace {
// Above this many new points (and 1/32 of those listed) one rebuild is cheaper than their scans.
constexpr std::size_t kMostAdded = 64;
}    // namespace

bool CrushableSurfaceLists::stale(LAMMPS *lmp) const
{
  const int nall = lmp->atom->nlocal + lmp->atom->nghost;
  return built_at != lmp->neighbor->ncalls || built_at < 0 || static_cast<int>(listed.size()) != nall;
}

void CrushableSurfaceLists::update(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<char> &query,
                                   const std::vector<char> &target, const std::vector<int> &apart)
{
  if (stale(lmp)) {
    build(lmp, reach, query, target, apart);
    return;
  }
  const int nall = lmp->atom->nlocal + lmp->atom->nghost;
  std::vector<int> fresh, became_queries;
  for (int i = 0; i < nall; ++i) {
    const int p = listed[i] - 1;
    if (p < 0) {
      if (reach[i] >= 0.0 && (query[i] || target[i])) fresh.push_back(i);
      continue;
    }
    // a listed atom asking for more reach, or becoming a target, would miss pairs: rebuild (one
    // that stops being a target stays in the lists until then, and the pair passes over it)
    if (reach[i] > r[p] || (target[i] && !is_target[p])) {
      build(lmp, reach, query, target, apart);
      return;
    }
    // an element that became a particle leaves its body's group: its new list (below) holds every
    // body's elements; the lists it is in stay as they are
    group[p] = apart[i];
    if (query[i] && !is_query[p]) became_queries.push_back(p);
  }
  if (fresh.empty() && became_queries.empty()) return;
  if (fresh.size() + became_queries.size() > std::max(kMostAdded, atoms.size() / 32)) {
    build(lmp, reach, query, target, apart);
    return;
  }
  const int first_new = static_cast<int>(atoms.size());
  for (const int i : fresh) {
    atoms.push_back(i);
    r.push_back(reach[i]);
    owned.push_back(i < lmp->atom->nlocal);
    is_query.push_back(query[i]);
    is_target.push_back(target[i]);
    group.push_back(apart[i]);
  }
  for (const int p : became_queries) is_query[p] = 1;
  gather_positions(lmp);
  // every atom moved less than skin/2 since the last reneighbouring: pairs within 2 skin more
  try {
    search.add_bipartite(x, r, owned, is_query, is_target, 2.0 * lmp->neighbor->skin, first_new, became_queries,
                         &group);
  } catch (const std::exception &e) {
    lmp->error->one(FLERR, "pair crushable/contact: {}; a node or particle blew up: check the time step "
                           "and the material parameters", e.what());
  }
  make_atom_lists(nall);
}

void CrushableSurfaceLists::build(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<char> &query,
                                  const std::vector<char> &target, const std::vector<int> &apart)
{
  Atom *atom = lmp->atom;
  built_at = lmp->neighbor->ncalls;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  atoms.clear();
  r.clear();
  owned.clear();
  is_query.clear();
  is_target.clear();
  group.clear();
  for (int i = 0; i < nall; ++i) {
    if (reach[i] < 0.0 || (!query[i] && !target[i])) continue;
    atoms.push_back(i);
    r.push_back(reach[i]);
    owned.push_back(i < nlocal);
    is_query.push_back(query[i]);
    is_target.push_back(target[i]);
    group.push_back(apart[i]);
  }
  gather_positions(lmp);
  try {
    search.build_bipartite(x, r, owned, is_query, is_target, lmp->neighbor->skin, &group);
  } catch (const std::exception &e) {
    lmp->error->one(FLERR, "pair crushable/contact: {}; a node or particle blew up: check the time step "
                           "and the material parameters", e.what());
  }
  make_atom_lists(nall);
}

void CrushableSurfaceLists::gather_positions(LAMMPS *lmp)
{
  gather_atom_positions(lmp, atoms, x);
}

void CrushableSurfaceLists::make_atom_lists(int nall)
{
  listed.assign(nall, 0);
  for (std::size_t p = 0; p < atoms.size(); ++p) listed[atoms[p]] = static_cast<int>(p) + 1;
  fill_lists(atoms, search, [&](std::size_t p) { return owned[p] && is_query[p]; });
  list_index.assign(nall, -1);
  for (int ii = 0; ii < inum(); ++ii) list_index[atom(ii)] = ii;
}

double CrushableSurfaceLists::memory_usage() const
{
  return static_cast<double>(lists_bytes() + (atoms.capacity() + listed.capacity() + list_index.capacity()) * sizeof(int) +
                             r.capacity() * sizeof(double) + x.capacity() * sizeof(Eigen::Vector3d) +
                             owned.capacity() + is_query.capacity() + is_target.capacity() + group.capacity() * sizeof(int) +
                             search.memory_bytes());
}
