#include "crushable_neighbour_lists.h"

#include "atom.h"
#include "error.h"
#include "lammps.h"
#include "neighbor.h"

#include <stdexcept>

using namespace LAMMPS_NS;

void CrushableNeighbourLists::update(LAMMPS *lmp, const std::vector<double> &reach)
{
  Atom *atom = lmp->atom;
  if (built_at == lmp->neighbor->ncalls && built_at >= 0) return;
  built_at = lmp->neighbor->ncalls;
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  ilist.clear();
  atoms.clear();
  for (int i = 0; i < nall; ++i)
    if (reach[i] >= 0.0) {
      if (i < nlocal) ilist.push_back(i);
      atoms.push_back(i);
    }
  std::vector<Eigen::Vector3d> x(atoms.size());
  std::vector<double> r(atoms.size());
  std::vector<char> owned(atoms.size());
  double **ax = atom->x;
  for (std::size_t p = 0; p < atoms.size(); ++p) {
    const int i = atoms[p];
    x[p] = Eigen::Vector3d(ax[i][0], ax[i][1], ax[i][2]);
    r[p] = reach[i];
    owned[p] = i < nlocal;
  }
  try {
    search.build(x, r, owned, lmp->neighbor->skin);
  } catch (const std::exception &e) {
    lmp->error->one(FLERR, "crushable pair styles: {}; a node or particle blew up: check the time step "
                           "and the material parameters", e.what());
  }
  // locals come first among the searched points, so point ii is ilist[ii]
  offsets.assign(ilist.size() + 1, 0);
  jatoms.clear();
  for (std::size_t ii = 0; ii < ilist.size(); ++ii) {
    const int *q = search.neighbours(static_cast<int>(ii));
    for (int k = 0; k < search.count(static_cast<int>(ii)); ++k) jatoms.push_back(atoms[q[k]]);
    offsets[ii + 1] = static_cast<int>(jatoms.size());
  }
}

double CrushableNeighbourLists::memory_usage() const
{
  return static_cast<double>((ilist.capacity() + atoms.capacity() + offsets.capacity() + jatoms.capacity()) * sizeof(int) +
                             search.memory_bytes());
}
