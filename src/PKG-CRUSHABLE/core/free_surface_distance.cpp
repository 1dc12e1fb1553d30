#include "core/free_surface_distance.h"

#include <Eigen/Geometry>

#include <algorithm>

#include <cmath>
#include <limits>

namespace crushable {

using Eigen::Vector3d;

// Ericson, Real-Time Collision Detection (2005), Sec. 5.1.5: the Voronoi regions of the vertices,
// then of the edges, else the interior.
Vector3d closest_point_weights(const Vector3d &p, const Vector3d &a, const Vector3d &b, const Vector3d &c)
{
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {1.0 - v, v, 0.0};
  }
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {1.0 - w, 0.0, w};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - w, w};
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return {1.0 - v - w, v, w};
}

void FreeSurfaceDistance::offer(const Vector3d x[4], unsigned free_faces, int id)
{
  for (int k = 0; k < 4; ++k) {
    if (!(free_faces & (1u << k))) continue;
    const int i0 = (k + 1) % 4, i1 = (k + 2) % 4, i2 = (k + 3) % 4;
    const Vector3d &a = x[i0], &b = x[i1], &e = x[i2];
    Face f;
    f.id = id;
    // square roots (the normal's length, the distance, the edges) wait until a face is needed
    f.normal = (b - a).cross(e - a);
    if (f.normal.dot(x[k] - a) > 0.0) f.normal = -f.normal;    // away from the opposite node
    const Vector3d wf = closest_point_weights(c, a, b, e);
    f.q = wf[0] * a + wf[1] * b + wf[2] * e;
    f.distance2 = (c - f.q).squaredNorm();
    f.w[k] = 0.0;
    f.w[i0] = wf[0];
    f.w[i1] = wf[1];
    f.w[i2] = wf[2];
    f.v[0] = a;
    f.v[1] = b;
    f.v[2] = e;
    f.edge2 = std::max({(b - a).squaredNorm(), (e - b).squaredNorm(), (a - e).squaredNorm()});
    faces.push_back(f);
    if (best < 0 || f.distance2 < faces[best].distance2) best = static_cast<int>(faces.size()) - 1;
    sign = 0;
  }
}

Vector3d FreeSurfaceDistance::unit_normal(const Face &f)
{
  const double norm = f.normal.norm();
  return norm > 0.0 ? Vector3d(f.normal / norm) : f.normal;
}

// Outside when the angle-weighted pseudo-normal of the faces that share the nearest point q points
// towards c: sum over them of angle * normal . (c - q) >= 0 (Baerentzen-Aanaes). Which faces share
// q, and whether q is a corner, are decided once from q itself: a face shares it if its own nearest
// point lies within round-off of q, and if q lies within round-off of a corner every such face is
// weighed by its angle there (else by 1). Each face's own closest-point region is not enough: at a
// corner, round-off put q on an edge for some faces and on the corner for others, and mixing their
// weights flipped the sign of a point a contact radius outside (test
// OutsideAnIsolatedTetrahedronNearItsCorner). On debris the free surface need not be closed: when
// the faces sharing q are all nearly tangent to c - q (c beyond an edge whose other face is
// missing), they cannot tell; then every face as near as q (to round-off) votes, wherever its
// nearest point lies (the rule before, which there found an equally near face facing c).
void FreeSurfaceDistance::decide_sign() const
{
  const Face &b = faces[best];
  const double tol = 1e-9 * std::sqrt(b.edge2), near2 = 4.0 * tol * tol;
  const double distance = std::sqrt(b.distance2), tie = distance + tol;
  double sharing = 0.0, as_near = 0.0;
  for (const Face &f : faces) {
    if (f.distance2 > tie * tie) continue;
    double angle = 1.0;
    for (int m = 0; m < 3; ++m)
      if ((f.v[m] - b.q).squaredNorm() <= near2) {
        const Vector3d eu = f.v[(m + 1) % 3] - f.v[m], ev = f.v[(m + 2) % 3] - f.v[m];
        angle = std::atan2(eu.cross(ev).norm(), eu.dot(ev));
      }
    const double vote = angle * unit_normal(f).dot(c - f.q);
    as_near += vote;
    if ((f.q - b.q).squaredNorm() <= near2) sharing += vote;
  }
  const double side = std::fabs(sharing) > 1e-3 * distance ? sharing : as_near;
  sign = side >= 0.0 ? 1 : -1;
}

double FreeSurfaceDistance::s() const
{
  if (sign == 0) decide_sign();
  return sign * std::sqrt(faces[best].distance2);
}

Vector3d FreeSurfaceDistance::n() const
{
  if (sign == 0) decide_sign();
  const Face &b = faces[best];
  const double distance = std::sqrt(b.distance2);
  // over a face's interior the direction is its normal, exactly (c - q over a tiny distance would
  // carry the round-off of q); off an edge or a corner, along c - q
  const bool interior = b.w[0] < 1.0 && b.w[1] < 1.0 && b.w[2] < 1.0 && b.w[3] < 1.0 &&
                        (b.w[0] > 0.0) + (b.w[1] > 0.0) + (b.w[2] > 0.0) + (b.w[3] > 0.0) == 3;
  if (interior || !(distance > 0.0)) {
    const Vector3d normal = unit_normal(b);
    return (normal.dot(c - b.q) >= 0.0 ? sign : -sign) * normal;
  }
  return sign * (c - b.q) / distance;
}

}    // namespace crushable
