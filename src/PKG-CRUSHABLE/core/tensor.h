// Small-tensor helpers shared by the constitutive updates (3x3, Eigen).
#pragma once

#include <Eigen/Dense>

#include <cmath>

namespace crushable {

using Mat3 = Eigen::Matrix3d;
using Vec3 = Eigen::Vector3d;

inline Mat3 sym(const Mat3 &a) { return 0.5 * (a + a.transpose()); }
inline Mat3 skew(const Mat3 &a) { return 0.5 * (a - a.transpose()); }
inline Mat3 dev(const Mat3 &a) { return a - (a.trace() / 3.0) * Mat3::Identity(); }
// Pressure, positive in compression: 3p = -tr(sigma) (paper after eq. 11).
inline double pressure(const Mat3 &sigma) { return -sigma.trace() / 3.0; }
// Effective (von Mises) value sqrt(3/2 s:s) of a deviator s.
inline double von_mises(const Mat3 &s) { return std::sqrt(1.5 * s.cwiseProduct(s).sum()); }
// Effective strain rate sqrt(2/3 d:d) of a deviatoric rate d (paper after eq. 20).
inline double effective_rate(const Mat3 &d) { return std::sqrt(2.0 / 3.0 * d.cwiseProduct(d).sum()); }
inline double ddot(const Mat3 &a, const Mat3 &b) { return a.cwiseProduct(b).sum(); }
// A symmetric tensor as its 6 components xx, yy, zz, xy, xz, yz (LAMMPS's order), and back.
inline void to_voigt(const Mat3 &a, double *v)
{
  v[0] = a(0, 0);
  v[1] = a(1, 1);
  v[2] = a(2, 2);
  v[3] = a(0, 1);
  v[4] = a(0, 2);
  v[5] = a(1, 2);
}
inline Mat3 from_voigt(const double *v)
{
  Mat3 a;
  a << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return a;
}

// Cube root of x > 0 from a guess close to it. std::cbrt was about a sixth of a crushing concrete
// update (three a step), and where the update has a good guess Halley's iteration, which converges
// cubically, is cheaper: c <- c + c (x - c^3) / (2 c^3 + x), two steps from a guess within 1% of
// the root, one within 1e-6; a worse guess falls back to std::cbrt. Within 1 ulp of the exact root
// (std::cbrt is within 2.4; test Tensor.CubeRootFromAGuessIsExactToAnUlp).
inline double cube_root_from(double x, double guess)
{
  double c = guess, c3 = c * c * c;
  const double miss = std::fabs(c3 - x);
  if (!(miss <= 3e-2 * x)) return std::cbrt(x);    // also for NaN
  if (miss > 3e-6 * x) {
    c += c * (x - c3) / (2.0 * c3 + x);
    c3 = c * c * c;
  }
  return c + c * (x - c3) / (2.0 * c3 + x);
}

// The same near x = 1, from the series 1 + d/3 - d^2/9 + 5 d^3/81 in d = x - 1 (off by about
// (10/243) d^4: one Halley step for |d| < 0.07, two to |d| ~ 0.9).
inline double cube_root_near_one(double x)
{
  const double d = x - 1.0;
  return cube_root_from(x, 1.0 + d * (1.0 / 3.0 - d * (1.0 / 9.0 - d * (5.0 / 81.0))));
}

// exp(L dt) in the approximation of eq. (60): 1 + sin(W)/W L dt + (1 - cos W)/W^2 (L dt)^2 with
// W = sqrt(1/2 L:L) dt; exact for skew L. Used to update the elastic deformation gradient.
Mat3 exponential_update(const Mat3 &L, double dt);

}    // namespace crushable
