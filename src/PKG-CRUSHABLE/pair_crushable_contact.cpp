/* ----------------------------------------------------------------------
   crushable: pair crushable/contact fix-ID (see doc/pair_crushable_contact.rst).

   Each particle of fix crushable/tet fix-ID is a sphere of the radius of its reference volume,
   r = (3 V_0 / 4 pi)^(1/3), and so is each element at its centroid (a pinball). Contacts repel
   with the Hertz force F = 4/3 E* sqrt(R*) delta^(3/2) at overlap delta > 0, E* from pair_coeff:
   no friction, no damping, potential energy 8/15 E* sqrt(R*) delta^(5/2). Pairs that interact:
     element - element   pinballs of different bodies (atom types), both on a surface (group
                         crushable_surface: a free face, also one exposed by erosion), along the
                         line of their centres, R* = r_i r_j / (r_i + r_j);
     particle - body     the particle's sphere against the body's free surface, every body's: the
                         signed distance s of its centre to the free faces of the body's surface
                         elements near it (core/free_surface_distance.h; negative once the centre
                         is inside the body), delta = r - s, R* = r (a sphere on a plane), the
                         force along the gradient of s and its reaction on the nodes of the face
                         holding the nearest point, by that point's weights (exact gradient:
                         momentum and energy conserved).
                         Pinballs cover only part of a free face, and a particle of small contact
                         radius slipped between them into the body (doc/pair_crushable_contact.rst);
     particle - particle pinballs, R* as for elements; with pair crushable/sph in hybrid/overlay,
                         particles of one body interact through that alone.
   Only surface elements and particles have a pinball (atom->radius; 0 inside a body, until erosion
   exposes an element), so the neighbour lists (crushable_neighbour_lists.h) hold only them. Contact
   acts between contact radii, at most r: a new particle or a newly exposed element starts at its
   clearance to every sphere and surface it may touch, of its own body and of the others (no
   overlap, hence no impulse), and each radius grows each step by at most half of its smallest gap,
   up to r: growing never makes an overlap. The contact energy a converted element held, and what a
   changed surface releases, are counted by the fix with the conversions; a changed surface never
   makes contact energy (hold_contact_energy). A pinball's force goes in
   equal quarters to its element's four nodes (its centroid is their mean). Pinball pairs: each
   rank computes the force on its own carriers only, from a full neighbour list; the other side
   computes the exact negative from the same (communicated) positions and radii. Particle - body:
   the particle's rank computes both sides, its element's nodes may be ghosts (LAMMPS sums their
   forces back to the owners). Linear momentum is conserved to round-off.
------------------------------------------------------------------------- */

#include "pair_crushable_contact.h"

#include "crushable_mesh_arrays.h"

#include "core/free_surface_distance.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_store_atom.h"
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

PairCrushableContact::PairCrushableContact(LAMMPS *lmp) :
    Pair(lmp), elements(nullptr), estar(nullptr), rmax(0.0), nodes_index(-1), faces_index(-1), elements_bit(0),
    particles_bit(0), surface_bit(0), missing_node(0), nbodies(1), sph_active(false)
{
  single_enable = 0;
  restartinfo = 0;
  one_coeff = 0;
  comm_forward = 5;
  finitecutflag = 1;    // inputs may still say 'neighbor multi' with 'collection/interval'
  no_virial_fdotr_compute = 1;    // forces go to the nodes, not to the atoms x f refers to
  nextra = kCounters;
  pvector = new double[kCounters]();
}

PairCrushableContact::~PairCrushableContact()
{
  // the fix may be gone already (unfix); find it by its ID
  if (auto *fix = dynamic_cast<CrushableElements *>(modify->get_fix_by_id(fix_id))) fix->stop_listening(this);
  if (last_distances && modify->get_fix_by_id(distances_id)) modify->delete_fix(distances_id);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(estar);
  }
  delete[] pvector;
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
  if (narg < 1)
    error->all(FLERR, "pair_style crushable/contact needs the ID of a fix crushable/tet, optionally followed by "
                      "'bodies pinball' or 'bodies faces'");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair_style crushable/contact requires 'units si' (the crushable package works in "
                      "SI units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[0];
  node_faces = false;
  for (int iarg = 1; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    const std::string value = iarg + 1 < narg ? arg[iarg + 1] : "";
    if (key == "bodies" && (value == "pinball" || value == "faces"))
      node_faces = value == "faces";
    else
      error->all(FLERR, "pair_style crushable/contact: unknown keyword '{} {}'; the only keyword is "
                        "'bodies pinball' (the default) or 'bodies faces'", key, value);
  }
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
  elements = dynamic_cast<CrushableElements *>(fix);
  elements->listen_to_conversions(this);
  if (!force->newton_pair) error->all(FLERR, "pair_style crushable/contact needs 'newton on'");
  if (!comm->ghost_velocity)
    error->all(FLERR, "pair_style crushable/contact needs 'comm_modify vel yes'");
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  if (!conn.found()) error->all(FLERR, "pair_style crushable/contact: no mesh; use crushable/read_mesh first");
  nodes_index = conn.nodes;
  faces_index = conn.faces;
  elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  surface_bit = group->bitmask[group->find(CrushableMesh::kSurfaceGroup)];

  // node types carry no pinball; the cut-off of every other type pair is 2 rmax, rmax over every
  // element, also the interior ones that erosion may expose later
  double rmine = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & (elements_bit | particles_bit))
      rmine = std::max(rmine, CrushableMesh::pinball_radius(elements->reference_volume(i)));
  nbodies = std::max(1, elements->body_count());
  MPI_Allreduce(&rmine, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  // the particles' last signed distances (hold_surface_jumps), in LAMMPS's internal per-atom store
  // so that they migrate with the particles; not in restart files: a run's set-up records them
  distances_id = "crushable_contact_distances";
  last_distances = dynamic_cast<FixStoreAtom *>(modify->get_fix_by_id(distances_id));
  if (!last_distances)
    last_distances = dynamic_cast<FixStoreAtom *>(
        modify->add_fix(fmt::format("{} all STORE/ATOM {} 0 0 0", distances_id, nbodies + 1)));
  // no list from LAMMPS: the pair searches its pinballs alone (a pair within r_i + r_j + skin)
  lists.invalidate();
  surface_lists.invalidate();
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
  return CrushableMesh::body_of_type(atom->type[i], nbodies);
}

