// The crack_band damage law of clayton_concrete (doc/damage_laws.md) against physics and its
// published sources: the tensile DIF of Malvar and Ross (1998) computed by hand, the spall strength
// under uniaxial strain at three loading rates, the energy of a crack through a bar at two element
// sizes (the crack band), HJC's failure strain, and the second law along random histories.
#include "core/concrete_model.h"
#include "core/concrete_parameters.h"
#include "core/tet_element.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using crushable::ConcreteParameters;
using crushable::ConcreteState;
using crushable::Mat3;
using crushable::Vec3d;

namespace {

ConcreteParameters crack_band()
{
  return crushable::concrete_parameters(crushable::read_parameter_file(
      CRUSHABLE_POTENTIALS "/SAC7_crack_band.crushable", {crushable::concrete_schema()}));
}

ConcreteParameters crack_band(crushable::TensionCutoff cutoff)
{
  ConcreteParameters m = crack_band();
  m.tension_cutoff = cutoff;
  return m;
}

ConcreteParameters crack_band(crushable::CrackDamage cracks)
{
  ConcreteParameters m = crack_band();
  m.cracks = cracks;
  return m;
}

constexpr crushable::TensionCutoff kCutoffs[] = {crushable::TensionCutoff::principal, crushable::TensionCutoff::mean};
const char *name_of(crushable::TensionCutoff c) { return c == crushable::TensionCutoff::principal ? "principal" : "mean"; }
constexpr crushable::CrackDamage kCrackModes[] = {crushable::CrackDamage::isotropic, crushable::CrackDamage::oriented};
const char *name_of(crushable::CrackDamage c) { return c == crushable::CrackDamage::isotropic ? "isotropic" : "oriented"; }

// The laws' variants: both cut-offs with isotropic cracks, and the principal one with oriented
// cracks, each without friction; with friction (hjc for each, closed_cracks for oriented cracks)
// only where a test says so (it changes what a failed point carries)
std::vector<ConcreteParameters> all_variants(bool with_friction = false)
{
  std::vector<ConcreteParameters> out;
  for (const auto cutoff : kCutoffs) out.push_back(crack_band(cutoff));
  out.push_back(crack_band(crushable::CrackDamage::oriented));
  if (with_friction) {
    const std::size_t n = out.size();
    for (std::size_t k = 0; k < n; ++k) {
      out.push_back(out[k]);
      out.back().friction = crushable::Friction::hjc;
    }
    out.push_back(crack_band(crushable::CrackDamage::oriented));
    out.back().friction = crushable::Friction::closed_cracks;
  }
  return out;
}
std::string name_of(const ConcreteParameters &m)
{
  return std::string(name_of(m.tension_cutoff)) + ", " + name_of(m.cracks) +
      (m.friction == crushable::Friction::hjc ? ", friction hjc"
                                               : m.friction == crushable::Friction::closed_cracks ? ", friction closed_cracks" : "");
}

// A crack has gone through the point: it failed (isotropic cracks raise D to 1) or one of its
// oriented cracks has softened through (d_i > 0.95).
bool cracked_through(const ConcreteState &st)
{
  if (st.failed) return true;
  for (const double d : st.crack_damage)
    if (d > crushable::kFailureDamage) return true;
  return false;
}

Mat3 uniaxial_strain(double rate)
{
  Mat3 L = Mat3::Zero();
  L(0, 0) = rate;
  return L;
}

}    // namespace

TEST(CrackBand, TheFileSelectsTheLawAndItsPublishedConstants)
{
  const auto m = crack_band();
  EXPECT_EQ(m.damage_law, crushable::DamageLaw::crack_band);
  EXPECT_DOUBLE_EQ(m.G_F, 146.6);
  EXPECT_DOUBLE_EQ(m.T_bar * m.sigma_0, 0.083 * 48e6);
}

