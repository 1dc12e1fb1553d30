// The signed distance of a particle's centre to a body's free surface (core/free_surface_distance.h):
// the nearest point of a triangle against brute-force sampling, the distance above a face, off an
// edge and a corner, inside an element and inside the body beside it, and the gradients that make
// the contact force conservative, against finite differences.
#include "core/free_surface_distance.h"

#include "gtest/gtest.h"

#include <random>

using Vec3 = Eigen::Vector3d;
using crushable::closest_point_weights;
using crushable::FreeSurfaceDistance;

namespace {

// the corner tetrahedron: face 3 (opposite node 3) on z = 0, face 2 on y = 0, face 1 on x = 0,
// face 0 the slanted one x + y + z = 1; the solid is x, y, z >= 0 under x + y + z <= 1
void corner_tet(Vec3 x[4])
{
  x[0] = Vec3(0, 0, 0);
  x[1] = Vec3(1, 0, 0);
  x[2] = Vec3(0, 1, 0);
  x[3] = Vec3(0, 0, 1);
}

constexpr unsigned kBottom = 1u << 3;    // face z = 0, opposite node 3

FreeSurfaceDistance one_tet(const Vec3 x[4], unsigned faces, const Vec3 &c)
{
  FreeSurfaceDistance d(c);
  d.offer(x, faces, 0);
  return d;
}

}    // namespace

TEST(FreeSurfaceDistance, NearestPointOfATriangleBeatsEverySample)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), s(0.0, 1.0);
  const Vec3 a(0.1, -0.3, 0.2), b(1.3, 0.2, -0.1), c(0.2, 0.9, 0.4);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const Vec3 w = closest_point_weights(p, a, b, c);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), -1e-12);
    const double d = (p - (w[0] * a + w[1] * b + w[2] * c)).norm();
    for (int k = 0; k < 400; ++k) {
      double r1 = s(rng), r2 = s(rng);
      if (r1 + r2 > 1.0) {
        r1 = 1.0 - r1;
        r2 = 1.0 - r2;
      }
      const Vec3 q = a + r1 * (b - a) + r2 * (c - a);
      ASSERT_LE(d, (p - q).norm() + 1e-12);
    }
  }
}

TEST(FreeSurfaceDistance, AboveTheFreeFaceIsItsHeight)
{
  Vec3 x[4];
  corner_tet(x);
  const auto r = one_tet(x, kBottom, Vec3(0.2, 0.3, -0.05));
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.s(), 0.05, 1e-14);
  EXPECT_NEAR(r.n().z(), -1.0, 1e-14);
  // the nearest point (0.2, 0.3, 0) = 0.5 X_0 + 0.2 X_1 + 0.3 X_2
  EXPECT_NEAR(r.weights()[0], 0.5, 1e-14);
  EXPECT_NEAR(r.weights()[1], 0.2, 1e-14);
  EXPECT_NEAR(r.weights()[2], 0.3, 1e-14);
  EXPECT_EQ(r.weights()[3], 0.0);
  EXPECT_FALSE(one_tet(x, 0u, Vec3(0.2, 0.2, -0.1)).found());    // no free face
}

TEST(FreeSurfaceDistance, BeyondAnEdgeOfTheFaceIsTheDistanceToTheEdge)
{
  Vec3 x[4];
  corner_tet(x);
  // beyond the edge x = 0 of the bottom face, below it: nearest point (0, 0.4, 0)
  const auto r = one_tet(x, kBottom, Vec3(-0.03, 0.4, -0.04));
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.s(), 0.05, 1e-14);
  EXPECT_NEAR(r.n().x(), -0.6, 1e-14);
  EXPECT_NEAR(r.n().z(), -0.8, 1e-14);
  EXPECT_NEAR(r.weights()[0], 0.6, 1e-14);
  EXPECT_NEAR(r.weights()[2], 0.4, 1e-14);
}

TEST(FreeSurfaceDistance, InsideIsMinusTheDepthBelowTheNearestFreeFace)
{
  Vec3 x[4];
  corner_tet(x);
  // bottom and x = 0 faces free; the point is 0.05 above the bottom and 0.1 from x = 0
  const unsigned faces = kBottom | (1u << 1);
  const auto r = one_tet(x, faces, Vec3(0.1, 0.2, 0.05));
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.s(), -0.05, 1e-14);
  EXPECT_NEAR(r.n().z(), -1.0, 1e-14);    // pushed back out through the bottom
  // continuous through the face: just below it s is +, just above it -
  const auto below = one_tet(x, faces, Vec3(0.1, 0.2, -1e-9));
  const auto above = one_tet(x, faces, Vec3(0.1, 0.2, 1e-9));
  EXPECT_NEAR(below.s(), 1e-9, 1e-15);
  EXPECT_NEAR(above.s(), -1e-9, 1e-15);
  EXPECT_NEAR((below.n() - above.n()).norm(), 0.0, 1e-12);
}

