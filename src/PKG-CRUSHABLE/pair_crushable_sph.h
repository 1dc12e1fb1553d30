/* -*- c++ -*- ----------------------------------------------------------
   crushable: pair crushable/sph, the particles that eroded elements become, as a continuum of
   smoothed particles of their own material (doc/pair_crushable_sph.rst).
------------------------------------------------------------------------- */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(crushable/sph,PairCrushableSph);
// clang-format on
#else

#ifndef LMP_PAIR_CRUSHABLE_SPH_H
#define LMP_PAIR_CRUSHABLE_SPH_H

#include "crushable_elements.h"
#include "crushable_neighbour_lists.h"
#include "pair.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairCrushableSph : public Pair {
 public:
  PairCrushableSph(class LAMMPS *);
  ~PairCrushableSph() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  // support 2 h_ij of two particles of pinball radii ri, rj (for 'neighbor multi')
  double radii2cut(double ri, double rj) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

 private:
  std::string fix_id;
  CrushableElements *elements;    // fix crushable/tet
  double eta;                  // h = eta V_0^(1/3)
  double alpha, beta;          // Monaghan's artificial viscosity
  bool correction;             // corrected velocity gradient (keyword correction; default no: the raw
                               // gradient is conjugate to the forces, so the energy balance closes)
  int nbodies;                 // bodies of crushable/read_mesh (= the node types)
  double hmax;                 // largest smoothing length (m)
  int particles_bit;
  // per local+ghost particle, this step: stress (xx yy zz xy xz yz), V_0, mass, sound speed, h
  std::vector<double> data;
  static constexpr int kData = 10;
  int comm_size;               // values the next forward communication carries
  // per local+ghost particle, this step: the kernel sums A (9), K (9) and the neighbour count
  std::vector<double> sums;
  static constexpr int kSums = 19;
  std::vector<int> update_ids;    // the local particles and their velocity gradients, one batch
  std::vector<Eigen::Matrix3d> update_gradients;    // for fix crushable/tet's update_particles
  std::vector<double> vmax2;   // largest |v_i - v_j|^2 over the pairs of each particle seen here
  static constexpr double kNoNeighbour = -1.0;    // vmax2 of a particle without a pair this step
  CrushableNeighbourLists lists{crushable::Sides::once};    // of the particles, each pair once
  // pvector (compute pair crushable/sph), cumulative on this rank: seconds in compute(), pairs
  // within their support
  enum Counter { kSeconds, kPairs, kCounters };
  std::vector<double> reach;   // their smoothing lengths h (-1: not a particle), for the lists
  // a pair within its support: grad_i W_ij = dw (x_i - x_j), the separation taken again from the
  // positions where needed (24 bytes a pair, not 64 with both vectors; the same speed, less memory)
  struct Near {
    int j;
    double r;     // |x_i - x_j|
    double dw;    // W'(r) / r
  };
  std::vector<int> particle_body;    // per local + ghost atom: its body if a particle, else -1
  // per local + ghost particle, this step: what the pair passes read of a neighbour j besides its
  // stress, in one cache line instead of j's rows of x, v and data (the passes wait on the
  // neighbours' rows; CHANGELOG.md). Positions and velocities do not change within
  // compute(); the volume is the one before this step's material update (the kernel sums' V_j).
  struct alignas(64) Neighbour {
    Eigen::Vector3d x;
    double h;
    Eigen::Vector3d v;
    double volume;
  };
  std::vector<Neighbour> rows;
  std::vector<Near> near;        // this step's interacting pairs, CSR over the lists' local particles
  std::vector<int> near_start;

  void allocate();
  void fill(int i);
  void find_near();
  void sum_velocity_gradients();
};

}    // namespace LAMMPS_NS

#endif
#endif
