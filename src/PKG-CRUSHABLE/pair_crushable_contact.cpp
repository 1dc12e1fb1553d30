/* ----------------------------------------------------------------------
   crushable: pair crushable/contact fix-ID (see doc/pair_crushable_contact.rst).

   Pinball contact: each element of fix crushable/tet fix-ID is a sphere at its centroid of the
   radius of its reference volume, r = (3 V_0 / 4 pi)^(1/3), and so is each particle. Two spheres
   that overlap by delta > 0 repel along the line of their centres with the Hertz force of two
   spheres, F = 4/3 E* sqrt(R*) delta^(3/2), R* = r_i r_j / (r_i + r_j), E* from pair_coeff: no
   friction, no damping, potential energy 8/15 E* sqrt(R*) delta^(5/2). Pairs that interact:
     element - element   only of different bodies (atom types) and both on a surface
                         (group crushable_surface: a free face, also one exposed by erosion);
     particle - element  surface elements of every body;
     particle - particle with pair crushable/sph in hybrid/overlay, particles of one body
                         interact through that alone.
   Only surface elements and particles have a pinball (atom->radius; 0 inside a body, until erosion
   exposes an element), so the neighbour lists (crushable_neighbour_lists.h) hold only them. Contact
   acts between contact radii, at most r: a new particle or a newly exposed element starts at its
   clearance to every sphere it may touch, of its own body and of the others (no overlap, hence no
   impulse), and each radius grows each step by at most half of its smallest gap, up to r: growing
   never makes an overlap. The contact energy a converted element held is released and counted by
   the fix. The force on an element goes in equal quarters to its four nodes (its centroid is their
   mean). Each rank computes the force on its own carriers only, from a full neighbour list; the
   other side of a pair computes the exact negative from the same (communicated) positions and
   radii, so linear momentum is conserved to round-off.
------------------------------------------------------------------------- */

#include "pair_crushable_contact.h"

#include "crushable_mesh_arrays.h"
#include "fix_crushable_tet.h"

#include "atom.h"
#include "math_const.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using MathConst::MY_PI;

PairCrushableContact::PairCrushableContact(LAMMPS *lmp) :
    Pair(lmp), elements(nullptr), estar(nullptr), rmax(0.0), nodes_index(-1), elements_bit(0),
    particles_bit(0), surface_bit(0), missing_node(0), nbodies(1), sph_active(false)
{
  single_enable = 0;
  restartinfo = 0;
  one_coeff = 0;
  comm_forward = 4;
  finitecutflag = 1;    // inputs may still say 'neighbor multi' with 'collection/interval'
  no_virial_fdotr_compute = 1;    // forces go to the nodes, not to the atoms x f refers to
}

PairCrushableContact::~PairCrushableContact()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(estar);
  }
}

void PairCrushableContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(estar, n, n, "pair:estar");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) setflag[i][j] = 0;
}

void PairCrushableContact::settings(int narg, char **arg)
{
  if (narg != 1) error->all(FLERR, "pair_style crushable/contact needs one argument: the ID of a fix crushable/tet");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair_style crushable/contact requires 'units si' (the crushable package works in "
                      "SI units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[0];
}

// pair_coeff I J E*   (Pa): 1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2 of the two materials
void PairCrushableContact::coeff(int narg, char **arg)
{
  if (narg != 3) error->all(FLERR, "pair_coeff for crushable/contact needs: I J E* (effective modulus, Pa)");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double e = utils::numeric(FLERR, arg[2], false, lmp);
  if (!(e > 0.0)) error->all(FLERR, "pair_coeff crushable/contact: E* must be > 0 Pa, got {}", e);
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      estar[i][j] = e;
      setflag[i][j] = 1;
    }
}

