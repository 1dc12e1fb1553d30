// The body of johnson_cook_lanes for one instruction set Arch; included only by
// johnson_cook_lanes.cpp (the baseline) and johnson_cook_lanes_avx2.cpp (vector_lanes.h). Every line mirrors
// johnson_cook_update (johnson_cook.cpp) and the helpers it calls; the branches of the scalar code
// become selects, and what the common path does not cover marks the lane `scalar`.
#pragma once

#include "johnson_cook_lanes.h"
#include "lanes_math.h"

namespace crushable {
namespace {    // internal linkage: each instruction set's copy stays its own

template <class Arch>
struct JohnsonCookKernel : LaneMath<Arch> {
  using M = LaneMath<Arch>;
  using typename M::Mask;
  using typename M::V;
  using M::contract;
  using M::power;
  using M::width;

  struct Eos {
    V pressure, sound_speed;
    Mask bad;
  };
  // mie_gruneisen (mie_gruneisen.cpp), both branches of mu and their validity
  static Eos mie_gruneisen(const JohnsonCookLaneConstants &k, const V &rho, const V &e)
  {
    const V mu = rho / V(k.rho_0) - V(1.0);
    const double c02 = k.c_0 * k.c_0, K = k.rho_0 * c02;
    const V thermal = V(k.Gamma_0 * k.rho_0) * e;
    const Mask compressed = mu > V(0.0);
    const V den = V(1.0) - V(k.s - 1.0) * mu;
    const V N = mu + V(1.0 - 0.5 * k.Gamma_0) * mu * mu;
    const V dN = V(1.0) + V(2.0 - k.Gamma_0) * mu;
    const V den2 = den * den;
    const V p = xsimd::select(compressed, V(K) * N / den2 + thermal, V(K) * mu + thermal);
    const V dp_drho = xsimd::select(compressed, V(c02) * (dN / den2 + V(2.0 * (k.s - 1.0)) * N / (den2 * den)), V(c02));
    const V c2 = dp_drho + xsimd::max(p, V(0.0)) * V(k.Gamma_0 * k.rho_0) / (rho * rho);
    Eos r;
    r.bad = ~(rho > V(0.0)) | ~xsimd::isfinite(rho) | ~xsimd::isfinite(e) | (compressed & ~(den > V(0.0))) |
            ~xsimd::isfinite(p) | ~xsimd::isfinite(c2);
    r.pressure = p;
    r.sound_speed = xsimd::sqrt(xsimd::max(c2, V(0.0)));
    return r;
  }

