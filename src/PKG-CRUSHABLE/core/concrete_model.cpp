// Clayton's crushable-solid model: the constitutive update of Table 2. See concrete_model.h and
// doc/concrete.md; equation numbers are the paper's, N1..N11 the readings of doc/paper_notes.md.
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
// N10 (doc/paper_notes.md): the fully dense part is K1 x + K2 x^2 + K3 x^3 in the compression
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
// the material has locked (N6); the two differ by 0.2% there (N10, doc/paper_notes.md).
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

// Pressure and tangent bulk modulus at the elastic volume ratio c^3, porous or compacted.
Porous response_at(const ConcreteParameters &m, double c, double phi)
{
  if (!compacted(m, phi)) return porous_response_of_cbrt(m, c, phi);
  const double JE = c * c * c;
  return {compacted_pressure(m, JE), compacted_tangent(m, JE), 0.0};
}

// damage crack_band: compression first closes open cracks, reversibly and at no pressure (the crack
// faces meet before the matrix is compressed again). Returns the factor by which closing scales F^E.
double close_cracks(const ConcreteParameters &m, double c_trial, double phi, ConcreteState &st)
{
  const Porous r = response_at(m, c_trial, phi);
  if (!(r.p > 0.0)) return 1.0;
  const double closed = std::min(st.crack_strain, r.p / std::max(r.K_t, m.K_E));
  st.crack_strain -= closed;
  return std::exp(closed / 3.0);
}

// damage crack_band: the tensile cut-off t <= T_dyn (1 - D), with t the largest principal stress
// (tension_cutoff principal) or the mean tension -p (tension_cutoff mean, HJC's), and crack-band
// softening. T_dyn = T DIF(rate), with the rate a loading-history one: the mean largest principal
// stretch rate since this tension began (the instantaneous rate falls to zero at each pulse's peak),
// fixed once the point cracks. Beyond the cut-off a crack opens, as the inelastic strain de n (x) n
// normal to the principal direction n (principal) or the dilatation de (mean), put into F^D, and
// D grows by dD = T_dyn h / (2 G_F) per unit crack strain, so that the work T_dyn (1 - D) de of one
// band of width h totals G_F / h per unit volume: G_F per unit crack area (crack band, Bazant & Oh
// 1983).
struct Crack {
  double scale = 1.0;          // factor by which the crack's dilatation scales F^E
  double p = 0.0;              // pressure after the cut-off
  Mat3 s = Mat3::Zero();       // deviator after the cut-off
  Mat3 shear = Mat3::Zero();   // deviatoric part of the crack strain of the step (principal)
  double dD = 0.0;             // damage of the opened crack
  double work = 0.0;           // its work per unit current volume
};
// Whether the largest eigenvalue of the symmetric S is at most x: x 1 - S positive semidefinite,
// all its principal minors >= 0. Cheaper than an eigen-solve, and most steps need no more.
bool largest_eigenvalue_at_most(const Mat3 &S, double x)
{
  const Mat3 A = x * Mat3::Identity() - S;
  return A(0, 0) >= 0.0 && A(1, 1) >= 0.0 && A(2, 2) >= 0.0 && A(0, 0) * A(1, 1) - A(0, 1) * A(0, 1) >= 0.0 &&
         A(0, 0) * A(2, 2) - A(0, 2) * A(0, 2) >= 0.0 && A(1, 1) * A(2, 2) - A(1, 2) * A(1, 2) >= 0.0 &&
         A.determinant() >= 0.0;
}