TEST(FreeSurfaceDistance, InsideTheBodyBesideTheSurfaceElementsIsStillInside)
{
  // two surface elements whose free faces tile the square [0,1]^2 of z = 0 (the body above it);
  // the point lies in neither of them (in the wedge an element touching the surface only by an
  // edge would fill), 0.05 under the surface: it must still be pushed out, not let in
  Vec3 a[4], b[4] = {Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(1, 1, 1)};
  corner_tet(a);
  const Vec3 c(0.6, 0.6, 0.05);
  FreeSurfaceDistance d(c);
  d.offer(a, kBottom, 10);
  d.offer(b, kBottom, 11);
  ASSERT_TRUE(d.found());
  EXPECT_NEAR(d.s(), -0.05, 1e-14);
  EXPECT_NEAR(d.n().z(), -1.0, 1e-14);
  EXPECT_EQ(d.element(), 11);
  // over the shared edge, inside: both faces are nearest, one surface and one push, inwards
  FreeSurfaceDistance e(Vec3(0.5, 0.5, 0.02));
  e.offer(a, kBottom, 10);
  e.offer(b, kBottom, 11);
  EXPECT_NEAR(e.s(), -0.02, 1e-14);
  EXPECT_NEAR(e.n().z(), -1.0, 1e-12);
}

TEST(FreeSurfaceDistance, ConvexCornerAndEdgeOfTheBodyAreOutside)
{
  Vec3 x[4];
  corner_tet(x);
  const unsigned faces = kBottom | (1u << 1) | (1u << 2);    // the three faces through node 0
  const auto r = one_tet(x, faces, Vec3(-0.1, -0.2, -0.2));
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.s(), 0.3, 1e-14);
  EXPECT_NEAR(r.weights()[0], 1.0, 1e-14);
  // beside the convex edge x = y = 0, outside both faces through it
  EXPECT_NEAR(one_tet(x, faces, Vec3(-0.03, -0.04, 0.5)).s(), 0.05, 1e-14);
  // near that edge inside the solid: the nearer face's depth
  EXPECT_NEAR(one_tet(x, faces, Vec3(0.01, 0.02, 0.5)).s(), -0.01, 1e-14);
}

TEST(FreeSurfaceDistance, ConcaveEdgeOfAnLShapedBody)
{
  // the body fills x < 0 or y < 0 near the z axis (an L in cross-section); the notch x, y > 0 is
  // empty. P's free face is on x = 0 (y > 0), Q's on y = 0 (x > 0).
  const Vec3 p[4] = {Vec3(0, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const Vec3 q[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
  auto distance = [&](const Vec3 &c) {
    FreeSurfaceDistance d(c);
    d.offer(p, 1u << 1, 0);
    d.offer(q, 1u << 2, 1);
    return d.s();
  };
  EXPECT_NEAR(distance(Vec3(0.03, 0.04, 0.3)), 0.03, 1e-14);      // in the notch
  EXPECT_NEAR(distance(Vec3(0.03, -0.01, 0.3)), -0.01, 1e-14);    // in Q, under its face
  // in the body's corner behind the edge, in neither element: both faces nearest at the edge
  EXPECT_NEAR(distance(Vec3(-0.03, -0.04, 0.3)), -0.05, 1e-14);
}

// s(c, X) is the potential's argument: its gradient in c must be n and in X_k -w_k n, by central
// differences, above a face, off an edge, inside, and inside beside the element (both
// orientations of the nodes)
TEST(FreeSurfaceDistance, GradientsMatchFiniteDifferences)
{
  Vec3 x[4] = {Vec3(0.01, -0.02, 0.0), Vec3(1.1, 0.05, 0.03), Vec3(-0.05, 0.9, -0.02), Vec3(0.1, 0.2, 1.2)};
  const unsigned faces = kBottom | (1u << 1);
  const Vec3 points[] = {Vec3(0.3, 0.3, -0.07), Vec3(-0.05, 0.5, -0.02), Vec3(0.15, 0.25, 0.06),
                         Vec3(0.3, -0.1, -0.1), Vec3(0.7, 0.7, 0.05)};
  const double h = 1e-7;
  for (int flip = 0; flip < 2; ++flip) {
    if (flip) std::swap(x[1], x[2]);
    for (const Vec3 &c : points) {
      const auto r = one_tet(x, faces, c);
      ASSERT_TRUE(r.found()) << c.transpose();
      for (int d = 0; d < 3; ++d) {
        Vec3 cp = c, cm = c;
        cp[d] += h;
        cm[d] -= h;
        const double g = (one_tet(x, faces, cp).s() - one_tet(x, faces, cm).s()) / (2 * h);
        EXPECT_NEAR(g, r.n()[d], 1e-6) << "c " << c.transpose() << " d " << d;
        for (int k = 0; k < 4; ++k) {
          Vec3 xp[4] = {x[0], x[1], x[2], x[3]}, xm[4] = {x[0], x[1], x[2], x[3]};
          xp[k][d] += h;
          xm[k][d] -= h;
          const double gk = (one_tet(xp, faces, c).s() - one_tet(xm, faces, c).s()) / (2 * h);
          EXPECT_NEAR(gk, -r.weights()[k] * r.n()[d], 1e-6) << "c " << c.transpose() << " node " << k << " d " << d;
        }
      }
    }
  }
}
