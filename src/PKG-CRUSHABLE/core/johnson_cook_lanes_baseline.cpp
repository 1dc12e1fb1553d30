// johnson_cook_lanes for the instruction set the whole build targets (SSE2 on x86-64 by default).
#include "johnson_cook_lanes_kernel.h"

namespace crushable {

void johnson_cook_lanes_baseline(const JohnsonCookLaneConstants &c, double dt, JohnsonCookLanes &io)
{
  Lanes<xsimd::default_arch>::run(c, dt, io);
}

int johnson_cook_lane_width_baseline() { return Lanes<xsimd::default_arch>::width; }

}    // namespace crushable