// T_dyn = T DIF(rate) of damage crack_band, with the rate a loading-history one: the mean largest
// principal stretch rate since this tension began (the instantaneous rate falls to zero at each
// pulse's peak); out of tension the history restarts. Once the point has cracked, the strength is
// the one of the loading rate at which cracking began: within the band the rate then localises
// (v / h), and a strength following it would harden the crack that formed and push the cracking
// into its neighbours. Meaningless out of tension before the point has cracked.
double dynamic_tensile_strength(const ConcreteParameters &m, const Mat3 &Drate, double dt, bool tension,
                                ConcreteState &st)
{
  if (!tension) {
    st.tension_strain = 0.0;
    st.tension_time = 0.0;
    return st.crack_strength;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> rate;
  rate.computeDirect(Drate, Eigen::EigenvaluesOnly);
  st.tension_strain += std::max(rate.eigenvalues()(2), 0.0) * dt;
  st.tension_time += dt;
  return st.crack_strength > 0.0 ? st.crack_strength
                                 : m.T_bar * m.sigma_0 * tensile_dif(m, st.tension_strain / st.tension_time);
}

Crack open_crack(const ConcreteParameters &m, const Mat3 &Drate, double dt, double p_trial, const Mat3 &s_trial,
                 double G_D, double c, double phi, double D_old, const PointExtent &extent, ConcreteState &st)
{
  Crack out;
  out.p = p_trial;
  out.s = s_trial;
  const bool principal = m.tension_cutoff == TensionCutoff::principal;
  const Mat3 sigma = s_trial - p_trial * Mat3::Identity();
  const bool in_tension = principal ? !largest_eigenvalue_at_most(sigma, 0.0) : p_trial < 0.0;
  const double T_dyn = dynamic_tensile_strength(m, Drate, dt, in_tension, st);
  if (!in_tension) return out;
  const double T_cut = T_dyn * (1.0 - D_old);
  if (principal ? largest_eigenvalue_at_most(sigma, T_cut) : !(-p_trial > T_cut)) return out;
  // the point cracks: the tension t and the crack normal n
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(principal ? sigma : Drate);
  const double tension = principal ? eig.eigenvalues()(2) : -p_trial;
  if (!(tension > T_cut)) return out;    // round-off of the test above
  const Eigen::Vector3d n = eig.eigenvectors().col(2);
  if (!(st.crack_strength > 0.0)) {
    st.crack_strength = T_dyn;
    st.crack_width = extent.width(n);
  }
  // t - M de = T_dyn (1 - D_old - g de), linearised in de, with M the modulus of t against de:
  // the uniaxial-strain modulus for a crack normal to n, the bulk modulus for a dilatation
  const double K = std::max(response_at(m, c, phi).K_t, m.K_E);
  const double M = principal ? K + 4.0 / 3.0 * G_D : K;
  const double g = st.crack_width > 0.0 ? T_dyn * st.crack_width / (2.0 * m.G_F) : 0.0;
  const double a = T_dyn * g / M;
  double de = 0.0, dD = 0.0;
  if (g > 0.0 && a < 1.0) {
    de = (tension - T_cut) / (M * (1.0 - a));
    dD = g * de;
  }
  // a >= 1: the band is wider than G_F allows (it would snap back); no width: a point without
  // size; both fail at once, as does a band that softens to D = 1 within the step
  if (!(g > 0.0 && a < 1.0) || D_old + dD >= 1.0) {
    dD = 1.0 - D_old;
    de = tension / M;
  }
  out.scale = std::exp(-de / 3.0);
  out.p = response_at(m, c * out.scale, phi).p;
  if (principal) {
    out.shear = de * dev(n * n.transpose());
    out.s = s_trial - 2.0 * G_D * out.shear;
  }
  out.dD = dD;
  out.work = 0.5 * (T_cut + T_dyn * (1.0 - D_old - dD)) * de;    // trapezoid along the softening branch
  st.crack_strain += de;
  return out;
}

// cracks oriented: the crack frame (columns n_1, n_2, n_3) and each crack's shear retention
// r_i = 1 - d_i (1 for a direction without a crack).
// n_2 is fixed when the second crack opens; until then any unit vector normal to n_1 completes the
// frame (with one crack, the shear factors of the two in-plane axes are the same).
bool has_crack_frame(const ConcreteState &st) { return st.crack_normal1.squaredNorm() > 0.0; }
bool has_second_crack(const ConcreteState &st) { return st.crack_normal2.squaredNorm() > 0.0; }
Mat3 crack_frame(const ConcreteState &st)
{
  Mat3 Q;
  const Vec3 &n1 = st.crack_normal1;
  Q.col(0) = n1;
  if (has_second_crack(st)) {
    Q.col(1) = st.crack_normal2;
  } else {
    const Vec3 other = std::fabs(n1.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    Q.col(1) = (other - other.dot(n1) * n1).normalized();
  }
  Q.col(2) = n1.cross(Q.col(1));
  return Q;
}

// The direction of the largest principal stress in the plane normal to n (the next crack's normal)
// and that stress.
std::pair<Vec3, double> largest_in_plane(const Mat3 &sigma, const Vec3 &n)
{
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(P * sigma * P);
  // P sigma P has n as an eigenvector (eigenvalue 0); of the other two, the larger
  int best = -1;
  for (int k = 2; k >= 0; --k) {
    if (std::fabs(eig.eigenvectors().col(k).dot(n)) > 0.5) continue;
    if (best < 0 || eig.eigenvalues()(k) > eig.eigenvalues()(best)) best = k;
  }
  const Vec3 v = eig.eigenvectors().col(best);
  return {(v - v.dot(n) * n).normalized(), eig.eigenvalues()(best)};
}
// Scales the shear components of s on the crack planes, in the frame Q: component (a, b), a != b,
// by factor_a factor_b (a crack's plane carries shear in proportion to 1 - d, as eq. (58) scales the
// whole deviator by 1 - D). Diagonal components are the cut-off's; s stays deviatoric.
void scale_crack_shear(Mat3 &s, const Mat3 &Q, const std::array<double, 3> &factor)
{
  Mat3 f = Q.transpose() * s * Q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b) f(a, b) *= factor[a] * factor[b];
  s = Q * f * Q.transpose();
}

// friction hjc: the cracks closed (no opening) with compression across them at the step's
// start. Their faces are pressed together and stick: the shear across their planes grows elastically.
std::array<bool, 3> pressed_closed_cracks(const Mat3 &sigma, const ConcreteState &st)
{
  std::array<bool, 3> out{false, false, false};
  const Mat3 Q = crack_frame(st);
  for (int i = 0; i < 3; ++i)
    out[i] = st.crack_damage[i] > 0.0 && !(st.crack_opening[i] > 0.0) && Q.col(i).dot(sigma * Q.col(i)) < 0.0;
  return out;
}

// friction hjc: the shear traction across a closed crack's plane, |(s n)_t|, is at most
// (1 - d) tau(D) + d tau(1): its intact ligament (area fraction 1 - d) holds HJC's shear strength
// tau(D) = (20)/sqrt(3), its crack faces slide on that of fully damaged concrete, B P*^N (the
// strength HJC leaves comminuted concrete: friction that grows with the pressure). The shear above
// it slips; the slip strain, deviatoric, is returned (its work heats, as plastic flow's does).
Mat3 slip_on_closed_cracks(const ConcreteParameters &m, double p, double D, double eps_dot, double G_D, const Mat3 &Q,
                           const std::array<bool, 3> &sticking, const ConcreteState &st, Mat3 &s)
{
  const double tau_intact = hjc_flow_stress(m, p, D, eps_dot) / std::sqrt(3.0);
  const double tau_rubble = hjc_flow_stress(m, p, 1.0, eps_dot) / std::sqrt(3.0);
  Mat3 f = Q.transpose() * s * Q;
  const Mat3 f_stuck = f;
  for (int i = 0; i < 3; ++i) {
    if (!sticking[i]) continue;
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double tau = std::hypot(f(i, j), f(i, k));
    const double cap = (1.0 - st.crack_damage[i]) * tau_intact + st.crack_damage[i] * tau_rubble;
    if (!(tau > cap)) continue;
    const double r = cap / tau;
    f(i, j) = f(j, i) = r * f(i, j);
    f(i, k) = f(k, i) = r * f(i, k);
  }
  if (f == f_stuck) return Mat3::Zero();
  s = Q * f * Q.transpose();
  return G_D > 0.0 ? Mat3(Q * (f_stuck - f) * Q.transpose() / (2.0 * G_D)) : Mat3::Zero();
}

// cracks oriented: the tensile cut-off and crack-band softening of open_crack, per crack. The first
// crack opens normal to the largest principal stress when it passes T_dyn (1 - D); the frame of the
// principal directions then stays in the material (fixed orthogonal cracks, as in smeared fixed-crack
// models, Rots 1988). Each direction i carries its own damage d_i: the normal stress across it is
// cut off at T_dyn (1 - D) (1 - d_i), d_i grows by T_dyn h_i / (2 G_F) per unit opening strain (G_F per
// unit area of that crack), and a crack under compression closes first, reversibly. A crack does not
// raise D: concrete between cracks is intact (D is the plastic part's), so a point split by one crack
// still carries stress along its plane and compression across it.
Crack open_oriented_cracks(const ConcreteParameters &m, const Mat3 &Drate, double dt, double p_trial,
                           const Mat3 &s_trial, double G_D, double c, double phi, double D_old,
                           const PointExtent &extent, ConcreteState &st)
{
  Crack out;
  out.p = p_trial;
  out.s = s_trial;
  Mat3 sigma = s_trial - p_trial * Mat3::Identity();
  const bool tension = !largest_eigenvalue_at_most(sigma, 0.0);
  const double T_dyn = dynamic_tensile_strength(m, Drate, dt, tension, st);
  if (!tension && (!has_crack_frame(st) || st.crack_strain <= 0.0)) return out;    // nothing to open or close
  const double T_intact = T_dyn * (1.0 - D_old);    // the cut-off of a direction without a crack
  if (!has_crack_frame(st)) {
    if (largest_eigenvalue_at_most(sigma, T_intact)) return out;
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(sigma);
    if (!(eig.eigenvalues()(2) > T_intact)) return out;    // round-off of the test above
    st.crack_normal1 = eig.eigenvectors().col(2);
    st.crack_strength = T_dyn;
  }
  Mat3 Q = crack_frame(st);
  const double K = std::max(response_at(m, c, phi).K_t, m.K_E);
  const double M = K + 4.0 / 3.0 * G_D;    // uniaxial-strain modulus: a crack opens normal to n
  double scale = 1.0;
  for (int i = 0; i < 3; ++i) {
    // the second crack opens normal to the largest principal stress in the first one's plane
    if (i == 1 && !has_second_crack(st)) {
      const auto [n2, t2] = largest_in_plane(sigma, st.crack_normal1);
      if (!(t2 > T_intact)) break;    // no second crack, hence no third
      st.crack_normal2 = n2;
      Q = crack_frame(st);
    }
    const Vec3 n = Q.col(i);
    const double t = n.dot(sigma * n);
    double &e = st.crack_opening[i], &d = st.crack_damage[i];
    double de = 0.0, dd = 0.0, work = 0.0;
    if (e > 0.0 && t < 0.0) {
      de = -std::min(e, -t / M);    // compression closes the crack first, at no traction
    } else {
      const double T_cut = T_intact * (1.0 - d);
      if (!(t > T_cut)) continue;
      if (!(st.crack_widths[i] > 0.0)) st.crack_widths[i] = extent.width(n);
      const double g = st.crack_widths[i] > 0.0 ? T_dyn * st.crack_widths[i] / (2.0 * m.G_F) : 0.0;
      const double a = T_intact * g / M;
      if (g > 0.0 && a < 1.0) {
        de = (t - T_cut) / (M * (1.0 - a));
        dd = g * de;
      }
      if (!(g > 0.0 && a < 1.0) || d + dd >= 1.0) {    // snap-back, no size, or softened through
        dd = 1.0 - d;
        de = t / M;
      }
      work = 0.5 * (T_cut + T_intact * (1.0 - d - dd)) * de;
    }
    e = std::max(e + de, 0.0);
    d += dd;
    scale *= std::exp(-de / 3.0);
    const Mat3 shear = de * dev(n * n.transpose());
    out.s -= 2.0 * G_D * shear;
    out.shear += shear;
    out.work += work;
    out.p = response_at(m, c * scale, phi).p;
    sigma = out.s - out.p * Mat3::Identity();
  }
  st.crack_strain = st.crack_opening[0] + st.crack_opening[1] + st.crack_opening[2];
  out.scale = scale;
  return out;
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
  } else if (m.damage_law == DamageLaw::crack_band) {
    S = m.A * (1.0 - D);    // crack_band: tension is its cut-off's, the cohesion A (1 - D) limits shear
  } else if (P > -m.T_bar) {
    S = m.A * (1.0 - D) * (1.0 + P / m.T_bar);       // CHOICE C2 (N7): linear to zero at -T_bar
  } else {
    S = 0.0;
  }
  // CHOICE C3 (N7): the rate factor never softens, 1 + C ln(max(eps_dot/eps_dot_0, 1))
  const double rate = 1.0 + m.C * std::log(std::max(eps_dot / m.eps_dot_0, 1.0));
  return std::min(S * rate, m.S_max) * m.sigma_0;    // S_max cap of ref. [7] (N7)
}