void PairCrushableContact::init_style()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "pair_style crushable/contact: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<FixCrushableTet *>(fix);
  if (!force->newton_pair) error->all(FLERR, "pair_style crushable/contact needs 'newton on'");
  if (!comm->ghost_velocity)
    error->all(FLERR, "pair_style crushable/contact needs 'comm_modify vel yes'");
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  if (!conn.found()) error->all(FLERR, "pair_style crushable/contact: no mesh; use crushable/read_mesh first");
  nodes_index = conn.nodes;
  elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  surface_bit = group->bitmask[group->find(CrushableMesh::kSurfaceGroup)];

  // node types carry no pinball; the cut-off of every other type pair is 2 rmax, rmax over every
  // element, also the interior ones that erosion may expose later
  double rmine = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & (elements_bit | particles_bit))
      rmine = std::max(rmine, std::cbrt(3.0 * elements->reference_volume(i) / (4.0 * MY_PI)));
  nbodies = std::max(1, elements->body_count());
  MPI_Allreduce(&rmine, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  // no list from LAMMPS: the pair searches its pinballs alone (a pair within r_i + r_j + skin)
  lists.invalidate();
  // with pair crushable/sph (hybrid/overlay), particles of one body interact through it alone
  sph_active = force->pair_match("crushable/sph", 1) != nullptr;
}

double PairCrushableContact::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    if (setflag[j][i] == 0) error->all(FLERR, "pair_coeff crushable/contact is not set for types {} {}", i, j);
    estar[i][j] = estar[j][i];
  }
  estar[j][i] = estar[i][j];
  if ((i - 1) / nbodies == 0 || (j - 1) / nbodies == 0) return 0.0;    // node types
  return 2.0 * rmax;
}

int PairCrushableContact::body(int i) const
{
  return (atom->type[i] - 1) % nbodies;
}

// The reach r_i + r_j of a pair, of their contact radii (at most their pinballs' radii).
double PairCrushableContact::reach(int i, int j) const
{
  return radius[i] + radius[j];
}

// Whether carriers i and j (local or ghost) may touch; the same answer on every rank.
bool PairCrushableContact::in_contact_set(int i, int j) const
{
  const int mi = atom->mask[i], mj = atom->mask[j];
  if (!(mi & (elements_bit | particles_bit)) || !(mj & (elements_bit | particles_bit))) return false;
  if ((mi & particles_bit) && (mj & particles_bit)) return !(sph_active && body(i) == body(j));
  if (mi & particles_bit) return mj & (particles_bit | surface_bit);
  if (mj & particles_bit) return mi & surface_bit;
  return atom->type[i] != atom->type[j] && (mi & surface_bit) && (mj & surface_bit);
}

// radius[] of the local carriers (elements: their pinball; particles: their contact radius), and the
// surface elements' centroids of this step's node positions (fix crushable/tet moves its carriers
// only after the forces; interior ones have no pinball here), then both on the ghosts by forward
// communication
void PairCrushableContact::gather_radii()
{
  const int nall = atom->nlocal + atom->nghost;
  radius.assign(nall, 0.0);
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (atom->mask[i] & particles_bit) {
      radius[i] = elements->contact_radius(i);
    } else if ((atom->mask[i] & elements_bit) && (atom->mask[i] & surface_bit)) {
      radius[i] = elements->contact_radius(i);
      const int *tags = atom->iarray[nodes_index][i];
      double c[3] = {0.0, 0.0, 0.0};
      bool found = true;
      for (int k = 0; k < 4 && found; ++k) {
        const int m = atom->map(tags[k]);
        if (m < 0) {
          found = false;
          missing_node = tags[k];
          break;
        }
        const int n = domain->closest_image(i, m);
        for (int d = 0; d < 3; ++d) c[d] += 0.25 * x[n][d];
      }
      if (found)
        for (int d = 0; d < 3; ++d) x[i][d] = c[d];
    }
  }
  comm->forward_comm(this);
}

