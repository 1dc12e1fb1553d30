// The vector lanes of the batched material updates (johnson_cook_lanes.h, hjc_lanes.h): which copy
// of their kernels this CPU runs. Each kernel is built twice on x86-64, for AVX2 with FMA (the
// model's *_avx2.cpp, compiled with -mavx2 -mfma: CMakeLists.txt) and for the build's baseline
// instruction set (SSE2; NEON on 64-bit ARM); the choice is made once, at run time, so a plugin
// built on one node runs on any other.
#pragma once

namespace crushable {

bool vector_lanes_avx2();           // the AVX2+FMA copies run here
const char *vector_lanes_isa();     // "avx2+fma", "sse2", ...
int vector_lanes_width();           // doubles per register of the copy that runs

}    // namespace crushable
