// johnson_cook_lanes: the constants, and the choice of instruction set at run time (the build's
// baseline, or AVX2 with FMA where the compiler and the CPU have them; CMakeLists.txt).
#include "johnson_cook_lanes.h"

#include "metal_parameters.h"

#include <xsimd/xsimd.hpp>

namespace crushable {

int johnson_cook_lane_width_baseline();
#ifdef CRUSHABLE_LANES_AVX2
void johnson_cook_lanes_avx2(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io);
#endif

namespace {

bool use_avx2()
{
#ifdef CRUSHABLE_LANES_AVX2
  static const bool has = xsimd::available_architectures().fma3_avx2;
  return has;
#else
  return false;
#endif
}

}    // namespace

JohnsonCookLaneConstants johnson_cook_lane_constants(const MetalParameters &p)
{
  return {p.G,  p.A,  p.B,  p.n,  p.C,  p.m,   p.eps_dot_0, p.T_room, p.T_melt, p.D1, p.D2,
          p.D3, p.D4, p.D5, p.chi, p.c_hat, p.rho_0, p.c_0,    p.s,      p.Gamma_0, p.fracture};
}

void johnson_cook_lanes(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io)
{
#ifdef CRUSHABLE_LANES_AVX2
  if (use_avx2()) return johnson_cook_lanes_avx2(c, dt, io);
#endif
  johnson_cook_lanes_baseline(c, dt, io);
}

const char *johnson_cook_lanes_isa() { return use_avx2() ? "avx2+fma" : xsimd::default_arch::name(); }

int johnson_cook_lane_width() { return use_avx2() ? 4 : johnson_cook_lane_width_baseline(); }

}    // namespace crushable
