// Signed distance from a point (a particle's centre) to the free surface of a body, one surface
// tetrahedron at a time, for the particle-element contact of pair crushable/contact.
//
// Pinballs at element centroids cover only part of a free face (a regular tetrahedron's pinball cuts
// the face plane in a circle of radius 0.225 a), so a particle with a small contact radius could slip
// between them into a body; against the tetrahedron itself it cannot. For tetrahedron T with nodes
// X_0..X_3 and free faces F (face k is the one opposite node k), the particle centre c is at
//     s = + dist(c, F)   if c lies outside T, on the outer side of the plane of a free face whose
//                        triangle is the nearest (elsewhere outside T, c is inside the body beside
//                        T: no contact with T);
//     s = - dist(c, F)   if c lies inside T (it has crossed a free face).
// s is continuous where c crosses a free face. Its gradient in c is the unit vector n from the
// nearest point q = sum_k w_k X_k of F to c (reversed inside), and in X_k it is -w_k n (q moves with
// its weights; a first-order change of q along the surface does not change the distance). So a
// contact force f n on the particle and -w_k f n on the nodes is the exact gradient of a potential
// U(r - s): linear and angular momentum and energy are conserved. No LAMMPS here.
#pragma once

#include <Eigen/Core>

namespace crushable {

struct SurfaceDistance {
  bool found = false;           // false: T has no free face facing c
  double s = 0.0;               // signed distance (m); negative inside T
  Eigen::Vector3d n{0, 0, 0};   // unit gradient of s in c: the direction the contact pushes c
  double w[4] = {0, 0, 0, 0};   // weights of the nearest point on the nodes (sum 1, each >= 0)
};

// Nearest point of triangle (a, b, c) to p, as its barycentric weights (u, v, w) on a, b, c.
Eigen::Vector3d closest_point_weights(const Eigen::Vector3d &p, const Eigen::Vector3d &a,
                                      const Eigen::Vector3d &b, const Eigen::Vector3d &c);

// s, n and the weights of c against the free faces of tetrahedron x (free_faces: bit k set when the
// face opposite node k is free). x may have either orientation.
SurfaceDistance tet_surface_distance(const Eigen::Vector3d x[4], unsigned free_faces, const Eigen::Vector3d &c);

}    // namespace crushable
