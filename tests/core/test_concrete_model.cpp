// Clayton's concrete model at one material point, against the paper's own checks and against
// physics: calibration identities (Sec. 4.1, N3), crush curve and locking (N1, N2, N6), elastic
// limit, tensile failure, objectivity, and the second law along random histories. N1..N11 are the
// readings of doc/paper_notes.md.
#include "core/concrete_model.h"
#include "core/concrete_parameters.h"

#include "gtest/gtest.h"

#include <cmath>
#include <random>

using crushable::ConcreteParameters;
using crushable::ConcreteState;
using crushable::ConcreteUpdate;
using crushable::Mat3;

namespace {

ConcreteParameters sac7()
{
  return crushable::concrete_parameters(
      crushable::read_parameter_file(CRUSHABLE_POTENTIALS "/SAC7.crushable", {crushable::concrete_schema()}));
}

Mat3 simple_shear(double rate)
{
  Mat3 L = Mat3::Zero();
  L(0, 1) = rate;
  return L;
}

Mat3 hydrostatic(double rate) { return rate / 3.0 * Mat3::Identity(); }    // tr L = rate

// Plastic strain at which D first exceeds the failure threshold of N8 at p = 0.
double kFailureLambda(const ConcreteParameters &m) { return crushable::kFailureDamage / m.kappa_hat; }

double sigma_eq(const ConcreteUpdate &u) { return crushable::von_mises(crushable::dev(u.sigma)); }

}    // namespace

TEST(ConcreteModel, ElasticLimitReproducesKEandG)
{
  const auto m = sac7();
  // small hydrostatic compression: p = K_E dV/V to first order
  ConcreteState st;
  const double dt = 1e-6, rate = -1.0;    // 1e-6 volumetric strain
  const auto u = crushable::concrete_update(m, hydrostatic(rate), dt, 0.0, st);
  EXPECT_NEAR(st.p / (-rate * dt), m.K_E, 1e-5 * m.K_E);
  EXPECT_NEAR(u.sigma(0, 0), -st.p, 1e-9 * st.p);
  // small simple shear: tau = G gamma
  ConcreteState sh;
  const auto v = crushable::concrete_update(m, simple_shear(1.0), dt, 0.0, sh);
  EXPECT_NEAR(v.sigma(0, 1) / (1.0 * dt), m.G, 1e-5 * m.G);
  EXPECT_EQ(sh.lambda, 0.0);
  // longitudinal wave speed of the intact material
  EXPECT_NEAR(v.sound_speed, std::sqrt((m.K_E + 4.0 / 3.0 * m.G) / m.rho_0), 1e-3 * v.sound_speed);
}

TEST(ConcreteModel, DamageCalibrationAtZeroPressure)
{
  // Sec. 4.1, N3: D = kappa_hat lambda at p = 0, so lambda = 0.0033 gives D = 0.99 and failure
  const auto m = sac7();
  ConcreteState st;
  const double dt = 1e-6;
  const Mat3 L = simple_shear(1.0);    // isochoric: p stays 0
  double t = 0.0;
  while (st.lambda < 0.0033 && !st.failed) {
    crushable::concrete_update(m, L, dt, t, st);
    t += dt;
    ASSERT_NEAR(st.p, 0.0, 1e-8 * m.sigma_0);    // only the O(dt^3) volume error of (60)
    if (!st.failed) ASSERT_NEAR(st.D, m.kappa_hat * st.lambda, 1e-9);
  }
  // D > 0.95 is reached at lambda = 0.95/300 = 0.003167, failure (D = 1) on the next cycle (N8)
  EXPECT_TRUE(st.failed);
  EXPECT_NEAR(st.lambda, kFailureLambda(m), 2e-6);
}

