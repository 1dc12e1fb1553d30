// friction hjc of damage crack_band (doc/damage_laws.md): broken concrete under compression slides
// on friction up to HJC's strength of fully damaged concrete, B P*^N (Holmquist, Johnson & Cook
// 1993). Checked by hand against that strength, against the elastic shear modulus below it and
// against the work of the slip; with friction none the same histories carry no shear.
#include "core/concrete_model.h"
#include "core/concrete_parameters.h"
#include "core/tet_element.h"

#include "gtest/gtest.h"

#include <cmath>
#include <utility>

using crushable::ConcreteParameters;
using crushable::ConcreteState;
using crushable::Mat3;

namespace {

ConcreteParameters with(crushable::CrackDamage cracks, crushable::Friction friction)
{
  ConcreteParameters m = crushable::concrete_parameters(crushable::read_parameter_file(
      CRUSHABLE_POTENTIALS "/SAC7_crack_band.crushable", {crushable::concrete_schema()}));
  m.cracks = cracks;
  m.friction = friction;
  return m;
}

const crushable::PointExtent kExtent{nullptr, 0, 1e-3};
constexpr double kDt = 1e-8, kRate = 100.0;

Mat3 along(int a, int b, double rate)
{
  Mat3 L = Mat3::Zero();
  L(a, b) = rate;
  return L;
}

// Runs steps of velocity gradient L; returns the last update and adds up the plastic work.
crushable::ConcreteUpdate run(const ConcreteParameters &m, const Mat3 &L, int steps, double &t, ConcreteState &st,
                              double *plastic_work = nullptr)
{
  crushable::ConcreteUpdate u;
  for (int k = 0; k < steps; ++k) {
    u = crushable::concrete_update(m, L, kDt, t, st, kExtent);
    t += kDt;
    if (plastic_work) *plastic_work += u.plastic_work;
  }
  return u;
}

// Uniaxial strain along x: pulled until the crack across x has softened through (d = 1), then pushed
// back until the crack has closed and the stress across it is sigma_xx = -sigma_n.
ConcreteState cracked_then_pressed(const ConcreteParameters &m, double sigma_n, double &t)
{
  ConcreteState st;
  while (!st.failed && st.crack_damage[0] < 1.0 && t < 1e-3) run(m, along(0, 0, kRate), 1, t, st);
  double sigma_xx = 0.0;
  while ((st.crack_strain > 0.0 || sigma_xx > -sigma_n) && t < 1e-2)
    sigma_xx = run(m, along(0, 0, -kRate), 1, t, st).sigma(0, 0);
  return st;
}

// HJC's strength of fully damaged concrete, (20) at D = 1, as a shear stress: B P*^N sigma_0 times
// the rate factor 1 + C ln(eps_dot / eps_dot_0), over sqrt(3) (von Mises)
double rubble_shear_strength(const ConcreteParameters &m, double p, double eps_dot)
{
  return m.B * std::pow(p / m.sigma_0, m.N) * m.sigma_0 * (1.0 + m.C * std::log(eps_dot / m.eps_dot_0)) /
      std::sqrt(3.0);
}

}    // namespace

// A crack softened through and closed by 20 MPa across it takes shear across its plane at the
// shear modulus until it slips at the rubble's strength; the slip's work is the plastic work. With
// friction none the same crack carries no shear.
TEST(CrackFriction, AClosedCrackSlipsAtTheRubblesStrength)
{
  for (const auto friction : {crushable::Friction::closed_cracks, crushable::Friction::hjc, crushable::Friction::none}) {
    const auto m = with(crushable::CrackDamage::oriented, friction);
    double t = 0.0;
    ConcreteState st = cracked_then_pressed(m, 20e6, t);
    ASSERT_EQ(st.crack_damage[0], 1.0);
    ASSERT_EQ(st.crack_opening[0], 0.0);
    ASSERT_FALSE(st.failed);
    const double p = st.p, tau0 = st.s(0, 1);
    ASSERT_GT(p, 5e6);
    // simple shear across the crack's plane, engineering strain gamma = rate t
    const Mat3 L = along(0, 1, kRate);
    const double eps_dot = crushable::effective_rate(crushable::dev(crushable::sym(L)));
    const double tau_f = rubble_shear_strength(m, p, eps_dot);
    double work = 0.0;
    const int stick = 50, steps = 5000;    // gamma 5e-5 (well below tau_f / G ~ 1.6e-3), then 5e-3
    const double early = run(m, L, stick, t, st, &work).sigma(0, 1) - tau0;
    const double late = run(m, L, steps - stick, t, st, &work).sigma(0, 1);
    const double gamma_stick = kRate * kDt * stick, gamma = kRate * kDt * steps;
    if (friction != crushable::Friction::none) {
      EXPECT_NEAR(early, m.G * gamma_stick, 0.02 * m.G * gamma_stick);    // the faces stick
      EXPECT_NEAR(late, tau_f, 0.02 * tau_f) << "p " << p;                // then slide
      // the slip's work tau_f (gamma - tau_f / G), booked as plastic work (it heats)
      const double slip_work = tau_f * (gamma - tau_f / m.G);
      EXPECT_NEAR(work, slip_work, 0.03 * slip_work);
    } else {
      EXPECT_LT(std::fabs(late), 1e-3 * m.G * gamma);
      EXPECT_EQ(work, 0.0);
    }
    EXPECT_EQ(st.D, 0.0);
  }
}