// After LAMMPS reneighboured: the lists of the carriers with a pinball (surface elements and
// particles, at their positions of this step), each pair within its pinballs' radii and the skin.
void PairCrushableContact::update_lists()
{
  const int nall = atom->nlocal + atom->nghost;
  list_reach.resize(nall);
  for (int i = 0; i < nall; ++i)
    list_reach[i] = (atom->mask[i] & (elements_bit | particles_bit)) && atom->radius[i] > 0.0 ? atom->radius[i] : -1.0;
  lists.update(lmp, list_reach);
}

// Contact radii of particles and surface elements: a new one (a new particle, a newly exposed
// element, or any at the first step) takes its clearance to the pinballs it may touch, of its own
// body and of the others (half of it to another new one), the others grow by half of their smallest
// gap to them; none grows towards a new one this step. So no pinball ever appears or grows into an
// overlap: an element exposed under the penetrator, or a particle made there, would otherwise start
// deep in contact and the penalty would create energy. Two elements of a body never touch.
void PairCrushableContact::set_contact_radii()
{
  double **x = atom->x;
  const double fresh = FixCrushableTet::kNewParticle;
  double released = 0.0;
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const bool particle_i = atom->mask[i] & particles_bit;
    if (!particle_i && !(atom->mask[i] & surface_bit)) continue;
    const bool new_i = radius[i] == fresh;
    double r = atom->radius[i], gap = std::numeric_limits<double>::infinity();
    const int *jlist = lists.neighbours(ii);
    for (int jj = 0; jj < lists.count(ii); ++jj) {
      const int j = jlist[jj];
      const bool particle_j = atom->mask[j] & particles_bit;
      if (!particle_j && !(atom->mask[j] & surface_bit)) continue;    // j has no pinball
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const bool new_j = radius[j] == fresh;
      // as a surface element, a new particle i touched the other bodies and the particles of its
      // own body: those contacts end (their energy is counted as released by the conversion)
      if (new_i && particle_i && !new_j && elements->release_radius(i) != fresh && (body(i) != body(j) || particle_j))
        released += energy(i, j, elements->release_radius(i) + radius[j] - d);
      if (!in_contact_set(i, j)) continue;    // particles of one body with pair crushable/sph
      if (new_i) r = std::min(r, new_j ? 0.5 * d : d - radius[j]);
      else gap = std::min(gap, new_j ? 0.0 : d - radius[i] - radius[j]);
    }
    if (!new_i) r = gap > 0.0 ? std::min(atom->radius[i], radius[i] + 0.5 * gap) : radius[i];
    elements->contact_radius(i) = r;
  }
  elements->add_conversion_energy(released);
}

// Hertz potential energy 8/15 E* sqrt(R*) delta^(5/2) of the pair at overlap delta (0 if apart).
double PairCrushableContact::energy(int i, int j, double delta) const
{
  if (!(delta > 0.0)) return 0.0;
  const double rstar = atom->radius[i] * atom->radius[j] / (atom->radius[i] + atom->radius[j]);
  return 8.0 / 15.0 * estar[atom->type[i]][atom->type[j]] * std::sqrt(rstar) * delta * delta * std::sqrt(delta);
}

// Force fi on carrier i: on a particle itself, on an element in quarters on its nodes.
void PairCrushableContact::add_force(int i, const double *fi)
{
  double **f = atom->f;
  if (atom->mask[i] & particles_bit) {
    for (int d = 0; d < 3; ++d) f[i][d] += fi[d];
    return;
  }
  const int *tags = atom->iarray[nodes_index][i];
  for (int k = 0; k < 4; ++k) {
    const int m = atom->map(tags[k]);
    if (m < 0) {    // reported by compute() on every rank together
      missing_node = tags[k];
      continue;
    }
    const int n = domain->closest_image(i, m);
    for (int d = 0; d < 3; ++d) f[n][d] += 0.25 * fi[d];
  }
}

void PairCrushableContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  missing_node = 0;
  gather_radii();
  update_lists();
  if (update->setupflag == 0) {    // the radii change over steps, not at the set-up of a run
    set_contact_radii();
    gather_radii();
  }

  double **x = atom->x, **v = atom->v;
  const double skin = neighbor->skin;
  double dt_min = std::numeric_limits<double>::infinity(), overlap = 0.0, potential = 0.0;
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const int itype = atom->type[i];
    const int *jlist = lists.neighbours(ii);
    double fi[3] = {0.0, 0.0, 0.0};
    for (int jj = 0; jj < lists.count(ii); ++jj) {
      const int j = jlist[jj];
      if (!in_contact_set(i, j)) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double rij = reach(i, j);
      if (rij <= 0.0) continue;
      // a pair closing fast must not overlap deeply within one step (the penalty's energy would
      // jump): the step lets it approach at most a quarter of the smaller radius (pairs within the
      // neighbour skin count, so that a contact is never entered deeper than that)
      const double approach = (v[i][0] - v[j][0]) * dx + (v[i][1] - v[j][1]) * dy + (v[i][2] - v[j][2]) * dz;
      if (approach < 0.0 && rsq < (rij + skin) * (rij + skin)) {
        const double closing = -approach / std::sqrt(rsq);
        dt_min = std::min(dt_min, 0.25 * std::min(atom->radius[i], atom->radius[j]) / closing);
      }
      if (rsq >= rij * rij) continue;
      const double d = std::sqrt(rsq);
      const double delta = rij - d;
      overlap = std::max(overlap, delta / std::min(atom->radius[i], atom->radius[j]));
      const double rstar = atom->radius[i] * atom->radius[j] / (atom->radius[i] + atom->radius[j]);
      const double k0 = estar[itype][atom->type[j]] * std::sqrt(rstar);
      const double fmag = 4.0 / 3.0 * k0 * delta * std::sqrt(delta);
      const double scale = d > 0.0 ? fmag / d : 0.0;    // coincident centres: no direction, no force
      fi[0] += scale * dx;
      fi[1] += scale * dy;
      fi[2] += scale * dz;
      const double u = 0.5 * 8.0 / 15.0 * k0 * delta * delta * std::sqrt(delta);    // half: each side
      potential += u;
      if (eflag_global) eng_vdwl += u;
      // stable step of the pair as a spring of stiffness dF/d delta on the reduced mass m_i / 2
      const double stiffness = 2.0 * k0 * std::sqrt(delta);
      dt_min = std::min(dt_min, 2.0 * std::sqrt(0.5 * elements->carrier_mass(i) / stiffness));
    }
    if (fi[0] != 0.0 || fi[1] != 0.0 || fi[2] != 0.0) add_force(i, fi);
  }
  elements->report_contact_time_step(dt_min);
  elements->report_contact_overlap(overlap);
  elements->report_contact_energy(potential);
  int missing = missing_node, any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, world);
  if (any > 0)
    error->all(FLERR, "pair crushable/contact: node {} of an element in contact is not known on its "
                      "element's rank; increase 'comm_modify cutoff'", any);
}

// radius and position; a periodic image's position is shifted as LAMMPS's own forward comm does
int PairCrushableContact::pack_forward_comm(int n, int *list_, double *buf, int pbc_flag, int *pbc)
{
  double dx = 0.0, dy = 0.0, dz = 0.0;
  if (pbc_flag) {
    dx = pbc[0] * domain->xprd;
    dy = pbc[1] * domain->yprd;
    dz = pbc[2] * domain->zprd;
  }
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list_[k];
    buf[m++] = radius[j];
    buf[m++] = atom->x[j][0] + dx;
    buf[m++] = atom->x[j][1] + dy;
    buf[m++] = atom->x[j][2] + dz;
  }
  return m;
}

void PairCrushableContact::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; ++k) {
    radius[k] = buf[m++];
    for (int d = 0; d < 3; ++d) atom->x[k][d] = buf[m++];
  }
}

double PairCrushableContact::memory_usage()
{
  return static_cast<double>(radius.capacity() + list_reach.capacity()) * sizeof(double) + lists.memory_usage();
}