TEST(ConcreteModel, DamageCalibrationUnderConfinement)
{
  // Sec. 4.1, N3: D = 1 at lambda = 0.01 with p / sigma_0 = 1/6, i.e. D = kappa_hat lambda (1 - pi_D/6)
  const auto m = sac7();
  ConcreteState st;
  const double dt = 1e-6, p_target = m.sigma_0 / 6.0;    // 8 MPa < p_C: elastic compression
  double t = 0.0;
  while (st.p < p_target) {
    crushable::concrete_update(m, hydrostatic(-0.001), dt, t, st);
    t += dt;
  }
  const double p0 = st.p;
  ASSERT_NEAR(p0, p_target, 1e-3 * p_target);
  ASSERT_EQ(st.phi, 0.0);
  const double slope = m.kappa_hat * (1.0 - m.pi_D * p0 / m.sigma_0);
  while (!st.failed) {
    crushable::concrete_update(m, simple_shear(1.0), dt, t, st);
    t += dt;
    ASSERT_NEAR(st.p, p0, 1e-6 * p0);    // plastic flow is isochoric: the pressure holds
    if (!st.failed) ASSERT_NEAR(st.D, slope * st.lambda, 1e-9);
  }
  // with p exactly sigma_0/6 the slope is 100: D = 1 at lambda = 0.01, failure past D = 0.95
  EXPECT_NEAR(slope * 0.01, 1.0, 2e-3);
  EXPECT_NEAR(st.lambda, crushable::kFailureDamage / slope, 2e-6);
}

TEST(ConcreteModel, TensileFailureAtMinus4MPa)
{
  // N3: under growing tension D = -p / (T_bar sigma_0), so D = 1 at p = -T_bar sigma_0 = -3.98 MPa
  const auto m = sac7();
  ConcreteState st;
  const double dt = 1e-7;
  double t = 0.0, p_min = 0.0;
  while (!st.failed) {
    crushable::concrete_update(m, hydrostatic(1.0), dt, t, st);
    t += dt;
    p_min = std::min(p_min, st.p);
    if (!st.failed) ASSERT_NEAR(st.D, -st.p / (m.T_bar * m.sigma_0), 1e-9);
    ASSERT_LT(t, 1e-3) << "no tensile failure";
  }
  // failure is declared once D > 0.95 (N8), i.e. at 0.95 of the tensile strength, within one step
  const double strength = m.T_bar * m.sigma_0;
  EXPECT_NEAR(strength, 4.0e6, 0.02e6);
  EXPECT_NEAR(-p_min, crushable::kFailureDamage * strength, m.K_E * 1e-7 * 1.01);
  // failed material carries no tension and no deviatoric stress (N8)
  for (int i = 0; i < 10; ++i) {
    const auto u = crushable::concrete_update(m, hydrostatic(1.0) + simple_shear(1.0), dt, t, st);
    t += dt;
    EXPECT_EQ(st.p, 0.0);
    EXPECT_EQ(sigma_eq(u), 0.0);
  }
  // but it still resists compression once the opened volume (about 2.4e-4) has closed again
  for (int i = 0; i < 4000; ++i) crushable::concrete_update(m, hydrostatic(-1.0), dt, t, st);
  EXPECT_GT(st.p, 0.0);
}

TEST(ConcreteModel, RingingTensionDamagesOnlyPastItsPeak)
{
  // Choice C7 (N3): p oscillating between -1 and -2 MPa (as behind a wave front) leaves D at the
  // peak's 2 / 3.98 with tension_peak_only = 1; the rate form taken literally adds 1 / 3.98 per
  // cycle, 0.50 + 2 x 0.25 > 0.95, and fails the point in the second cycle although the tension
  // never passes half of T.
  const double dt = 1e-7, rate = 1.0;
  for (const bool peak_only : {true, false}) {
    auto m = sac7();
    m.tension_peak_only = peak_only;
    ConcreteState st;
    double t = 0.0;
    auto stretch_until = [&](double sign, double p_target) {
      for (int i = 0; i < 100000 && sign * (st.p - p_target) > 0.0 && !st.failed; ++i, t += dt)
        crushable::concrete_update(m, hydrostatic(sign * rate), dt, t, st);
    };
    stretch_until(1.0, -2.0e6);
    const double D_peak = st.D;
    EXPECT_NEAR(D_peak, 2.0e6 / (m.T_bar * m.sigma_0), 2e-3);
    int cycles = 0;
    for (; cycles < 10 && !st.failed; ++cycles) {
      stretch_until(-1.0, -1.0e6);
      stretch_until(1.0, -2.0e6);
    }
    if (peak_only) {
      EXPECT_FALSE(st.failed);
      EXPECT_NEAR(st.D, D_peak, 2e-3);
    } else {
      EXPECT_TRUE(st.failed);
      EXPECT_EQ(cycles, 2);
    }
  }
}