bool PairCrushableContact::is_node(int i) const
{
  return CrushableMesh::kind_of_type(atom->type[i], nbodies) == CrushableMesh::AtomKind::Node;
}

int PairCrushableContact::element_type(int b) const
{
  return CrushableMesh::atom_type(CrushableMesh::AtomKind::Element, b, nbodies);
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
  // bodies faces: a surface node meets the other bodies' surface elements (their free faces)
  if (is_node(i)) return node_faces && (mj & elements_bit) && (mj & surface_bit) && body(i) != body(j);
  if (!(mi & (elements_bit | particles_bit)) || !(mj & (elements_bit | particles_bit))) return false;
  if ((mi & particles_bit) && (mj & particles_bit)) return !(sph_active && body(i) == body(j));
  if (mi & particles_bit) return mj & (particles_bit | surface_bit);
  if (mj & particles_bit) return mi & surface_bit;
  return atom->type[i] != atom->type[j] && (mi & surface_bit) && (mj & surface_bit);
}

// radius[] of the local carriers (elements: their pinball; particles: their contact radius), and the
// surface elements' centroids of this step's node positions (fix crushable/tet moves its carriers
// only after the forces; interior ones have no pinball here) and extents, then all on the ghosts by
// forward communication (the fix places the carriers: centre_carrier)
void PairCrushableContact::gather_radii()
{
  const int nall = atom->nlocal + atom->nghost;
  radius.assign(nall, 0.0);
  extent.assign(nall, 0.0);
  for (int i = 0; i < atom->nlocal; ++i) {
    if (atom->mask[i] & particles_bit) {
      radius[i] = elements->contact_radius(i);
    } else if ((atom->mask[i] & elements_bit) && (atom->mask[i] & surface_bit)) {
      radius[i] = elements->contact_radius(i);
      int node[4];
      if (!elements->cached_nodes(i, node)) {    // name the missing node
        const int *tags = atom->iarray[nodes_index][i];
        for (int k = 0; k < 4; ++k)
          if (atom->map(tags[k]) < 0) missing_node = tags[k];
        continue;
      }
      extent[i] = elements->centre_carrier(i, node);
    }
  }
  comm->forward_comm(this);
}

// Distance of element i's farthest node from their centroid (local or ghost), 0 if a node is not
// on this rank; the carrier moves to that centroid, as in gather_radii (a ghost carrier's position
// is its owner's from before this step's move, and find_surface_contacts bounds the distance of
// the element's points by the carrier's).
double PairCrushableContact::element_extent(int i)
{
  const int *tags = atom->iarray[nodes_index][i];
  int node[4];
  for (int k = 0; k < 4; ++k) {
    const int m = atom->map(tags[k]);
    if (m < 0) return 0.0;
    node[k] = domain->closest_image(i, m);
  }
  return elements->centre_carrier(i, node);
}

// The nodes of element j (local or ghost; the images nearest to it), their positions, and its free
// faces (bit k: the face opposite node k has no element across it, or one that became a particle).
// False when a node or a face neighbour is not on this rank, with missing_node set.
bool PairCrushableContact::element_nodes(int j, int node[4], Eigen::Vector3d xn[4], unsigned &free_faces)
{
  double **x = atom->x;
  const int *tags = atom->iarray[nodes_index][j];
  const int *across = atom->iarray[faces_index][j];
  free_faces = 0;
  for (int k = 0; k < 4; ++k) {
    const int m = atom->map(tags[k]);
    if (m < 0) {
      missing_node = tags[k];
      return false;
    }
    node[k] = domain->closest_image(j, m);
    xn[k] = Eigen::Vector3d(x[node[k]][0], x[node[k]][1], x[node[k]][2]);
    const int n = across[k] > 0 ? atom->map(across[k]) : -1;
    if (across[k] > 0 && n < 0) {
      missing_node = across[k];
      return false;
    }
    if (n < 0 || (atom->mask[n] & particles_bit)) free_faces |= 1u << k;
  }
  return true;
}

// After LAMMPS reneighboured: the lists of the carriers with a pinball (surface elements and
// particles, at their positions of this step), each pair within its pinballs' radii and the skin.
// With pair crushable/sph no pinball pair of one body acts (its elements never touch, its particles
// interact through SPH, and a particle meets its body's faces through the surface lists), so the
// lists hold only pairs of different bodies; without it, particles of one body touch.
void PairCrushableContact::update_lists()
{
  const int nall = atom->nlocal + atom->nghost;
  list_reach.resize(nall);
  list_body.resize(nall);
  for (int i = 0; i < nall; ++i) {
    const bool carrier = atom->mask[i] & (elements_bit | particles_bit);
    list_reach[i] = carrier && atom->radius[i] > 0.0 ? atom->radius[i] : -1.0;
    list_body[i] = carrier ? body(i) : -1;
  }
  lists.update(lmp, list_reach, sph_active ? &list_body : nullptr);
  update_surface_lists();
}

