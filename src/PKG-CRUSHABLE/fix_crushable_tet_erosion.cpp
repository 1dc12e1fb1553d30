/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, erosion of elements into particles (paper Sec. 4.2, reading note
   N8 of doc/paper_notes.md).

   An element that reaches its erosion strain or is about to invert (element_loop) becomes a
   meshless particle at the end of the same step: its carrier atom takes the element's mass rho_0 V_0 and the mass-averaged velocity
   of its nodes, keeps its material state, moves to the particle atom type of its body and from group
   crushable_elements to crushable_particles. The nodes' lumped masses are then recomputed from the
   remaining elements (so each node gives up exactly the element's quarter, at its own velocity:
   mass and momentum are conserved to round-off); nodes left with no element stop, leave every group
   and are deleted at the next reneighbouring. Face neighbours of the element join the surface and
   get their pinball radius. The new groups, types and radii go to the ghost copies at once
   (forward communication); the pair styles add the new particles and the newly exposed surface to
   their lists without a reneighbouring.
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"

#include "crushable_mesh_arrays.h"

#include "core/erosion.h"
#include "core/tet_element.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using crushable::Vec3d;

bool FixCrushableTet::erodes(int i, const crushable::TetGeometry &g, double vol0) const
{
  return crushable::element_erodes(erosion_criterion, state[i][kErosionStrain], g.volume, vol0, g.min_altitude,
                                   state[i][kAltitude0]);
}

// increment: the step's equivalent_strain_increment, from the material update's rate of L
void FixCrushableTet::accumulate_erosion_strain(int i, double increment)
{
  state[i][kErosionStrain] += increment;
}

// Turns the elements of `eroded` into particles, at the end of the step (v = v(n+1), forces f(n+1)
// summed on their owners). Every piece of mass keeps its velocity and its acceleration: the
// particle takes from each node k the share m/4 with velocity v_k and force (m/4) f_k / m_k, and the
// node keeps the rest of its force in proportion to the mass it keeps. So the next half step of
// fix nve moves everything as if nothing had happened, and linear momentum and the sum of the
// forces are unchanged; an orphan node hands all its force to its particles.
void FixCrushableTet::convert_eroded()
{
  bigint mine = static_cast<bigint>(eroded.size()), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0) return;
  nparticles += all;

  comm_pass = CommPass::NodeState;    // the owners' v, f and mass on the ghost nodes
  comm->forward_comm(this, 7);
  const int nall = atom->nlocal + atom->nghost;
  exposed.assign(nall, 0.0);
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double *rmass = atom->rmass;
  for (const int i : eroded) {
    int j[4];
    if (!find_nodes(i, j)) continue;
    std::array<Vec3d, 4> node_v;
    Vec3d centroid = Vec3d::Zero(), force = Vec3d::Zero();
    const double m = carrier_mass(i);
    for (int k = 0; k < 4; ++k) {
      node_v[k] = Vec3d(v[j[k]][0], v[j[k]][1], v[j[k]][2]);
      centroid += 0.25 * Vec3d(x[j[k]][0], x[j[k]][1], x[j[k]][2]);
      force += 0.25 * m / rmass[j[k]] * Vec3d(f[j[k]][0], f[j[k]][1], f[j[k]][2]);
    }
    const auto p = crushable::particle_from_element(m, node_v);
    energy[EROSION] += p.kinetic_energy_removed;
    rmass[i] = p.mass;
    for (int d = 0; d < 3; ++d) {
      x[i][d] = centroid[d];
      v[i][d] = p.velocity[d];
      f[i][d] = force[d];
    }
    const int body = atom->ivector[body_index][i];
    const int nbodies = CrushableMesh::bodies_of_carrier(atom->type[i], body, false);
    atom->type[i] = CrushableMesh::atom_type(CrushableMesh::AtomKind::Particle, body, nbodies);
    atom->mask[i] = (atom->mask[i] & ~(elements_bit | surface_bit)) | particles_bit;
    atom->radius[i] = CrushableMesh::pinball_radius(atom->dvector[volume_index][i]);
    state[i][kReleaseRadius] = state[i][kContactRadius];
    state[i][kContactRadius] = kNewParticle;
    state[i][kConversionStep] = static_cast<double>(update->ntimestep);
    state[i][kSurfaceEnergy] = 0.0;
    state[i][kSurfaceOffset] = 0.0;
    for (int k = 0; k < 4; ++k) {
      const int tag_n = atom->iarray[faces_index][i][k];
      const int n = tag_n > 0 ? atom->map(tag_n) : -1;
      if (n >= 0) exposed[domain->closest_image(i, n)] = 1.0;
    }
  }
  eroded.clear();
  stop_if_failed();
  expose_neighbours();
  std::vector<double> old_mass(rmass, rmass + atom->nlocal);
  lumped_masses(true);
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & nodes_bit) && old_mass[i] > 0.0)
      for (int d = 0; d < 3; ++d) f[i][d] *= rmass[i] / old_mass[i];
  comm_pass = CommPass::Flags;    // new particles and surface elements, orphans, on the ghosts
  comm->forward_comm(this, 3);
  // no reneighbouring: the atoms keep their indices, and the pair styles add the new particles and
  // surface to their lists (crushable_neighbour_lists.h)
  if (conversion_listener) conversion_listener->conversions_done();
}

// The face neighbours of eroded elements, some of them ghosts here, join crushable_surface on their
// owners (contact sees the newly exposed surface).
void FixCrushableTet::expose_neighbours()
{
  comm_pass = CommPass::Exposed;
  comm->reverse_comm(this, 1);
  for (int i = 0; i < atom->nlocal; ++i)
    if (exposed[i] > 0.0 && (atom->mask[i] & elements_bit) && !(atom->mask[i] & surface_bit)) {
      atom->mask[i] |= surface_bit;
      atom->radius[i] = CrushableMesh::pinball_radius(atom->dvector[volume_index][i]);
      state[i][kContactRadius] = kNewParticle;    // the contact sets it to its clearance
    }
}

// Deletes the local nodes that lost their last element (lumped_masses); as fix evaporate does.
void FixCrushableTet::pre_exchange()
{
  bigint ndeleted = 0;
  if (orphans_pending) {
    for (int i = atom->nlocal - 1; i >= 0; --i)
      if (atom->mask[i] == 1 && atom->rmass[i] == 0.0 && atom->radius[i] == 0.0) {
        atom->avec->copy(atom->nlocal - 1, i, 1);
        atom->nlocal--;
        ++ndeleted;
      }
    orphans_pending = false;
  }
  bigint all = 0;
  MPI_Allreduce(&ndeleted, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0) return;
  atom->natoms -= all;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}
