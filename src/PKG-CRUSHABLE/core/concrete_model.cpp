// Clayton's crushable-solid model: the constitutive update of Table 2. See concrete_model.h and
// doc/concrete.md; equation numbers are the paper's, N1..N9 the reading notes.
#include "concrete_model.h"

#include <algorithm>
#include <cmath>

namespace crushable {
namespace {

double macaulay(double x) { return x > 0.0 ? x : 0.0; }

// Elastic volumetric strain theta_E = tr E^E (5) of a purely volumetric F^E with det F^E = J^E,
// from c = (J^E)^(1/3): callers take one cube root for all they need of J^E (cube roots took about
// 15% of an elastic update).
// CHOICE C1: the pressure sees only the volumetric part of F^E (elastic shape changes are small,
// the paper's own assumption behind (58)).
double elastic_strain_of_cbrt(double c) { return 1.5 * (c * c - 1.0); }

bool compacted(const ConcreteParameters &m, double phi) { return phi >= m.phi_L * (1.0 - 1e-12); }

// Effective bulk modulus K of eq. (15) (free energy K theta_E^2), in the sign of N10: the
// compacted part is K1/2 - K2 theta/3 + K3 theta^2/4, so that -d(K theta^2)/d theta is the
// polynomial K1 x + K2 x^2 + K3 x^3 in the compression x = -theta_E.
double bulk_of_15(const ConcreteParameters &m, double th, double phi)
{
  const double f = phi / m.phi_L;
  return m.K_E * (1.0 - f) / 2.0 + (m.K_1 / 2.0 - m.K_2 * th * (1.0 / 3.0) + m.K_3 * th * th / 4.0) * f;
}

// d(K theta^2)/d phi at fixed theta, used in (23).
double dW_dphi(const ConcreteParameters &m, double th)
{
  return th * th * (-m.K_E / (2.0 * m.phi_L) +
                    (m.K_1 / 2.0 - m.K_2 * th * (1.0 / 3.0) + m.K_3 * th * th / 4.0) / m.phi_L);
}

// Hughes-Winget rotation (1 - W dt/2)^-1 (1 + W dt/2): an exact rotation, so that the W terms of
// (58) rotate the stress without changing its invariants (incremental objectivity).
Mat3 spin_rotation(const Mat3 &W, double dt)
{
  // Cayley transform of the skew A = W dt/2, closed form: I + 2 (A + A^2) / (1 + |a|^2), a = axial(A)
  const Mat3 A = 0.5 * dt * skew(W);
  const double a2 = A(2, 1) * A(2, 1) + A(0, 2) * A(0, 2) + A(1, 0) * A(1, 0);
  return Mat3::Identity() + (2.0 / (1.0 + a2)) * (A + A * A);
}

// Pressure (18) of the porous material, Cauchy pressure of a volumetric F^E (see concrete_pressure),
// from c = (J^E)^(1/3).
// N10 (doc/concrete.md): the fully dense part is K1 x + K2 x^2 + K3 x^3 in the compression
// x = -theta_E; as printed, -(K1 theta + K2 theta^2 + K3 theta^3), its K2 term changes sign and the
// curve leaves the Hugoniot fit (59) by 42% at 7.6 GPa instead of agreeing within 1.5% to 20 GPa.
double dense_pressure(const ConcreteParameters &m, double x)
{
  return m.K_1 * x + m.K_2 * x * x + m.K_3 * x * x * x;
}
double porous_pressure_of_cbrt(const ConcreteParameters &m, double c, double phi)
{
  const double x = -elastic_strain_of_cbrt(c);
  const double f = phi / m.phi_L;
  return (m.K_E * x * (1.0 - f) + dense_pressure(m, x) * f) / c;
}

double porous_pressure(const ConcreteParameters &m, double JE, double phi)
{
  return porous_pressure_of_cbrt(m, std::cbrt(JE), phi);
}

// Pressure (18) with, in closed form, its tangent bulk modulus K_t = -J^E dp/dJ^E and its
// derivative in phi at fixed J^E, from c = (J^E)^(1/3): p = p~(x, phi) / c with
// x = -(3/2)(c^2 - 1), dx/dJ = -1/c. One evaluation for all three, as the crush-curve iteration
// and the end of every update need them together.
struct Porous {
  double p, K_t, dp_dphi;
};
Porous porous_response_of_cbrt(const ConcreteParameters &m, double c, double phi)
{
  const double x = -elastic_strain_of_cbrt(c);
  const double f = phi / m.phi_L;
  const double dense = dense_pressure(m, x);
  const double p_tilde = m.K_E * x * (1.0 - f) + dense * f;
  const double dp_dx = m.K_E * (1.0 - f) + (m.K_1 + 2.0 * m.K_2 * x + 3.0 * m.K_3 * x * x) * f;
  const double inv_c = 1.0 / c;
  const double p = p_tilde * inv_c;
  return {p, dp_dx * c + p * (1.0 / 3.0), (dense - m.K_E * x) * inv_c / m.phi_L};
}

double porous_tangent(const ConcreteParameters &m, double JE, double phi)
{
  return porous_response_of_cbrt(m, std::cbrt(JE), phi).K_t;
}

// Fully compacted (N6): the cubic of ref. [7] in mu_bar (59). With phi = phi_L,
// mu_bar = (mu - phi_L)/(1 + phi_L) = 1/J^E - 1 exactly, since 1 + mu = (1 + phi)/J^E.
double compacted_pressure(const ConcreteParameters &m, double JE)
{
  const double mb = 1.0 / JE - 1.0;
  return m.K_1 * mb + m.K_2_hat * mb * mb + m.K_3 * mb * mb * mb;
}

// K_t = -J^E dp/dJ^E of compacted_pressure (dmu_bar/dJ = -1/J^2)
double compacted_tangent(const ConcreteParameters &m, double JE)
{
  const double mb = 1.0 / JE - 1.0;
  return (m.K_1 + 2.0 * m.K_2_hat * mb + 3.0 * m.K_3 * mb * mb) / JE;
}

// Pressure, tangent bulk modulus and theta_E of the state reached by a step, from J^E and its cube
// root c (they are what the end of every update needs).
struct Volumetric {
  double p, K_t, theta_E;
};
Volumetric volumetric_response(const ConcreteParameters &m, double JE, double c, double phi)
{
  if (compacted(m, phi)) return {compacted_pressure(m, JE), compacted_tangent(m, JE), elastic_strain_of_cbrt(c)};
  const Porous r = porous_response_of_cbrt(m, c, phi);
  return {r.p, r.K_t, elastic_strain_of_cbrt(c)};
}

// Porosity reached by a step whose trial elastic volume ratio is JE_trial = c_trial^3, on the crush
// curve (N2):
// solve p(J^E(phi), phi) = p_crush(phi) for phi in [phi_old, phi_L], where compaction moves volume
// from F^E into F^D: J^E(phi) = JE_trial (1 + phi) / (1 + phi_old), from (3) with F fixed.
// The porous curve (18) is used up to and including phi_L: the cubic of (59) takes over only once
// the material has locked (N6); the two differ by 0.2% there (doc/concrete.md).
// Solved in u = ((1 + phi) / (1 + phi_old))^(1/3), the factor by which compaction scales F^E: then
// (J^E)^(1/3) = c_trial u needs no cube root in the loop (the Newton steps' cube roots were most of
// those of a crushing step). `trial` is the response at phi_old, which the caller has (its pressure
// above the crush curve is why it calls). Returns phi, u and the pressure there.
struct Crushed {
  double phi, u, p;
};
Crushed crush_onto_curve(const ConcreteParameters &m, double c_trial, double phi_old, const Porous &trial)
{
  // g(u) = p - p_crush and dg/du = dg/dphi dphi/du, dphi/du = 3 (1 + phi_old) u^2, with
  // dg/dphi = -K_t/(1 + phi) + dp/dphi at fixed J^E - sigma_0/alpha_hat
  struct Residual {
    double g, dg, p;
  };
  const double crush_slope = m.sigma_0 / m.alpha_hat;    // dp_crush/dphi
  auto residual_of = [&](const Porous &r, double phi, double u) {
    const double dg_dphi = -r.K_t / (1.0 + phi) + r.dp_dphi - crush_slope;
    return Residual{r.p - (m.p_C + crush_slope * phi), dg_dphi * 3.0 * (1.0 + phi_old) * u * u, r.p};
  };
  auto residual = [&](double u) {
    const double phi = (1.0 + phi_old) * u * u * u - 1.0;
    return residual_of(porous_response_of_cbrt(m, c_trial * u, phi), phi, u);
  };
  Residual r = residual_of(trial, phi_old, 1.0);
  if (r.g <= 0.0) return {phi_old, 1.0, trial.p};
  // Newton from u = 1 (phi_old), kept inside the bracket [a, b] (g(a) > 0 > g(b)) by bisection.
  // Whether b = u_locked brackets the root is asked only when an iterate would leave [a, b]
  // (most steps compact a little and never ask): g(u_locked) >= 0 means the step locks.
  const double u_locked = cube_root_near_one((1.0 + m.phi_L) / (1.0 + phi_old));
  double a = 1.0, b = u_locked, u = a;
  bool b_brackets = false;
  for (int it = 0; it < 60; ++it) {
    double next = r.dg < 0.0 ? u - r.g / r.dg : b;
    if (!(next > a && next < b)) {
      if (!b_brackets) {
        if (residual(u_locked).g >= 0.0) {    // the step compacts the material fully: locked
          const double c = c_trial * u_locked;
          return {m.phi_L, u_locked, compacted_pressure(m, c * c * c)};
        }
        b_brackets = true;
      }
      next = 0.5 * (a + b);
    }
    u = next;
    r = residual(u);
    if (std::fabs(r.g) <= 1e-12 * m.p_L || b - a <= 4e-16) break;
    if (r.g > 0.0) {
      a = u;
    } else {
      b = u;
      b_brackets = true;
    }
  }
  const double phi_u = (1.0 + phi_old) * u * u * u - 1.0;
  const double phi = std::clamp(phi_u, phi_old, m.phi_L);    // against round-off
  if (phi == phi_u && !compacted(m, phi)) return {phi, u, r.p};
  const double c = c_trial * u;
  return {phi, u, compacted(m, phi) ? compacted_pressure(m, c * c * c) : porous_pressure_of_cbrt(m, c, phi)};
}

}    // namespace

double concrete_pressure(const ConcreteParameters &m, double JE, double phi)
{
  if (compacted(m, phi)) return compacted_pressure(m, JE);    // N6
  // (18): intermediate-frame pressure p~; the Cauchy pressure of a volumetric F^E = J^(1/3) 1 is
  // p = p~ J^(2/3) / J = p~ J^(-1/3) (paper after (19): -3p = tr(J^-1 F^E S F^ET)).
  return porous_pressure(m, JE, phi);
}

double concrete_tangent_bulk(const ConcreteParameters &m, double JE, double phi)
{
  // K_t = -J^E dp/dJ^E of concrete_pressure, differentiated in closed form
  return compacted(m, phi) ? compacted_tangent(m, JE) : porous_tangent(m, JE, phi);
}

double crush_curve_pressure(const ConcreteParameters &m, double phi)
{
  return m.p_C + m.sigma_0 * phi / m.alpha_hat;
}

double hjc_flow_stress(const ConcreteParameters &m, double p, double D, double eps_dot)
{
  const double P = p / m.sigma_0;
  double S;
  if (P >= 0.0) {
    S = m.A * (1.0 - D) + m.B * std::pow(P, m.N);    // (20)
  } else if (P > -m.T_bar) {
    S = m.A * (1.0 - D) * (1.0 + P / m.T_bar);       // CHOICE C2 (N7): linear to zero at -T_bar
  } else {
    S = 0.0;
  }
  // CHOICE C3 (N7): the rate factor never softens, 1 + C ln(max(eps_dot/eps_dot_0, 1))
  const double rate = 1.0 + m.C * std::log(std::max(eps_dot / m.eps_dot_0, 1.0));
  return std::min(S * rate, m.S_max) * m.sigma_0;    // S_max cap of ref. [7] (N7)
}

double fragment_dimension(const ConcreteParameters &m, double D, double rho, double eps_dot)
{
  if (D <= m.D_T || eps_dot <= 0.0) return 0.0;
  return std::sqrt(8.0 * m.K_C * m.K_C * m.omega_C * (D - m.D_T) / (m.K_E * rho * eps_dot * eps_dot));
}

double concrete_density(const ConcreteParameters &m, const ConcreteState &st)
{
  return m.rho_0 * (1.0 + st.phi) / st.FE.determinant();
}

ConcreteUpdate concrete_update(const ConcreteParameters &m, const Mat3 &L, double dt, double t,
                               ConcreteState &st)
{
  ConcreteUpdate out;
  // N8: damage past 0.95 in the previous cycle becomes failure in this one
  if (!st.failed && st.D > kFailureDamage) {
    st.D = 1.0;
    st.failed = true;
    st.s.setZero();
  }
  const Mat3 Drate = sym(L), W = skew(L);
  const Mat3 Ddev = dev(Drate);
  const double eps_dot = effective_rate(Ddev);    // rate of eq. (20)
  out.equivalent_rate = eps_dot;
  const double D_old = st.D, phi_old = st.phi, p_old = st.p;

  // ---- volumetric: trial F^E carries the whole step; compaction on the crush curve (21), N2 ----
  // J^E from det(A B) = det A det B: the trial F^E itself is never needed, only its volume ratio,
  // and the two determinants do not wait on each other (the product was on the update's critical path)
  const Mat3 expL = exponential_update(L, dt);
  const double JE_old = st.FE.determinant();
  const double JE_trial = expL.determinant() * JE_old;
  double phi = phi_old;
  const double c_trial = cube_root_near_one(JE_trial);
  double p_trial, vol_factor = 1.0;    // vol_factor: compaction's scaling of F^E
  if (compacted(m, phi_old)) {
    p_trial = compacted_pressure(m, JE_trial);
  } else {
    const Porous trial = porous_response_of_cbrt(m, c_trial, phi_old);
    p_trial = trial.p;
    if (p_trial > crush_curve_pressure(m, phi_old)) {
      const Crushed crushed = crush_onto_curve(m, c_trial, phi_old, trial);
      phi = crushed.phi;
      vol_factor = crushed.u;
      p_trial = crushed.p;
    }
  }
  const double p_new = st.failed ? std::max(p_trial, 0.0) : p_trial;

  // ---- deviatoric: rate form (58) with the damaged shear modulus, radial return onto (20) ----
  const double G_D = m.G * (1.0 - D_old);
  const Mat3 R = spin_rotation(W, dt);
  Mat3 s = R * st.s * R.transpose() + 2.0 * G_D * dt * Ddev;
  double dlambda = 0.0;
  Mat3 flow = Mat3::Zero();    // plastic flow direction, d(sigma_eq)/d(sigma)
  const double q = von_mises(s);
  // below min(A (1 - D), S_max) sigma_0 (20) cannot yield under compression (the B term and the
  // rate factor only raise the flow stress): such steps skip its pow and log
  const bool below_floor = !st.failed && p_new >= 0.0 && q <= std::min(m.A * (1.0 - D_old), m.S_max) * m.sigma_0;
  const double Y = st.failed ? 0.0 : (below_floor ? q : hjc_flow_stress(m, p_new, D_old, eps_dot));
  if (q > Y && q > 0.0) {
    flow = (1.5 / q) * s;
    dlambda = G_D > 0.0 ? (q - Y) / (3.0 * G_D) : 0.0;
    s *= Y / q;
    out.plastic_work = Y * dlambda;    // (25): sigma_hat : L_hat^D dt = sigma_eq d lambda
  }

  // ---- damage (21), N3: plastic term with the confinement bracket, tensile term in tension ----
  // C7: with tension_peak_only the tensile term counts only tension beyond the deepest reached so
  // far, so that ringing behind a wave front (p going up and down in tension) does not ratchet D up;
  // under monotonic tension both forms give D = -p / (T_bar sigma_0).
  double dD = 0.0;
  if (!st.failed) {
    dD = m.kappa_hat * dlambda * macaulay(1.0 - m.pi_D * p_new / m.sigma_0);
    if (p_new < 0.0) {
      const double p_ref = m.tension_peak_only ? st.p_peak_tension : std::min(p_old, 0.0);
      const double tension_growth = macaulay(p_ref - p_new) / m.sigma_0;
      dD += m.T_bar > 0.0 ? tension_growth / m.T_bar : (tension_growth > 0.0 ? 1.0 : 0.0);
    }
  }
  const double D_new = std::min(1.0, D_old + dD);
  // last term of (58): the deviator scales with 1 - D
  s *= D_old < 1.0 ? (1.0 - D_new) / (1.0 - D_old) : 0.0;
  if (D_new >= 1.0) {
    st.failed = true;    // failed material: no deviatoric stress, no tension (N8)
    s.setZero();
  }

  // ---- elastic deformation gradient (60): L^E = L - L^D, L^D from (4) with null plastic spin ----
  // an elastic step (no flow) has L^E = L: its exponential is the trial's, and without compaction
  // its J^E the trial's, bit for bit (cube roots and exponentials were a fifth of an update)
  const double lambda_rate = dlambda / dt;
  // J^E as the product of determinants again, so that a step without flow has J^E = JE_trial u^3
  // and the cube root c_trial u exactly, with no root to take
  const bool flows = dlambda > 0.0;
  const Mat3 expLE = flows ? exponential_update(L - lambda_rate * flow, dt) : expL;
  st.FE = expLE * st.FE * vol_factor;
  const double u3 = vol_factor * vol_factor * vol_factor;
  const double JE = (flows ? expLE.determinant() * JE_old : JE_trial) * u3;
  // with flow, the trial's cube root scaled by compaction's factor is within about |L dt|^3 of
  // J^E's (the flow is deviatoric, and (60) keeps det exp to that order)
  const Volumetric vol =
      volumetric_response(m, JE, flows ? cube_root_from(JE, c_trial * vol_factor) : c_trial * vol_factor, phi);
  st.phi = phi;
  st.D = D_new;
  st.lambda += dlambda;
  st.s = s;
  st.p = vol.p;
  st.p_peak_tension = std::min(st.p_peak_tension, p_new);
  if (st.failed) st.p = std::max(st.p, 0.0);

  // ---- energies and adiabatic temperature (13) with the dissipations (23), (25), (26) ----
  const Mat3 EE = 0.5 * (st.FE.transpose() * st.FE - Mat3::Identity());
  const Mat3 EEdev = dev(EE);
  const double shear_energy = m.G * ddot(EEdev, EEdev);    // G E^E_hat : E^E_hat, in (22)
  const double crack_energy = m.K_C * m.K_C * m.omega_C / (2.0 * m.K_E);    // (16), per unit dD
  const double dD_frag = macaulay(D_new - std::max(D_old, m.D_T));          // part past D_T
  const double inv_JE = 1.0 / JE;    // per unit volume of the current configuration
  out.damage_heat = (shear_energy * (D_new - D_old) + crack_energy * (D_new - D_old - dD_frag)) * inv_JE;
  out.fracture_energy = crack_energy * dD_frag * inv_JE;    // (28): goes to fragment expansion, not heat
  const double th = vol.theta_E;
  const double W_el = bulk_of_15(m, th, phi) * th * th + (1.0 - D_new) * shear_energy;
  const double W_all = W_el - crack_energy * D_new;    // (14) with Gamma of (16)
  if (phi > phi_old) {
    // (24) with (23): (p/(1+phi) - rho dpsi/dphi) dphi, rho0 psi read as the mechanical W/(1+phi)
    const double rho_dpsi = (dW_dphi(m, th) - W_all / (1.0 + phi)) * inv_JE;
    out.compaction_work = (st.p / (1.0 + phi) - rho_dpsi) * (phi - phi_old);
  }
  out.stored_energy = W_el * inv_JE;
  const double rho = m.rho_0 * (1.0 + phi) * inv_JE;
  st.theta += (out.plastic_work + out.damage_heat + out.compaction_work) / (rho * m.c_hat);

  // ---- fragmentation bookkeeping (Table 2, N8) ----
  if (D_new > m.D_T) {
    if (st.t_F < 0.0) st.t_F = t;
    st.eps_frag += dt * std::sqrt(ddot(Drate, Drate));
    st.eps_dot_frag = st.eps_frag / (t + dt - st.t_F);
    st.b = fragment_dimension(m, D_new, rho, st.eps_dot_frag);
  }

  out.sigma = s - st.p * Mat3::Identity();
  const double K_t = std::max(vol.K_t, m.K_E);
  out.sound_speed = std::sqrt((K_t + 4.0 / 3.0 * m.G * (1.0 - D_new)) / rho);
  out.reliable = JE > 0.0 && std::isfinite(st.p) && std::isfinite(st.theta) && out.sigma.allFinite();
  return out;
}

}    // namespace crushable