void PairCrushableContact::update_surface_lists()
{
  const int nall = atom->nlocal + atom->nghost;

  // particles (queries) against surface elements (targets); an element's reach covers its nodes
  // (a particle touches its faces), with a skin for its deformation until the next build (each
  // node and its centroid move less than half a skin before LAMMPS reneighbours, so the extent
  // grows by less than a skin). A listed atom keeps the reach it was listed with, or every step's
  // deformation would rebuild the lists.
  const double skin = neighbor->skin;
  const bool renumbered = surface_lists.stale(lmp);
  surface_reach.assign(nall, -1.0);
  is_query.assign(nall, 0);
  is_target.assign(nall, 0);
  // a node meets only the other bodies' faces; a particle every body's, its own too
  surface_group.assign(nall, -1);
  for (int i = 0; i < nall; ++i) {
    const int mask = atom->mask[i];
    if (surface_node[i]) {    // bodies faces: a local surface node reaches its penalty length deep
      is_query[i] = 1;
      surface_reach[i] = elements->node_contact_length(i);
      surface_group[i] = body(i);
      continue;
    }
    if (!(atom->radius[i] > 0.0)) continue;
    const bool particle = mask & particles_bit, surface = (mask & elements_bit) && (mask & surface_bit);
    if (!particle && !surface) continue;
    is_query[i] = particle;
    is_target[i] = surface;
    if (surface) surface_group[i] = body(i);
    const double listed = renumbered ? -1.0 : surface_lists.listed_reach(i);
    double want = atom->radius[i];
    if (is_target[i]) want = std::max(want, extent[i] + skin);
    surface_reach[i] = want <= listed || (is_target[i] && extent[i] <= listed) ? std::max(listed, atom->radius[i]) : want;
  }
  surface_lists.update(lmp, surface_reach, is_query, is_target, surface_group);
}

// Contact radii of particles and surface elements: a new one (a new particle, a newly exposed
// element, or any at the first step) takes its clearance to the pinballs and surfaces it may touch,
// of its own body and of the others (half of it to another new particle), the others grow by half
// of their smallest gap to them; none grows towards a new one this step. So no pinball ever appears
// or grows into an overlap: an element exposed under the penetrator, or a particle made there,
// would otherwise start deep in contact and the penalty would create energy. Two elements of a body
// never touch; an element's radius matters only against the other bodies' elements.
void PairCrushableContact::set_contact_radii()
{
  double **x = atom->x;
  double released = 0.0;
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const bool particle_i = atom->mask[i] & particles_bit;
    if (!particle_i && !(atom->mask[i] & surface_bit)) continue;
    const bool new_i = fresh[i];
    double r = atom->radius[i], gap = std::numeric_limits<double>::infinity();
    const int *jlist = lists.neighbours(ii);
    for (int jj = 0; jj < lists.count(ii); ++jj) {
      const int j = jlist[jj];
      const bool particle_j = atom->mask[j] & particles_bit;
      if (!particle_j && !(atom->mask[j] & surface_bit)) continue;    // j has no pinball
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      // as a surface element, a new particle i touched the other bodies' elements: those contacts
      // end (their energy is counted as released by the conversion; its contacts with particles
      // are counted from the particles' side, as a change of the body's surface)
      if (!node_faces && new_i && particle_i && !particle_j && !fresh[j] &&
          elements->release_radius(i) != CrushableElements::kNewParticle && body(i) != body(j))
        released += energy(i, j, elements->release_radius(i) + radius[j] - d);
      if (!in_contact_set(i, j)) continue;    // particles of one body with pair crushable/sph
      if (!particle_i && particle_j) continue;    // a particle meets the element's faces, not its pinball
      if (particle_i && !particle_j) continue;    // the body's surface, below
      if (new_i) r = std::min(r, fresh[j] ? 0.5 * d : d - radius[j]);
      else gap = std::min(gap, fresh[j] ? 0.0 : d - radius[i] - radius[j]);
    }
    if (particle_i && surface_lists.list_of(i) >= 0) {
      for (int b = 0; b < nbodies; ++b) {
        const SurfaceContact &sc = contacts[surface_lists.list_of(i) * nbodies + b];
        if (new_i) {
          if (sc.found) r = std::min(r, sc.s);
          continue;
        }
        // not towards a newly exposed element
        if (sc.found) gap = std::min(gap, sc.fresh_element ? 0.0 : sc.s - contact_reach(i));
      }
    }
    if (!new_i) r = gap > 0.0 ? std::min(atom->radius[i], radius[i] + 0.5 * gap) : radius[i];
    if (particle_i && !new_i) relax_surface_offset(i, r);
    // a particle made with its centre inside a body (the pinballs of two bodies in a hard impact
    // interpenetrate, and an element there converts) starts at a negative contact radius, its
    // clearance, so that it touches that body only deeper than it is; down to minus its radius,
    // where the surface's energy starts (surface_energy_at)
    elements->contact_radius(i) = particle_i ? std::max(-atom->radius[i], r) : r;
  }
  elements->add_conversion_energy(released);
  pvector[kReleasedEnergy] += released;
}