// Tension across the crack opens it again: its faces part and the friction's shear is gone.
TEST(CrackFriction, ACrackThatReopensLosesItsShear)
{
  const auto m = with(crushable::CrackDamage::oriented, crushable::Friction::closed_cracks);
  double t = 0.0;
  ConcreteState st = cracked_then_pressed(m, 20e6, t);
  const double tau = run(m, along(0, 1, kRate), 2000, t, st).sigma(0, 1);
  ASSERT_GT(tau, 5e6);
  int k = 0;
  while (!(st.crack_opening[0] > 0.0) && k++ < 100000) run(m, along(0, 0, kRate), 1, t, st);
  ASSERT_GT(st.crack_opening[0], 0.0);
  // the shear traction on the crack's plane (the normal has turned a little with the shear's spin)
  const crushable::Vec3 n = st.crack_normal1, traction = st.s * n;
  EXPECT_LT((traction - n.dot(traction) * n).norm(), 1e-6 * tau);
}

// With friction hjc a point that has failed is rubble. Pressed, it resists shear at the intact shear
// modulus up to B P*^N; in tension it carries nothing. With none or closed_cracks it carries no
// shear at all (the paper's failure rule). Isotropic cracks fail it with one crack through, oriented
// ones with three.
TEST(CrackFriction, FailedConcreteUnderPressureHasTheRubblesStrength)
{
  for (const auto &[cracks, friction] :
       {std::pair{crushable::CrackDamage::isotropic, crushable::Friction::hjc},
        std::pair{crushable::CrackDamage::isotropic, crushable::Friction::none},
        std::pair{crushable::CrackDamage::oriented, crushable::Friction::hjc},
        std::pair{crushable::CrackDamage::oriented, crushable::Friction::closed_cracks}}) {
    const auto m = with(cracks, friction);
    double t = 0.0;
    ConcreteState st;
    while (!st.failed && t < 1e-3) run(m, kRate * Mat3::Identity(), 1, t, st);    // cracks in every direction
    run(m, Mat3::Zero(), 1, t, st);                                              // N8: failure the cycle after
    ASSERT_TRUE(st.failed);
    // pressed from all sides: the cracks close, then the pressure rises
    while ((st.crack_strain > 0.0 || st.p < 20e6) && t < 1e-2) run(m, -kRate * Mat3::Identity(), 1, t, st);
    const double p = st.p;
    ASSERT_GT(p, 19e6);
    const Mat3 L = along(0, 1, kRate);
    const double eps_dot = crushable::effective_rate(crushable::dev(crushable::sym(L)));
    const double early = run(m, L, 50, t, st).sigma(0, 1);
    const auto u = run(m, L, 4950, t, st);
    if (friction == crushable::Friction::hjc) {
      const double gamma_stick = kRate * kDt * 50, tau_f = rubble_shear_strength(m, p, eps_dot);
      EXPECT_NEAR(early, m.G * gamma_stick, 0.02 * m.G * gamma_stick);
      EXPECT_NEAR(u.sigma(0, 1), tau_f, 0.02 * tau_f);
      // its waves travel at the intact moduli (the time step must see them)
      const double rho = crushable::concrete_density(m, st);
      EXPECT_GE(u.sound_speed, std::sqrt((m.K_E + 4.0 / 3.0 * m.G) / rho));
    } else {
      EXPECT_EQ(u.sigma(0, 1), 0.0);
    }
    // pulled apart, the rubble carries no shear and no tension
    const auto pulled = run(m, kRate * Mat3::Identity(), 20000, t, st);
    EXPECT_EQ(pulled.sigma(0, 1), 0.0);
    EXPECT_GE(-pulled.sigma.trace() / 3.0, 0.0);
  }
}
