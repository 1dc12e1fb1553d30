// What the vector-lane kernels share (johnson_cook_lanes_kernel.h, hjc_lanes_kernel.h): 3x3 tensors
// as 9 registers of lanes, column-major as Eigen stores them, and the pieces of tensor.h the updates
// use, with the same operations in the same order. Included only by kernels, inside their
// instruction set's translation unit.
#pragma once

#include <xsimd/xsimd.hpp>

namespace crushable {
namespace {    // internal linkage: each instruction set's copy stays its own

template <class Arch>
struct LaneMath {
  using V = xsimd::batch<double, Arch>;
  using Mask = xsimd::batch_bool<double, Arch>;
  static constexpr int width = static_cast<int>(V::size);

  // (r, c) at r + 3 c
  static void multiply(const V *a, const V *b, V *out)
  {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) out[r + 3 * c] = a[r] * b[3 * c] + a[r + 3] * b[1 + 3 * c] + a[r + 6] * b[2 + 3 * c];
  }
  static V contract(const V *a, const V *b)
  {
    V sum = a[0] * b[0];
    for (int k = 1; k < 9; ++k) sum += a[k] * b[k];
    return sum;
  }
  // x^y for x >= 0 and y > 0 (0 at x = 0, as std::pow gives)
  static V power(const V &x, double y)
  {
    const Mask positive = x > V(0.0);
    return xsimd::select(positive, xsimd::exp(V(y) * xsimd::log(xsimd::select(positive, x, V(1.0)))), V(0.0));
  }
  // D = sym L, W = skew L, d = dev D and tr D (tensor.h)
  static void split_gradient(const V *L, V *D, V *W, V *d, V &trD)
  {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        D[r + 3 * c] = V(0.5) * (L[r + 3 * c] + L[c + 3 * r]);
        W[r + 3 * c] = V(0.5) * (L[r + 3 * c] - L[c + 3 * r]);
      }
    trD = D[0] + D[4] + D[8];
    for (int q = 0; q < 9; ++q) d[q] = D[q];
    for (int q = 0; q < 9; q += 4) d[q] = D[q] - trD / V(3.0);
  }
  // R s R^T with R = exp(W dt) by the series of exponential_update (tensor.cpp); the lanes whose
  // rotation is beyond the series (sin and cos there) are returned: their result is not valid
  static Mask rotate(const V *W, double dt, const V *s, V *out)
  {
    const V w2 = V(0.5) * contract(W, W) * V(dt * dt);
    const V c1 = V(1.0) - w2 * V(1.0 / 6.0) *
                              (V(1.0) - w2 * V(1.0 / 20.0) * (V(1.0) - w2 * V(1.0 / 42.0) * (V(1.0) - w2 * V(1.0 / 72.0))));
    const V c2 = V(0.5) * (V(1.0) - w2 * V(1.0 / 12.0) *
                                        (V(1.0) - w2 * V(1.0 / 30.0) * (V(1.0) - w2 * V(1.0 / 56.0) * (V(1.0) - w2 * V(1.0 / 90.0)))));
    V A[9], A2[9], R[9], Rt[9], Rs[9];
    for (int q = 0; q < 9; ++q) A[q] = W[q] * V(dt);
    multiply(A, A, A2);
    for (int q = 0; q < 9; ++q) R[q] = c1 * A[q] + c2 * A2[q];
    for (int q = 0; q < 9; q += 4) R[q] = R[q] + V(1.0);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) Rt[r + 3 * c] = R[c + 3 * r];
    multiply(R, s, Rs);
    multiply(Rs, Rt, out);
    return ~(w2 < V(1e-3));
  }
  static Mask any_not_finite(const V *a)
  {
    Mask bad = ~xsimd::isfinite(a[0]);
    for (int q = 1; q < 9; ++q) bad = bad | ~xsimd::isfinite(a[q]);
    return bad;
  }
};

}    // namespace
}    // namespace crushable