double tensile_dif(const ConcreteParameters &m, double rate)
{
  // Malvar & Ross (1998): (rate/rate_s)^delta up to rate_t, beta (rate/rate_s)^(1/3) beyond, with
  // delta = 1/(1 + 8 f'_c/f'_co) and beta from continuity at rate_t (= 10^(6 delta - 2) for their
  // rate_s = 1e-6 /s and rate_t = 1 /s); f'_c is the static compressive strength sigma_0.
  const double delta = 1.0 / (1.0 + 8.0 * m.sigma_0 / m.dif_f_c0);
  const double r = std::min(rate, m.dif_rate_max);
  if (!(r > m.dif_rate_s)) return 1.0;
  if (r <= m.dif_rate_t) return std::pow(r / m.dif_rate_s, delta);
  const double beta = std::pow(m.dif_rate_t / m.dif_rate_s, delta - 1.0 / 3.0);
  return beta * std::cbrt(r / m.dif_rate_s);
}

double hjc_failure_strain(const ConcreteParameters &m, double p)
{
  const double x = p / m.sigma_0 + m.T_bar;    // P* + T*
  return std::max(m.EFMIN, x > 0.0 ? m.D_1 * std::pow(x, m.D_2) : 0.0);
}

double fragment_dimension(const ConcreteParameters &m, double D, double rho, double eps_dot)
{
  if (D <= m.D_T || eps_dot <= 0.0) return 0.0;
  return std::sqrt(8.0 * m.K_C * m.K_C * m.omega_C * (D - m.D_T) / (m.K_E * rho * eps_dot * eps_dot));
}

