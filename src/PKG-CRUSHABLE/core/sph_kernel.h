// Smoothed-particle kernel and the corrected velocity gradient of the particles that eroded
// elements become (pair crushable/sph). No LAMMPS here.
#pragma once

#include "tensor.h"

namespace crushable {

constexpr double kKernelPi = 3.14159265358979323846;

// Cubic B-spline kernel in 3D (Monaghan 1992) with support 2h: W = 1/(pi h^3) f(q), q = r/h,
// f = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), 1/4 (2 - q)^3 (1 <= q < 2), 0 beyond. Integrates to 1.
double cubic_spline(double r, double h);
// dW/dr (<= 0).
inline double cubic_spline_derivative(double r, double h)
{
  const double q = r / h, norm = 1.0 / (kKernelPi * h * h * h * h);
  if (q < 1.0) return norm * (-3.0 * q + 2.25 * q * q);
  if (q < 2.0) return -norm * 0.75 * (2.0 - q) * (2.0 - q);
  return 0.0;
}

// The velocity gradient of a particle from the kernel sums A = sum_j V_j (v_j - v_i) (x) grad_i W_ij
// and K = sum_j V_j (x_j - x_i) (x) grad_i W_ij: L = A K^-1, exact for a linear velocity field
// (Randles & Libersky 1996's normalised gradient). Where K cannot be inverted safely (fewer than
// kMinNeighbours neighbours, or an eigenvalue of sym(K) outside [0.25, 4], K being the identity in a
// full, even neighbourhood) it returns A itself.
constexpr int kMinNeighbours = 8;
Mat3 corrected_velocity_gradient(const Mat3 &A, const Mat3 &K, int neighbours);

}    // namespace crushable
