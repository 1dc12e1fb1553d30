/* -*- c++ -*- ----------------------------------------------------------
   crushable: compute crushable/fragments, the debris cloud's totals and its mass or speed
   distributions by the energetic and statistical theories (doc/compute_crushable_fragments.rst).
------------------------------------------------------------------------- */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crushable/fragments,ComputeCrushableFragments);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRUSHABLE_FRAGMENTS_H
#define LMP_COMPUTE_CRUSHABLE_FRAGMENTS_H

#include "compute.h"

#include "core/crack_planes.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeCrushableFragments : public Compute {
 public:
  ComputeCrushableFragments(class LAMMPS *, int, char **);
  ~ComputeCrushableFragments() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 private:
  std::string fix_id;
  class CrushableElements *elements;    // fix crushable/tet
  bool by_speed;                  // bins of fragment speed (else of fragment mass)
  std::vector<double> edges;      // bin edges (kg or m/s)
  double nominal_size;            // b of the statistical theory's N = M / (rho_0 b^3) (m)
  double **table;                 // rows: bins; columns: lo, hi, energetic, statistical mass, number
  void totals(double *out);       // the values of the vector
  // intact pieces (keyword pieces): connected groups of unconverted elements
  bool pieces;
  // per local+ghost carrier: the labels of its parts (kParts each), failed, the cracks through it
  static constexpr int kParts = 4;    // an element not failed has at most two cracks through: 4 parts
  std::vector<double> label, broken;
  std::vector<crushable::ThroughCracks> cracks;
  int comm_values;    // what the forward communication carries: 1 labels, 2 all
  std::vector<int> mirror_bits;         // group bits of the symmetry planes' nodes (keyword mirror)
  static constexpr std::size_t kMaxMirrors = 3;
  struct Piece {
    double mass, speed, mirror;    // mirror: 2^(planes it touches)
  };
  std::vector<Piece> find_pieces();
};

}    // namespace LAMMPS_NS

#endif
#endif