double concrete_density(const ConcreteParameters &m, const ConcreteState &st)
{
  return m.rho_0 * (1.0 + st.phi) / (st.FE.determinant() * std::exp(st.crack_strain));
}

ConcreteUpdate concrete_update(const ConcreteParameters &m, const Mat3 &L, double dt, double t,
                               ConcreteState &st, const PointExtent &extent)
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
  const bool crack_band = m.damage_law == DamageLaw::crack_band;
  const bool oriented = crack_band && m.cracks == CrackDamage::oriented;
  double p_trial, vol_factor = 1.0;    // vol_factor: compaction's (and the cracks') scaling of F^E
  // isotropic cracks close on the pressure here; oriented ones on their normal stress (below), and
  // like isotropic ones once the point has failed (rubble has no crack planes left)
  if (crack_band && (!oriented || st.failed) && st.crack_strain > 0.0) {
    const double open = st.crack_strain;
    vol_factor = close_cracks(m, c_trial, phi_old, st);
    if (oriented)
      for (double &e : st.crack_opening) e *= st.crack_strain / open;
  }
  const double c_eff = c_trial * vol_factor;
  if (compacted(m, phi_old)) {
    p_trial = compacted_pressure(m, vol_factor == 1.0 ? JE_trial : c_eff * c_eff * c_eff);
  } else {
    const Porous trial = porous_response_of_cbrt(m, c_eff, phi_old);
    p_trial = trial.p;
    if (p_trial > crush_curve_pressure(m, phi_old)) {
      const Crushed crushed = crush_onto_curve(m, c_eff, phi_old, trial);
      phi = crushed.phi;
      vol_factor *= crushed.u;
      p_trial = crushed.p;
    }
  }
  // ---- deviatoric trial: rate form (58) with the damaged shear modulus ----
  // friction hjc: a failed point is rubble that, pressed, resists shear with the intact modulus up to
  // (20) at D = 1, B P*^N: HJC's strength of fully damaged concrete (Holmquist et al. 1993 keep it;
  // the paper's failure rule, N8, drops it)
  const bool rubble = st.failed && m.friction == Friction::hjc;
  const double G_D = rubble ? m.G : m.G * (1.0 - D_old);
  const Mat3 R = spin_rotation(W, dt);
  Mat3 s_increment = 2.0 * G_D * dt * Ddev;
  // cracks oriented: the frame turns with the material; a crack's plane takes shear at G_D (1 - d)
  const bool cracked = oriented && has_crack_frame(st);
  std::array<double, 3> retention_old{1.0, 1.0, 1.0};
  std::array<bool, 3> sticking{false, false, false};    // friction hjc: closed and pressed
  if (cracked) {
    st.crack_normal1 = R * st.crack_normal1;
    st.crack_normal2 = R * st.crack_normal2;
    for (int i = 0; i < 3; ++i) retention_old[i] = 1.0 - st.crack_damage[i];
    if (m.friction != Friction::none) sticking = pressed_closed_cracks(R * st.s * R.transpose() - p_old * Mat3::Identity(), st);
    for (int i = 0; i < 3; ++i)
      if (sticking[i]) retention_old[i] = 1.0;    // its faces stick until friction gives (below)
    scale_crack_shear(s_increment, crack_frame(st), retention_old);
  }
  Mat3 s = R * st.s * R.transpose() + s_increment;

  // ---- damage crack_band: the tensile cut-off on the principal stress opens cracks ----
  Crack crack;
  if (crack_band && !st.failed) {
    crack = oriented ? open_oriented_cracks(m, Drate, dt, p_trial, s, G_D, c_trial * vol_factor, phi, D_old, extent, st)
                     : open_crack(m, Drate, dt, p_trial, s, G_D, c_trial * vol_factor, phi, D_old, extent, st);
    vol_factor *= crack.scale;
    p_trial = crack.p;
    s = crack.s;
  }
  // cracks oriented: the shear the cracks' planes can no longer carry, as (58) scales the deviator
  bool all_cracks_through = false;
  double slip_work = 0.0;    // friction hjc: the friction's work on the closed cracks
  if (oriented && has_crack_frame(st) && !st.failed) {
    std::array<double, 3> ratio;
    all_cracks_through = true;
    for (int i = 0; i < 3; ++i) {
      const double r_new = 1.0 - st.crack_damage[i];
      ratio[i] = retention_old[i] > 0.0 ? r_new / retention_old[i] : 0.0;
      // a sticking crack that opened in this step loses its friction: back to 1 - d
      if (sticking[i]) ratio[i] = st.crack_opening[i] > 0.0 ? r_new : 1.0;
      all_cracks_through = all_cracks_through && st.crack_damage[i] > kFailureDamage;
    }
    scale_crack_shear(s, crack_frame(st), ratio);
    for (int i = 0; i < 3; ++i) sticking[i] = sticking[i] && !(st.crack_opening[i] > 0.0);
    if (sticking[0] || sticking[1] || sticking[2]) {
      const Mat3 slip = slip_on_closed_cracks(m, p_trial, D_old, eps_dot, G_D, crack_frame(st), sticking, st, s);
      crack.shear += slip;
      slip_work = ddot(s, slip);
    }
  }
  const double p_new = st.failed ? std::max(p_trial, 0.0) : p_trial;

  // ---- deviatoric: radial return onto (20) ----
  double dlambda = 0.0;
  Mat3 flow = Mat3::Zero();    // plastic flow direction, d(sigma_eq)/d(sigma)
  const double q = von_mises(s);
  // below min(A (1 - D), S_max) sigma_0 (20) cannot yield under compression (the B term and the
  // rate factor only raise the flow stress): such steps skip its pow and log
  const bool below_floor = !st.failed && p_new >= 0.0 && q <= std::min(m.A * (1.0 - D_old), m.S_max) * m.sigma_0;
  const double Y_failed = rubble && p_new > 0.0 ? hjc_flow_stress(m, p_new, 1.0, eps_dot) : 0.0;
  const double Y = st.failed ? Y_failed : (below_floor ? q : hjc_flow_stress(m, p_new, D_old, eps_dot));
  if (q > Y && q > 0.0) {
    flow = (1.5 / q) * s;
    dlambda = G_D > 0.0 ? (q - Y) / (3.0 * G_D) : 0.0;
    s *= Y / q;
    out.plastic_work = Y * dlambda;    // (25): sigma_hat : L_hat^D dt = sigma_eq d lambda
  }
  out.plastic_work += slip_work;    // friction on closed cracks heats like plastic flow

  // ---- damage (21), N3: plastic term with the confinement bracket, tensile term in tension ----
  // C7: with tension_peak_only the tensile term counts only tension beyond the deepest reached so
  // far, so that ringing behind a wave front (p going up and down in tension) does not ratchet D up;
  // under monotonic tension both forms give D = -p / (T_bar sigma_0).
  // damage crack_band: plastic strain over HJC's failure strain, plus the opened cracks.
  double dD = 0.0;
  if (!st.failed && crack_band) {
    dD = dlambda / hjc_failure_strain(m, p_new) + crack.dD;
    // cracks oriented: a point cracked through in all three directions is rubble: it fails (N8)
    if (all_cracks_through) dD = 1.0 - D_old;
  } else if (!st.failed) {
    dD = m.kappa_hat * dlambda * macaulay(1.0 - m.pi_D * p_new / m.sigma_0);
    if (p_new < 0.0) {
      const double p_ref = m.tension_peak_only ? st.p_peak_tension : std::min(p_old, 0.0);
      const double tension_growth = macaulay(p_ref - p_new) / m.sigma_0;
      dD += m.T_bar > 0.0 ? tension_growth / m.T_bar : (tension_growth > 0.0 ? 1.0 : 0.0);
    }
  }
  const double D_new = std::min(1.0, D_old + dD);
  // last term of (58): the deviator scales with 1 - D
  if (!rubble) s *= D_old < 1.0 ? (1.0 - D_new) / (1.0 - D_old) : 0.0;
  if (D_new >= 1.0 && !rubble) {
    st.failed = true;    // failed material: no deviatoric stress, no tension (N8)
    s.setZero();
  }

  // ---- elastic deformation gradient (60): L^E = L - L^D, L^D from (4) with null plastic spin ----
  // an elastic step (no flow) has L^E = L: its exponential is the trial's, and without compaction
  // its J^E the trial's, bit for bit (cube roots and exponentials were a fifth of an update)
  const double lambda_rate = dlambda / dt;
  // J^E as the product of determinants again, so that a step without flow has J^E = JE_trial u^3
  // and the cube root c_trial u exactly, with no root to take
  // the crack's deviatoric part, dev(de n (x) n), is inelastic too (its dilatation is in vol_factor)
  const bool flows = dlambda > 0.0 || crack.dD > 0.0 || crack.shear != Mat3::Zero();
  const Mat3 LD = lambda_rate * flow + crack.shear / dt;
  const Mat3 expLE = flows ? exponential_update(L - LD, dt) : expL;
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
  // damage crack_band: the cracks' opening work is damage energy too, to fragments past D_T (28)
  const double frag_share = D_new > D_old ? dD_frag / (D_new - D_old) : 0.0;
  out.crack_work = crack.work;
  out.damage_heat += crack.work * (1.0 - frag_share);
  out.fracture_energy += crack.work * frag_share;
  const double th = vol.theta_E;
  const double W_el = bulk_of_15(m, th, phi) * th * th + (1.0 - D_new) * shear_energy;
  const double W_all = W_el - crack_energy * D_new;    // (14) with Gamma of (16)
  if (phi > phi_old) {
    // (24) with (23): (p/(1+phi) - rho dpsi/dphi) dphi, rho0 psi read as the mechanical W/(1+phi)
    const double rho_dpsi = (dW_dphi(m, th) - W_all / (1.0 + phi)) * inv_JE;
    out.compaction_work = (st.p / (1.0 + phi) - rho_dpsi) * (phi - phi_old);
  }
  out.stored_energy = W_el * inv_JE;
  const double rho = m.rho_0 * (1.0 + phi) * inv_JE;    // of the matrix between open cracks
  const double rho_bulk = st.crack_strain > 0.0 ? rho * std::exp(-st.crack_strain) : rho;
  st.theta += (out.plastic_work + out.damage_heat + out.compaction_work) / (rho_bulk * m.c_hat);

  // ---- fragmentation bookkeeping (Table 2, N8) ----
  if (D_new > m.D_T) {
    if (st.t_F < 0.0) st.t_F = t;
    st.eps_frag += dt * std::sqrt(ddot(Drate, Drate));
    st.eps_dot_frag = st.eps_frag / (t + dt - st.t_F);
    st.b = fragment_dimension(m, D_new, rho, st.eps_dot_frag);
  }

  out.sigma = s - st.p * Mat3::Identity();
  const double K_t = std::max(vol.K_t, m.K_E);
  // rubble's waves see the intact shear modulus (the product kept in its order: the time step is
  // bit for bit the same without friction)
  out.sound_speed = std::sqrt((K_t + 4.0 / 3.0 * m.G * (rubble ? 1.0 : 1.0 - D_new)) / rho);
  out.reliable = JE > 0.0 && std::isfinite(st.p) && std::isfinite(st.theta) && out.sigma.allFinite();
  return out;
}

}    // namespace crushable