// Particle i's offset against the surfaces (hold_contact_energy) follows it back up to 0 as it
// leaves them, at its new contact radius r: never past where a surface would press it, so the
// energy does not change.
void PairCrushableContact::relax_surface_offset(int i, double r)
{
  double &offset = elements->particle_surface_offset(i);
  if (offset == 0.0) return;
  double nearest = std::numeric_limits<double>::infinity();
  if (surface_lists.list_of(i) >= 0)
    for (int b = 0; b < nbodies; ++b) {
      const SurfaceContact &sc = contacts[surface_lists.list_of(i) * nbodies + b];
      if (sc.found && sc.s >= -atom->radius[i]) nearest = std::min(nearest, sc.s);
    }
  offset = std::min(0.0, std::max(offset, nearest - r));
}

// Hertz potential energy 8/15 E* sqrt(R*) delta^(5/2) of the pair at overlap delta (0 if apart).
double PairCrushableContact::energy(int i, int j, double delta) const
{
  if (!(delta > 0.0)) return 0.0;
  const double rstar = atom->radius[i] * atom->radius[j] / (atom->radius[i] + atom->radius[j]);
  return 8.0 / 15.0 * estar[atom->type[i]][atom->type[j]] * std::sqrt(rstar) * delta * delta * std::sqrt(delta);
}

// Hertz energy of particle i on the surface of body b at overlap delta, R* = r_i (0 if apart).
double PairCrushableContact::surface_energy(int i, int b, double delta) const
{
  if (!(delta > 0.0)) return 0.0;
  return 8.0 / 15.0 * estar[atom->type[i]][element_type(b)] * std::sqrt(atom->radius[i]) * delta * delta * std::sqrt(delta);
}

// The energy of particle i on the surface of body b at signed distance s_ (if found). A centre
// deeper in the body than the particle's radius has no contact: the faces within the lists' reach
// tell inside from outside only up to there (a particle so deep has tunnelled in).
double PairCrushableContact::surface_energy_at(int i, int b, bool found, double s_) const
{
  if (!found || s_ < -atom->radius[i]) return 0.0;
  return surface_energy(i, b, contact_reach(i) - s_);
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

// Element j's nodes, positions and free faces, found once a step (element_nodes) for all the
// particles near it. Null when a node or face neighbour is not on this rank (missing_node set).
const PairCrushableContact::ElementGeometry *PairCrushableContact::element_geometry(int j)
{
  if (geometry_slot[j] < 0) {
    geometry_slot[j] = static_cast<int>(geometry.size());
    geometry.emplace_back();
    ElementGeometry &g = geometry.back();
    g.ok = element_nodes(j, g.node, g.xn, g.faces);
  }
  const ElementGeometry &g = geometry[geometry_slot[j]];
  return g.ok ? &g : nullptr;
}

// Particle ii of the surface lists against the free surface of each body near it
// (contacts[ii nbodies + b]): the free faces of the surface elements within reach. None of it
// depends on the contact radius: set_contact_radii and the forces share it.
void PairCrushableContact::find_surface_contacts(int ii)
{
  double **x = atom->x;
  const int i = surface_lists.atom(ii);
  const Eigen::Vector3d c(x[i][0], x[i][1], x[i][2]);
  surface.resize(nbodies);
  for (int b = 0; b < nbodies; ++b) surface[b].reset(c);
  offered.clear();
  candidates.clear();
  const double skin = neighbor->skin;
  const int *jlist = surface_lists.neighbours(ii);
  double max_extent = 0.0;
  for (int jj = 0; jj < surface_lists.count(ii); ++jj) {
    const int j = jlist[jj];
    if (!(atom->mask[j] & elements_bit) || !in_contact_set(i, j)) continue;    // j a particle now
    const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
    const double d2 = dx * dx + dy * dy + dz * dz, reach = query_reach(i) + extent[j] + skin;
    if (d2 >= reach * reach) continue;    // out of reach of its faces
    // no point of the element is nearer to c than its centroid's distance less its extent
    candidates.push_back({std::sqrt(d2) - extent[j], j});
    max_extent = std::max(max_extent, extent[j]);
  }
  // nearest first, so that the elements whose every point lies beyond the nearest face found so far
  // are left out: their faces could not change the distance, its sign or its gradient (half of the
  // face tests of the coarse perforation; CHANGELOG.md)
  std::sort(candidates.begin(), candidates.end(), [](const Candidate &a, const Candidate &b) {
    return a.lower_bound < b.lower_bound || (a.lower_bound == b.lower_bound && a.j < b.j);
  });
  for (const Candidate &cand : candidates) {
    const int j = cand.j;
    crushable::FreeSurfaceDistance &nearest = surface[body(j)];
    if (nearest.beyond(cand.lower_bound, 2.0 * max_extent)) continue;    // edges <= 2 extents
    const ElementGeometry *g = element_geometry(j);
    if (!g || g->faces == 0) continue;
    pvector[kFaceTests] += 1.0;
    nearest.offer(g->xn, g->faces, static_cast<int>(offered.size()));
    offered.push_back(j);
  }
  for (int b = 0; b < nbodies; ++b) {
    SurfaceContact &sc = contacts[ii * nbodies + b];
    sc = SurfaceContact();
    if (!(sc.found = surface[b].found())) continue;
    const int j = offered[surface[b].element()];
    sc.s = surface[b].s();
    sc.n = surface[b].n();
    sc.fresh_element = fresh[j];
    const ElementGeometry *g = element_geometry(j);
    for (int k = 0; k < 4; ++k) {
      sc.w[k] = surface[b].weights()[k];
      sc.node[k] = g->node[k];
    }
  }
}

// Particle ii's contact energy on the bodies' surfaces, at its contact radius.
double PairCrushableContact::surface_energy_of(int ii) const
{
  const int i = surface_lists.atom(ii);
  const bool node = is_node(i);
  double u = 0.0;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    u += node ? node_energy_at(i, b, sc.found, sc.s) : surface_energy_at(i, b, sc.found, sc.s);
  }
  return u;
}

