/* ----------------------------------------------------------------------
   crushable: compute ID group crushable/energy fix-ID

   Global vector: 1 kinetic energy of the group's atoms and of the particles of crushable/tet
   fix-ID (J), 2 internal work of its elements (J), 3 the total 1 + 2 + 10 + 11 - 12, 4 the balance error
   (total - total at the first evaluation) / (|total at the first evaluation| + the work of value 12 done
   on the bodies since, if positive), 5-9 plastic,
   damage-heat, fracture, compaction and viscous work, 10 kinetic energy removed by conversions of
   elements into particles (the nodes' motion relative to the particle), 11 potential energy of
   pair crushable/contact at the last force evaluation (the pair reports it every step), 12 work done
   on the nodes and particles by the forces of the fixes defined after fix-ID (setforce on moving
   nodes, walls, drag; J). The total is conserved, so 4 measures the error of the time integration
   and of everything that does not conserve energy; velocities changed other than by forces
   (velocity, rescaling thermostats) are not counted.
------------------------------------------------------------------------- */

#include "compute_crushable_energy.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

ComputeCrushableEnergy::ComputeCrushableEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), elements(nullptr), have_reference(false), reference(0.0), reference_external(0.0)
{
  if (narg != 4) error->all(FLERR, "compute crushable/energy needs exactly one argument: the ID of a fix crushable/tet");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "compute crushable/energy requires 'units si' (the crushable package works in "
                      "SI units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[3];
  vector_flag = 1;
  size_vector = 12;
  // energies are extensive (thermo_modify norm yes divides them by the atom count); value 4, the
  // relative balance error, is a ratio and is not
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; ++k) extlist[k] = 1;
  extlist[3] = 0;
  vector = new double[size_vector];
}

ComputeCrushableEnergy::~ComputeCrushableEnergy()
{
  delete[] vector;
}

void ComputeCrushableEnergy::init()
{
  elements = modify->get_fix_by_id(fix_id);
  if (!elements || strcmp(elements->style, "crushable/tet") != 0)
    error->all(FLERR, "compute crushable/energy: {} is not the ID of a fix crushable/tet", fix_id);
}

void ComputeCrushableEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  double ke = 0.0;
  const double *rmass = atom->rmass;
  double **v = atom->v;
  const int igroup_particles = group->find(CrushableMesh::kParticlesGroup);
  const int moving = groupbit | (igroup_particles >= 0 ? group->bitmask[igroup_particles] : 0);
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & moving) {
      const double m = rmass ? rmass[i] : atom->mass[atom->type[i]];
      ke += 0.5 * m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    }
  double ke_all = 0.0;
  MPI_Allreduce(&ke, &ke_all, 1, MPI_DOUBLE, MPI_SUM, world);
  vector[0] = ke_all * force->mvv2e;
  vector[1] = elements->compute_vector(0);
  vector[9] = elements->compute_vector(7);
  vector[10] = dynamic_cast<CrushableElements *>(elements)->contact_energy_total();
  vector[11] = elements->compute_vector(11);
  vector[2] = vector[0] + vector[1] + vector[9] + vector[10] - vector[11];
  if (!have_reference) {
    reference = vector[2];
    reference_external = vector[11];
    have_reference = true;
  }
  vector[3] = crushable_balance_error(vector[2], reference, vector[11] - reference_external);
  for (int k = 0; k < 5; ++k) vector[4 + k] = elements->compute_vector(1 + k);
}
