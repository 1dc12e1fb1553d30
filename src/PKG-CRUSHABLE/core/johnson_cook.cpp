#include "johnson_cook.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crushable {

MetalState initial_metal_state(const MetalParameters &p)
{
  MetalState st;
  st.theta = p.T_room;
  st.rho = p.rho_0;
  return st;
}

MieGruneisen mie_gruneisen_of(const MetalParameters &p) { return {p.rho_0, p.c_0, p.s, p.Gamma_0}; }

double homologous_temperature(const MetalParameters &p, double theta)
{
  // Below T_room the fit is not extended (no hardening by cooling): T* = 0. Above T_melt: T* = 1.
  const double t = (theta - p.T_room) / (p.T_melt - p.T_room);
  return std::clamp(t, 0.0, 1.0);
}

namespace {

// ln eps_dot* with eps_dot* = max(eps_dot / eps_dot_0, 1): the rate factors never drop below 1,
// so rates under the reference rate neither soften (C ln < 0) nor diverge (ln 0).
double log_rate(const MetalParameters &p, double eps_dot)
{
  return std::log(std::max(eps_dot / p.eps_dot_0, 1.0));
}

}    // namespace

double johnson_cook_flow_stress(const MetalParameters &p, double eps_p, double eps_dot, double theta)
{
  const double T = homologous_temperature(p, theta);
  if (T >= 1.0) return 0.0;    // melted: no strength
  // eps_p^n at eps_p = 0 is 0 for n > 0 (the schema requires n > 0); no derivative is taken, so the
  // infinite hardening slope of n < 1 at eps_p = 0 never enters.
  const double hardening = p.A + p.B * std::pow(std::max(eps_p, 0.0), p.n);
  const double rate = 1.0 + p.C * log_rate(p, eps_dot);
  const double thermal = 1.0 - std::pow(T, p.m);
  return hardening * rate * thermal;
}

double johnson_cook_fracture_strain(const MetalParameters &p, double triaxiality, double eps_dot,
                                    double theta)
{
  // D3 sigma* may be +-inf (sigma_eq = 0, see johnson_cook_update); exp is capped so that the
  // result stays finite; D2 = 0 or D3 = 0 drop the term instead of forming 0 * inf.
  double arg = (p.D3 == 0.0 || triaxiality == 0.0) ? 0.0 : p.D3 * triaxiality;
  arg = std::clamp(arg, -700.0, 700.0);
  const double f1 = p.D1 + (p.D2 == 0.0 ? 0.0 : p.D2 * std::exp(arg));
  const double f2 = 1.0 + p.D4 * log_rate(p, eps_dot);
  const double f3 = 1.0 + p.D5 * homologous_temperature(p, theta);
  return f1 * f2 * f3;
}

namespace {

double wave_speed(const MetalParameters &p, double bulk, double rho, bool failed)
{
  return failed ? bulk : std::sqrt(bulk * bulk + 4.0 * p.G / (3.0 * rho));
}

bool finite(const Mat3 &a) { return a.allFinite(); }

}    // namespace

