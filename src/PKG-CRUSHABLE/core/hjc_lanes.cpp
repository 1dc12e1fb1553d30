// hjc_lanes: the constants, the baseline copy of the kernel, and the choice of copy.
#include "hjc_lanes.h"
#include "hjc_lanes_kernel.h"

#include "hjc_parameters.h"
#include "vector_lanes.h"

namespace crushable {

#ifdef CRUSHABLE_LANES_AVX2
void hjc_lanes_avx2(const HjcLaneConstants &c, double dt, HjcLanes &io);
#endif

HjcLaneConstants hjc_lane_constants(const HjcParameters &p)
{
  return {p.rho_0,   p.G,        p.c_hat,  p.f_c,     p.T,   p.A,   p.B,   p.N,         p.C,
          p.eps_dot_0, p.S_max,  p.D_1,    p.D_2,     p.EFMIN, p.p_crush, p.mu_crush, p.p_lock, p.mu_lock,
          p.K_1,     p.K_2,      p.K_3,    p.K_elastic, p.mu_plock};
}

void hjc_lanes_baseline(const HjcLaneConstants &c, double dt, HjcLanes &io)
{
  HjcKernel<xsimd::default_arch>::run(c, dt, io);
}

void hjc_lanes(const HjcLaneConstants &c, double dt, HjcLanes &io)
{
#ifdef CRUSHABLE_LANES_AVX2
  if (vector_lanes_avx2()) return hjc_lanes_avx2(c, dt, io);
#endif
  hjc_lanes_baseline(c, dt, io);
}

}    // namespace crushable