TEST(ConcreteModel, HydrostaticCrushCurveAndLocking)
{
  const auto m = sac7();
  ConcreteState st;
  const double dt = 1e-6, rate = -20.0;    // volumetric strain rate
  double t = 0.0, J = 1.0;
  bool crossed_lock = false;
  while (st.p < 2.0e9) {
    crushable::concrete_update(m, hydrostatic(rate), dt, t, st);
    t += dt;
    J *= std::exp(rate * dt);    // total volume ratio of the imposed history
    const double JE = st.FE.determinant();
    // F = F^E F^D with J^D = 1/(1+phi) (3): the total volume splits exactly
    ASSERT_NEAR(JE / (1.0 + st.phi), J, 1e-9);
    if (st.p < m.p_C) {
      ASSERT_EQ(st.phi, 0.0);    // no crushing below p_C
    } else if (st.phi < m.phi_L) {
      // on the crush curve: phi = alpha_hat (p - p_C) / sigma_0 (N2 integrated)
      ASSERT_NEAR(st.phi, m.alpha_hat * (st.p - m.p_C) / m.sigma_0, 1e-9);
    } else {
      crossed_lock = true;
      // fully compacted: p = K1 mu_bar + K2_hat mu_bar^2 + K3 mu_bar^3, mu_bar from (59) (N6)
      const double mu = 1.0 / J - 1.0;
      const double mb = (mu - m.phi_L) / (1.0 + m.phi_L);
      ASSERT_NEAR(st.p, m.K_1 * mb + m.K_2_hat * mb * mb + m.K_3 * mb * mb * mb, 1e-6 * st.p);
    }
  }
  EXPECT_TRUE(crossed_lock);
  EXPECT_EQ(st.phi, m.phi_L);
  // locking happens at p_L = 0.80 GPa (N1): the crush curve reaches phi_L there
  EXPECT_NEAR(crushable::crush_curve_pressure(m, m.phi_L), m.p_L, 0.005 * m.p_L);
}

// One large step from the virgin state, as a shock front's first step gives: the crush-curve
// solve (its bracket's locked end asked only when Newton would leave it) must land on the curve
// when the step compacts partly, and on the fully dense curve (59) when it passes phi_L.
TEST(ConcreteModel, OneLargeStepCrushesOntoTheCurveOrLocks)
{
  const auto m = sac7();
  for (const double volume_strain : {-0.03, -0.08, -0.2, -0.35}) {
    ConcreteState st;
    const Mat3 L = hydrostatic(volume_strain / 1e-6);
    crushable::concrete_update(m, L, 1e-6, 0.0, st);
    const double J = crushable::exponential_update(L, 1e-6).determinant();    // the step's kinematics
    EXPECT_NEAR(st.FE.determinant() / (1.0 + st.phi), J, 1e-12) << volume_strain;
    EXPECT_GT(st.phi, 0.0) << volume_strain;
    if (st.phi < m.phi_L) {
      EXPECT_LT(volume_strain, -0.02);
      EXPECT_GT(volume_strain, -0.1);
      EXPECT_NEAR(st.phi, m.alpha_hat * (st.p - m.p_C) / m.sigma_0, 1e-9) << volume_strain;
    } else {
      EXPECT_LT(volume_strain, -0.1);
      const double mb = (1.0 / J - 1.0 - m.phi_L) / (1.0 + m.phi_L);
      EXPECT_NEAR(st.p, m.K_1 * mb + m.K_2_hat * mb * mb + m.K_3 * mb * mb * mb, 1e-9 * st.p) << volume_strain;
    }
  }
}

