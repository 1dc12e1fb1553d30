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

}    // namespace CrushableMesh
}    // namespace LAMMPS_NS

#endif
