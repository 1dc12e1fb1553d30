// Signed distance from a point (a particle's centre) to the free surface of a body, for the
// particle-body contact of pair crushable/contact.
//
// Pinballs at element centroids cover only part of a free face (a regular tetrahedron's pinball cuts
// the face plane in a circle of radius 0.225 a), so a particle with a small contact radius could slip
// between them into a body; against the faces themselves it cannot. The body's free surface near c
// is the union of the free faces (no element across them) of its surface elements; s is the distance
// from c to its nearest point q, negative when c is inside the body. Inside or out is decided at q by
// the angle-weighted pseudo-normal of the faces that share q (Baerentzen and Aanaes, IEEE TVCG 11
// (2005) 243), right also at edges and corners, where a single face's side is not.
// s is continuous (it changes sign on the surface), its gradient in c is the unit vector n along
// +-(c - q), and in the nodes X_k of the face holding q it is -w_k n, with w_k the weights of q on
// them (q moves with its weights; a first-order change of q along the surface does not change the
// distance). So a contact force f n on the particle and -w_k f n on those nodes is the exact gradient
// of a potential U(r - s): linear and angular momentum and energy are conserved. No LAMMPS here.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace crushable {

// Nearest point of triangle (a, b, c) to p, as its barycentric weights (u, v, w) on a, b, c.
Eigen::Vector3d closest_point_weights(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                                      const Eigen::Vector3d &b, const Eigen::Vector3d &c);

class FreeSurfaceDistance {
 public:
  explicit FreeSurfaceDistance(const Eigen::Vector3d &centre = Eigen::Vector3d::Zero()) : c(centre) {}
  // start again for another point (keeps the storage)
  void reset(const Eigen::Vector3d &centre)
  {
    c = centre;
    faces.clear();
    best = -1;
    sign = 0;
  }
  // The free faces of one tetrahedron of the body: x its nodes (either orientation), bit k of
  // free_faces set when the face opposite node k is free; id tells the tetrahedra apart (>= 0).
  void offer(const Eigen::Vector3d x[4], unsigned free_faces, int id);
  // True when a face no nearer to c than lower_bound can neither be the nearest one nor tie with it
  // in the sign's pseudo-normal, for faces whose edges are at most max_edge long: a tetrahedron
  // whose points all lie that far from c need not be offered (it changes nothing).
  bool beyond(double lower_bound, double max_edge) const
  {
    if (best < 0 || !(lower_bound > 0.0)) return false;
    const double tie = std::sqrt(faces[best].distance2) + 2e-9 * max_edge;    // decide_sign's, doubled
    return lower_bound > tie * (1.0 + 1e-12);
  }
  bool found() const { return best >= 0; }
  // signed distance (m), negative inside the body; its unit gradient in c (the direction in which
  // a contact pushes c); the tetrahedron holding the nearest point and the weights of that point
  // on its four nodes (sum 1, each >= 0). Only when found().
  double s() const;
  Eigen::Vector3d n() const;
  int element() const { return faces[best].id; }
  const double *weights() const { return faces[best].w; }

 private:
  struct Face {
    int id;
    double distance2;             // squared distance to q
    Eigen::Vector3d q, normal;    // nearest point, outward normal (not of unit length)
    double w[4];                  // q's weights on the tetrahedron's nodes
    Eigen::Vector3d v[3];         // the face's corners, for the angle at a shared corner
    double edge2;                 // longest edge squared, for the round-off of ties
  };
  Eigen::Vector3d c;
  std::vector<Face> faces;
  int best = -1;
  mutable int sign = 0;    // +1 outside, -1 inside; 0: not yet decided
  void decide_sign() const;
  static Eigen::Vector3d unit_normal(const Face &f);
};

}    // namespace crushable