TEST(ConcreteModel, DenseCurvesOf18And59Agree)
{
  // Sec. 4.1, Fig. 2: K1, K2, K3 fit (18) for the fully crushed material to the granite Hugoniot up
  // to 20 GPa, and K1, K2_hat, K3 of ref. [7] fit the same data in mu_bar (59). Read with N10, both
  // curves agree within 1.5% from locking (0.8 GPa) to 20 GPa: two fits of one set of data.
  const auto m = sac7();
  for (double JE = 0.99; JE >= 0.72; JE -= 0.01) {    // p59 from 0.84 to 20 GPa
    const double p59 = crushable::concrete_pressure(m, JE, m.phi_L);
    const double p18 = crushable::concrete_pressure(m, JE, m.phi_L * (1.0 - 1e-9));
    EXPECT_NEAR(p18 / p59, 1.0, 0.015) << "J^E = " << JE << ", p59 = " << p59;
  }
}

TEST(ConcreteModel, TangentBulkModulusIsTheDerivativeOfThePressure)
{
  // the closed-form K_t = -J dp/dJ against a central difference, porous and compacted, in
  // compression and tension
  const auto m = sac7();
  for (double phi : {0.0, 0.05, m.phi_L})
    for (double JE : {1.002, 1.0, 0.99, 0.95, 0.8}) {
      const double h = 1e-6;
      const double fd = -JE * (crushable::concrete_pressure(m, JE * (1 + h), phi) -
                               crushable::concrete_pressure(m, JE * (1 - h), phi)) / (2 * h * JE);
      EXPECT_NEAR(crushable::concrete_tangent_bulk(m, JE, phi), fd, 1e-6 * std::fabs(fd)) << phi << " " << JE;
    }
  // the initial modulus is K_E (15), and the fully dense one K1 (18), (59)
  EXPECT_NEAR(crushable::concrete_tangent_bulk(m, 1.0, 0.0), m.K_E, 1e-9 * m.K_E);
  EXPECT_NEAR(crushable::concrete_tangent_bulk(m, 1.0, m.phi_L), m.K_1, 1e-9 * m.K_1);
}

TEST(ConcreteModel, CompactionIsIrreversible)
{
  const auto m = sac7();
  ConcreteState st;
  const double dt = 1e-6;
  double t = 0.0;
  while (st.p < 0.4e9) crushable::concrete_update(m, hydrostatic(-20.0), dt, t += dt, st);
  const double phi_peak = st.phi;
  EXPECT_GT(phi_peak, 0.0);
  // unload to 0.1 GPa and reload to just below the previous peak: no further compaction (N2)
  while (st.p > 0.1e9) crushable::concrete_update(m, hydrostatic(20.0), dt, t += dt, st);
  EXPECT_EQ(st.phi, phi_peak);
  while (st.p < 0.39e9) crushable::concrete_update(m, hydrostatic(-20.0), dt, t += dt, st);
  EXPECT_EQ(st.phi, phi_peak);
  // past the peak it crushes again along the same curve
  while (st.p < 0.5e9) crushable::concrete_update(m, hydrostatic(-20.0), dt, t += dt, st);
  EXPECT_GT(st.phi, phi_peak);
  EXPECT_NEAR(st.phi, m.alpha_hat * (st.p - m.p_C) / m.sigma_0, 1e-9);
}

