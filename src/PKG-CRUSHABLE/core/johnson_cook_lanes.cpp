// johnson_cook_lanes: the constants, the baseline copy of the kernel, and the choice of copy.
#include "johnson_cook_lanes.h"
#include "johnson_cook_lanes_kernel.h"

#include "metal_parameters.h"
#include "vector_lanes.h"

namespace crushable {

#ifdef CRUSHABLE_LANES_AVX2
void johnson_cook_lanes_avx2(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io);
#endif

JohnsonCookLaneConstants johnson_cook_lane_constants(const MetalParameters &p)
{
  return {p.G,  p.A,  p.B,  p.n,  p.C,   p.m,     p.eps_dot_0, p.T_room, p.T_melt, p.D1,      p.D2,
          p.D3, p.D4, p.D5, p.chi, p.c_hat, p.rho_0, p.c_0,       p.s,      p.Gamma_0, p.fracture};
}

void johnson_cook_lanes_baseline(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io)
{
  JohnsonCookKernel<xsimd::default_arch>::run(c, dt, io);
}

void johnson_cook_lanes(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io)
{
#ifdef CRUSHABLE_LANES_AVX2
  if (vector_lanes_avx2()) return johnson_cook_lanes_avx2(c, dt, io);
#endif
  johnson_cook_lanes_baseline(c, dt, io);
}

}    // namespace crushable
