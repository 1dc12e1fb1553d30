// The SPH kernel and the corrected velocity gradient (core/sph_kernel.h).
#include "core/sph_kernel.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>

using crushable::Mat3;
using Vec3 = Eigen::Vector3d;

TEST(SphKernel, IntegratesToOneAndItsDerivativeMatches)
{
  const double h = 0.7e-3, PI = std::acos(-1.0);
  double integral = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {    // 4 pi r^2 W dr over the support 2h, midpoint rule
    const double r = (k + 0.5) * 2.0 * h / n;
    integral += 4.0 * PI * r * r * crushable::cubic_spline(r, h) * 2.0 * h / n;
  }
  EXPECT_NEAR(integral, 1.0, 1e-7);
  EXPECT_EQ(crushable::cubic_spline(2.0 * h, h), 0.0);
  for (double q : {0.3, 0.99, 1.01, 1.7}) {
    const double r = q * h, e = 1e-9 * h;
    const double numeric = (crushable::cubic_spline(r + e, h) - crushable::cubic_spline(r - e, h)) / (2.0 * e);
    EXPECT_NEAR(crushable::cubic_spline_derivative(r, h), numeric, 1e-6 * std::fabs(numeric)) << "q = " << q;
  }
}

TEST(SphKernel, CorrectedGradientIsExactForLinearVelocity)
{
  // irregular particles around x_i = 0, v = G x: L = G whatever the spacing
  Mat3 G;
  G << 1.0, -2.0, 0.5, 3.0, 0.1, -1.0, 0.2, 0.4, -0.7;
  const double h = 1.0;
  std::vector<Vec3> xs;
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int c = -2; c <= 2; ++c)
        if (a || b || c) xs.emplace_back(0.6 * a + 0.05 * b * b, 0.55 * b - 0.04 * c, 0.62 * c + 0.03 * a);
  Mat3 A = Mat3::Zero(), K = Mat3::Zero();
  int count = 0;
  for (const auto &x : xs) {
    const double r = x.norm();
    if (r >= 2.0 * h) continue;
    const Vec3 grad = crushable::cubic_spline_derivative(r, h) * (-x / r);    // grad_i W, x_i - x_j = -x
    const double V = 0.2;
    A += V * (G * x) * grad.transpose();
    K += V * x * grad.transpose();
    ++count;
  }
  const Mat3 L = crushable::corrected_velocity_gradient(A, K, count);
  EXPECT_LT((L - G).norm(), 1e-12 * G.norm());
  // too few neighbours, or a lopsided neighbourhood: the raw sum comes back
  EXPECT_EQ(crushable::corrected_velocity_gradient(A, K, crushable::kMinNeighbours - 1), A);
  EXPECT_EQ(crushable::corrected_velocity_gradient(A, 0.1 * K, count), A);
}