MetalUpdate johnson_cook_update(const MetalParameters &p, const Mat3 &L, double dt, MetalState &st)
{
  const MieGruneisen eos = mie_gruneisen_of(p);
  const Mat3 I = Mat3::Identity();
  // Applied pressure: a failed material carries no tension.
  auto applied = [](double pressure, bool failed) { return failed ? std::max(pressure, 0.0) : pressure; };
  // The answer for a step that cannot be trusted: state untouched, its own stress returned.
  auto keep = [&](EosStatus why) {
    MetalUpdate u;
    u.reliable = false;
    u.eos = why;
    const EosResult now = mie_gruneisen(eos, st.rho, st.e);
    u.sigma = st.s;
    if (now.status == EosStatus::ok) {
      u.pressure = applied(now.pressure, st.failed);
      u.sigma -= u.pressure * I;
      u.sound_speed = wave_speed(p, now.sound_speed, st.rho, st.failed);
    }
    return u;
  };

  if (!(dt > 0.0) || !std::isfinite(dt) || !finite(L)) return keep(EosStatus::ok);
  const EosResult start = mie_gruneisen(eos, st.rho, st.e);
  if (start.status != EosStatus::ok) return keep(start.status);
  const double p_n = applied(start.pressure, st.failed);

  const Mat3 D = sym(L);
  const Mat3 W = skew(L);
  const Mat3 d = dev(D);
  const double eps_dot = effective_rate(d);    // total effective deviatoric rate sqrt(2/3 d:d)
  const double rho_new = st.rho * std::exp(-D.trace() * dt);

  // Deviatoric stress: Jaumann rate s_dot = 2G d + W s - s W. The spin part is integrated exactly
  // for constant W, s -> R s R^T with R = exp(W dt) (eq. 60 helper, exact for skew W), so that a
  // rigid rotation rotates s without changing its invariants; then the elastic trial 2G d dt and
  // the radial return onto sigma_y evaluated at the start-of-step eps_p, rate and temperature.
  Mat3 s_new = Mat3::Zero();
  double sigma_y = 0.0, deps_p = 0.0;
  if (!st.failed) {
    const Mat3 R = exponential_update(W, dt);
    const Mat3 s_trial = R * st.s * R.transpose() + 2.0 * p.G * dt * d;
    sigma_y = johnson_cook_flow_stress(p, st.eps_p, eps_dot, st.theta);
    const double q = von_mises(s_trial);
    if (q > sigma_y) {
      deps_p = (q - sigma_y) / (3.0 * p.G);
      s_new = (sigma_y / q) * s_trial;
    } else {
      s_new = s_trial;
    }
  }
  const double plastic_work = sigma_y * deps_p;    // per unit current volume

  // Internal energy from the full stress power, trapezoidal in time: the deviatoric power with the
  // mean of start and end deviators, the volumetric work -p_mean dv with the exact change of
  // specific volume dv of the density update. p_end = p(rho_new, 0) + Gamma_0 rho_0 e_end is linear
  // in e_end, so the implicit trapezoid is solved in closed form.
  const double v_n = 1.0 / st.rho, v_new = 1.0 / rho_new, dv = v_new - v_n;
  const double dev_work = 0.5 * (v_n + v_new) * dt * ddot(0.5 * (st.s + s_new), d);
  const EosResult cold = mie_gruneisen(eos, rho_new, 0.0);
  if (cold.status != EosStatus::ok) return keep(cold.status);
  const double K_e = p.Gamma_0 * p.rho_0;    // (dp/de) at constant rho
  const double denom = 1.0 + 0.5 * K_e * dv;
  if (!(denom > 0.0)) return keep(EosStatus::invalid_state);
  double e_new = (st.e + dev_work - 0.5 * (p_n + cold.pressure) * dv) / denom;
  double p_new = cold.pressure + K_e * e_new;
  if (st.failed && p_new < 0.0) {    // no tension: the applied end pressure is 0
    p_new = 0.0;
    e_new = st.e + dev_work - 0.5 * p_n * dv;
  }

  // Johnson-Cook damage, with the end-of-step pressure and von Mises stress in the triaxiality and
  // the same rate and temperature as the flow stress. sigma_eq = 0 with plastic flow happens only
  // when melted; sigma* is then -inf, 0 or +inf with the sign of -p (the limit of -p/sigma_eq).
  double D_new = st.D;
  bool failed_new = st.failed;
  if (deps_p > 0.0) {
    const double sigma_eq = von_mises(s_new);
    const double inf = std::numeric_limits<double>::infinity();
    const double triax = sigma_eq > 0.0 ? -p_new / sigma_eq : (p_new > 0.0 ? -inf : (p_new < 0.0 ? inf : 0.0));
    const double eps_f = std::max(johnson_cook_fracture_strain(p, triax, eps_dot, st.theta), kMinFractureStrain);
    D_new += deps_p / eps_f;
    if (p.fracture && D_new >= 1.0) {
      failed_new = true;
      s_new = Mat3::Zero();
      p_new = std::max(p_new, 0.0);
    }
  }

  // Adiabatic heating by the Taylor-Quinney fraction chi of the plastic work.
  const double theta_new = st.theta + p.chi * plastic_work / (rho_new * p.c_hat);

  const EosResult end = mie_gruneisen(eos, rho_new, e_new);
  if (end.status != EosStatus::ok) return keep(end.status);
  if (!finite(s_new) || !std::isfinite(e_new) || !std::isfinite(p_new) || !std::isfinite(theta_new) ||
      !std::isfinite(D_new) || !std::isfinite(rho_new))
    return keep(EosStatus::invalid_state);

  st.s = s_new;
  st.eps_p += deps_p;
  st.theta = theta_new;
  st.e = e_new;
  st.D = D_new;
  st.rho = rho_new;
  st.failed = failed_new;

  MetalUpdate out;
  out.reliable = true;
  out.pressure = p_new;
  out.sigma = s_new - p_new * I;
  out.sound_speed = wave_speed(p, end.sound_speed, rho_new, failed_new);
  out.plastic_work = plastic_work;
  out.equivalent_rate = eps_dot;
  out.eos = EosStatus::ok;
  return out;
}

}    // namespace crushable
