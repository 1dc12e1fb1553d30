/* -*- c++ -*- ----------------------------------------------------------
   crushable: pair crushable/contact, frictionless pinball contact between bodies, and between the
   particles that eroded elements become and everything else (doc/pair_crushable_contact.rst).
------------------------------------------------------------------------- */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(crushable/contact,PairCrushableContact);
// clang-format on
#else

#ifndef LMP_PAIR_CRUSHABLE_CONTACT_H
#define LMP_PAIR_CRUSHABLE_CONTACT_H

#include "core/free_surface_distance.h"
#include "crushable_neighbour_lists.h"
#include "crushable_surface_lists.h"
#include "crushable_elements.h"
#include "pair.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairCrushableContact : public Pair, public CrushableConversionListener {
 public:
  PairCrushableContact(class LAMMPS *);
  ~PairCrushableContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double radii2cut(double ri, double rj) override { return ri + rj; }
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;
  void conversions_done() override;

 private:
  std::string fix_id;
  CrushableElements *elements;    // fix crushable/tet
  // 'bodies faces': the bodies meet node on face (each body's surface nodes against the other
  // bodies' free faces, a penalty layer that thins with the mesh) instead of pinball on pinball
  bool node_faces = false;
  std::vector<char> surface_node;  // local node on a free face of its body, this step (bodies faces)
  std::vector<char> fresh_node;    // ... that was on none before (its offset starts at its clearance)
  double **estar;                  // effective modulus E* of each type pair (Pa)
  double rmax;                     // largest pinball radius (m)
  std::vector<double> radius;      // contact radius of every local+ghost carrier, this step
  std::vector<double> extent;      // surface elements: farthest node from the centroid (m)
  std::vector<char> fresh;         // a new particle or newly exposed element, this step
  std::vector<char> freed;         // an element with a face freed by this step's conversions
  int nodes_index, faces_index;    // custom arrays i2_crushable_nodes, i2_crushable_faces
  int elements_bit, particles_bit, surface_bit;
  int missing_node;                // tag of a node add_force did not find (0: none)
  CrushableNeighbourLists lists;   // of the carriers with a pinball
  std::vector<double> list_reach;  // their pinball radii (-1: none), for the lists
  std::vector<int> list_body;      // their bodies, kept apart in the lists with pair crushable/sph
  CrushableSurfaceLists surface_lists;          // particles against surface elements
  std::vector<double> surface_reach;            // their reaches, for those lists
  std::vector<char> is_query, is_target;
  std::vector<int> surface_group;               // nodes and surface elements: their bodies (-1: particles)
  // pvector (compute pair crushable/contact), cumulative on this rank: seconds in compute(),
  // pinball pairs examined, particle - element face tests, the contact energy the conversions
  // released (J), contacts a conversion would have pressed deeper (hold_contact_energy) and the
  // energy that would have made (J), jumps of a particle's signed distance that changed its energy
  // (hold_surface_jumps) and the contact energy the falling ones released (J)
  enum Counter {
    kSeconds,
    kPinballPairs,
    kFaceTests,
    kReleasedEnergy,
    kHeldContacts,
    kHeldEnergy,
    kSurfaceJumps,
    kJumpReleasedEnergy,
    kCounters
  };


  void allocate();
  int nbodies;                     // bodies of crushable/read_mesh (= the node types)
  bool sph_active;                 // pair crushable/sph is a sub-style of hybrid/overlay
  int body(int i) const;
  double reach(int i, int j) const;
  double energy(int i, int j, double delta) const;
  double surface_energy(int i, int b, double delta) const;
  int element_type(int b) const;    // atom type of body b's elements
  double element_extent(int i);
  bool element_nodes(int j, int node[4], Eigen::Vector3d x[4], unsigned &free_faces);
  double surface_energy_at(int i, int b, bool found, double s) const;
  void particle_on_surfaces(int ii, double *fi, double &dt_min, double &overlap, double &potential);
  // bodies faces: the surface nodes, their penalty lengths and offsets, their contacts
  void mark_surface_nodes();
  bool is_node(int i) const;    // node types 1 .. nbodies
  double query_reach(int i) const;
  double node_energy_at(int i, int b, bool found, double s) const;
  void settle_node_offset(int ii, bool relax, bool only_fresh_elements);
  double hold_contact_energy(int ii, double before);
  // each local particle's signed distances to the bodies' surfaces at the last forces (column 0:
  // 1 + that step, 0 if none; 1 + b: body b, +inf where none was found); they migrate with it
  std::string distances_id;
  class FixStoreAtom *last_distances = nullptr;
  void hold_surface_jumps(bool check);
  void record_surface_distances(int ii);
  void relax_surface_offset(int i, double r);
  // where particle i's contact with the surfaces begins: its contact radius plus its offset
  double contact_reach(int i) const { return radius[i] + elements->particle_surface_offset(i); }
  void node_on_surfaces(int ii, double &dt_min, double &overlap, double &potential);
  // an element's nodes, their positions, its free faces
  struct ElementGeometry {
    bool ok;
    int node[4];
    Eigen::Vector3d xn[4];
    unsigned faces;
  };
  std::vector<int> geometry_slot;           // per atom: index into geometry, -1: not yet this step
  std::vector<ElementGeometry> geometry;
  const ElementGeometry *element_geometry(int j);
  // a particle's contact with one body's free surface this step: signed distance, its gradient,
  // the nearest point's weights on its element's nodes
  struct SurfaceContact {
    bool found = false, fresh_element = false;
    double s = 0.0;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    double w[4] = {0, 0, 0, 0};
    int node[4] = {0, 0, 0, 0};
  };
  std::vector<SurfaceContact> contacts;    // per list entry ii and body: ii * nbodies + b
  void relative_velocity(int i, const SurfaceContact &sc, double *u) const;
  double normal_speed(int i, const SurfaceContact &sc) const;
  double relative_speed(int i, const SurfaceContact &sc) const;
  void find_surface_contacts(int ii);
  double surface_energy_of(int ii) const;
  std::vector<int> offered;                // scratch: the elements offered to the surfaces
  struct Candidate {
    double lower_bound;    // no point of element j is nearer to the particle (m)
    int j;
  };
  std::vector<Candidate> candidates;       // scratch: the elements within reach of a particle
  std::vector<crushable::FreeSurfaceDistance> surface;
  bool in_contact_set(int i, int j) const;
  void gather_radii();
  void update_lists();
  void update_surface_lists();
  std::vector<int> mask_at_forces;    // the atoms' masks at this step's forces (for conversions_done)
  void set_contact_radii();
  void add_force(int i, const double *fi);
};

}    // namespace LAMMPS_NS

#endif
#endif
