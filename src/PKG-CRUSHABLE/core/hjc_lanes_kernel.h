// The body of hjc_lanes for one instruction set Arch; included only by hjc_lanes.cpp (the
// baseline) and hjc_lanes_avx2.cpp (vector_lanes.h). Every line mirrors hjc_update (hjc_model.cpp)
// and the helpers it calls; their branches become selects.
#pragma once

#include "hjc_lanes.h"
#include "lanes_math.h"

namespace crushable {
namespace {    // internal linkage: each instruction set's copy stays its own

template <class Arch>
struct HjcKernel : LaneMath<Arch> {
  using M = LaneMath<Arch>;
  using typename M::Mask;
  using typename M::V;
  using M::contract;
  using M::width;

  // x^y as std::pow gives it for x >= 0, y >= 0
  static V power(const V &x, double y) { return y == 0.0 ? V(1.0) : M::power(x, y); }

  struct Volumetric {
    V p, modulus, bulk, mu_p;
  };
  // hjc_pressure: the three regions of the curve of the largest compression, selected per lane
  static Volumetric pressure(const HjcLaneConstants &k, const V &mu, const V &mu_max_in)
  {
    const V mu_max = xsimd::max(mu, mu_max_in);
    const Mask dense = mu_max > V(k.mu_plock), crushing = mu_max > V(k.mu_crush);
    // region III: the fully dense cubic (its linear term below mu_lock)
    const V x = (mu - V(k.mu_lock)) / V(1.0 + k.mu_lock);
    const Mask beyond = x > V(0.0);
    const V slope3 = xsimd::select(beyond, V(k.K_1) + x * (V(2.0 * k.K_2) + V(3.0 * k.K_3) * x), V(k.K_1));
    const V p3 = xsimd::select(beyond, x * (V(k.K_1) + x * (V(k.K_2) + V(k.K_3) * x)), V(k.K_1) * x);
    const V modulus3 = slope3 / V(1.0 + k.mu_lock);
    // region II: crushing, unloading with the interpolated modulus
    const V F = (mu_max - V(k.mu_crush)) / V(k.mu_plock - k.mu_crush);
    const V p_max = V(k.p_crush) + V(k.p_lock - k.p_crush) * F;
    const V K2 = (V(1.0) - F) * V(k.K_elastic) + F * V(k.K_1);
    const V p2 = p_max - K2 * (mu_max - mu);
    // region I: elastic
    Volumetric v;
    v.p = xsimd::select(dense, p3, xsimd::select(crushing, p2, V(k.K_elastic) * mu));
    v.modulus = xsimd::select(dense, modulus3, xsimd::select(crushing, K2, V(k.K_elastic)));
    v.bulk = (V(1.0) + mu) * v.modulus;
    v.mu_p = xsimd::select(dense, V(k.mu_plock - k.p_lock / k.K_1),
                           xsimd::select(crushing, mu_max - p_max / K2, V(0.0)));
    return v;
  }
  // hjc_flow_stress
  static V flow_stress(const HjcLaneConstants &k, const V &p, const V &D, const V &eps_dot)
  {
    const V compressive = V(k.A) * (V(1.0) - D) + V(k.B) * power(xsimd::max(p / V(k.f_c), V(0.0)), k.N);
    const V tensile = k.T > 0.0 ? V(k.A) * xsimd::max(V(1.0) - D + p / V(k.T), V(0.0)) : V(0.0);
    const V S = xsimd::select(p >= V(0.0), compressive, tensile);
    const V rate = V(1.0) + V(k.C) * xsimd::log(xsimd::max(eps_dot / V(k.eps_dot_0), V(1.0)));
    return xsimd::min(S * rate, V(k.S_max)) * V(k.f_c);
  }
  // hjc_failure_strain
  static V failure_strain(const HjcLaneConstants &k, const V &p)
  {
    const V x = xsimd::max((p + V(k.T)) / V(k.f_c), V(0.0));
    return xsimd::max(V(k.EFMIN), V(k.D_1) * power(x, k.D_2));
  }
  // unloading_energy: what unloading along p = K (mu - mu_p) gives back, per unit reference volume
  static V unloading_energy(const V &mu, const Volumetric &v)
  {
    const V a = V(1.0) + v.mu_p, b = V(1.0) + mu;
    return v.modulus * (xsimd::log(b / a) + a / b - V(1.0));
  }