TEST(ConcreteModel, FlowStressBranchesOfN7)
{
  const auto m = sac7();
  const double s0 = m.sigma_0;
  // (20) at p = sigma_0, D = 0, reference rate
  EXPECT_NEAR(crushable::hjc_flow_stress(m, s0, 0.0, 1.0), (m.A + m.B) * s0, 1e-9 * s0);
  // tension branch: continuous at p = 0, linear, zero at -T_bar sigma_0
  EXPECT_NEAR(crushable::hjc_flow_stress(m, -1e-9, 0.0, 1.0), m.A * s0, 1e-6 * s0);
  EXPECT_NEAR(crushable::hjc_flow_stress(m, -0.5 * m.T_bar * s0, 0.0, 1.0), 0.5 * m.A * s0, 1e-9 * s0);
  EXPECT_EQ(crushable::hjc_flow_stress(m, -m.T_bar * s0, 0.0, 1.0), 0.0);
  // the rate factor hardens above eps_dot_0 and never softens below it
  EXPECT_NEAR(crushable::hjc_flow_stress(m, 0.0, 0.0, 1000.0), m.A * s0 * (1.0 + m.C * std::log(1000.0)), 1e-9 * s0);
  EXPECT_EQ(crushable::hjc_flow_stress(m, 0.0, 0.0, 1e-3), m.A * s0);
  // damage lowers only the cohesive part A (1 - D)
  EXPECT_NEAR(crushable::hjc_flow_stress(m, s0, 0.5, 1.0), (0.5 * m.A + m.B) * s0, 1e-9 * s0);
  // the normalised strength is capped at S_max (ref. [7])
  EXPECT_NEAR(crushable::hjc_flow_stress(m, 100.0 * s0, 0.0, 1.0), m.S_max * s0, 1e-9 * s0);
}

TEST(ConcreteModel, RateHardeningInCompression)
{
  // uniaxial strain compression at two rates: the flow stress at the same pressure grows by the
  // ratio of the rate factors of (20)
  const auto m = sac7();
  auto yield_at = [&](double rate) {
    ConcreteState st;
    Mat3 L = Mat3::Zero();
    L(0, 0) = -rate;
    const double dt = 1e-5 / rate;
    double t = 0.0;
    ConcreteUpdate u;
    while (st.lambda == 0.0) u = crushable::concrete_update(m, L, dt, t += dt, st);
    return std::make_pair(sigma_eq(u), st.p);
  };
  const auto [q1, p1] = yield_at(1.0);
  const auto [q2, p2] = yield_at(100.0);
  // uniaxial strain: dev(D) = rate diag(-2/3, 1/3, 1/3), sqrt(2/3 dev(D):dev(D)) = 2/3 rate
  const double eps_dot_1 = 2.0 / 3.0;
  EXPECT_NEAR(q1, crushable::hjc_flow_stress(m, p1, 0.0, eps_dot_1), 1e-9 * q1);
  EXPECT_NEAR(q2, crushable::hjc_flow_stress(m, p2, 0.0, 100.0 * eps_dot_1), 1e-9 * q2);
  EXPECT_GT(q2, q1);
}

TEST(ConcreteModel, SuperposedRotationIsObjective)
{
  const auto m = sac7();
  const Mat3 Q = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::mt19937 gen(7);
  std::normal_distribution<double> n(0.0, 1.0);
  ConcreteState a, b;
  b.FE = Q * a.FE * Q.transpose();
  const double dt = 2e-6;
  double t = 0.0;
  for (int step = 0; step < 3000; ++step) {
    Mat3 L;
    for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = 300.0 * n(gen);
    const auto ua = crushable::concrete_update(m, L, dt, t, a);
    const auto ub = crushable::concrete_update(m, Q * L * Q.transpose(), dt, t, b);
    t += dt;
    const double scale = 1.0 + ua.sigma.norm();
    ASSERT_LT((Q * ua.sigma * Q.transpose() - ub.sigma).norm(), 1e-9 * scale) << "step " << step;
    ASSERT_NEAR(a.D, b.D, 1e-12);
    ASSERT_NEAR(a.phi, b.phi, 1e-12);
    ASSERT_NEAR(a.lambda, b.lambda, 1e-12);
    ASSERT_NEAR(a.theta, b.theta, 1e-9);
  }
  EXPECT_GT(a.D, 0.0);    // the history did reach the inelastic regime
}