  // johnson_cook_update for the `width` points from column o on
  static void step(const JohnsonCookLaneConstants &k, double dt, JohnsonCookLanes &io, int o)
  {
    auto load = [o](const double *a) { return V::load_unaligned(a + o); };
    V L[9], s[9];
    Mask scalar = Mask(false);
    for (int q = 0; q < 9; ++q) {
      L[q] = load(io.L[q]);
      s[q] = load(io.s[q]);
    }
    scalar = scalar | M::any_not_finite(L);
    const V eps_p = load(io.eps_p), theta = load(io.theta), e = load(io.e), D = load(io.D), rho = load(io.rho);

    const Eos start = mie_gruneisen(k, rho, e);
    scalar = scalar | start.bad;
    const V p_n = start.pressure;

    V Dm[9], Wm[9], d[9], trD;
    M::split_gradient(L, Dm, Wm, d, trD);
    const V eps_dot = xsimd::sqrt(V(2.0 / 3.0) * contract(d, d));
    const V rho_new = rho * xsimd::exp(-trD * V(dt));

    // s_trial = R s R^T + 2G d dt; rotations beyond the series of exp(W dt) go the scalar way
    V s_trial[9];
    scalar = scalar | M::rotate(Wm, dt, s, s_trial);
    for (int q = 0; q < 9; ++q) s_trial[q] = s_trial[q] + V(2.0 * k.G * dt) * d[q];

    // johnson_cook_flow_stress; melted points (T* = 1) go the scalar way
    const V T = xsimd::min(xsimd::max((theta - V(k.T_room)) / V(k.T_melt - k.T_room), V(0.0)), V(1.0));
    scalar = scalar | ~(T < V(1.0));
    const V log_rate = xsimd::log(xsimd::max(eps_dot / V(k.eps_dot_0), V(1.0)));
    const V hardening = V(k.A) + V(k.B) * power(xsimd::max(eps_p, V(0.0)), k.n);
    const V sigma_y = hardening * (V(1.0) + V(k.C) * log_rate) * (V(1.0) - power(T, k.m));
    const V q_trial = xsimd::sqrt(V(1.5) * contract(s_trial, s_trial));
    const Mask plastic = q_trial > sigma_y;
    const V deps_p = xsimd::select(plastic, (q_trial - sigma_y) / V(3.0 * k.G), V(0.0));
    const V scale = xsimd::select(plastic, sigma_y / q_trial, V(1.0));
    V s_new[9];
    for (int q = 0; q < 9; ++q) s_new[q] = scale * s_trial[q];
    const V plastic_work = sigma_y * deps_p;

    // internal energy, trapezoidal, closed form in e_end
    const V v_n = V(1.0) / rho, v_new = V(1.0) / rho_new, dv = v_new - v_n;
    V s_mean[9];
    for (int q = 0; q < 9; ++q) s_mean[q] = V(0.5) * (s[q] + s_new[q]);
    const V dev_work = V(0.5) * (v_n + v_new) * V(dt) * contract(s_mean, d);
    const Eos cold = mie_gruneisen(k, rho_new, V(0.0));
    scalar = scalar | cold.bad;
    const double K_e = k.Gamma_0 * k.rho_0;
    const V denom = V(1.0) + V(0.5 * K_e) * dv;
    scalar = scalar | ~(denom > V(0.0));
    const V e_new = (e + dev_work - V(0.5) * (p_n + cold.pressure) * dv) / denom;
    const V p_new = cold.pressure + V(K_e) * e_new;

    // Johnson-Cook damage; a lane that fractures this step goes the scalar way
    const Mask flowing = deps_p > V(0.0);
    const V sigma_eq = xsimd::sqrt(V(1.5) * contract(s_new, s_new));
    const V triax = -p_new / xsimd::select(flowing, sigma_eq, V(1.0));
    V arg = (k.D3 == 0.0) ? V(0.0) : xsimd::select(triax == V(0.0), V(0.0), V(k.D3) * triax);
    arg = xsimd::min(xsimd::max(arg, V(-700.0)), V(700.0));
    const V f1 = V(k.D1) + (k.D2 == 0.0 ? V(0.0) : V(k.D2) * xsimd::exp(arg));
    const V f2 = V(1.0) + V(k.D4) * log_rate;
    const V f3 = V(1.0) + V(k.D5) * T;
    const V eps_f = xsimd::max(f1 * f2 * f3, V(1e-12));    // kMinFractureStrain (johnson_cook.h)
    const V D_new = xsimd::select(flowing, D + deps_p / eps_f, D);
    if (k.fracture) scalar = scalar | (flowing & (D_new >= V(1.0)));

    const V theta_new = theta + V(k.chi) * plastic_work / (rho_new * V(k.c_hat));
    const Eos end = mie_gruneisen(k, rho_new, e_new);
    scalar = scalar | end.bad;
    scalar = scalar | M::any_not_finite(s_new);
    scalar = scalar | ~xsimd::isfinite(e_new) | ~xsimd::isfinite(p_new) | ~xsimd::isfinite(theta_new) |
             ~xsimd::isfinite(D_new) | ~xsimd::isfinite(rho_new);

    auto store = [o](double *a, const V &v) { v.store_unaligned(a + o); };
    for (int q = 0; q < 9; ++q) store(io.s[q], s_new[q]);
    store(io.eps_p, eps_p + deps_p);
    store(io.theta, theta_new);
    store(io.e, e_new);
    store(io.D, D_new);
    store(io.rho, rho_new);
    store(io.p, p_new);
    store(io.sound_speed, xsimd::sqrt(end.sound_speed * end.sound_speed + V(4.0 * k.G) / (V(3.0) * rho_new)));
    store(io.plastic_work, plastic_work);
    store(io.equivalent_rate, eps_dot);
    store(io.scalar, xsimd::select(scalar, V(1.0), V(0.0)));
  }

  static void run(const JohnsonCookLaneConstants &k, double dt, JohnsonCookLanes &io)
  {
    static_assert(kLanePoints % width == 0, "the lane points fill whole registers");
    for (int o = 0; o < kLanePoints; o += width) step(k, dt, io, o);
  }
};

}    // namespace
}    // namespace crushable