TEST(CrackBand, MalvarRossDifByHand)
{
  // f'_c = 48 MPa: delta = 1/(1 + 8 * 4.8) = 0.025381, beta = 10^(6 delta - 2) = 0.014199
  const auto m = crack_band();
  EXPECT_NEAR(crushable::tensile_dif(m, 1e-6), 1.0, 1e-12);
  EXPECT_NEAR(crushable::tensile_dif(m, 1e-3), std::pow(1e3, 0.025381), 1e-4);
  EXPECT_NEAR(crushable::tensile_dif(m, 1.0), 1.4201, 1e-3);
  EXPECT_NEAR(crushable::tensile_dif(m, 100.0), 0.014199 * std::cbrt(1e8), 2e-3);    // 6.591
  // held at the data's highest rate, 157 /s, beyond it
  EXPECT_NEAR(crushable::tensile_dif(m, 1e4), 0.014199 * std::cbrt(1.57e8), 2e-3);    // 7.658
  EXPECT_DOUBLE_EQ(crushable::tensile_dif(m, 1e4), crushable::tensile_dif(m, 157.0));
  // continuous where the exponent changes
  EXPECT_NEAR(crushable::tensile_dif(m, 1.0 - 1e-9), crushable::tensile_dif(m, 1.0 + 1e-9), 1e-8);
}