// The step's conversions are done (fix crushable/tet, at the end of the step, all ranks): each
// particle near a converted element or a newly exposed one releases the contact energy it held at
// this step's force computation (stored then, at these positions) less what it holds against the
// changed surface (negative when a newly exposed face is nearer: contact made). Exact: nothing has
// moved since the forces.
void PairCrushableContact::conversions_done()
{
  const int nall = atom->nlocal + atom->nghost;
  if (static_cast<int>(mask_at_forces.size()) != nall) return;    // no force computation yet
  // what the conversions changed, on the ghosts too (the fix has sent their flags): particles that
  // were elements at the forces, elements that were not on the surface (their extents, for the lists)
  fresh.assign(nall, 0);
  freed.assign(nall, 0);
  for (int i = 0; i < nall; ++i) {
    const int now = atom->mask[i], then = mask_at_forces[i];
    const bool converted = (now & particles_bit) && !(then & particles_bit);
    const bool exposed = (now & elements_bit) && (now & surface_bit) && !(then & surface_bit);
    fresh[i] = converted || exposed;
    if (exposed) extent[i] = element_extent(i);
    // its face neighbours have a face freed (those already on the surface are not fresh, and a
    // particle may list one of them without listing the converted element)
    if (converted)
      for (int k = 0; k < 4; ++k) {
        const int tag = atom->iarray[faces_index][i][k];
        const int n = tag > 0 ? atom->map(tag) : -1;
        if (n >= 0) freed[domain->closest_image(i, n)] = 1;
      }
  }
  mark_surface_nodes();
  update_surface_lists();
  geometry_slot.assign(nall, -1);
  geometry.clear();
  contacts.resize(static_cast<std::size_t>(surface_lists.inum()) * nbodies);
  double released = 0.0;
  // a node whose every element converted is on no surface now: its contact ends
  if (node_faces)
    for (int i = 0; i < atom->nlocal; ++i)
      if (is_node(i) && !surface_node[i] && elements->surface_contact_energy(i) != 0.0) {
        released += elements->surface_contact_energy(i);
        elements->surface_contact_energy(i) = 0.0;
      }
  for (int ii = 0; ii < surface_lists.inum(); ++ii) {
    const int i = surface_lists.atom(ii);
    if (fresh[i] || (is_node(i) && !surface_node[i])) continue;
    const int *jlist = surface_lists.neighbours(ii);
    bool changed = fresh_node[i];
    for (int jj = 0; jj < surface_lists.count(ii) && !changed; ++jj) changed = fresh[jlist[jj]] || freed[jlist[jj]];
    if (!changed) continue;
    find_surface_contacts(ii);
    // a node newly on the surface, or one that a newly exposed face holds, starts at its clearance
    if (is_node(i)) settle_node_offset(ii, false, true);
    const double before = elements->surface_contact_energy(i);
    // what it holds against the changed surface: the energy a jump next step would keep
    const double after = hold_contact_energy(ii, before);
    released += before - after;
    elements->surface_contact_energy(i) = after;
    record_surface_distances(ii);    // the changed surface's distances: no jump next step
  }
  elements->add_conversion_energy(released);
  pvector[kReleasedEnergy] += released;
}

// A conversion never makes contact energy: a particle or node that the changed surface would press
// deeper than the forces found it (a face freed beside it, a nearest face that switched from one
// side of a fold to the other) gets the offset at which it holds the energy it held, the largest
// offset not above it (the energy falls with the offset). Otherwise the penalty would start at an
// overlap of up to the particle's radius, an impulse that no time step taken before it resolves.
// Returns the energy at the offset kept.
double PairCrushableContact::hold_contact_energy(int ii, double before)
{
  const int i = surface_lists.atom(ii);
  const bool node = is_node(i);
  double &offset = node ? elements->node_contact_offset(i) : elements->particle_surface_offset(i);
  const double after = surface_energy_of(ii);
  // (an unchanged contact found again may differ by round-off)
  if (!(after > before * (1.0 + 1e-9))) return after;
  pvector[kHeldContacts] += 1.0;
  pvector[kHeldEnergy] += after - before;
  // where no contact presses: every face found at or beyond the offset's reach
  const double depth = node ? elements->node_contact_length(i) : atom->radius[i];
  const double reach = node ? 0.0 : radius[i];
  double lo = offset, hi = offset;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    if (sc.found && sc.s >= -depth) lo = std::min(lo, sc.s - reach);
  }
  for (int k = 0; k < 64 && hi - lo > 1e-12 * depth; ++k) {
    offset = 0.5 * (lo + hi);
    (surface_energy_of(ii) > before ? hi : lo) = offset;
  }
  offset = lo;
  return surface_energy_of(ii);
}

