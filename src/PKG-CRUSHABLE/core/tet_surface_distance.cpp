#include "core/tet_surface_distance.h"

#include <Eigen/Geometry>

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

SurfaceDistance tet_surface_distance(const Vector3d x[4], unsigned free_faces, const Vector3d &c)
{
  SurfaceDistance out;
  if ((free_faces & 15u) == 0) return out;
  struct Face {
    int node[3];
    Vector3d normal;    // outward unit normal
    double side;        // normal . (c - face): > 0 on the outer side
    Vector3d weights;
    double distance;
  } face[4];
  bool inside = true;
  double nearest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    Face &f = face[k];
    for (int m = 0; m < 3; ++m) f.node[m] = (k + 1 + m) % 4;
    const Vector3d &a = x[f.node[0]], &b = x[f.node[1]], &e = x[f.node[2]];
    f.normal = (b - a).cross(e - a);
    if (f.normal.dot(x[k] - a) > 0.0) f.normal = -f.normal;    // away from the opposite node
    const double norm = f.normal.norm();
    if (norm > 0.0) f.normal /= norm;
    f.side = f.normal.dot(c - a);
    if (f.side > 0.0) inside = false;
    if (free_faces & (1u << k)) {
      f.weights = closest_point_weights(c, a, b, e);
      const Vector3d q = f.weights[0] * a + f.weights[1] * b + f.weights[2] * e;
      f.distance = (c - q).norm();
      nearest = std::min(nearest, f.distance);
    }
  }
  // the nearest free face; outside T, one on whose outer side c lies (a convex edge or corner of
  // the body: two free faces share the nearest point, to round-off)
  const double tie = nearest + 1e-12 * (x[1] - x[0]).norm();
  int best = -1;
  for (int k = 0; k < 4 && best < 0; ++k)
    if ((free_faces & (1u << k)) && face[k].distance <= tie && (inside || face[k].side >= 0.0)) best = k;
  if (best < 0) return out;
  const Face &f = face[best];
  Vector3d q = Vector3d::Zero();
  for (int m = 0; m < 3; ++m) {
    out.w[f.node[m]] = f.weights[m];
    q += f.weights[m] * x[f.node[m]];
  }
  out.found = true;
  out.s = inside ? -f.distance : f.distance;
  // over the face's interior the direction is its normal, exactly (c - q over a tiny distance would
  // carry the round-off of q); off an edge or a corner, from the nearest point
  if (f.weights.minCoeff() > 0.0 || !(f.distance > 0.0))
    out.n = f.normal;    // inside or out, the contact pushes c out through the face
  else
    out.n = (inside ? q - c : c - q) / f.distance;
  return out;
}

}    // namespace crushable
