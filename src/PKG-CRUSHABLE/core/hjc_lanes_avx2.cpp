// hjc_lanes for AVX2 with FMA, compiled with -mavx2 -mfma (CMakeLists.txt) and called only on CPUs
// that have them (vector_lanes.h). It includes nothing but the kernel, so that no inline function
// shared with the rest of the build is compiled here with those instructions.
#ifdef CRUSHABLE_LANES_AVX2
#include "hjc_lanes_kernel.h"

namespace crushable {

void hjc_lanes_avx2(const HjcLaneConstants &c, double dt, HjcLanes &io)
{
  HjcKernel<xsimd::fma3<xsimd::avx2>>::run(c, dt, io);
}

}    // namespace crushable
#endif