// A particle's signed distance to a body's surface changes over a step by at most their relative
// motion, |v_i - v_q| dt. Where the nearest face switches to another sheet of a fold or a crack
// (the particle outside one sheet and inside the other at nearly the same distance) it jumps from
// +d to -d instead, and the penalty with it, to the energy of an overlap of up to the particle's
// radius that no motion did work for (or back). So where a distance moved by more than twice the
// relative motion, plus a tenth of the particle's radius (below which such a jump's energy is
// small), the particle keeps the energy it held at the last forces: a rise is held by its offset
// (hold_contact_energy), as at a conversion; a fall is booked as released, with the conversions'
// (value 10 of compute crushable/energy). A particle crossing a surface moves its distance
// continuously and is not touched; but one that crosses the depth -r, below which a surface has no
// energy (surface_energy_at: a particle so deep has tunnelled in), is treated as a jump: coming up
// through it would start at an overlap of r_c + r. At a run's set-up the distances are only recorded.
void PairCrushableContact::hold_surface_jumps(bool check)
{
  double **last = last_distances->astore;
  const double recorded_then = static_cast<double>(update->ntimestep);    // 1 + the last step (0: none)
  double released = 0.0;
  for (int ii = 0; ii < surface_lists.inum(); ++ii) {
    const int i = surface_lists.atom(ii);
    if (!(atom->mask[i] & particles_bit)) continue;
    bool jumped = false;
    if (check && !fresh[i] && last[i][0] == recorded_then)
      for (int b = 0; b < nbodies && !jumped; ++b) {
        const SurfaceContact &sc = contacts[ii * nbodies + b];
        const double s_before = last[i][1 + b];
        if (!sc.found || !std::isfinite(s_before)) continue;
        // (crossing the depth -r where the surface's energy begins is a jump of the energy too)
        const double cut = -atom->radius[i];
        jumped = (s_before < cut) != (sc.s < cut) ||
            std::fabs(sc.s - s_before) > 2.0 * relative_speed(i, sc) * update->dt + 0.1 * atom->radius[i];
      }
    if (jumped) {
      const double before = elements->surface_contact_energy(i), unheld = surface_energy_of(ii);
      if (unheld > before * (1.0 + 1e-9) || unheld < before * (1.0 - 1e-9)) pvector[kSurfaceJumps] += 1.0;
      const double after = hold_contact_energy(ii, before);
      if (after < before) released += before - after;
    }
    record_surface_distances(ii);
  }
  elements->add_conversion_energy(released);
  pvector[kJumpReleasedEnergy] += released;
}

// Particle ii's step (as 1 + the step) and signed distances to the bodies' surfaces, this step.
void PairCrushableContact::record_surface_distances(int ii)
{
  const int i = surface_lists.atom(ii);
  if (!(atom->mask[i] & particles_bit)) return;
  double *last = last_distances->astore[i];
  last[0] = static_cast<double>(update->ntimestep) + 1.0;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    last[1 + b] = sc.found ? sc.s : std::numeric_limits<double>::infinity();
  }
}

// Velocity of atom i relative to the nearest point of its contact sc (its nodes' velocities by that
// point's weights).
void PairCrushableContact::relative_velocity(int i, const SurfaceContact &sc, double *u) const
{
  double **v = atom->v;
  for (int d = 0; d < 3; ++d) {
    double vq = 0.0;
    for (int k = 0; k < 4; ++k) vq += sc.w[k] * v[sc.node[k]][d];
    u[d] = v[i][d] - vq;
  }
}

double PairCrushableContact::relative_speed(int i, const SurfaceContact &sc) const
{
  double u[3];
  relative_velocity(i, sc, u);
  return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
}

// Speed of atom i along the normal of its contact sc, relative to the nearest point of the face;
// negative when closing.
double PairCrushableContact::normal_speed(int i, const SurfaceContact &sc) const
{
  double u[3];
  relative_velocity(i, sc, u);
  double speed = 0.0;
  for (int d = 0; d < 3; ++d) speed += u[d] * sc.n[d];
  return speed;
}

// Particle i against the free surface of each body: one contact per body, at the nearest point of
// its surface (a particle over an edge or a corner of two faces feels one surface, not two). The
// force on i goes to fi, the reactions straight onto the nodes of the face holding that point.
void PairCrushableContact::particle_on_surfaces(int ii, double *fi, double &dt_min, double &overlap,
                                                double &potential)
{
  double **f = atom->f;
  const int i = surface_lists.atom(ii);
  const double skin = neighbor->skin;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    const double u = surface_energy_at(i, b, sc.found, sc.s);
    if (!sc.found) continue;
    const double s_ = sc.s;
    const Eigen::Vector3d &n = sc.n;
    const double *w = sc.w;
    const double delta = contact_reach(i) - s_;
    // a pair closing fast must not overlap deeply within one step: the step lets the centre
    // approach the surface by at most a quarter of the particle's radius
    if (-delta < skin) {
      const double approach = normal_speed(i, sc);
      if (approach < 0.0) dt_min = std::min(dt_min, 0.25 * atom->radius[i] / -approach);
    }
    if (!(u > 0.0)) continue;
    potential += u;
    if (eflag_global) eng_vdwl += u;
    const double k0 = estar[atom->type[i]][element_type(b)] * std::sqrt(atom->radius[i]);
    const double fmag = 4.0 / 3.0 * k0 * delta * std::sqrt(delta);
    for (int d = 0; d < 3; ++d) {
      const double fd = fmag * n[d];
      fi[d] += fd;
      for (int k = 0; k < 4; ++k) f[sc.node[k]][d] -= w[k] * fd;
    }
    overlap = std::max(overlap, delta / atom->radius[i]);
    // stable step of the contact as a spring of stiffness dF/d delta on half the particle's mass
    const double stiffness = 2.0 * k0 * std::sqrt(delta);
    dt_min = std::min(dt_min, 2.0 * std::sqrt(0.5 * atom->rmass[i] / stiffness));
  }
  // for conversions_done, should this step's conversions change the surface near it
  elements->surface_contact_energy(i) = surface_energy_of(ii);
}