TEST(ConcreteModel, SpinningFrameConvergesToTheSameScalars)
{
  // F'(t) = R(t) F(t) with a steady spin: L' = R L R^T + Omega. The scalar state must not depend on
  // the spin; the Hughes-Winget rotation makes the difference vanish with dt.
  const auto m = sac7();
  auto difference = [&](int steps) {
    const double T = 2e-4, dt = T / steps, omega = 2.0e4;    // rad/s: 4 rad over the history
    Mat3 Om = Mat3::Zero();
    Om(0, 1) = -omega;
    Om(1, 0) = omega;
    Mat3 L = Mat3::Zero();
    L(0, 0) = -40.0;
    L(1, 1) = 15.0;
    L(0, 2) = 30.0;
    ConcreteState a, b;
    double t = 0.0;
    for (int i = 0; i < steps; ++i) {
      const Mat3 R = Eigen::AngleAxisd(omega * (t + 0.5 * dt), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      crushable::concrete_update(m, L, dt, t, a);
      crushable::concrete_update(m, R * L * R.transpose() + Om, dt, t, b);
      t += dt;
    }
    return std::fabs(a.D - b.D) + std::fabs(a.lambda - b.lambda) * 100.0 + std::fabs(a.p - b.p) / m.sigma_0;
  };
  const double coarse = difference(2000), fine = difference(8000);
  EXPECT_LT(fine, 0.01);
  EXPECT_LT(fine, 0.5 * coarse);
}

TEST(ConcreteModel, SecondLawAlongRandomHistories)
{
  // (24)-(26): no dissipation term is ever negative, D and phi never decrease, theta never falls
  const auto m = sac7();
  std::mt19937 gen(2026);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int history = 0; history < 40; ++history) {
    ConcreteState st;
    const double dt = 1e-6;
    double t = 0.0;
    // each history: a random mean compaction or expansion plus random shear and spin
    const double bias = 200.0 * n(gen);
    for (int step = 0; step < 1500; ++step) {
      Mat3 L;
      for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = 150.0 * n(gen);
      L += bias * Mat3::Identity();
      const ConcreteState before = st;
      const auto u = crushable::concrete_update(m, L, dt, t, st);
      t += dt;
      ASSERT_TRUE(u.reliable);
      ASSERT_GE(u.plastic_work, 0.0);
      ASSERT_GE(u.damage_heat, 0.0);
      ASSERT_GE(u.fracture_energy, 0.0);
      ASSERT_GE(u.compaction_work, 0.0) << "history " << history << " step " << step << " phi " << st.phi
                                        << " p " << st.p;
      ASSERT_GE(st.D, before.D);
      ASSERT_GE(st.phi, before.phi);
      ASSERT_LE(st.phi, m.phi_L);
      ASSERT_LE(st.D, 1.0);
      ASSERT_GE(st.theta, before.theta);
    }
  }
}

TEST(ConcreteModel, FragmentSizeFollowsEq32)
{
  const auto m = sac7();
  // N4: the calibration point, b = 9.5 mm / sqrt(3) at eps_dot = 2e4 /s, D = 1, rho = rho_0
  EXPECT_NEAR(crushable::fragment_dimension(m, 1.0, m.rho_0, 2.0e4), 9.5e-3 / std::sqrt(3.0), 0.01 * 5.48e-3);
  EXPECT_EQ(crushable::fragment_dimension(m, m.D_T, m.rho_0, 2.0e4), 0.0);
  // a hand-made history: tension to failure at a constant stretching rate; the bookkeeping of
  // Table 2 must give eps_dot = sqrt(D:D) and b from (32) with the final D and density
  ConcreteState st;
  const double rate = 3000.0, dt = 1e-9;
  Mat3 L = Mat3::Zero();
  L(0, 0) = rate;
  double t = 0.0, t_cross = -1.0;
  for (int i = 0; i < 20000 && !st.failed; ++i) {
    crushable::concrete_update(m, L, dt, t, st);
    if (t_cross < 0.0 && st.D > m.D_T) t_cross = t;
    t += dt;
  }
  ASSERT_TRUE(st.failed);
  EXPECT_EQ(st.t_F, t_cross);
  EXPECT_NEAR(st.eps_dot_frag, rate, 1e-9 * rate);
  const double rho = crushable::concrete_density(m, st);
  const double b = std::sqrt(8.0 * m.K_C * m.K_C * m.omega_C * (1.0 - m.D_T) / (m.K_E * rho * rate * rate));
  EXPECT_NEAR(st.b, b, 1e-9 * b);
}
