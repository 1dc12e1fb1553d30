/* -*- c++ -*- ----------------------------------------------------------
   crushable: names shared by crushable/read_mesh and the element styles.

   Every tetrahedron is an element-carrier atom at its centroid. Its four node tags, its body index
   and its reference volume are per-atom arrays owned by an internal fix property/atom (so that
   they migrate with the atom and go to restart files; and to the ghosts, for the contact of a
   particle with the faces of a ghost element):
     i2_crushable_nodes[4], i_crushable_body, d_crushable_vol0, and
     i2_crushable_faces[4]: the atom ID of the element across the face opposite each node (0: none)
------------------------------------------------------------------------- */
#ifndef LMP_CRUSHABLE_MESH_ARRAYS_H
#define LMP_CRUSHABLE_MESH_ARRAYS_H

#include <cmath>

namespace LAMMPS_NS {
class LAMMPS;
namespace CrushableMesh {

constexpr const char *kNodesGroup = "crushable_nodes";
constexpr const char *kElementsGroup = "crushable_elements";    // elements not eroded
constexpr const char *kParticlesGroup = "crushable_particles";  // eroded elements, now particles
constexpr const char *kSurfaceGroup = "crushable_surface";      // elements with a free face
constexpr const char *kArraysFixId = "crushable_mesh";

struct Connectivity {
  int nodes = -1;     // index into atom->iarray (4 columns)
  int body = -1;      // index into atom->ivector
  int volume = -1;    // index into atom->dvector
  int faces = -1;     // index into atom->iarray (4 columns)
  bool found() const { return nodes >= 0 && body >= 0 && volume >= 0 && faces >= 0; }
};

// The indices of the arrays; with create, the internal fix property/atom is made if missing.
Connectivity find_connectivity(LAMMPS *lmp, bool create);

// Atom types of a mesh of nbodies bodies: the nodes of body b (0-based) have type b + 1, its
// element carriers nbodies + b + 1, and the particles they erode into 2 nbodies + b + 1.
enum class AtomKind { Node = 0, Element = 1, Particle = 2 };
inline int atom_type(AtomKind kind, int body, int nbodies) { return static_cast<int>(kind) * nbodies + body + 1; }
inline int body_of_type(int type, int nbodies) { return (type - 1) % nbodies; }
inline AtomKind kind_of_type(int type, int nbodies) { return static_cast<AtomKind>((type - 1) / nbodies); }
// The pinball radius of an element or particle of volume V: the sphere of the same volume,
// (3 V / 4 pi)^(1/3) (pair crushable/contact's radius, the particles' SPH support scales with it).
inline double pinball_radius(double volume)
{
  return std::cbrt(3.0 * volume / (4.0 * 3.14159265358979323846));
}
// The body count, from an element carrier's or particle's type and its body index.
inline int bodies_of_carrier(int type, int body, bool particle) { return (type - body - 1) / (particle ? 2 : 1); }

}    // namespace CrushableMesh
}    // namespace LAMMPS_NS

#endif