// ---- bodies faces: node on face ----
// Each body's surface nodes against the other bodies' free faces (and so each body's faces against
// the other's nodes: both sides are checked). A node n at signed distance s from a body's free
// surface (core/free_surface_distance.h, negative inside) has the penalty energy
// U = 1/2 E* l_n delta^2 at delta = o_n - s > 0, a layer of modulus E* about one element thick:
// its compliance falls with the element size, so the contact converges to the bodies' own
// (doc/pair_crushable_contact.rst). l_n is the cube root of the mean reference volume of the
// node's surface elements when it first lies on a surface, fixed from then on, so that U depends
// on positions only. o_n <= 0 is where its contact begins: a node newly on the surface, or one a
// newly exposed face holds, starts at its clearance (no energy appears), and o_n follows the node
// back up to 0 as it leaves.

// The local nodes on a free face of their body (faces of surface elements, local or ghost, with no
// element across them); a node on none before gets its penalty length (fresh_node).
void PairCrushableContact::mark_surface_nodes()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  surface_node.assign(nall, 0);
  fresh_node.assign(nall, 0);
  if (!node_faces) return;
  std::vector<double> length_sum(nlocal, 0.0);
  std::vector<int> faces_on(nlocal, 0);
  for (int j = 0; j < nall; ++j) {
    if (!(atom->mask[j] & elements_bit) || !(atom->mask[j] & surface_bit)) continue;
    const int *tags = atom->iarray[nodes_index][j];
    const int *across = atom->iarray[faces_index][j];
    int node[4], missing = 0;
    bool has_local = false;
    for (int k = 0; k < 4; ++k) {
      const int m = atom->map(tags[k]);
      if (m < 0) {
        missing = tags[k];
        node[k] = -1;
        continue;
      }
      node[k] = domain->closest_image(j, m);
      has_local = has_local || node[k] < nlocal;
    }
    if (!has_local) continue;    // a ghost element at the edge of the ghost region
    if (missing) {
      missing_node = missing;    // compute() names it on every rank together
      continue;
    }
    const double length = std::cbrt(elements->reference_volume(j));
    for (int k = 0; k < 4; ++k) {
      const int n = across[k] > 0 ? atom->map(across[k]) : -1;
      if (across[k] > 0 && n < 0) {
        missing_node = across[k];
        continue;
      }
      if (n >= 0 && !(atom->mask[n] & particles_bit)) continue;    // an element across: not free
      for (int m = 0; m < 4; ++m) {
        if (m == k || node[m] >= nlocal) continue;
        surface_node[node[m]] = 1;
        length_sum[node[m]] += length;
        faces_on[node[m]] += 1;
      }
    }
  }
  for (int i = 0; i < nlocal; ++i) {
    if (!surface_node[i] || elements->node_contact_length(i) > 0.0) continue;
    elements->node_contact_length(i) = length_sum[i] / faces_on[i];
    elements->node_contact_offset(i) = 0.0;
    fresh_node[i] = 1;
  }
}

// How far carrier or node i reaches for faces: a particle its radius, a node its penalty length.
double PairCrushableContact::query_reach(int i) const
{
  return is_node(i) ? elements->node_contact_length(i) : atom->radius[i];
}

// Node i's penalty energy on the surface of body b at signed distance s_ (if found); no contact
// deeper than its penalty length (the faces within its lists' reach tell inside from outside only
// that far).
double PairCrushableContact::node_energy_at(int i, int b, bool found, double s_) const
{
  const double length = elements->node_contact_length(i);
  if (!found || s_ < -length) return 0.0;
  const double delta = elements->node_contact_offset(i) - s_;
  if (!(delta > 0.0)) return 0.0;
  return 0.5 * estar[atom->type[i]][element_type(b)] * length * delta * delta;
}

// Node ii's offset: a fresh node starts at its clearance (down to minus its length); with
// only_fresh_elements (after conversions) a contact with a newly exposed face starts there too;
// with relax, the offset follows a node that has left every contact back up to 0. Neither changes
// the energy except through conversions_done's count.
void PairCrushableContact::settle_node_offset(int ii, bool relax, bool only_fresh_elements)
{
  const int i = surface_lists.atom(ii);
  const double length = elements->node_contact_length(i);
  double &offset = elements->node_contact_offset(i);
  double nearest = std::numeric_limits<double>::infinity(), fresh_nearest = nearest;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    if (!sc.found || sc.s < -length) continue;
    nearest = std::min(nearest, sc.s);
    if (sc.fresh_element) fresh_nearest = std::min(fresh_nearest, sc.s);
  }
  if (fresh_node[i]) offset = std::max(-length, std::min(0.0, nearest));
  else if (only_fresh_elements) offset = std::max(-length, std::min(offset, fresh_nearest));
  else if (relax) offset = std::min(0.0, std::max(offset, nearest));
}

