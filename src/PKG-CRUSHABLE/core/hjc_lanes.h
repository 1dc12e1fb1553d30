// The Holmquist-Johnson-Cook step (hjc_update) for several points at once, one point per lane of
// the CPU's vector registers (xsimd, vector_lanes.h): the same equations, so the same results to
// round-off, with the three regions of the pressure-volume curve, the strength's two branches and
// the crushing's dissipation evaluated on every lane and selected.
//
// A lane whose step the scalar update would not trust (a non-finite gradient or result, a density
// that is no longer positive) or whose rotation is beyond the series of exp(W dt) is marked
// `scalar`, and its outputs are not to be used: the caller gives that point to hjc_update.
#pragma once

namespace crushable {

struct HjcParameters;

// The constants one step needs, as plain doubles (the kernel is compiled for several instruction sets).
struct HjcLaneConstants {
  double rho_0, G, c_hat, f_c, T, A, B, N, C, eps_dot_0, S_max, D_1, D_2, EFMIN;
  double p_crush, mu_crush, p_lock, mu_lock, K_1, K_2, K_3, K_elastic, mu_plock;
};
HjcLaneConstants hjc_lane_constants(const HjcParameters &p);

// Up to kHjcLanePoints points, structure of arrays (point k in column k), 3x3 tensors column-major.
// In: L and the state s .. theta. Out: the state at the end of the step, and the step's results.
constexpr int kHjcLanePoints = 8;
struct HjcLanes {
  double L[9][kHjcLanePoints];
  double s[9][kHjcLanePoints];
  double rho[kHjcLanePoints], mu_max[kHjcLanePoints], mu_p[kHjcLanePoints], p[kHjcLanePoints];
  double D[kHjcLanePoints], eps_p[kHjcLanePoints], theta[kHjcLanePoints];
  double sound_speed[kHjcLanePoints], plastic_work[kHjcLanePoints], compaction_work[kHjcLanePoints];
  double stored_energy[kHjcLanePoints], equivalent_rate[kHjcLanePoints];
  double scalar[kHjcLanePoints];    // out: 1 where the lane left the common path (outputs not valid)
};

// One step of length dt > 0 for all kHjcLanePoints columns (fill unused ones with a copy of a used one).
void hjc_lanes(const HjcLaneConstants &c, double dt, HjcLanes &io);
// The same on the build's baseline instruction set, whatever the CPU has (the tests run both copies).
void hjc_lanes_baseline(const HjcLaneConstants &c, double dt, HjcLanes &io);

}    // namespace crushable
