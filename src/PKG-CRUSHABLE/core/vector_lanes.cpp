#include "vector_lanes.h"

#include <xsimd/xsimd.hpp>

namespace crushable {

bool vector_lanes_avx2()
{
#ifdef CRUSHABLE_LANES_AVX2
  static const bool has = xsimd::available_architectures().fma3_avx2;
  return has;
#else
  return false;
#endif
}

const char *vector_lanes_isa() { return vector_lanes_avx2() ? "avx2+fma" : xsimd::default_arch::name(); }

int vector_lanes_width() { return vector_lanes_avx2() ? 4 : static_cast<int>(xsimd::batch<double>::size); }

}    // namespace crushable
