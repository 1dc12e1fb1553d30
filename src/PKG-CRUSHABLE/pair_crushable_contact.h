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

#include "crushable_neighbour_lists.h"
#include "pair.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCrushableTet;

class PairCrushableContact : public Pair {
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

 private:
  std::string fix_id;
  FixCrushableTet *elements;
  double **estar;                  // effective modulus E* of each type pair (Pa)
  double rmax;                     // largest pinball radius (m)
  std::vector<double> radius;      // contact radius of every local+ghost carrier, this step
  int nodes_index;                 // custom array i2_crushable_nodes
  int elements_bit, particles_bit, surface_bit;
  int missing_node;                // tag of a node add_force did not find (0: none)
  CrushableNeighbourLists lists;   // of the carriers with a pinball
  std::vector<double> list_reach;  // their pinball radii (-1: none), for the lists

  void allocate();
  int nbodies;                     // bodies of crushable/read_mesh (= the node types)
  bool sph_active;                 // pair crushable/sph is a sub-style of hybrid/overlay
  int body(int i) const;
  double reach(int i, int j) const;
  double energy(int i, int j, double delta) const;
  bool in_contact_set(int i, int j) const;
  void gather_radii();
  void update_lists();
  void set_contact_radii();
  void add_force(int i, const double *fi);
};

}    // namespace LAMMPS_NS

#endif
#endif