  // hjc_update for the `width` points from column o on
  static void step(const HjcLaneConstants &k, double dt, HjcLanes &io, int o)
  {
    auto load = [o](const double *a) { return V::load_unaligned(a + o); };
    V L[9], s[9];
    for (int q = 0; q < 9; ++q) {
      L[q] = load(io.L[q]);
      s[q] = load(io.s[q]);
    }
    Mask scalar = M::any_not_finite(L);
    const V rho = load(io.rho), mu_max_old = load(io.mu_max), mu_p_old = load(io.mu_p);
    const V D = load(io.D), eps_p = load(io.eps_p), theta = load(io.theta);

    V Dm[9], Wm[9], d[9], trD;
    M::split_gradient(L, Dm, Wm, d, trD);
    const V eps_dot = xsimd::sqrt(V(2.0 / 3.0) * contract(d, d));
    const V rho_new = rho * xsimd::exp(-trD * V(dt));
    const V mu_old = rho / V(k.rho_0) - V(1.0), mu = rho_new / V(k.rho_0) - V(1.0);
    const V mu_max = xsimd::max(mu_max_old, mu);

    // pressure with the tensile cut-off -T (1 - D), and crushing's dissipation
    const Volumetric vol = pressure(k, mu, mu_max);
    const V p_new = xsimd::max(vol.p, V(-k.T) * (V(1.0) - D));
    const V dmu_p = xsimd::max(vol.mu_p - mu_p_old, V(0.0));
    const Volumetric before = pressure(k, mu_old, mu_max_old);
    const V work = V(0.5) * (before.p + vol.p) * (V(1.0) / (V(1.0) + mu_old) - V(1.0) / (V(1.0) + mu));
    const V stored = unloading_energy(mu, vol) - unloading_energy(mu_old, before);
    const V compaction_work =
        xsimd::select(dmu_p > V(0.0), xsimd::max(work - stored, V(0.0)) * (V(1.0) + mu), V(0.0));

    // deviator: exact spin, elastic trial, radial return at the new pressure and the old damage
    V s_trial[9];
    scalar = scalar | M::rotate(Wm, dt, s, s_trial);
    for (int q = 0; q < 9; ++q) s_trial[q] = s_trial[q] + V(2.0 * k.G * dt) * d[q];
    const V sigma_y = flow_stress(k, p_new, D, eps_dot);
    const V q_trial = xsimd::sqrt(V(1.5) * contract(s_trial, s_trial));
    const Mask plastic = q_trial > sigma_y;
    const V deps_p = xsimd::select(plastic, (q_trial - sigma_y) / V(3.0 * k.G), V(0.0));
    const V scale = xsimd::select(plastic, xsimd::select(q_trial > V(0.0), sigma_y / q_trial, V(0.0)), V(1.0));
    V s_new[9];
    for (int q = 0; q < 9; ++q) s_new[q] = scale * s_trial[q];

    const V plastic_work = sigma_y * deps_p;
    const V D_new = xsimd::min(D + (deps_p + dmu_p) / failure_strain(k, p_new), V(1.0));
    const V theta_new = theta + (plastic_work + compaction_work) / (rho_new * V(k.c_hat));
    scalar = scalar | M::any_not_finite(s_new) | ~xsimd::isfinite(p_new) | ~xsimd::isfinite(rho_new) |
             ~(rho_new > V(0.0)) | ~xsimd::isfinite(D_new) | ~xsimd::isfinite(theta_new);

    auto store = [o](double *a, const V &v) { v.store_unaligned(a + o); };
    for (int q = 0; q < 9; ++q) store(io.s[q], s_new[q]);
    store(io.rho, rho_new);
    store(io.mu_max, mu_max);
    store(io.mu_p, xsimd::max(mu_p_old, vol.mu_p));
    store(io.p, p_new);
    store(io.D, D_new);
    store(io.eps_p, eps_p + deps_p);
    store(io.theta, theta_new);
    store(io.sound_speed, xsimd::sqrt((vol.bulk + V(4.0 / 3.0 * k.G)) / rho_new));
    store(io.plastic_work, plastic_work);
    store(io.compaction_work, compaction_work);
    store(io.stored_energy, contract(s_new, s_new) / V(4.0 * k.G) + p_new * p_new / (V(2.0) * vol.bulk));
    store(io.equivalent_rate, eps_dot);
    store(io.scalar, xsimd::select(scalar, V(1.0), V(0.0)));
  }

  static void run(const HjcLaneConstants &k, double dt, HjcLanes &io)
  {
    static_assert(kHjcLanePoints % width == 0, "the lane points fill whole registers");
    for (int o = 0; o < kHjcLanePoints; o += width) step(k, dt, io, o);
  }
};

}    // namespace
}    // namespace crushable
