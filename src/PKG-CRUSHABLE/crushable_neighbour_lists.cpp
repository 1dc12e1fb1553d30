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

void CrushableNeighbourLists::update(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart)
{
  Atom *atom = lmp->atom;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const bool reneighboured = built_at != lmp->neighbor->ncalls || built_at < 0;
  if (reneighboured || static_cast<int>(listed.size()) != nall || grouped != (apart != nullptr)) {
    build(lmp, reach, apart);
    return;
  }
  // Between reneighbourings the atoms keep their indices; erosion only gives some of them a reach
  // (new particles, newly exposed surface). Those join the lists; a listed atom whose reach grew
  // or vanished (not done by erosion), or whose group changed, needs a rebuild.
  std::vector<int> fresh;
  for (int i = 0; i < nall; ++i) {
    if (reach[i] < 0.0 && !listed[i]) continue;
    if (!listed[i]) {
      fresh.push_back(i);
    } else if (reach[i] < 0.0 || reach[i] > r[listed[i] - 1] || (apart && (*apart)[i] != group[listed[i] - 1])) {
      build(lmp, reach, apart);
      return;
    }
  }
  if (fresh.empty()) return;
  if (fresh.size() > std::max(kMostAdded, atoms.size() / 32)) {
    build(lmp, reach, apart);
    return;
  }
  add(lmp, reach, apart, fresh);
}

void CrushableNeighbourLists::build(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart)
{
  Atom *atom = lmp->atom;
  built_at = lmp->neighbor->ncalls;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  atoms.clear();
  for (int i = 0; i < nall; ++i)
    if (reach[i] >= 0.0) atoms.push_back(i);
  r.resize(atoms.size());
  owned.resize(atoms.size());
  grouped = apart != nullptr;
  group.resize(apart ? atoms.size() : 0);
  for (std::size_t p = 0; p < atoms.size(); ++p) {
    r[p] = reach[atoms[p]];
    owned[p] = atoms[p] < nlocal;
    if (apart) group[p] = (*apart)[atoms[p]];
  }
  gather_positions(lmp);
  try {
    search.build(x, r, owned, lmp->neighbor->skin, sides, apart ? &group : nullptr);
  } catch (const std::exception &e) {
    lmp->error->one(FLERR, "crushable pair styles: {}; a node or particle blew up: check the time step "
                           "and the material parameters", e.what());
  }
  make_atom_lists(nall);
}

// The points of `fresh` join at the end. Every atom has moved less than skin/2 since the last
// reneighbouring (LAMMPS's check), so two atoms approach each other by less than 2 skin before the
// next one: the new pairs are searched within r_i + r_j + 2 skin.
void CrushableNeighbourLists::add(LAMMPS *lmp, const std::vector<double> &reach, const std::vector<int> *apart,
                                  const std::vector<int> &fresh)
{
  const int first_new = static_cast<int>(atoms.size());
  for (const int i : fresh) {
    atoms.push_back(i);
    r.push_back(reach[i]);
    owned.push_back(i < lmp->atom->nlocal);
    if (apart) group.push_back((*apart)[i]);
  }
  gather_positions(lmp);
  try {
    search.add(x, r, owned, 2.0 * lmp->neighbor->skin, first_new, sides, apart ? &group : nullptr);
  } catch (const std::exception &e) {
    lmp->error->one(FLERR, "crushable pair styles: {}; a node or particle blew up: check the time step "
                           "and the material parameters", e.what());
  }
  make_atom_lists(static_cast<int>(listed.size()));
}

void LAMMPS_NS::gather_atom_positions(LAMMPS *lmp, const std::vector<int> &atoms, std::vector<Eigen::Vector3d> &x)
{
  double **ax = lmp->atom->x;
  x.resize(atoms.size());
  for (std::size_t p = 0; p < atoms.size(); ++p) {
    const int i = atoms[p];
    x[p] = Eigen::Vector3d(ax[i][0], ax[i][1], ax[i][2]);
  }
}

void CrushableNeighbourLists::gather_positions(LAMMPS *lmp)
{
  gather_atom_positions(lmp, atoms, x);
}

// ilist (the owned points, in point order) and each one's neighbours as atom indices
void CrushableNeighbourLists::make_atom_lists(int nall)
{
  listed.assign(nall, 0);
  for (std::size_t p = 0; p < atoms.size(); ++p) listed[atoms[p]] = static_cast<int>(p) + 1;
  fill_lists(atoms, search, [&](std::size_t p) { return owned[p] != 0; });
}

double CrushableNeighbourLists::memory_usage() const
{
  return static_cast<double>(lists_bytes() + (atoms.capacity() + listed.capacity()) * sizeof(int) +
                             group.capacity() * sizeof(int) + r.capacity() * sizeof(double) +
                             x.capacity() * sizeof(Eigen::Vector3d) +
                             owned.capacity() + search.memory_bytes());
}
