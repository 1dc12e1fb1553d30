#include "tet_element.h"

#include <algorithm>
#include <cmath>

namespace crushable {

TetGeometry tet_geometry(const std::array<Vec3d, 4> &x)
{
  TetGeometry g;
  // edges from node 0, the columns of the Jacobian J; natural coordinates xi_a (a = 1..3) satisfy
  // x - x0 = J xi, so grad xi_a = row a of J^-1 = (e_b x e_c) / det J over the cyclic (a, b, c)
  const Vec3d e1 = x[1] - x[0], e2 = x[2] - x[0], e3 = x[3] - x[0];
  const Vec3d c23 = e2.cross(e3), c31 = e3.cross(e1), c12 = e1.cross(e2);
  const double detJ = e1.dot(c23);
  g.volume = detJ * (1.0 / 6.0);
  if (!(g.volume > 0.0)) {
    for (auto &gr : g.grad) gr.setZero();
    return g;
  }
  const double inv = 1.0 / detJ;
  const Vec3d c0 = -(c23 + c31 + c12);
  g.grad[0] = inv * c0;
  g.grad[1] = inv * c23;
  g.grad[2] = inv * c31;
  g.grad[3] = inv * c12;
  // altitude over face opposite node a is 1/|grad N_a| = detJ/|c_a| (c_a: the unscaled gradient,
  // twice the face's area vector), taken from the c_a so that it need not wait for the division
  // above; one square root, not four (the same value: sqrt is monotone)
  const double max_c2 = std::max(std::max(c0.squaredNorm(), c23.squaredNorm()),
                                 std::max(c31.squaredNorm(), c12.squaredNorm()));
  g.min_altitude = detJ / std::sqrt(max_c2);
  return g;
}

Mat3 tet_velocity_gradient(const TetGeometry &g, const std::array<Vec3d, 4> &v)
{
  // written out entry by entry: as a sum of four Eigen outer products it was about 5% of a plastic
  // element-step by the profile, and the step is about 5% faster so (CHANGELOG.md)
  Mat3 L;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      L(r, c) = v[0][r] * g.grad[0][c] + v[1][r] * g.grad[1][c] + v[2][r] * g.grad[2][c] + v[3][r] * g.grad[3][c];
  return L;
}

std::array<Vec3d, 4> tet_internal_forces(const TetGeometry &g, const Mat3 &sigma)
{
  std::array<Vec3d, 4> f;
  for (int a = 0; a < 4; ++a) f[a] = -g.volume * (sigma * g.grad[a]);
  return f;
}

}    // namespace crushable
