// The cracks that run through a point (damage d_i > 0.95 of cracks oriented, doc/damage_laws.md),
// and which side of them a neighbour lies on: what compute crushable/fragments needs to tell intact
// pieces apart. No LAMMPS here.
#pragma once

#include "tensor.h"

#include <array>

namespace crushable {

// Unit normals of the point's cracks through, count 0-3 (three through: the point has failed).
struct ThroughCracks {
  int count = 0;
  std::array<Vec3, 3> normal{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

// A point split by k cracks through its centre is 2^k parts (halves, quarters), numbered 0 to 2^k - 1:
// bit c of the number is set where the crack c's normal points. The part that a neighbour in
// direction r (from the point's centre) touches.
inline int crack_side(const ThroughCracks &cracks, const Vec3 &r)
{
  int side = 0;
  for (int c = 0; c < cracks.count; ++c)
    if (cracks.normal[c].dot(r) > 0.0) side |= 1 << c;
  return side;
}

}    // namespace crushable
