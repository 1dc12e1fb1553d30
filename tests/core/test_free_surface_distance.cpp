// The signed distance of a particle's centre to a body's free surface (core/free_surface_distance.h):
// the nearest point of a triangle against brute-force sampling, the distance above a face, off an
// edge and a corner, inside an element and inside the body beside it, the gradients that make
// the contact force conservative, against finite differences, the cull of far tetrahedra, and a
// point beside a corner that round-off once put inside.
#include "core/free_surface_distance.h"
#include "core/tet_adjacency.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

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

// The cull of pair crushable/contact: offering the tetrahedra nearest-first and leaving out those
// `beyond` the nearest face found so far gives the same distance, sign, direction and nearest
// point as offering every one, over a jittered block of 5 x 5 x 5 cubes of 6 tetrahedra each with
// its boundary faces free, at points inside, outside, off an edge and a corner and beside the nodes.
TEST(FreeSurfaceDistance, LeavingOutTetrahedraBeyondTheNearestFaceChangesNothing)
{
  const int n = 5;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  auto node = [&](int i, int j, int k) { return (i * (n + 1) + j) * (n + 1) + k; };
  std::vector<Vec3> X((n + 1) * (n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        const bool inner = i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
        X[node(i, j, k)] = Vec3(i, j, k) + (inner ? Vec3(jitter(rng), jitter(rng), jitter(rng)) : Vec3::Zero());
      }
  // each cube in 6 tetrahedra around its diagonal from corner 0 to corner 7 (Kuhn's split)
  const int paths[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  std::vector<std::int64_t> tets;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        for (const auto &path : paths) {
          int corner = 0;
          tets.push_back(node(i, j, k));
          for (int step : path) {
            corner += step;
            tets.push_back(node(i + (corner >> 2 & 1), j + (corner >> 1 & 1), k + (corner & 1)));
          }
        }
  const auto across = crushable::tet_face_neighbours(tets);
  struct Tet {
    Vec3 x[4], centroid;
    unsigned faces = 0;
    double extent = 0.0;
  };
  std::vector<Tet> surface;
  for (std::size_t e = 0; 4 * e < tets.size(); ++e) {
    Tet t;
    for (int k = 0; k < 4; ++k) {
      t.x[k] = X[tets[4 * e + k]];
      if (across[4 * e + k] < 0) t.faces |= 1u << k;
    }
    if (!t.faces) continue;
    t.centroid = 0.25 * (t.x[0] + t.x[1] + t.x[2] + t.x[3]);
    for (const Vec3 &xk : t.x) t.extent = std::max(t.extent, (xk - t.centroid).norm());
    surface.push_back(t);
  }
  std::vector<Vec3> points;
  std::uniform_real_distribution<double> around(-0.7, n + 0.7);
  for (int m = 0; m < 400; ++m) points.emplace_back(around(rng), around(rng), around(rng));
  for (int m = 0; m < 100; ++m)    // beside nodes: exact ties of the faces through them
    points.push_back(X[m * 7 % X.size()] + 1e-3 * Vec3(jitter(rng), jitter(rng), jitter(rng)));
  points.emplace_back(-0.3, -0.2, 2.5);                                  // off an edge
  points.emplace_back(n + 0.1, n + 0.2, n + 0.3);                        // off a corner
  int culled = 0, offered_all = 0;
  for (const Vec3 &c : points) {
    FreeSurfaceDistance all(c), some(c);
    std::vector<std::pair<double, int>> order;
    double max_extent = 0.0;
    for (std::size_t e = 0; e < surface.size(); ++e) {
      all.offer(surface[e].x, surface[e].faces, static_cast<int>(e));
      order.emplace_back((c - surface[e].centroid).norm() - surface[e].extent, static_cast<int>(e));
      max_extent = std::max(max_extent, surface[e].extent);
    }
    std::sort(order.begin(), order.end());
    for (const auto &[lower_bound, e] : order) {
      if (some.beyond(lower_bound, 2.0 * max_extent)) {
        ++culled;
        continue;
      }
      some.offer(surface[e].x, surface[e].faces, e);
    }
    offered_all += static_cast<int>(surface.size());
    ASSERT_TRUE(all.found() && some.found());
    EXPECT_EQ(some.s(), all.s()) << c.transpose();
    EXPECT_NEAR((some.n() - all.n()).norm(), 0.0, 1e-12) << c.transpose();
    Vec3 q_all = Vec3::Zero(), q_some = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      q_all += all.weights()[k] * surface[all.element()].x[k];
      q_some += some.weights()[k] * surface[some.element()].x[k];
    }
    EXPECT_NEAR((q_some - q_all).norm(), 0.0, 1e-12) << c.transpose();
  }
  // and the cull does its job: most tetrahedra are left out
  EXPECT_GT(culled, 0.9 * offered_all);
}

// A point of a perforation run (2026-12-17) 0.84 mm outside an isolated tetrahedron (every face
// free), nearest to one of its corners: round-off put it on an edge for the two faces through that
// edge and on the corner for the third, and weighing one face by its angle and the others by 1
// made the pseudo-normal point inwards (s = -0.84 mm, a contact energy jump of 80 J). The point
// is outside: its barycentric coordinates on the tetrahedron are (0.257, 0.139, 1.052, -0.448).
TEST(FreeSurfaceDistance, OutsideAnIsolatedTetrahedronNearItsCorner)
{
  const Vec3 c(0.0045100405904437042, -0.0024538156872609749, 0.006926931330860483);
  const Vec3 x[4] = {Vec3(0.0013704234145686832, -0.00068150613696026021, 0.0082641415482033378),
                     Vec3(0.0010760409180632158, -0.0052205855565877262, 0.0062309643946954754),
                     Vec3(0.0041567677332858561, -0.0030451526617299124, 0.0074120199339406233),
                     Vec3(0.00081297684500838225, -0.003684305490973793, 0.0086156009456902997)};
  const auto r = one_tet(x, 0xF, c);
  ASSERT_TRUE(r.found());
  EXPECT_NEAR(r.s(), (c - x[2]).norm(), 1e-12);
  EXPECT_GT(r.n().dot(c - x[2]), 0.0);
}