TEST(CrackBand, HjcFailureStainHasTheMinimumAndThePapersTwoPoints)
{
  const auto m = crack_band();
  // D_1 (P* + T*)^D_2: 0.04 * 0.083 = 0.0033 at P* = 0 and 0.01 at P* = 1/6 (the paper's Sec. 4.1
  // calibration points), with HJC's floor EFMIN = 0.01 below P* = 1/6 and in tension
  EXPECT_DOUBLE_EQ(crushable::hjc_failure_strain(m, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(crushable::hjc_failure_strain(m, -1e6), 0.01);
  EXPECT_NEAR(crushable::hjc_failure_strain(m, m.sigma_0 / 6.0), 0.01, 1e-4);
  EXPECT_NEAR(crushable::hjc_failure_strain(m, m.sigma_0), 0.04 * 1.083, 1e-9);
}

// Uniaxial strain pulled at a constant rate: the largest tension the point carries, its spall
// strength, is the dynamic strength T DIF(rate), as axial stress with tension_cutoff principal and as
// mean tension -p with tension_cutoff mean; it falls to zero as the cracks open.
TEST(CrackBand, SpallStrengthUnderUniaxialStrainIsTTimesDifAtThreeRates)
{
  for (const auto &m : all_variants()) {
    const double T = m.T_bar * m.sigma_0;
    for (const double rate : {1.0, 30.0, 150.0}) {
      ConcreteState st;
      const double dt = 2e-6 / rate;    // 2e-6 strain a step
      double peak_tension = 0.0, t = 0.0;
      int steps = 0;
      while (!cracked_through(st) && steps < 100000) {
        const auto u =
            crushable::concrete_update(m, uniaxial_strain(rate), dt, t, st, crushable::PointExtent{nullptr, 0, 1e-3});
        peak_tension =
            std::max(peak_tension, m.tension_cutoff == crushable::TensionCutoff::principal ? u.sigma(0, 0) : -st.p);
        t += dt;
        ++steps;
      }
      ASSERT_TRUE(cracked_through(st)) << name_of(m) << " rate " << rate;
      const double expected = T * crushable::tensile_dif(m, rate);
      EXPECT_NEAR(peak_tension, expected, 0.10 * expected) << name_of(m) << " rate " << rate << " /s";
      EXPECT_GT(st.crack_strain, 0.0);
      if (m.cracks == crushable::CrackDamage::oriented) {
        EXPECT_NEAR(std::fabs(st.crack_normal1.x()), 1.0, 1e-9) << "the crack opens normal to the pull";
        EXPECT_EQ(st.D, 0.0) << "a crack does not damage the concrete between cracks";
      }
    }
  }
}

namespace {

// A bar of cubes of edge h along x, each split into six tetrahedra along its diagonal, in uniaxial
// strain (nodes move along x only), x = 0 held and x = length pulled at v0 after a ramp; the middle
// cell starts with a little damage (the notch). Explicit central differences, lumped mass.
struct BarRun {
  double crack_work = 0.0;      // J, summed over all elements
  double crack_work_notch = 0.0;    // J, of the notched cell's six
  double area = 0.0;            // m^2, the bar's cross-section
  int failed = 0;               // elements cracked through (failed, or an oriented crack through)
  int cracked = 0;              // elements with open cracks
};

BarRun pull_notched_bar(const ConcreteParameters &m, double h, int cells)
{
  const int nn = 4 * (cells + 1);
  std::vector<Vec3d> x(nn);
  for (int i = 0; i <= cells; ++i)
    for (int c = 0; c < 4; ++c) x[4 * i + c] = Vec3d(i * h, (c & 1) * h, ((c >> 1) & 1) * h);
  // Kuhn's six tetrahedra of a cube: 0 -> e_a -> e_a + e_b -> (1,1,1) for each order (a, b, c)
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<std::array<int, 4>> tets;
  for (int i = 0; i < cells; ++i)
    for (const auto &o : orders) {
      int corner[3] = {0, 0, 0};
      std::array<int, 4> t;
      auto node = [&]() { return 4 * (i + corner[0]) + corner[1] + 2 * corner[2]; };
      t[0] = node();
      for (int k = 0; k < 3; ++k) {
        corner[o[k]] = 1;
        t[k + 1] = node();
      }
      std::array<Vec3d, 4> X = {x[t[0]], x[t[1]], x[t[2]], x[t[3]]};
      if (crushable::tet_geometry(X).volume <= 0.0) std::swap(t[2], t[3]);
      tets.push_back(t);
    }
  std::vector<double> mass(nn, 0.0);
  std::vector<ConcreteState> state(tets.size());
  double min_altitude = h;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    std::array<Vec3d, 4> X;
    for (int k = 0; k < 4; ++k) X[k] = x[tets[e][k]];
    const auto g = crushable::tet_geometry(X);
    min_altitude = std::min(min_altitude, g.min_altitude);
    for (int k = 0; k < 4; ++k) mass[tets[e][k]] += 0.25 * m.rho_0 * g.volume;
    if (static_cast<int>(e) / 6 == cells / 2) state[e].D = 0.02;    // the notch
  }
  const double c = std::sqrt((m.K_E + 4.0 / 3.0 * m.G) / m.rho_0);
  const double dt = 0.3 * min_altitude / c;
  const double v0 = 0.2, ramp = 20e-6;    // 10 /s in a 20 mm bar
  std::vector<double> v(nn, 0.0), f(nn, 0.0);
  std::vector<Mat3> sigma(tets.size(), Mat3::Zero());
  BarRun run;
  run.area = h * h;
  double t = 0.0, t_failed = -1.0;
  while (t < 1e-3 && (t_failed < 0.0 || t < t_failed + 20e-6)) {
    // stresses over the step from the mid-step geometry, as fix crushable/tet does
    for (std::size_t e = 0; e < tets.size(); ++e) {
      std::array<Vec3d, 4> X, Xm, V;
      for (int k = 0; k < 4; ++k) {
        X[k] = x[tets[e][k]];
        V[k] = Vec3d(v[tets[e][k]], 0.0, 0.0);
        Xm[k] = X[k] + 0.5 * dt * V[k];
      }
      const auto gm = crushable::tet_geometry(Xm);
      const auto u = crushable::concrete_update(m, crushable::tet_velocity_gradient(gm, V), dt, t, state[e],
                                                crushable::PointExtent{X.data(), 4});
      run.crack_work += u.crack_work * gm.volume;
      if (static_cast<int>(e) / 6 == cells / 2) run.crack_work_notch += u.crack_work * gm.volume;
      sigma[e] = u.sigma;
    }
    for (int n = 0; n < nn; ++n) x[n].x() += dt * v[n];
    t += dt;
    std::fill(f.begin(), f.end(), 0.0);
    for (std::size_t e = 0; e < tets.size(); ++e) {
      std::array<Vec3d, 4> X;
      for (int k = 0; k < 4; ++k) X[k] = x[tets[e][k]];
      const auto fe = crushable::tet_internal_forces(crushable::tet_geometry(X), sigma[e]);
      for (int k = 0; k < 4; ++k) f[tets[e][k]] += fe[k].x();
    }
    for (int n = 0; n < nn; ++n) v[n] += dt * f[n] / mass[n];
    for (int k = 0; k < 4; ++k) {
      v[k] = 0.0;
      v[4 * cells + k] = v0 * std::min(t / ramp, 1.0);
    }
    if (t_failed < 0.0)
      for (int e = 6 * (cells / 2); e < 6 * (cells / 2) + 6; ++e)
        if (cracked_through(state[e])) t_failed = t;
  }
  for (const auto &s : state) {
    run.failed += cracked_through(s) ? 1 : 0;
    run.cracked += s.crack_strain > 0.0 || cracked_through(s) ? 1 : 0;
  }
  return run;
}

}    // namespace

// The crack band: the energy a crack dissipates per unit area is G_F at either element size. With
// tension_cutoff mean it is not (doc/damage_laws.md): the deviator keeps carrying the axial load of
// a cell whose mean tension softens, so the bar does not unload and cracking spreads.
TEST(CrackBand, CrackThroughABarDissipatesGFPerAreaAtTwoElementSizes)
{
  for (const auto cracks : kCrackModes) {
    const auto m = crack_band(cracks);
    for (const auto &[h, cells] : {std::pair<double, int>{1e-3, 21}, std::pair<double, int>{0.5e-3, 41}}) {
      const BarRun run = pull_notched_bar(m, h, cells);
      std::printf("%s, h %g: crack work %.4e J (notched cell %.4e), G_F A %.4e J, %d elements cracked, %d through\n",
                  name_of(m).c_str(), h, run.crack_work, run.crack_work_notch, m.G_F * run.area, run.cracked,
                  run.failed);
      EXPECT_GE(run.failed, 1) << name_of(m) << " h " << h;
      EXPECT_GT(run.crack_work_notch, 0.95 * run.crack_work)
          << name_of(m) << " h " << h << ": the crack stays in the notched cell";
      EXPECT_NEAR(run.crack_work, m.G_F * run.area, 0.10 * m.G_F * run.area) << name_of(m) << " h " << h;
    }
  }
}

TEST(CrackBand, SecondLawAlongRandomHistories)
{
  // no dissipation term is ever negative, D never decreases, theta never falls, and the open
  // cracks never have negative volume; friction's slip only dissipates
  for (const auto &m : all_variants(true)) {
    std::mt19937 gen(2027);
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> size(0.2e-3, 20e-3);
    for (int history = 0; history < 40; ++history) {
      ConcreteState st;
      const double dt = 1e-6;
      double t = 0.0;
      const double bias = 200.0 * n(gen);
      const crushable::PointExtent extent{nullptr, 0, size(gen)};
      for (int step = 0; step < 1500; ++step) {
        Mat3 L;
        for (int i = 0; i < 9; ++i) L(i / 3, i % 3) = 150.0 * n(gen);
        L += bias * Mat3::Identity();
        const ConcreteState before = st;
        const auto u = crushable::concrete_update(m, L, dt, t, st, extent);
        t += dt;
        ASSERT_TRUE(u.reliable);
        ASSERT_GE(u.plastic_work, 0.0);
        ASSERT_GE(u.crack_work, 0.0) << name_of(m) << " history " << history << " step " << step;
        ASSERT_GE(u.damage_heat, 0.0);
        ASSERT_GE(u.fracture_energy, 0.0);
        ASSERT_GE(u.compaction_work, 0.0);
        ASSERT_GE(st.D, before.D);
        ASSERT_LE(st.D, 1.0);
        ASSERT_GE(st.crack_strain, 0.0);
        ASSERT_GE(st.theta, before.theta);
        for (int i = 0; i < 3; ++i) {
          ASSERT_GE(st.crack_damage[i], before.crack_damage[i]) << name_of(m);
          ASSERT_LE(st.crack_damage[i], 1.0);
          ASSERT_GE(st.crack_opening[i], 0.0);
        }
      }
    }
  }
}

// Compression closes the cracks that tension opened before the matrix carries pressure again.
TEST(CrackBand, CompressionClosesOpenCracksFirst)
{
  const auto m = crack_band();
  ConcreteState st;
  const crushable::PointExtent extent{nullptr, 0, 1e-3};
  const double dt = 1e-8;
  double t = 0.0;
  while (st.D < 0.5) {
    crushable::concrete_update(m, uniaxial_strain(100.0), dt, t, st, extent);
    t += dt;
  }
  const double open = st.crack_strain, p_start = st.p;
  ASSERT_GT(open, 0.0);
  ASSERT_LT(p_start, 0.0);
  // compression first unloads the matrix's elastic tension, then closes the cracks at no pressure
  int steps = 0;
  while (st.crack_strain > 0.0 && steps < 100000) {
    crushable::concrete_update(m, uniaxial_strain(-100.0), dt, t, st, extent);
    t += dt;
    ++steps;
    ASSERT_LE(st.p, 1e-6 * m.K_E) << "step " << steps;
  }
  EXPECT_EQ(st.crack_strain, 0.0);
  const double expected = open - p_start / m.K_E;    // crack strain + the elastic tension's strain
  EXPECT_NEAR(steps * dt * 100.0, expected, 0.02 * expected);
}

namespace {

// One point in uniaxial strain along x pulled until its crack has softened through to d = 1 (or,
// isotropic, failed).
ConcreteState cracked_along_x(const ConcreteParameters &m, double &t)
{
  ConcreteState st;
  const double dt = 1e-8;
  while (!st.failed && st.crack_damage[0] < 1.0 && t < 1e-3) {
    crushable::concrete_update(m, uniaxial_strain(100.0), dt, t, st, crushable::PointExtent{nullptr, 0, 1e-3});
    t += dt;
  }
  return st;
}

}    // namespace

// cracks oriented: a point split by one crack is concrete on both sides. It carries compression
// and tension along the crack's plane, with the elastic moduli of the intact concrete, but no
// shear across the crack's plane; with isotropic cracks the same point has failed and carries none.
TEST(CrackBand, OrientedCrackCarriesStressAlongItsPlaneButNoShearAcrossIt)
{
  const auto m = crack_band(crushable::CrackDamage::oriented);
  double t = 0.0;
  const ConcreteState cracked = cracked_along_x(m, t);
  ASSERT_TRUE(cracked_through(cracked));
  ASSERT_FALSE(cracked.failed);
  const crushable::PointExtent extent{nullptr, 0, 1e-3};
  const double dt = 1e-8, rate = 100.0, steps = 100;    // 1e-4 strain
  // compression along y, in the crack's plane, z held: the open crack leaves x free (its closing
  // takes the Poisson strain), so sigma_yy = -(M - lambda^2 / M) strain with M = K + 4/3 G and
  // lambda = K - 2/3 G, and sigma_xx stays 0
  {
    ConcreteState st = cracked;
    Mat3 L = Mat3::Zero();
    L(1, 1) = -rate;
    const Mat3 start = st.s - st.p * Mat3::Identity();
    crushable::ConcreteUpdate u;
    for (int k = 0; k < steps; ++k) u = crushable::concrete_update(m, L, dt, t + k * dt, st, extent);
    const double strain = rate * dt * steps;
    const double M = m.K_E + 4.0 / 3.0 * m.G, lambda = m.K_E - 2.0 / 3.0 * m.G;
    const double expected = (M - lambda * lambda / M) * strain;
    EXPECT_NEAR(start(1, 1) - u.sigma(1, 1), expected, 0.02 * expected);
    EXPECT_LT(std::fabs(u.sigma(0, 0)), 1e-3 * expected);
    EXPECT_EQ(st.D, 0.0);
  }
  // shear in the crack's plane (y-z) is carried at G; shear across it (x-y) is not
  for (const auto &[a, b, carried] : {std::tuple<int, int, bool>{1, 2, true}, std::tuple<int, int, bool>{0, 1, false}}) {
    ConcreteState st = cracked;
    Mat3 L = Mat3::Zero();
    L(a, b) = rate;    // simple shear: gamma = rate t
    crushable::ConcreteUpdate u;
    for (int k = 0; k < steps; ++k) u = crushable::concrete_update(m, L, dt, t + k * dt, st, extent);
    const double elastic = m.G * rate * dt * steps;
    if (carried) EXPECT_NEAR(u.sigma(a, b), elastic, 0.02 * elastic) << a << b;
    else EXPECT_LT(std::fabs(u.sigma(a, b)), 1e-3 * elastic) << a << b;
  }
  // the isotropic law's point cracked the same way has failed and carries nothing in tension
  const auto iso = crack_band(crushable::CrackDamage::isotropic);
  double t_iso = 0.0;
  const ConcreteState failed = cracked_along_x(iso, t_iso);
  EXPECT_TRUE(failed.failed);
}

// cracks oriented: the next crack opens across the first one's plane, at the strength the first
// fixed, and a point cracked through in all three directions is rubble: it fails (D = 1).
TEST(CrackBand, OrientedCracksAreOrthogonalAndThreeFailThePoint)
{
  const auto m = crack_band(crushable::CrackDamage::oriented);
  double t = 0.0;
  ConcreteState st = cracked_along_x(m, t);
  const double T_dyn = st.crack_strength;
  const crushable::PointExtent extent{nullptr, 0, 1e-3};
  const double dt = 1e-8;
  for (int axis = 1; axis < 3; ++axis) {
    Mat3 L = Mat3::Zero();
    L(axis, axis) = 100.0;
    double peak = 0.0;
    int k = 0;
    while (st.crack_damage[axis] <= crushable::kFailureDamage && k++ < 100000) {
      const auto u = crushable::concrete_update(m, L, dt, t, st, extent);
      peak = std::max(peak, u.sigma(axis, axis));
      t += dt;
    }
    EXPECT_NEAR(peak, T_dyn, 0.05 * T_dyn) << "axis " << axis;
    EXPECT_EQ(st.failed, axis == 2) << "axis " << axis;
  }
  crushable::concrete_update(m, Mat3::Zero(), dt, t, st, extent);    // N8: failure the cycle after
  EXPECT_TRUE(st.failed);
  EXPECT_EQ(st.D, 1.0);
  // the rubble's cracks close under compression before it carries pressure
  ASSERT_GT(st.crack_strain, 0.0);
  int k = 0;
  while (st.crack_strain > 0.0 && k++ < 100000) {
    crushable::concrete_update(m, -100.0 * Mat3::Identity(), dt, t, st, extent);
    t += dt;
    ASSERT_LE(st.p, 1e-6 * m.K_E) << "step " << k;
  }
  EXPECT_EQ(st.crack_strain, 0.0);
  for (const double e : st.crack_opening) EXPECT_EQ(e, 0.0);
}

// cracks oriented: the cracks turn with the material (a rigid rotation carries the frame), and
// compression across an open crack first closes it at no stress.
TEST(CrackBand, OrientedCrackTurnsWithTheMaterialAndClosesUnderCompression)
{
  const auto m = crack_band(crushable::CrackDamage::oriented);
  double t = 0.0;
  ConcreteState st = cracked_along_x(m, t);
  const crushable::PointExtent extent{nullptr, 0, 1e-3};
  // a quarter turn about z: the normal goes from x to y
  const double dt = 1e-7, spin = 1e3;
  Mat3 W = Mat3::Zero();
  W(1, 0) = spin;
  W(0, 1) = -spin;
  const int turn = static_cast<int>(std::lround(0.5 * M_PI / (spin * dt)));
  for (int k = 0; k < turn; ++k) crushable::concrete_update(m, W, dt, t + k * dt, st, extent);
  t += turn * dt;
  EXPECT_NEAR(std::fabs(st.crack_normal1.y()), 1.0, 1e-3);
  // compressing along the normal (now y) closes the crack before the stress across it turns compressive
  const double open = st.crack_opening[0];
  ASSERT_GT(open, 0.0);
  Mat3 L = Mat3::Zero();
  L(1, 1) = -100.0;
  const double dt_c = 1e-8;
  int steps = 0;
  double sigma_yy = 0.0;
  while (st.crack_opening[0] > 0.0 && steps < 100000) {
    sigma_yy = crushable::concrete_update(m, L, dt_c, t, st, extent).sigma(1, 1);
    t += dt_c;
    ++steps;
    ASSERT_LE(-sigma_yy, 1e-4 * m.K_E) << "step " << steps;
  }
  EXPECT_NEAR(steps * dt_c * 100.0, open, 0.02 * open);
}