// Node ii against the free surface of each other body: the force on the node along the gradient
// of s, the reactions on the nodes of the face holding the nearest point (momentum and energy
// exact, as for particles).
void PairCrushableContact::node_on_surfaces(int ii, double &dt_min, double &overlap, double &potential)
{
  double **f = atom->f;
  const int i = surface_lists.atom(ii);
  const double length = elements->node_contact_length(i), offset = elements->node_contact_offset(i);
  const double skin = neighbor->skin;
  for (int b = 0; b < nbodies; ++b) {
    const SurfaceContact &sc = contacts[ii * nbodies + b];
    if (!sc.found || sc.s < -length) continue;
    const Eigen::Vector3d &n = sc.n;
    const double *w = sc.w;
    // closing fast, a node must not sink more than a quarter of its length within one step
    if (sc.s - offset < skin) {
      const double approach = normal_speed(i, sc);
      if (approach < 0.0) dt_min = std::min(dt_min, 0.25 * length / -approach);
    }
    const double delta = offset - sc.s;
    if (!(delta > 0.0)) continue;
    const double stiffness = estar[atom->type[i]][element_type(b)] * length;
    const double u = 0.5 * stiffness * delta * delta;
    potential += u;
    if (eflag_global) eng_vdwl += u;
    const double fmag = stiffness * delta;
    for (int d = 0; d < 3; ++d) {
      const double fd = fmag * n[d];
      f[i][d] += fd;
      for (int k = 0; k < 4; ++k) f[sc.node[k]][d] -= w[k] * fd;
    }
    overlap = std::max(overlap, delta / length);
    // the penalty as a spring on half the node's mass
    if (atom->rmass[i] > 0.0) dt_min = std::min(dt_min, 2.0 * std::sqrt(0.5 * atom->rmass[i] / stiffness));
  }
  elements->surface_contact_energy(i) = surface_energy_of(ii);
}

void PairCrushableContact::compute(int eflag, int vflag)
{
  const double start = MPI_Wtime();
  ev_init(eflag, vflag);
  missing_node = 0;
  gather_radii();
  const int nall = atom->nlocal + atom->nghost;
  fresh.resize(nall);
  for (int i = 0; i < nall; ++i) fresh[i] = radius[i] == CrushableElements::kNewParticle;
  mark_surface_nodes();
  update_lists();
  mask_at_forces.assign(atom->mask, atom->mask + nall);
  // the particles' surfaces, with each element's geometry found once
  geometry_slot.assign(nall, -1);
  geometry.clear();
  contacts.resize(static_cast<std::size_t>(surface_lists.inum()) * nbodies);
  for (int ii = 0; ii < surface_lists.inum(); ++ii) find_surface_contacts(ii);
  // (a node stays in the lists until the next build after its last element converted)
  if (node_faces)
    for (int ii = 0; ii < surface_lists.inum(); ++ii)
      if (surface_node[surface_lists.atom(ii)]) settle_node_offset(ii, update->setupflag == 0, false);
  if (update->setupflag == 0) {    // the radii change over steps, not at the set-up of a run
    set_contact_radii();
    gather_radii();
  }
  hold_surface_jumps(update->setupflag == 0);

  double **x = atom->x, **v = atom->v;
  const double skin = neighbor->skin;
  double dt_min = std::numeric_limits<double>::infinity(), overlap = 0.0, potential = 0.0;
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const int itype = atom->type[i];
    const bool particle_i = atom->mask[i] & particles_bit;
    if (node_faces && !particle_i) continue;    // the bodies meet node on face (below)
    const int *jlist = lists.neighbours(ii);
    double fi[3] = {0.0, 0.0, 0.0};
    if (particle_i && surface_lists.list_of(i) >= 0)
      particle_on_surfaces(surface_lists.list_of(i), fi, dt_min, overlap, potential);
    // pinball pairs: element - element of two bodies, particle - particle
    for (int jj = 0; jj < lists.count(ii); ++jj) {
      const int j = jlist[jj];
      if (particle_i != static_cast<bool>(atom->mask[j] & particles_bit) || !in_contact_set(i, j)) continue;
      pvector[kPinballPairs] += 1.0;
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
  if (node_faces)
    for (int ii = 0; ii < surface_lists.inum(); ++ii)
      if (surface_node[surface_lists.atom(ii)]) node_on_surfaces(ii, dt_min, overlap, potential);
  elements->report_contact_time_step(dt_min);
  elements->report_contact_overlap(overlap);
  elements->report_contact_energy(potential);
  pvector[kSeconds] += MPI_Wtime() - start;
  int missing = missing_node, any = 0;
  MPI_Allreduce(&missing, &any, 1, MPI_INT, MPI_MAX, world);
  if (any > 0)
    error->all(FLERR, "pair crushable/contact: atom {} (a node or face neighbour of an element in contact) is "
                      "not known on a rank that needs it; increase 'comm_modify cutoff'", any);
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
    buf[m++] = extent[j];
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
    extent[k] = buf[m++];
    elements->place_carrier(k, buf + m);
    m += 3;
  }
}

double PairCrushableContact::memory_usage()
{
  return static_cast<double>(radius.capacity() + extent.capacity() + list_reach.capacity() + surface_reach.capacity()) *
             sizeof(double) + static_cast<double>(list_body.capacity() * sizeof(int)) +
         static_cast<double>(fresh.capacity() + freed.capacity() + is_query.capacity() + is_target.capacity()) +
         static_cast<double>(geometry_slot.capacity() * sizeof(int) + geometry.capacity() * sizeof(ElementGeometry) +
                             contacts.capacity() * sizeof(SurfaceContact)) +
         lists.memory_usage() + surface_lists.memory_usage();
}
