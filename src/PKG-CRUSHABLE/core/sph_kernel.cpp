#include "sph_kernel.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace crushable {

double cubic_spline(double r, double h)
{
  const double q = r / h, norm = 1.0 / (kKernelPi * h * h * h);
  if (q < 1.0) return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
  if (q < 2.0) return norm * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
  return 0.0;
}

Mat3 corrected_velocity_gradient(const Mat3 &A, const Mat3 &K, int neighbours)
{
  if (neighbours < kMinNeighbours) return A;
  // K is the identity for a full, even neighbourhood; far from it (a lopsided or flat
  // neighbourhood at a free surface) its inverse would amplify noise instead of correcting
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(sym(K));
  const auto &lambda = eig.eigenvalues();
  if (!(lambda.minCoeff() > 0.25 && lambda.maxCoeff() < 4.0)) return A;
  return A * K.inverse();
}

}    // namespace crushable
