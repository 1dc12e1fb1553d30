// The exponential map of eq. (60) used to update F^E: both of its evaluations (series below
// w^2 = 1e-3, sin and cos above) against a long-double reference free of the cancellation in
// 1 - cos w, and exact rotations for a skew L.
#include "core/tensor.h"

#include "gtest/gtest.h"

#include <cmath>

namespace {

using crushable::Mat3;

// (60) in long double, with 1 - cos w = 2 sin^2(w/2)
Mat3 reference_update(const Mat3 &L, double dt)
{
  const Mat3 A = L * dt;
  const long double w2 = 0.5L * static_cast<long double>((L.array() * L.array()).sum()) * dt * dt;
  const long double w = std::sqrt(w2);
  const long double c1 = std::sin(w) / w;
  const long double s = std::sin(w / 2.0L);
  const long double c2 = 2.0L * s * s / w2;
  return Mat3::Identity() + static_cast<double>(c1) * A + static_cast<double>(c2) * (A * A);
}

Mat3 general_gradient()
{
  Mat3 L;
  L << 0.3, -1.2, 0.5, 0.9, -0.4, 0.2, -0.7, 0.6, 0.1;
  return L;
}

}    // namespace

TEST(ExponentialUpdate, MatchesTheReferenceOnBothSidesOfTheSeries)
{
  const Mat3 L = general_gradient();
  const double w_unit = std::sqrt(0.5 * (L.array() * L.array()).sum());
  for (double w : {1e-9, 1e-6, 3e-6, 1e-4, 1e-2, 0.0316, 0.0317, 0.1, 1.0}) {
    const double dt = w / w_unit;
    const Mat3 E = crushable::exponential_update(L, dt) - Mat3::Identity();
    const Mat3 R = reference_update(L, dt) - Mat3::Identity();
    EXPECT_LT((E - R).norm(), 1e-14 * R.norm()) << "w = " << w;
  }
}

TEST(ExponentialUpdate, SkewGradientGivesARotation)
{
  Mat3 W;
  W << 0.0, -0.8, 0.3, 0.8, 0.0, -0.5, -0.3, 0.5, 0.0;
  for (double dt : {1e-9, 1e-5, 0.03, 0.5}) {
    const Mat3 Q = crushable::exponential_update(W, dt);
    EXPECT_LT((Q.transpose() * Q - Mat3::Identity()).norm(), 2e-15) << "dt = " << dt;
    EXPECT_NEAR(Q.determinant(), 1.0, 2e-15) << "dt = " << dt;
  }
}
