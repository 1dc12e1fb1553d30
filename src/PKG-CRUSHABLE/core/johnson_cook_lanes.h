// Johnson-Cook's step (johnson_cook_update) for several points at once, one point per lane of the
// CPU's vector registers (xsimd): the same equations, so the same results to round-off, with the
// transcendental functions (exp, log, pow, sqrt) of all lanes evaluated together.
//
// The lanes follow the common path of a step: an unfailed point, a small rotation per step, a
// valid Mie-Gruneisen state, no fracture in this step. A lane that leaves it is marked `scalar` and
// its outputs are not to be used: the caller gives that point to johnson_cook_update, which handles
// every case (fracture, the failed state's no-tension rule, the EOS's limits, large rotations).
//
// The kernel is compiled for several instruction sets, chosen at run time (vector_lanes.h), so
// what this header shares with them is plain data.
#pragma once

namespace crushable {

struct MetalParameters;

// The constants one step needs, as plain doubles.
struct JohnsonCookLaneConstants {
  double G, A, B, n, C, m, eps_dot_0, T_room, T_melt;
  double D1, D2, D3, D4, D5, chi, c_hat;
  double rho_0, c_0, s, Gamma_0;
  bool fracture;
};
JohnsonCookLaneConstants johnson_cook_lane_constants(const MetalParameters &p);

// Up to kLanePoints points, structure of arrays (point k in column k); 3x3 tensors column-major, as
// Eigen stores them. In: L, s, eps_p, theta, e, D, rho. Out: the state at the end of the step in
// s .. rho, and p, the wave speed, the plastic work sigma_y d eps_p and the equivalent rate.
constexpr int kLanePoints = 8;
struct JohnsonCookLanes {
  double L[9][kLanePoints];
  double s[9][kLanePoints];
  double eps_p[kLanePoints], theta[kLanePoints], e[kLanePoints], D[kLanePoints], rho[kLanePoints];
  double p[kLanePoints], sound_speed[kLanePoints], plastic_work[kLanePoints], equivalent_rate[kLanePoints];
  double scalar[kLanePoints];    // out: 1 where the lane left the common path (outputs not valid)
};

// One step of length dt > 0 for all kLanePoints columns (fill unused ones with a copy of a used one).
void johnson_cook_lanes(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io);

// The same on the build's baseline instruction set, whatever the CPU has (the tests run both copies).
void johnson_cook_lanes_baseline(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io);

}    // namespace crushable
