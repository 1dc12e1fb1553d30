/* ----------------------------------------------------------------------
   crushable: compute ID group crushable/fragments/atom fix-ID

   Per-atom array, on the particles of the group (zero elsewhere): 1 mean fragment dimension b of
   eq. (32) (m; 0 if the particle never passed D_T), 2 number of fragments m / (rho_0 b^3) (< 1: the
   particle is that part of one fragment spanning several particles), 3 mass of one fragment
   rho_0 b^3 (kg, N4; not capped at the particle's mass, N11), 4 the fragmentation strain rate of
   eq. (32) (1/s), 5 the time t_F at which fragmentation began (s; -1 if not). A particle that never
   fragmented is one fragment of its own mass.
------------------------------------------------------------------------- */

#include "compute_crushable_fragments_atom.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "core/element_material.h"
#include "core/fragments.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

ComputeCrushableFragmentsAtom::ComputeCrushableFragmentsAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), elements(nullptr), nmax(0), values(nullptr)
{
  if (narg != 4)
    error->all(FLERR, "compute crushable/fragments/atom needs exactly one argument: the ID of a fix crushable/tet");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "compute crushable/fragments/atom requires 'units si' (the crushable package works in "
                      "SI units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[3];
  peratom_flag = 1;
  size_peratom_cols = 5;
}

ComputeCrushableFragmentsAtom::~ComputeCrushableFragmentsAtom()
{
  memory->destroy(values);
}

void ComputeCrushableFragmentsAtom::init()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "compute crushable/fragments/atom: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<CrushableElements *>(fix);
}

void ComputeCrushableFragmentsAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, size_peratom_cols, "crushable/fragments/atom:values");
    array_atom = values;
  }
  const int iparticles = group->find(CrushableMesh::kParticlesGroup);
  const int particles_bit = iparticles >= 0 ? group->bitmask[iparticles] : 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    double *o = values[i];
    for (int c = 0; c < size_peratom_cols; ++c) o[c] = 0.0;
    if (!(atom->mask[i] & groupbit) || !(atom->mask[i] & particles_bit)) continue;
    const crushable::PointScalars s = elements->carrier_scalars(i);
    crushable::CloudParticle p;
    p.mass = atom->rmass[i];
    p.fragment_size = s.fragment_size;
    p.density = elements->reference_density(i);
    o[0] = s.fragment_size;
    o[1] = crushable::fragment_count(p);
    o[2] = crushable::fragment_mass(p);
    o[3] = s.fragmentation_rate;
    o[4] = s.fragmentation_start;
  }
}

double ComputeCrushableFragmentsAtom::memory_usage()
{
  return static_cast<double>(nmax) * size_peratom_cols * sizeof(double);
}
