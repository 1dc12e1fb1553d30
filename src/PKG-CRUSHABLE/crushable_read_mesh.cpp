/* ----------------------------------------------------------------------
   crushable: Clayton's crushable-solid model for LAMMPS.

   crushable/read_mesh file keyword value ...

   Reads a Gmsh MSH 4.1 mesh on rank 0 (core reader crushable::read_gmsh), broadcasts it, and
   creates one atom per mesh node on the rank that owns its position. Atom IDs are the Gmsh node
   tags (shifted past existing atoms); each body (physical volume) gets its own atom type and a
   group named after it, each physical surface a group of its nodes.
------------------------------------------------------------------------- */

#include "crushable_read_mesh.h"

#include "crushable_mesh_arrays.h"

#include "core/gmsh_mesh.h"
#include "core/spatial_order.h"
#include "core/tet_adjacency.h"
#include "core/input_error.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "input.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::CrushableMesh;

namespace {

// The part of the mesh every rank needs to create its atoms, flattened for MPI_Bcast.
struct NodeTable {
  std::vector<crushable::Tag> tag;
  std::vector<double> x;          // 3 per node
  std::vector<int> body;          // body index, -1 for nodes of no tetrahedron
  std::vector<int> face_bits;     // bit k set when the node lies on face group k
  std::vector<std::string> body_names, face_names;
  // tetrahedra: 4 node tags, body index and reference volume each
  std::vector<crushable::Tag> tet_nodes;
  std::vector<int> tet_body;
  std::vector<double> tet_volume;
  std::vector<crushable::Tag> tet_faces;    // 4 per tetrahedron: neighbour index or -1
};

// LAMMPS has 32 groups in all; all, crushable_nodes/elements/particles/surface and the bodies need some
constexpr int kMaxFaceGroups = 24;

void broadcast_strings(std::vector<std::string> &list, MPI_Comm world, int me)
{
  int n = static_cast<int>(list.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (me != 0) list.resize(n);
  for (auto &s : list) {
    int len = static_cast<int>(s.size());
    MPI_Bcast(&len, 1, MPI_INT, 0, world);
    if (me != 0) s.resize(len);
    MPI_Bcast(s.data(), len, MPI_CHAR, 0, world);
  }
}

template <typename T> void broadcast_vector(std::vector<T> &v, MPI_Datatype type, MPI_Comm world, int me)
{
  bigint n = static_cast<bigint>(v.size());
  MPI_Bcast(&n, 1, MPI_LMP_BIGINT, 0, world);
  if (me != 0) v.resize(n);
  if (n > 0) MPI_Bcast(v.data(), static_cast<int>(n), type, 0, world);
}

// Index of the node with this tag in the (sorted) table.
long node_index(const NodeTable &t, crushable::Tag tag)
{
  return static_cast<long>(std::lower_bound(t.tag.begin(), t.tag.end(), tag) - t.tag.begin());
}

NodeTable table_from_mesh(const crushable::GmshMesh &mesh)
{
  NodeTable t;
  const auto n = mesh.nodes.size();
  t.tag.resize(n);
  t.x.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    t.tag[i] = mesh.nodes[i].tag;
    for (int d = 0; d < 3; ++d) t.x[3 * i + d] = mesh.nodes[i].x[d];
  }
  t.body = mesh.node_bodies();
  t.face_bits.assign(n, 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (crushable::Tag tag : mesh.face_nodes(mesh.faces[f]))
      t.face_bits[mesh.find_node(tag)] |= 1 << f;
  for (const auto &b : mesh.bodies) t.body_names.push_back(b.name);
  for (const auto &f : mesh.faces) t.face_names.push_back(f.name);
  for (const auto &tet : mesh.tets) {
    const crushable::Vec3 *x[4];
    for (int k = 0; k < 4; ++k) {
      t.tet_nodes.push_back(tet.nodes[k]);
      x[k] = &mesh.nodes[mesh.find_node(tet.nodes[k])].x;
    }
    t.tet_body.push_back(tet.body);
    t.tet_volume.push_back(crushable::tet_signed_volume(*x[0], *x[1], *x[2], *x[3]));
  }
  t.tet_faces = crushable::tet_face_neighbours(t.tet_nodes);
  return t;
}

}    // namespace

void CrushableReadMesh::command(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "crushable/read_mesh", error);
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "crushable/read_mesh requires 'units si' (the crushable package works in SI "
                      "units throughout); the input has 'units {}'", update->unit_style);
  if (domain->box_exist && domain->triclinic)
    error->all(FLERR, "crushable/read_mesh does not support triclinic boxes");
  if (!atom->tag_enable) error->all(FLERR, "crushable/read_mesh needs atom IDs (atom_modify id yes)");

  const std::string file = arg[0];
  double margin = -1.0;    // negative: 1% of the mesh's largest extent
  for (int iarg = 1; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "crushable/read_mesh " + std::string(arg[iarg]), error);
    if (strcmp(arg[iarg], "margin") == 0) {
      margin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (margin < 0.0)
        error->all(FLERR, iarg + 1, "crushable/read_mesh margin must be >= 0 (a length in m), got {}", margin);
    } else {
      error->all(FLERR, iarg, "Unknown crushable/read_mesh keyword '{}'; expected: margin", arg[iarg]);
    }
  }

  // rank 0 reads and validates; every rank learns the outcome so that all stop together
  NodeTable table;
  std::string failure;
  if (comm->me == 0) {
    try {
      const crushable::GmshMesh mesh = crushable::read_gmsh(file);
      if (mesh.faces.size() > kMaxFaceGroups)
        throw crushable::InputError("Gmsh file " + file + " has " + std::to_string(mesh.faces.size()) +
                                    " physical surfaces; crushable/read_mesh takes at most " +
                                    std::to_string(kMaxFaceGroups));
      table = table_from_mesh(mesh);
      // gmsh's reader names the one body of a mesh without physical volumes body_1 (tag 0)
      if (mesh.bodies.size() == 1 && mesh.bodies[0].tag == 0)
        error->warning(FLERR, "crushable/read_mesh: {} has no physical volumes; all its tetrahedra form "
                              "one body, group {}. Name the volumes in Gmsh (Physical Volume(\"target\") "
                              "= {{...}};) to give each body its own group and material",
                       file, mesh.bodies[0].name);
    } catch (const crushable::InputError &e) {
      failure = e.what();
    }
  }
  std::vector<std::string> status{failure};
  broadcast_strings(status, world, comm->me);
  if (!status[0].empty()) error->all(FLERR, "{}", status[0]);

  broadcast_vector(table.tag, MPI_INT64_T, world, comm->me);
  broadcast_vector(table.x, MPI_DOUBLE, world, comm->me);
  broadcast_vector(table.body, MPI_INT, world, comm->me);
  broadcast_vector(table.face_bits, MPI_INT, world, comm->me);
  broadcast_strings(table.body_names, world, comm->me);
  broadcast_strings(table.face_names, world, comm->me);
  broadcast_vector(table.tet_nodes, MPI_INT64_T, world, comm->me);
  broadcast_vector(table.tet_body, MPI_INT, world, comm->me);
  broadcast_vector(table.tet_volume, MPI_DOUBLE, world, comm->me);
  broadcast_vector(table.tet_faces, MPI_INT64_T, world, comm->me);
  const bigint ntets = static_cast<bigint>(table.tet_body.size());

  const bigint nnodes = static_cast<bigint>(table.tag.size());
  const bigint norphans = std::count(table.body.begin(), table.body.end(), -1);
  const int nbodies = static_cast<int>(table.body_names.size());

  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (bigint i = 0; i < nnodes; ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], table.x[3 * i + d]);
      hi[d] = std::max(hi[d], table.x[3 * i + d]);
    }

  // atom types: nodes, element carriers and the particles they erode into, per body (CrushableMesh::atom_type)
  const int ntypes_needed = 3 * nbodies;
  if (!domain->box_exist) {
    create_box_around(lo, hi, ntypes_needed, margin);
  } else {
    if (atom->ntypes < ntypes_needed)
      error->all(FLERR, "crushable/read_mesh: {} has {} bodies, which need {} atom types (nodes, "
                        "elements and particles of each body), but the box has only {}; create the box with at "
                        "least {} types", file, nbodies, ntypes_needed, atom->ntypes, ntypes_needed);
    for (int d = 0; d < 3; ++d)
      if (lo[d] < domain->boxlo[d] || hi[d] > domain->boxhi[d])
        error->all(FLERR, "crushable/read_mesh: the mesh of {} extends beyond the simulation box "
                          "in dimension {} ([{}, {}] vs box [{}, {}]); enlarge the box", file,
                   "xyz"[d], lo[d], hi[d], domain->boxlo[d], domain->boxhi[d]);
  }

  // one group per body and per face; the masks are set below on the atoms each rank creates
  std::vector<int> body_bit(nbodies), face_bit(table.face_names.size());
  for (int b = 0; b < nbodies; ++b) body_bit[b] = group->bitmask[group->find_or_create(table.body_names[b].c_str())];
  for (std::size_t f = 0; f < table.face_names.size(); ++f)
    face_bit[f] = group->bitmask[group->find_or_create(table.face_names[f].c_str())];
  const int nodes_bit = group->bitmask[group->find_or_create(kNodesGroup)];
  const int elements_bit = group->bitmask[group->find_or_create(kElementsGroup)];
  const int surface_bit = group->bitmask[group->find_or_create(kSurfaceGroup)];
  group->find_or_create(kParticlesGroup);    // empty until elements erode
  const Connectivity conn = find_connectivity(lmp, true);

  // atoms go to the rank whose subdomain holds them; the outer faces of the box are closed
  double sublo[3], subhi[3];
  for (int d = 0; d < 3; ++d) {
    sublo[d] = domain->sublo[d];
    subhi[d] = domain->subhi[d];
    if (subhi[d] >= domain->boxhi[d]) subhi[d] = domain->boxhi[d] + 1e-12 * domain->prd[d];
  }
  tagint maxtag_mine = 0, tag_offset = 0;
  for (int i = 0; i < atom->nlocal; ++i) maxtag_mine = std::max(maxtag_mine, atom->tag[i]);
  MPI_Allreduce(&maxtag_mine, &tag_offset, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  // node IDs, then one ID per element after the largest node tag
  if (nnodes > 0 && static_cast<double>(tag_offset) + table.tag.back() + ntets > MAXTAGINT)
    error->all(FLERR, "crushable/read_mesh: the node tags (up to {}) and {} elements of {} exceed the "
                      "largest atom ID of this LAMMPS build; renumber the nodes contiguously from 1",
               table.tag.back(), ntets, file);
  const bigint natoms_before = atom->natoms;
  atom->nghost = 0;
  auto in_subdomain = [&](const double *xi) {
    bool mine = true;
    for (int d = 0; d < 3; ++d) mine = mine && xi[d] >= sublo[d] && xi[d] < subhi[d];
    return mine;
  };
  auto create_node = [&](bigint i) {
    double xi[3] = {table.x[3 * i], table.x[3 * i + 1], table.x[3 * i + 2]};
    if (!in_subdomain(xi)) return;
    const int body = table.body[i];
    atom->avec->create_atom(CrushableMesh::atom_type(CrushableMesh::AtomKind::Node, body, nbodies), xi);
    const int n = atom->nlocal - 1;
    atom->tag[n] = tag_offset + table.tag[i];
    atom->mask[n] |= nodes_bit | body_bit[body];
    for (std::size_t f = 0; f < face_bit.size(); ++f)
      if (table.face_bits[i] & (1 << f)) atom->mask[n] |= face_bit[f];
    if (atom->radius_flag) atom->radius[n] = 0.0;    // nodes are points; dump image hides them
  };

  // one element-carrier atom per tetrahedron, at its centroid, holding its node tags
  const tagint element_tag0 = tag_offset + (nnodes > 0 ? table.tag.back() : 0);
  std::vector<double> centroid(3 * ntets, 0.0);
  for (bigint e = 0; e < ntets; ++e)
    for (int k = 0; k < 4; ++k) {
      const long idx = node_index(table, table.tet_nodes[4 * e + k]);
      for (int d = 0; d < 3; ++d) centroid[3 * e + d] += 0.25 * table.x[3 * idx + d];
    }
  auto create_element = [&](bigint e) {
    double c[3] = {centroid[3 * e], centroid[3 * e + 1], centroid[3 * e + 2]};
    if (!in_subdomain(c)) return;
    atom->avec->create_atom(CrushableMesh::atom_type(CrushableMesh::AtomKind::Element, table.tet_body[e], nbodies), c);
    const int n = atom->nlocal - 1;
    atom->tag[n] = element_tag0 + static_cast<tagint>(e) + 1;
    atom->mask[n] |= elements_bit;
    for (int k = 0; k < 4; ++k)
      atom->iarray[conn.nodes][n][k] = static_cast<int>(tag_offset + table.tet_nodes[4 * e + k]);
    atom->ivector[conn.body][n] = table.tet_body[e];
    for (int k = 0; k < 4; ++k) {
      const crushable::Tag nb = table.tet_faces[4 * e + k];
      atom->iarray[conn.faces][n][k] = nb < 0 ? 0 : static_cast<int>(element_tag0 + nb + 1);
      if (nb < 0) atom->mask[n] |= surface_bit;    // a face on the body's boundary
    }
    atom->dvector[conn.volume][n] = table.tet_volume[e];
    // the pinball of pair crushable/contact, on the surface only: interior elements stay out of the
    // contact's (size-based) neighbour lists until erosion exposes them (fix crushable/tet)
    if (atom->radius_flag)
      atom->radius[n] = (atom->mask[n] & surface_bit) ? CrushableMesh::pinball_radius(table.tet_volume[e]) : 0.0;
    if (atom->rmass_flag) atom->rmass[n] = 0.0;    // the element's mass lives on its nodes
  };

  // nodes and carriers interleaved along a Morton curve (core/spatial_order.h): an element's
  // nodes then lie near it in the per-atom arrays; the IDs stay those of the file. A node of no
  // tetrahedron (a geometry point) gets no atom.
  std::vector<double> points(table.x);
  points.insert(points.end(), centroid.begin(), centroid.end());
  for (const std::size_t k : crushable::morton_order(points, lo, hi)) {
    const auto item = static_cast<bigint>(k);
    if (item >= nnodes) create_element(item - nnodes);
    else if (table.body[item] >= 0) create_node(item);
  }

  bigint nlocal = atom->nlocal;
  MPI_Allreduce(&nlocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->natoms - natoms_before != nnodes - norphans + ntets)
    error->all(FLERR, "crushable/read_mesh created {} of the {} nodes and elements of {}: some lie "
                      "outside every subdomain; enlarge the box", atom->natoms - natoms_before,
               nnodes - norphans + ntets, file);
  atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }

  if (comm->me == 0) {
    utils::logmesg(lmp, "crushable/read_mesh: {} nodes and {} tetrahedra from {}\n", nnodes - norphans, ntets, file);
    if (norphans > 0)
      utils::logmesg(lmp, "  {} nodes of no tetrahedron (geometry points) were skipped\n", norphans);
    for (int b = 0; b < nbodies; ++b)
      utils::logmesg(lmp, "  body {}: nodes atom type {}, elements atom type {}, particles atom type {}\n",
                     table.body_names[b], CrushableMesh::atom_type(CrushableMesh::AtomKind::Node, b, nbodies),
                     CrushableMesh::atom_type(CrushableMesh::AtomKind::Element, b, nbodies),
                     CrushableMesh::atom_type(CrushableMesh::AtomKind::Particle, b, nbodies));
    for (const auto &f : table.face_names) utils::logmesg(lmp, "  face group {}\n", f);
  }
}

void CrushableReadMesh::create_box_around(const double lo[3], const double hi[3], int ntypes, double margin)
{
  double extent = 0.0;
  for (int d = 0; d < 3; ++d) extent = std::max(extent, hi[d] - lo[d]);
  if (margin < 0.0) margin = 0.01 * extent;
  input->one(fmt::format("region crushable_mesh_box block {} {} {} {} {} {} units box",
                         lo[0] - margin, hi[0] + margin, lo[1] - margin, hi[1] + margin,
                         lo[2] - margin, hi[2] + margin));
  input->one(fmt::format("create_box {} crushable_mesh_box", ntypes));
  input->one("region crushable_mesh_box delete");
}
