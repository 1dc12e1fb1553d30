/* ----------------------------------------------------------------------
   crushable: fix crushable/tet (see fix_crushable_tet.h and doc/fix_crushable_tet.rst).

   Step order (LAMMPS verlet.cpp): initial_integrate (fix nve on the nodes: v^(n+1/2), x^(n+1)),
   pair compute, fix pre_reverse (here: material update with L from v^(n+1/2) on the mid-step
   geometry, internal forces with the end-of-step geometry, written to local and ghost nodes),
   reverse communication (sums ghost forces onto their owners), final_integrate.
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"
#include "fix_crushable_tet_nodes.h"

#include "crushable_mesh_arrays.h"

#include "core/element_material.h"
#include "core/material_constants.h"
#include "core/input_error.h"
#include "core/tet_element.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace FixConst;
using crushable::Mat3;
using crushable::Vec3d;
using crushable_tet::gather;
using crushable_tet::mid_step;

namespace {
// the per-atom array's columns before those of output/state (doc/fix_crushable_tet.rst)
constexpr int kOutputColumns = 16;
const char *const kKeywords[] = {"material", "temperature", "dt/safety", "viscosity", "volumetric", "conduction",
                                 "erosion", "erosion/altitude", "erosion/failed", "energy/guard", "new_constants",
                                 "output/state"};
// global vector: the energies 1-6, the stable step 7, then 8 EROSION, 9 the pair styles' stable
// step, 10 the number of particles, 11 the contact's largest overlap, 12 the work of the later
// fixes (EXTERNAL), 13 what sets the step, 14 the element with the smallest stable step
constexpr int kVectorSize = 14;
// an element whose stable step is below this fraction of the mesh's typical one is warned about
constexpr double kSliverFactor = 0.1;
// volumetric nodal: default share of the nodal average in the elements' dilatation and pressure
constexpr double kNodalBlend = 1.0;
}    // namespace

FixCrushableTet::FixCrushableTet(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), nstate(1), state(nullptr), peratom(nullptr), theta0(294.0), safety(0.0),
    visc_quadratic(1.5), visc_linear(0.06), nodes_index(-1), body_index(-1), volume_index(-1),
    dt_stable(0.0), comm_pass(CommPass::Mass), nodal_dilatation(false), nodal_blend(kNodalBlend), conduction(false),
    faces_index(-1), dt_conduction(std::numeric_limits<double>::infinity()),
    orphans_pending(false), nparticles(0),
    dt_contact(std::numeric_limits<double>::infinity()),
    dt_particles(std::numeric_limits<double>::infinity()), contact_overlap(0.0), contact_energy(0.0), nodes_bit(0), elements_bit(0),
    particles_bit(0), surface_bit(0)
{
  if (narg < 6) utils::missing_cmd_args(FLERR, "fix crushable/tet", error);
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "fix crushable/tet requires 'units si' (the crushable package works in SI "
                      "units throughout); the input has 'units {}'", update->unit_style);
  for (int iarg = 3; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "material") {
      if (iarg + 2 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet material", error);
      BodyMaterial b;
      b.group = arg[iarg + 1];
      b.file = utils::get_potential_file_path(arg[iarg + 2]);
      if (b.file.empty())
        error->all(FLERR, iarg + 2, "fix crushable/tet: cannot open material file {} (looked here and "
                                    "in LAMMPS_POTENTIALS)", arg[iarg + 2]);
      try {
        b.material = crushable::load_element_material(b.file);
      } catch (const crushable::InputError &e) {
        error->all(FLERR, iarg + 2, "fix crushable/tet: {}", e.what());
      }
      bodies.push_back(b);
      iarg += 3;
    } else if (key == "temperature") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet temperature", error);
      if (utils::strmatch(arg[iarg + 1], "^v_")) {
        theta_variable = arg[iarg + 1] + 2;
      } else {
        theta0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(theta0 > 0.0))
          error->all(FLERR, iarg + 1, "fix crushable/tet temperature must be > 0 K, got {}", theta0);
      }
      iarg += 2;
    } else if (key == "dt/safety") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet dt/safety", error);
      safety = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(safety > 0.0 && safety <= 1.0))
        error->all(FLERR, iarg + 1, "fix crushable/tet dt/safety must be in (0, 1], got {}", safety);
      iarg += 2;
    } else if (key == "conduction") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet conduction", error);
      conduction = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (key == "volumetric") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet volumetric", error);
      const std::string mode = arg[iarg + 1];
      if (mode == "nodal") nodal_dilatation = true;
      else if (mode == "element") nodal_dilatation = false;
      else error->all(FLERR, iarg + 1, "fix crushable/tet volumetric must be 'element' or 'nodal', got {}", mode);
      iarg += 2;
      // optional share beta of the nodal average (the rest is the element's own)
      if (nodal_dilatation && iarg < narg && utils::is_double(arg[iarg])) {
        nodal_blend = utils::numeric(FLERR, arg[iarg], false, lmp);
        if (!(nodal_blend >= 0.0 && nodal_blend <= 1.0))
          error->all(FLERR, iarg, "fix crushable/tet volumetric nodal share must be in [0, 1], got {}", nodal_blend);
        ++iarg;
      }
    } else if (key == "erosion") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet erosion", error);
      double strain = 0.0;
      if (strcmp(arg[iarg + 1], "none") != 0) {
        strain = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(strain > 0.0))
          error->all(FLERR, iarg + 1, "fix crushable/tet erosion strain must be > 0 or 'none', got {}", strain);
      }
      const bool failed = erosion_criterion.failed;
      erosion_criterion = crushable::ErosionCriterion(strain, erosion_criterion.altitude);
      erosion_criterion.failed = failed;
      iarg += 2;
    } else if (key == "erosion/failed") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet erosion/failed", error);
      erosion_criterion.failed = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (key == "erosion/altitude") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet erosion/altitude", error);
      const double altitude = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(altitude >= 0.0 && altitude < 1.0))
        error->all(FLERR, iarg + 1, "fix crushable/tet erosion/altitude must be in [0, 1), got {}", altitude);
      erosion_criterion.altitude = altitude;
      iarg += 2;
    } else if (key == "viscosity") {
      if (iarg + 2 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet viscosity", error);
      visc_quadratic = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      visc_linear = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (visc_quadratic < 0.0 || visc_linear < 0.0)
        error->all(FLERR, iarg + 1, "fix crushable/tet viscosity coefficients must be >= 0");
      iarg += 3;
    } else if (key == "energy/guard") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet energy/guard", error);
      if (strcmp(arg[iarg + 1], "none") == 0) {
        guard = crushable::EnergyGuard(0.0);
        iarg += 2;
        continue;
      }
      if (iarg + 2 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet energy/guard", error);
      const double bound = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(bound > 0.0))
        error->all(FLERR, iarg + 1, "fix crushable/tet energy/guard bound must be > 0 (or 'none'), got {}", bound);
      const std::string action = arg[iarg + 2];
      if (action != "warn" && action != "stop")
        error->all(FLERR, iarg + 2, "fix crushable/tet energy/guard action must be 'warn' or 'stop', got {}", action);
      guard = crushable::EnergyGuard(bound);
      guard_stop = action == "stop";
      iarg += 3;
    } else if (key == "new_constants") {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet new_constants", error);
      new_constants = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (key == "output/state") {
      // one internal state variable by name (the keyword repeats): per-atom columns 17, 18, ...
      // (its names may be keywords too: temperature)
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/tet output/state", error);
      output_names.emplace_back(arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Unknown fix crushable/tet keyword '{}'; expected {}", key,
                 utils::join_words({std::begin(kKeywords), std::end(kKeywords)}, ", "));
    }
  }
  if (bodies.empty()) error->all(FLERR, "fix crushable/tet needs at least one 'material <body> <file>'");
  resolve_state_outputs();
  if (!atom->rmass_flag)
    error->all(FLERR, "fix crushable/tet needs per-atom masses (lumped nodal masses): use "
                      "'atom_style sphere' before crushable/read_mesh");

  nstate = kHeader;
  for (const auto &b : bodies) nstate = std::max(nstate, kHeader + b.material->state_size());
  std::fill(energy, energy + NENERGY, 0.0);

  peratom_flag = 1;
  size_peratom_cols = kOutputColumns + static_cast<int>(output_names.size());
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = kVectorSize;
  global_freq = 1;
  extvector = -1;
  extlist = new int[size_vector];
  for (int k = 0; k < size_vector; ++k) extlist[k] = 1;
  // time steps, the overlap and the step's limiter are intensive
  extlist[6] = extlist[8] = extlist[10] = extlist[12] = extlist[13] = 0;
  comm_reverse = 2;
  comm_forward = 7;    // the most: node velocity, force and mass before a conversion
  restart_peratom = 1;
  restart_global = 1;
  maxexchange = nstate;
  nevery = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) set_arrays(i);
}

FixCrushableTet::~FixCrushableTet()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(peratom);
}

// After read_restart the mesh arrays' fix property/atom must exist again, with its ID, for LAMMPS to
// restore its per-atom values; creating it here (not in the constructor) is safe for Modify.
void FixCrushableTet::post_constructor()
{
  // the indices also serve the pair styles, whose init_style runs before this fix's init
  const auto conn = CrushableMesh::find_connectivity(lmp, true);
  nodes_index = conn.nodes;
  body_index = conn.body;
  volume_index = conn.volume;
  faces_index = conn.faces;
  // a material for a group that is no body, or a body without a material, is said at this command
  if (group->find(CrushableMesh::kNodesGroup) >= 0 && group->find(CrushableMesh::kElementsGroup) >= 0 &&
      group->find(CrushableMesh::kParticlesGroup) >= 0)
    assign_materials(true);
}

int FixCrushableTet::setmask()
{
  return INITIAL_INTEGRATE | PRE_REVERSE | POST_FORCE | END_OF_STEP | PRE_EXCHANGE | POST_NEIGHBOR;
}

void FixCrushableTet::init()
{
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  if (!conn.found()) error->all(FLERR, "fix crushable/tet: no mesh; use crushable/read_mesh first");
  nodes_index = conn.nodes;
  body_index = conn.body;
  volume_index = conn.volume;
  faces_index = conn.faces;
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "fix crushable/tet finds nodes by atom ID: add 'atom_modify map array' before "
                      "the box is created");
  if (!comm->ghost_velocity)
    error->all(FLERR, "fix crushable/tet needs the velocities of ghost nodes: add 'comm_modify vel yes'");
  if (!force->newton_pair)
    error->all(FLERR, "fix crushable/tet writes forces on ghost nodes and needs 'newton on'");
  for (const char *name : {CrushableMesh::kNodesGroup, CrushableMesh::kElementsGroup,
                           CrushableMesh::kParticlesGroup, CrushableMesh::kSurfaceGroup})
    if (group->find(name) < 0)
      error->all(FLERR, "fix crushable/tet: group {} of crushable/read_mesh is missing", name);
  nodes_bit = group->bitmask[group->find(CrushableMesh::kNodesGroup)];
  elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  surface_bit = group->bitmask[group->find(CrushableMesh::kSurfaceGroup)];

  assign_materials(false);
  warn_without_contact();
  warn_earlier_force_fixes();
}

// Body index of each material's node group: nodes of body b have atom type b + 1 (read_mesh).
// At the fix's definition a group without nodes is left for init() to judge: after read_restart a
// body whose elements all eroded has none, and restart() names its body from the restart file.
void FixCrushableTet::assign_materials(bool at_definition)
{
  const int nodes_bit = group->bitmask[group->find(CrushableMesh::kNodesGroup)];
  int nbody = body_count();
  for (auto &b : bodies) {
    const int igroup = group->find(b.group);
    if (igroup < 0)
      error->all(FLERR, "fix crushable/tet: material for unknown group {}; the mesh's bodies are {}",
                 b.group, mesh_body_list());
    const int bit = group->bitmask[igroup];
    int tmin = std::numeric_limits<int>::max(), tmax = 0;
    for (int i = 0; i < atom->nlocal; ++i)
      if ((atom->mask[i] & bit) && (atom->mask[i] & nodes_bit)) {
        tmin = std::min(tmin, atom->type[i]);
        tmax = std::max(tmax, atom->type[i]);
      }
    int gmin, gmax;
    MPI_Allreduce(&tmin, &gmin, 1, MPI_INT, MPI_MIN, world);
    MPI_Allreduce(&tmax, &gmax, 1, MPI_INT, MPI_MAX, world);
    if (gmax == 0 && (b.body >= 0 || at_definition)) {    // every element of the body eroded earlier
      nbody = std::max(nbody, b.body + 1);
      continue;
    }
    if (gmax == 0)
      error->all(FLERR, "fix crushable/tet: group {} holds no mesh nodes; the mesh's bodies are {}",
                 b.group, mesh_body_list());
    if (gmin != gmax)
      error->all(FLERR, "fix crushable/tet: group {} spans several bodies; give one material per "
                        "body (physical volume) of the mesh: {}", b.group, mesh_body_list());
    b.body = gmin - 1;
    nbody = std::max(nbody, b.body + 1);
  }
  material_of_body.assign(nbody, -1);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    if (bodies[k].body < 0) continue;
    if (material_of_body[bodies[k].body] >= 0)
      error->all(FLERR, "fix crushable/tet: body {} has two materials", bodies[k].group);
    material_of_body[bodies[k].body] = static_cast<int>(k);
  }
  for (int b = 0; b < nbody; ++b)
    if (material_of_body[b] < 0 && !(at_definition && nbody > 0 && unresolved_materials()))
      error->all(FLERR, "fix crushable/tet: body {} of the mesh has no material; add 'material {} <file>' "
                        "(the mesh's bodies are {})", body_name(b), body_name(b), mesh_body_list());
}

// Bodies without pair crushable/contact pass through each other and the run ends without a word;
// bodies that never meet are a valid run, so a warning, once per fix.
void FixCrushableTet::warn_without_contact()
{
  if (contact_warned || force->pair_match("crushable/contact", 0)) return;
  const int nbody = body_count();
  if (nbody < 2) return;
  const std::string names = mesh_body_list();    // collective
  contact_warned = true;
  if (comm->me == 0)
    error->warning(FLERR, "fix crushable/tet: the mesh has {} bodies ({}) and no pair style crushable/contact, "
                          "so they pass through each other; add 'pair_style crushable/contact {}' (with "
                          "crushable/sph: 'pair_style hybrid/overlay crushable/contact {} crushable/sph {}') "
                          "and 'pair_coeff * * crushable/contact E*'",
                   nbody, names, id, id, id);
}

bool FixCrushableTet::unresolved_materials() const
{
  return std::any_of(bodies.begin(), bodies.end(), [](const BodyMaterial &b) { return b.body < 0; });
}

// The group crushable/read_mesh named after body b: it holds exactly the nodes of atom type b + 1.
std::string FixCrushableTet::body_name(int b)
{
  if (body_names.empty()) find_body_names();
  return b < static_cast<int>(body_names.size()) ? body_names[b] : fmt::format("body {}", b + 1);
}

std::string FixCrushableTet::mesh_body_list()
{
  const int n = body_count();
  std::string list;
  for (int b = 0; b < n; ++b) list += (b == 0 ? "" : ", ") + body_name(b);
  return list.empty() ? "none (no elements left)" : list;
}

void FixCrushableTet::find_body_names()
{
  const int nbody = body_count();
  body_names.assign(nbody, "");
  const int nodes_bit = group->bitmask[group->find(CrushableMesh::kNodesGroup)];
  constexpr int kGroups = 32;    // LAMMPS's group slots (group.cpp's MAX_GROUP); deleted ones are null
  // per group: its local atoms, and its local nodes of each body; per body: its local nodes
  std::vector<bigint> counts((kGroups + 1) * (nbody + 1), 0), all(counts.size(), 0);
  for (int i = 0; i < atom->nlocal; ++i) {
    const bool node = atom->mask[i] & nodes_bit;
    const bool node_type = CrushableMesh::kind_of_type(atom->type[i], nbody) == CrushableMesh::AtomKind::Node;
    const int b = node && node_type ? CrushableMesh::body_of_type(atom->type[i], nbody) : -1;
    if (b >= 0) ++counts[kGroups * (nbody + 1) + b];
    for (int g = 0; g < kGroups; ++g)
      if (group->names[g] && (atom->mask[i] & group->bitmask[g])) {
        ++counts[g * (nbody + 1) + nbody];
        if (b >= 0) ++counts[g * (nbody + 1) + b];
      }
  }
  MPI_Allreduce(counts.data(), all.data(), static_cast<int>(counts.size()), MPI_LMP_BIGINT, MPI_SUM, world);
  for (int g = 1; g < kGroups; ++g) {    // group 0 is all; crushable_nodes holds a lone body's nodes
    if (!group->names[g] || utils::strmatch(group->names[g], "^crushable_")) continue;
    for (int b = 0; b < nbody; ++b) {
      const bigint nodes = all[kGroups * (nbody + 1) + b];
      if (nodes > 0 && all[g * (nbody + 1) + b] == nodes && all[g * (nbody + 1) + nbody] == nodes &&
          body_names[b].empty())
        body_names[b] = group->names[g];
    }
  }
  for (int b = 0; b < nbody; ++b)
    if (body_names[b].empty()) body_names[b] = fmt::format("body {}", b + 1);
}

void FixCrushableTet::initialise_states()
{
  std::vector<double> theta(atom->nlocal, theta0);
  if (!theta_variable.empty()) {
    const int ivar = input->variable->find(theta_variable.c_str());
    if (ivar < 0 || !input->variable->atomstyle(ivar))
      error->all(FLERR, "fix crushable/tet temperature: v_{} is not an atom-style variable", theta_variable);
    input->variable->compute_atom(ivar, igroup, theta.data(), 1, 0);
  }
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || state[i][kMaterial] != 0.0) continue;
    const int b = atom->ivector[body_index][i];
    const int k = b < static_cast<int>(material_of_body.size()) ? material_of_body[b] : -1;
    if (k < 0) {
      fail(fmt::format("fix crushable/tet: element {} belongs to a body without a material; add "
                       "'material <body group> <file>' for it", atom->tag[i]));
      continue;
    }
    if (!(theta[i] > 0.0)) {
      fail(fmt::format("fix crushable/tet: initial temperature {} K of element {} is not > 0", theta[i], atom->tag[i]));
      continue;
    }
    state[i][kMaterial] = k + 1;
    bodies[k].material->init_state(&state[i][kHeader], theta[i]);
    state[i][kErosionStrain] = 0.0;
    state[i][kContactRadius] = kNewParticle;
    state[i][kReleaseRadius] = kNewParticle;
    state[i][kConversionStep] = -1.0;
    state[i][kSurfaceEnergy] = 0.0;
    state[i][kSurfaceOffset] = 0.0;
    int j[4];
    if (!find_nodes(i, j)) continue;
    std::array<Vec3d, 4> X, V;
    gather(atom->x, atom->v, j, X, V);
    state[i][kAltitude0] = crushable::tet_geometry(X).min_altitude;
  }
}

// Index of the image of each node of carrier i closest to it; stops with a clear message when a
// node is not known on this rank (the ghost cut-off is too small for the elements).
bool FixCrushableTet::find_nodes(int i, int *j)
{
  return cached_nodes(i, j) || look_up_nodes(i, j);    // the look-up says which node is missing
}

bool FixCrushableTet::cached_nodes(int i, int *j)
{
  refresh_node_index();
  const auto &cached = node_index[i];
  if (cached[0] < 0) return false;
  for (int k = 0; k < 4; ++k) j[k] = cached[k];
  return true;
}

void FixCrushableTet::setup_post_neighbor()
{
  node_index_nlocal = -1;
}

void FixCrushableTet::post_neighbor()
{
  node_index_nlocal = -1;
}

// Fills node_index when a neighbour build or a change of the local or ghost count made it stale.
void FixCrushableTet::refresh_node_index()
{
  if (node_index_nlocal == atom->nlocal && node_index_nghost == atom->nghost) return;
  node_index.resize(atom->nlocal);
  for (int i = 0; i < atom->nlocal; ++i) {
    auto &cached = node_index[i];
    cached.fill(-1);
    if (!(atom->mask[i] & elements_bit)) continue;
    const int *tags = atom->iarray[nodes_index][i];
    int j[4];
    bool found = true;
    for (int k = 0; k < 4 && found; ++k) {
      const int m = atom->map(tags[k]);
      found = m >= 0;
      j[k] = found ? domain->closest_image(i, m) : -1;
    }
    if (found) std::copy(j, j + 4, cached.begin());
  }
  node_index_nlocal = atom->nlocal;
  node_index_nghost = atom->nghost;
}

bool FixCrushableTet::look_up_nodes(int i, int *j)
{
  const int *tags = atom->iarray[nodes_index][i];
  for (int k = 0; k < 4; ++k) {
    const int m = atom->map(tags[k]);
    if (m < 0) {
      fail(fmt::format("fix crushable/tet: node {} of element {} is not known on rank {}; increase "
                       "'comm_modify cutoff' to at least twice the largest element size",
                       tags[k], atom->tag[i], comm->me));
      return false;
    }
    j[k] = domain->closest_image(i, m);
  }
  return true;
}

// True if atom i is an element of this fix whose four nodes are found (else fail() records why).
bool FixCrushableTet::element_nodes(int i, int *j)
{
  return (atom->mask[i] & groupbit) && (atom->mask[i] & elements_bit) && state[i][kMaterial] != 0.0 &&
         find_nodes(i, j);
}

// Names the first node of element i whose position or velocity (values) is not finite.
std::string FixCrushableTet::non_finite_node(int i, const int *j, const std::array<Vec3d, 4> &values,
                                             const char *what) const
{
  int k = 0;
  while (k < 3 && values[k].allFinite()) ++k;
  return fmt::format("fix crushable/tet: node {} of element {} has a non-finite {} at step {}; it came from "
                     "outside the elements (an input velocity, a variable, another fix or pair): check those",
                     atom->tag[j[k]], atom->tag[i], what, update->ntimestep);
}

void FixCrushableTet::fail(const std::string &why)
{
  if (failure.empty()) failure = why;
}

void FixCrushableTet::stop_if_failed()
{
  const int mine = failure.empty() ? comm->nprocs : comm->me;
  int first = comm->nprocs;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == comm->nprocs) return;
  int len = static_cast<int>(failure.size());
  MPI_Bcast(&len, 1, MPI_INT, first, world);
  std::string message = failure;
  message.resize(len);
  MPI_Bcast(message.data(), len, MPI_CHAR, first, world);
  failure.clear();
  error->all(FLERR, "{}", message);
}

// From the carriers' types and bodies (the nodes may all be gone).
int FixCrushableTet::body_count()
{
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  const int ielements = group->find(CrushableMesh::kElementsGroup);
  const int iparticles = group->find(CrushableMesh::kParticlesGroup);
  if (!conn.found() || ielements < 0 || iparticles < 0)
    error->all(FLERR, "fix crushable/tet: no mesh; use crushable/read_mesh first");
  int mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int body = atom->ivector[conn.body][i];
    if (atom->mask[i] & group->bitmask[ielements])
      mine = std::max(mine, CrushableMesh::bodies_of_carrier(atom->type[i], body, false));
    else if (atom->mask[i] & group->bitmask[iparticles])
      mine = std::max(mine, CrushableMesh::bodies_of_carrier(atom->type[i], body, true));
  }
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
  return all;
}

double FixCrushableTet::reference_volume(int i) const
{
  return atom->dvector[volume_index][i];
}

double FixCrushableTet::carrier_mass(int i) const
{
  const auto &mat = *body_of(i).material;
  return mat.reference_density() * atom->dvector[volume_index][i];
}

// Lumped mass: a quarter of each element's mass on each of its nodes (rho_0 V_0 / 4). During a
// run (after conversions) a node left without elements has mass 0: it leaves every group, stops,
// and is deleted at the next reneighbouring (pre_exchange); at set-up such a node is an error.
void FixCrushableTet::lumped_masses(bool during_run)
{
  double *rmass = atom->rmass;
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; ++i)
    if (atom->mask[i] & nodes_bit) rmass[i] = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    int j[4];
    if (!element_nodes(i, j)) continue;
    const double m = carrier_mass(i) / 4.0;
    for (int k = 0; k < 4; ++k) rmass[j[k]] += m;
  }
  stop_if_failed();
  comm_pass = CommPass::Mass;
  comm->reverse_comm(this, 1);
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & nodes_bit) || rmass[i] > 0.0) continue;
    if (!during_run) {
      fail(fmt::format("fix crushable/tet: node {} has no mass: it belongs to no element of this fix",
                       atom->tag[i]));
      break;
    }
    atom->mask[i] = 1;    // group all only: no time integration, no boundary condition
    for (int d = 0; d < 3; ++d) atom->v[i][d] = atom->f[i][d] = 0.0;
    orphans_pending = true;
  }
  stop_if_failed();
}

void FixCrushableTet::setup_pre_reverse(int, int)
{
  if (!step_limit_reported) report_state_outputs();
  initialise_states();
  stop_if_failed();
  lumped_masses(false);
  step_limit = StepLimit();
  element_loop(false);
  check_step_limit();
}

// At the first set-up: which element sets the stable time step, and how far below the mesh's
// typical element (geometric mean of the elements' steps) it lies. A sliver or a stray tiny element
// makes every step of the run that much smaller; say so, naming it, rather than let a run crawl.
// At every set-up: a time step the user fixed (no dt/safety) above that stable step stops the run
// before it starts, rather than let it blow up.
void FixCrushableTet::check_step_limit()
{
  struct {
    double dt;
    int rank;
  } mine{step_limit.count > 0 ? step_limit.dt : std::numeric_limits<double>::infinity(), comm->me}, low{};
  MPI_Allreduce(&mine, &low, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  double limit[6] = {static_cast<double>(step_limit.element), step_limit.altitude, step_limit.speed,
                     step_limit.centroid[0], step_limit.centroid[1], step_limit.centroid[2]};
  MPI_Bcast(limit, 6, MPI_DOUBLE, low.rank, world);
  double log_sum = 0.0;
  bigint count = 0;
  MPI_Allreduce(&step_limit.log_sum, &log_sum, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&step_limit.count, &count, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (count == 0) return;
  const auto element = static_cast<tagint>(limit[0]);
  if (safety <= 0.0 && update->dt > low.dt)
    error->all(FLERR, "fix crushable/tet: timestep {:.3e} s exceeds the elements' stable step {:.3e} s, set by "
                      "element {} at ({:.4g}, {:.4g}, {:.4g}) m; use a smaller 'timestep' or let the fix choose "
                      "it with 'dt/safety 0.5'", update->dt, low.dt, element, limit[3], limit[4], limit[5]);
  const bool first = !step_limit_reported;
  step_limit_reported = true;
  if (first) dt_reference = low.dt;
  if (!first || comm->me != 0) return;
  const double typical = std::exp(log_sum / static_cast<double>(count));
  utils::logmesg(lmp, "fix crushable/tet: stable time step {:.3e} s (before dt/safety), set by element {} "
                      "at ({:.4g}, {:.4g}, {:.4g}) m (smallest altitude {:.3e} m, wave speed {:.0f} m/s); "
                      "typical of the {} elements: {:.3e} s\n",
                 low.dt, element, limit[3], limit[4], limit[5], limit[1], limit[2], count, typical);
  if (low.dt < kSliverFactor * typical)
    error->warning(FLERR, "fix crushable/tet: element {} at ({:.4g}, {:.4g}, {:.4g}) m limits the time step "
                          "to {:.3e} s, {:.0f} times below the mesh's typical {:.3e} s: a sliver or a stray "
                          "small element; remesh there (every step of the run is that much smaller)",
                   element, limit[3], limit[4], limit[5], low.dt, typical / low.dt, typical);
}

void FixCrushableTet::setup(int)
{
  post_force(0);    // the set-up's own forces: the later fixes' set-up adds theirs after this
  external_power_known = false;
  finish_step();    // the first step already obeys the stable time step
}

// The power of the later fixes' forces at the run's start, P_0, before anything moves: the forces
// are still the set-up's (this fix comes before the integrators that kick the velocities).
void FixCrushableTet::initial_integrate(int)
{
  if (external_power_known) return;
  external_power = external_power_now();
  external_power_known = true;
}

void FixCrushableTet::pre_reverse(int, int)
{
  if (conduction) conduct();
  if (nodal_dilatation) average_dilatation();
  element_loop(true);
}

// Heat conduction over the step (explicit, before the mechanical update): two-point fluxes between
// face neighbours, Q = kappa A (theta_n - theta_e) / d with A the shared face's area and d the
// distance of the two centroids along its normal. Each side computes the same Q with opposite sign,
// so heat is only moved. Bodies share no nodes, hence no faces: heat stays in its body.
void FixCrushableTet::conduct()
{
  const int nall = atom->nlocal + atom->nghost;
  element_temperature.assign(nall, 0.0);
  for (int i = 0; i < atom->nlocal; ++i)
    if ((atom->mask[i] & groupbit) && state[i][kMaterial] != 0.0)    // elements and particles
      element_temperature[i] = body_of(i).material->scalars(&state[i][kHeader]).temperature;
  comm_pass = CommPass::Temperature;
  comm->forward_comm(this, 1);
  double **x = atom->x;
  const double dt = update->dt;
  dt_conduction = std::numeric_limits<double>::infinity();
  for (int i = 0; i < atom->nlocal; ++i) {
    int j[4];
    if (!element_nodes(i, j)) continue;
    const auto &mat = *body_of(i).material;
    const double kappa = mat.conductivity();
    if (kappa <= 0.0) continue;
    std::array<Vec3d, 4> X, V;
    gather(atom->x, atom->v, j, X, V);
    const crushable::TetGeometry g = crushable::tet_geometry(X);
    if (!(g.volume > 0.0)) continue;    // element_loop reports it
    double heat = 0.0, conductance = 0.0;
    for (int k = 0; k < 4; ++k) {
      const int tag_n = atom->iarray[faces_index][i][k];
      if (tag_n == 0) continue;
      int n = atom->map(tag_n);
      if (n < 0) {
        fail(fmt::format("fix crushable/tet: element {}, neighbour of element {}, is not known on rank "
                         "{}; increase 'comm_modify cutoff'", tag_n, atom->tag[i], comm->me));
        continue;
      }
      if (!(atom->mask[n] & elements_bit)) continue;    // eroded: heat flows only between elements
      n = domain->closest_image(i, n);
      const Vec3d area = -3.0 * g.volume * g.grad[k];    // outward area vector of the face opposite k
      const double A = area.norm();
      const Vec3d link(x[n][0] - x[i][0], x[n][1] - x[i][1], x[n][2] - x[i][2]);
      double d = link.dot(area) / A;
      if (!(d > 0.0)) d = link.norm();
      const double C = kappa * A / d;
      heat += C * (element_temperature[n] - element_temperature[i]);
      conductance += C;
    }
    const double capacity = mat.reference_density() * atom->dvector[volume_index][i] * mat.specific_heat();
    mat.add_temperature(&state[i][kHeader], dt * heat / capacity);
    if (conductance > 0.0) dt_conduction = std::min(dt_conduction, capacity / conductance);
  }
  stop_if_failed();
}

void FixCrushableTet::sum_over_nodes()
{
  comm_pass = CommPass::NodalSums;
  comm->reverse_comm(this, 2);
  comm->forward_comm(this, 2);
}

// Nodal-averaged volumetric strain rate (average nodal pressure, against the volumetric locking of
// linear tetrahedra in isochoric plastic flow): each node gets the volume-weighted mean of tr L of
// its elements; each element then uses the mean over its 4 nodes as its own tr L (element_loop).
void FixCrushableTet::average_dilatation()
{
  const double dt = update->dt;
  const int nall = atom->nlocal + atom->nghost;
  nodal_weight.assign(nall, 0.0);
  nodal_mean.assign(nall, 0.0);
  for (int i = 0; i < atom->nlocal; ++i) {
    int j[4];
    if (!element_nodes(i, j)) continue;
    std::array<Vec3d, 4> X, V;
    gather(atom->x, atom->v, j, X, V);
    const crushable::TetGeometry gm = crushable::tet_geometry(mid_step(X, V, dt));
    if (!(gm.volume > 0.0)) continue;    // element_loop reports it
    const double trL = crushable::tet_velocity_gradient(gm, V).trace();
    for (int k = 0; k < 4; ++k) {
      nodal_weight[j[k]] += 0.25 * gm.volume;
      nodal_mean[j[k]] += 0.25 * gm.volume * trL;
    }
  }
  stop_if_failed();
  sum_over_nodes();
  for (int i = 0; i < nall; ++i)
    if (nodal_weight[i] > 0.0) nodal_mean[i] /= nodal_weight[i];
}

void FixCrushableTet::write_output(int i, const crushable::PointScalars &s, const Mat3 &sigma, double volume)
{
  double *o = peratom[i];
  o[0] = s.pressure;
  o[1] = s.damage;
  o[2] = s.porosity;
  o[3] = s.temperature;
  o[4] = s.plastic_strain;
  o[5] = s.fragment_size;
  o[6] = s.density;
  o[7] = s.failed;
  crushable::to_voigt(sigma, &o[8]);
  o[14] = volume;
  o[15] = s.crack_damage;
  if (output_names.empty()) return;
  const BodyMaterial &b = body_of(i);
  const double *st = &state[i][kHeader];
  for (std::size_t k = 0; k < output_names.size(); ++k) {
    const int at = b.output_offsets[k];
    o[kOutputColumns + k] = at >= 0 ? st[at] : 0.0;
  }
}

// output/state: where each named variable lies in each body's state (-1: its model has none). A
// name that no body's model knows is an error that lists the names they do know.
void FixCrushableTet::resolve_state_outputs()
{
  for (BodyMaterial &b : bodies) {
    const crushable::StateLayout layout = b.material->state_layout();
    b.output_offsets.clear();
    for (const std::string &name : output_names) b.output_offsets.push_back(crushable::state_offset(layout, name));
  }
  for (std::size_t k = 0; k < output_names.size(); ++k) {
    if (std::any_of(bodies.begin(), bodies.end(), [&](const BodyMaterial &b) { return b.output_offsets[k] >= 0; }))
      continue;
    std::string known;
    for (const BodyMaterial &b : bodies) {
      known += fmt::format("\n  {} ({}):", b.material->model(), b.group);
      for (const auto &v : b.material->state_layout())
        known += v.size == 1 ? fmt::format(" {}", v.name) : fmt::format(" {}[1..{}]", v.name, v.size);
    }
    error->all(FLERR, "fix crushable/tet output/state: no material of this fix has a state variable '{}' (a "
                      "variable of several values takes its component, e.g. crack_damage[2]); they have:{}",
               output_names[k], known);
  }
}

// At set-up, once: which state variable each output/state column holds, and on which bodies.
void FixCrushableTet::report_state_outputs() const
{
  if (output_names.empty() || comm->me != 0) return;
  std::string text = "fix crushable/tet: per-atom columns of output/state:";
  for (std::size_t k = 0; k < output_names.size(); ++k) {
    text += fmt::format("\n  f_{}[{}] = {}:", id, kOutputColumns + k + 1, output_names[k]);
    for (const BodyMaterial &b : bodies) {
      const int at = b.output_offsets[k];
      std::string meaning = "0 (no such variable)";
      if (at >= 0)
        for (const auto &v : b.material->state_layout())
          if (at >= v.offset && at < v.offset + v.size) meaning = v.meaning;
      text += fmt::format(" {} {};", b.group, meaning);
    }
  }
  utils::logmesg(lmp, text + "\n");
}

// The step's work of the later fixes, then finish_step.
void FixCrushableTet::end_of_step()
{
  book_external_work();
  finish_step();
}

// The forces of the fixes defined after this one act between post_force and the end of the step:
// their power P = sum (f - f_own) . v at the step's end, integrated by the trapezoid over the step,
// dt (P_n + P_n+1) / 2, which is what velocity Verlet's kinetic energy sees of a force (exact for a
// constant force on a free mass). P_0 is taken before the run's first kick (initial_integrate).
void FixCrushableTet::post_force(int)
{
  const int nlocal = atom->nlocal;
  own_forces.resize(3 * static_cast<std::size_t>(nlocal));
  double **f = atom->f;
  for (int i = 0; i < nlocal; ++i)
    for (int d = 0; d < 3; ++d) own_forces[3 * i + d] = f[i][d];
}

double FixCrushableTet::external_power_now() const
{
  double power = 0.0;
  double **f = atom->f, **v = atom->v;
  const int nlocal = std::min(atom->nlocal, static_cast<int>(own_forces.size() / 3));
  for (int i = 0; i < nlocal; ++i)
    if (atom->mask[i] & (nodes_bit | particles_bit))
      for (int d = 0; d < 3; ++d) power += (f[i][d] - own_forces[3 * i + d]) * v[i][d];
  return power;
}

void FixCrushableTet::book_external_work()
{
  const double power = external_power_now();
  // per rank: atoms move between ranks, but the sum over ranks of the ranks' trapezoids is the
  // trapezoid of the sums
  if (!external_power_known) external_power = power;
  energy[EXTERNAL] += 0.5 * update->dt * (external_power + power);    // SI: N m/s = W
  external_power = power;
  external_power_known = true;
}

// A fix with forces that comes before this one changes the forces before post_force sees them:
// its work is not booked. Said once, at the first set-up.
void FixCrushableTet::warn_earlier_force_fixes()
{
  if (force_fixes_warned) return;
  force_fixes_warned = true;
  std::string earlier;
  for (const auto *ifix : modify->get_fix_list()) {
    if (ifix == this) break;
    if (const_cast<Fix *>(ifix)->setmask() & FixConst::POST_FORCE)
      earlier += fmt::format("{}{} ({})", earlier.empty() ? "" : ", ", ifix->id, ifix->style);
  }
  if (!earlier.empty() && comm->me == 0)
    error->warning(FLERR, "fix crushable/tet: fix {} change(s) forces but come(s) before fix crushable/tet: "
                          "their work is not in the energy balance (compute crushable/energy, energy/guard); "
                          "define them after fix crushable/tet", earlier);
}

// Conversion of the eroded elements, the energy guard, then time step control: dt = safety x the
// smallest stable step of all elements (and of the contact and the particles).
void FixCrushableTet::finish_step()
{
  convert_eroded();
  guard_energy(false);
  double dtmin = 0.0;
  const double mine = std::min({dt_stable, dt_conduction, dt_contact, dt_particles});
  MPI_Allreduce(&mine, &dtmin, 1, MPI_DOUBLE, MPI_MIN, world);
  if (!std::isfinite(dtmin)) return;
  if (safety <= 0.0) {
    // the user's own time step: say once if the run has outgrown it (compression stiffens the
    // elements, contact and particles bring their own limits)
    if (update->dt > dtmin && !step_exceeded_warned && comm->me == 0)
      error->warning(FLERR, "fix crushable/tet: at step {} the timestep {:.3e} s exceeds the stable step "
                            "{:.3e} s of the elements, contact, particles and conduction; the run may blow "
                            "up: reduce 'timestep' or use 'dt/safety 0.5'", update->ntimestep, update->dt, dtmin);
    if (update->dt > dtmin) step_exceeded_warned = true;
    return;
  }
  const double dt = safety * dtmin;
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

// Collective: the rank with the smallest stable step says what sets it; the rank with the smallest
// element step names that element. Asked only when the output wants it (two small reductions).
std::pair<int, tagint> FixCrushableTet::step_limiter()
{
  const double limits[4] = {dt_stable, dt_contact, dt_particles, dt_conduction};
  int code = 0;
  for (int k = 1; k < 4; ++k)
    if (limits[k] < limits[code]) code = k;
  struct {
    double value;
    int rank;
  } step{limits[code], comm->me}, step_all{}, element{dt_stable, comm->me}, element_all{};
  MPI_Allreduce(&step, &step_all, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  MPI_Allreduce(&element, &element_all, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  int limiter = std::isfinite(step_all.value) ? code + 1 : 0;
  tagint tag = dt_stable_element;
  MPI_Bcast(&limiter, 1, MPI_INT, step_all.rank, world);
  MPI_Bcast(&tag, 1, MPI_LMP_TAGINT, element_all.rank, world);
  return {limiter, std::isfinite(element_all.value) ? tag : 0};
}

double FixCrushableTet::compute_vector(int n)
{
  if (n == 9) return static_cast<double>(nparticles);
  if (n == 12) return static_cast<double>(step_limiter().first);
  if (n == 13) return static_cast<double>(step_limiter().second);
  double mine = 0.0, all = 0.0;
  if (n < 6) mine = energy[n];
  else if (n == 11) mine = energy[EXTERNAL];
  else if (n == 6) mine = dt_stable;
  else if (n == 7) mine = energy[EROSION];
  else mine = std::min(dt_contact, dt_particles);
  if (n == 10) {
    MPI_Allreduce(&contact_overlap, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    return all;
  }
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, (n == 6 || n == 8) ? MPI_MIN : MPI_SUM, world);
  return all;
}

// (the sums as pair crushable/contact has always formed them, so that its lists see the same positions)
double FixCrushableTet::centre_carrier(int i, const int node[4])
{
  double **x = atom->x;
  double c[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) c[d] += 0.25 * x[node[k]][d];
  double e = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double dx = x[node[k]][0] - c[0], dy = x[node[k]][1] - c[1], dz = x[node[k]][2] - c[2];
    e = std::max(e, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  for (int d = 0; d < 3; ++d) x[i][d] = c[d];
  return e;
}

void FixCrushableTet::place_carrier(int i, const double *x)
{
  for (int d = 0; d < 3; ++d) atom->x[i][d] = x[d];
}

double FixCrushableTet::contact_energy_total()
{
  double all = 0.0;
  MPI_Allreduce(&contact_energy, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// ---- global restart: the energy accumulators, summed over the ranks, go to rank 0; then each
// material's body, group, file, reference density and constants, so that a restart with other
// materials is refused (restart()) instead of reading the old state as theirs ----

namespace {
// first value of the global record: files without it (their first value is an energy) predate the
// material records, and are read as energies and the particle count alone (all in the buffer)
constexpr double kMaterialRecordsTag = -7.20261220e77;
// the same with the external work among the energies (files with the tag above have one energy less)
constexpr double kExternalWorkTag = -7.20261221e77;
constexpr int kEnergiesWithoutExternal = 7;
constexpr int kRecordHeader = 2;    // the tag, the number of material records
}    // namespace

void FixCrushableTet::write_restart(FILE *fp)
{
  double total[NENERGY];
  MPI_Allreduce(energy, total, NENERGY, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  std::string records;
  for (const auto &b : bodies)
    records += fmt::format("{}\n{}\n{}\n{:.17g}\n{}\n", b.body, b.group, b.file, b.material->reference_density(),
                           b.material->constants().serialise());
  const double header[kRecordHeader] = {kExternalWorkTag, static_cast<double>(bodies.size())};
  const double count = static_cast<double>(nparticles);
  int size = (kRecordHeader + NENERGY + 1) * sizeof(double) + static_cast<int>(records.size()) + 1;
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(header, sizeof(double), kRecordHeader, fp);
  fwrite(total, sizeof(double), NENERGY, fp);
  fwrite(&count, sizeof(double), 1, fp);
  fwrite(records.c_str(), 1, records.size() + 1, fp);
}

void FixCrushableTet::restart(char *buf)
{
  const auto *values = reinterpret_cast<const double *>(buf);
  const bool records = values[0] == kMaterialRecordsTag || values[0] == kExternalWorkTag;
  const int nenergy = values[0] == kExternalWorkTag ? NENERGY : kEnergiesWithoutExternal;
  const double *tallies = records ? values + kRecordHeader : values;
  std::fill(energy, energy + NENERGY, 0.0);
  for (int k = 0; k < nenergy; ++k) energy[k] = comm->me == 0 ? tallies[k] : 0.0;
  nparticles = static_cast<bigint>(tallies[nenergy]);
  if (!records) {
    if (comm->me == 0)
      error->warning(FLERR, "fix crushable/tet: this restart file predates the material records; the "
                            "materials cannot be checked against those it was written with");
    return;
  }
  const int nrecords = static_cast<int>(values[1]);
  std::string text(buf + (kRecordHeader + nenergy + 1) * sizeof(double));
  std::vector<RestartMaterial> written;
  try {
    read_material_records(text, nrecords, written);
  } catch (const std::exception &e) {    // InputError, std::stoi/stod on a damaged file
    error->all(FLERR, "fix crushable/tet: the restart file's material records are damaged ({})", e.what());
  }
  check_restart_materials(written);
}

void FixCrushableTet::read_material_records(std::string text, int nrecords, std::vector<RestartMaterial> &written)
{
  for (int r = 0; r < nrecords; ++r) {
    RestartMaterial m;
    auto next_line = [&text]() {
      const auto end = text.find('\n');
      std::string line = text.substr(0, end);
      text.erase(0, end == std::string::npos ? text.size() : end + 1);
      return line;
    };
    m.body = std::stoi(next_line());
    m.group = next_line();
    m.file = next_line();
    m.density = std::stod(next_line());
    const auto end = text.find("\n\n");    // serialise() ends with a newline; the record with another
    m.constants = crushable::MaterialConstants::parse(text.substr(0, end));
    text.erase(0, end == std::string::npos ? text.size() : end + 2);
    written.push_back(m);
  }
}

// The materials of this fix against those the restart file was written with, body by body; the
// element states then get this fix's material index of their body (the order of the 'material'
// keywords may differ from the written one).
void FixCrushableTet::check_restart_materials(const std::vector<RestartMaterial> &written)
{
  for (const auto &m : written)    // a body whose nodes all eroded has no nodes to tell its index
    for (auto &b : bodies)
      if (b.body < 0 && b.group == m.group) b.body = m.body;
  assign_materials(false);
  restart_material_map.assign(written.size(), -1);
  for (std::size_t k = 0; k < written.size(); ++k) {
    const auto &m = written[k];
    const std::string name = body_name(m.body);    // collective: before any rank-0-only message
    const int now = m.body < static_cast<int>(material_of_body.size()) ? material_of_body[m.body] : -1;
    if (now < 0)
      error->all(FLERR, "fix crushable/tet: body {} was written to the restart file with material {} and "
                        "has none now; add 'material {} {}'", name, m.file, name, m.file);
    const auto &b = bodies[now];
    const auto &constants = b.material->constants();
    if (constants.model != m.constants.model)
      error->all(FLERR, "fix crushable/tet: body {} was written to the restart file as a {} (material {}) and "
                        "is now given a {} ({}); its element state means something else in another model, "
                        "so a restart cannot change it: give body {} a {} file, or start from the mesh",
                 name, m.constants.model, m.file, constants.model, b.file, name,
                 m.constants.model);
    const auto changes = crushable::constant_changes(m.constants, constants);
    if (b.material->reference_density() != m.density)
      error->all(FLERR, "fix crushable/tet: body {}: the reference density of {} is {:.6g} kg/m^3, the restart "
                        "file's material ({}) had {:.6g}; the nodes' masses were lumped from the written one, so "
                        "no restart can change it (not even with new_constants yes): start from the mesh",
                 name, b.file, b.material->reference_density(), m.file, m.density);
    if (!changes.empty() && !new_constants) {
      std::string list;
      for (std::size_t c = 0; c < changes.size() && c < 4; ++c)
        list += fmt::format("{}{} {} (restart file: {})", c == 0 ? "" : "; ", changes[c].name,
                            changes[c].now.empty() ? "absent" : changes[c].now,
                            changes[c].before.empty() ? "absent" : changes[c].before);
      if (changes.size() > 4) list += fmt::format("; and {} more", changes.size() - 4);
      error->all(FLERR, "fix crushable/tet: body {}: material {} differs from the one the restart file was "
                        "written with ({}): {}. Use that file, or add 'new_constants yes' to go on from the "
                        "written state with the new constants",
                 name, b.file, m.file, list);
    }
    if (!changes.empty() && comm->me == 0)
      error->warning(FLERR, "fix crushable/tet: body {} goes on from the restart file's state with {} changed "
                            "constant(s) of {} (new_constants yes); stress, damage, porosity and the other "
                            "internal variables are kept as written",
                     name, changes.size(), b.file);
    restart_material_map[k] = now;
  }
}

// ---- per-atom arrays: grow, copy, exchange, restart ----

void FixCrushableTet::grow_arrays(int nmax)
{
  memory->grow(state, nmax, nstate, "crushable/tet:state");
  memory->grow(peratom, nmax, size_peratom_cols, "crushable/tet:output");
  array_atom = peratom;
}

void FixCrushableTet::copy_arrays(int i, int j, int)
{
  std::copy(state[i], state[i] + nstate, state[j]);
  std::copy(peratom[i], peratom[i] + size_peratom_cols, peratom[j]);
}

void FixCrushableTet::set_arrays(int i)
{
  std::fill(state[i], state[i] + nstate, 0.0);
  std::fill(peratom[i], peratom[i] + size_peratom_cols, 0.0);
}

int FixCrushableTet::pack_exchange(int i, double *buf)
{
  std::copy(state[i], state[i] + nstate, buf);
  return nstate;
}

int FixCrushableTet::unpack_exchange(int nlocal, double *buf)
{
  std::copy(buf, buf + nstate, state[nlocal]);
  std::fill(peratom[nlocal], peratom[nlocal] + size_peratom_cols, 0.0);
  return nstate;
}

int FixCrushableTet::pack_restart(int i, double *buf)
{
  buf[0] = nstate + 1;    // first value: the count, as LAMMPS's other fixes unpack it
  std::copy(state[i], state[i] + nstate, buf + 1);
  return nstate + 1;
}

void FixCrushableTet::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != nstate + 1)
    error->one(FLERR, "fix crushable/tet: the restart file's element state has {} values, this fix "
                      "{}; use the same materials as when the restart was written",
               static_cast<int>(extra[nlocal][m]) - 1, nstate);
  std::copy(&extra[nlocal][m + 1], &extra[nlocal][m + 1] + nstate, state[nlocal]);
  // the material index as this fix numbers the bodies' materials (check_restart_materials)
  const int written = static_cast<int>(state[nlocal][kMaterial]) - 1;
  if (written >= 0 && written < static_cast<int>(restart_material_map.size()))
    state[nlocal][kMaterial] = restart_material_map[written] + 1;
}

int FixCrushableTet::size_restart(int)
{
  return nstate + 1;
}

int FixCrushableTet::maxsize_restart()
{
  return nstate + 1;
}

// ---- reverse communication of the lumped masses ----

int FixCrushableTet::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; ++k) {
    if (comm_pass == CommPass::Mass) {    // nodes only: a ghost particle keeps its own mass
      buf[m++] = (atom->mask[k] & nodes_bit) ? atom->rmass[k] : 0.0;
    } else if (comm_pass == CommPass::Exposed) {
      buf[m++] = exposed[k];
    } else {
      buf[m++] = nodal_weight[k];
      buf[m++] = nodal_mean[k];
    }
  }
  return m;
}

void FixCrushableTet::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    if (comm_pass == CommPass::Mass) {
      atom->rmass[list[k]] += buf[m++];
    } else if (comm_pass == CommPass::Exposed) {
      exposed[list[k]] += buf[m++];
    } else {
      nodal_weight[list[k]] += buf[m++];
      nodal_mean[list[k]] += buf[m++];
    }
  }
}

// forward communication: the owners' nodal sums, or element temperatures, to their ghosts
int FixCrushableTet::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    if (comm_pass == CommPass::Temperature) {
      buf[m++] = element_temperature[list[k]];
    } else if (comm_pass == CommPass::Flags) {
      buf[m++] = atom->mask[list[k]];
      buf[m++] = atom->type[list[k]];
      buf[m++] = atom->radius[list[k]];
    } else if (comm_pass == CommPass::NodeState) {
      const int i = list[k];
      for (int d = 0; d < 3; ++d) buf[m++] = atom->v[i][d];
      for (int d = 0; d < 3; ++d) buf[m++] = atom->f[i][d];
      buf[m++] = atom->rmass[i];
    } else {
      buf[m++] = nodal_weight[list[k]];
      buf[m++] = nodal_mean[list[k]];
    }
  }
  return m;
}

void FixCrushableTet::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; ++k) {
    if (comm_pass == CommPass::Temperature) {
      element_temperature[k] = buf[m++];
    } else if (comm_pass == CommPass::Flags) {
      atom->mask[k] = static_cast<int>(buf[m++]);
      atom->type[k] = static_cast<int>(buf[m++]);
      atom->radius[k] = buf[m++];
    } else if (comm_pass == CommPass::NodeState) {
      for (int d = 0; d < 3; ++d) atom->v[k][d] = buf[m++];
      for (int d = 0; d < 3; ++d) atom->f[k][d] = buf[m++];
      atom->rmass[k] = buf[m++];
    } else {
      nodal_weight[k] = buf[m++];
      nodal_mean[k] = buf[m++];
    }
  }
}

double FixCrushableTet::memory_usage()
{
  return static_cast<double>(atom->nmax) * (nstate + size_peratom_cols) * sizeof(double);
}
