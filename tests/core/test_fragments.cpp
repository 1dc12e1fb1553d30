// Fragment statistics (core/fragments.h): the paper's own identities (53)-(57) and the bookkeeping of
// the energetic theory (reading notes N4, N5, N11 of doc/paper_notes.md).
#include "core/crack_planes.h"
#include "core/fragments.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using crushable::CloudParticle;
using crushable::StatisticalCloud;

namespace {
const double kInf = std::numeric_limits<double>::infinity();
// the perforation cloud of Table 3: M = 14 g; N from the nominal fragment b = 9.5 mm / sqrt(3)
StatisticalCloud table3_cloud()
{
  const double b = 9.5e-3 / std::sqrt(3.0), M = 0.014;
  return {M, M / (2440.0 * b * b * b), 180.0};
}
}    // namespace

TEST(Fragments, StatisticalFractionsSumToOne)
{
  const StatisticalCloud c = table3_cloud();
  EXPECT_NEAR(crushable::statistical_mass_fraction(c, 0.0, kInf), 1.0, 1e-14);
  EXPECT_NEAR(crushable::statistical_number_fraction(c, 0.0, kInf), 1.0, 1e-14);
  EXPECT_NEAR(crushable::statistical_speed_mass_fraction(c, 0.0, kInf), 1.0, 1e-12);
  // the decades of Fig. 11(a) add up to what lies between their ends
  double sum = 0.0;
  for (double m = 1e-7; m < 1e-1; m *= 10.0) sum += crushable::statistical_mass_fraction(c, m, 10.0 * m);
  EXPECT_NEAR(sum, crushable::statistical_mass_fraction(c, 1e-7, 1.0), 1e-14);
}

TEST(Fragments, JointDensityGivesTheMomentsOfEqs53To56)
{
  // numerical double integrals of eq. (52): (53) N^-1 int p = 1 (N5: the integral is N), (54)
  // int m p = M, (55) mean speed N^-1 int v p = sqrt(4E/3M) = 2 v_bar, (56) int m v p = sqrt(EM/3) = M v_bar
  const StatisticalCloud c = table3_cloud();
  // midpoint rule in u = sqrt(m) (the speed moment has an integrable m^-1/2 at m = 0); for each
  // mass the speeds span 10 times their spread sqrt(4E / (3 N m))
  const double umax = std::sqrt(40.0 * c.M / c.N);
  const int nu = 4000, nv = 400;
  const double du = umax / nu;
  double p0 = 0.0, pm = 0.0, pv = 0.0, pmv = 0.0;
  for (int a = 0; a < nu; ++a) {
    const double u = (a + 0.5) * du, m = u * u, dm = 2.0 * u * du;
    const double dv = 10.0 * std::sqrt(4.0 * c.energy() / (3.0 * c.N * m)) / nv;
    for (int k = 0; k < nv; ++k) {
      const double v = (k + 0.5) * dv, w = crushable::joint_density(c, m, v) * dm * dv;
      p0 += w;
      pm += m * w;
      pv += v * w;
      pmv += m * v * w;
    }
  }
  EXPECT_NEAR(p0 / c.N, 1.0, 2e-3);
  EXPECT_NEAR(pm / c.M, 1.0, 2e-3);
  EXPECT_NEAR(pv / c.N, 2.0 * c.v_bar, 2e-3 * c.v_bar);
  EXPECT_NEAR(pmv, c.M * c.v_bar, 2e-3 * c.M * c.v_bar);
  EXPECT_NEAR(std::sqrt(c.energy() * c.M / 3.0), c.M * c.v_bar, 1e-12 * c.M * c.v_bar);
}

TEST(Fragments, EnergeticBinsConserveTheCloudsMass)
{
  // fragments rho b^3 (N4), a particle that never fragmented is one fragment of its own mass
  const std::vector<CloudParticle> cloud = {
      {1e-4, 50.0, 2e-3, 2440.0},     // fragments of 2440 x 8e-9 = 1.95e-5 kg, 5.1 of them
      {2e-4, 150.0, 5e-4, 2440.0},    // 3.05e-7 kg each
      {3e-4, 250.0, 0.0, 2440.0},     // never fragmented: one fragment of 3e-4 kg
      {4e-4, 1250.0, 1e-1, 2440.0}};  // b larger than the particle: part of one 2.44 kg fragment
  EXPECT_NEAR(crushable::fragment_mass(cloud[0]), 2440.0 * 8e-9, 1e-18);
  EXPECT_NEAR(crushable::fragment_count(cloud[0]), 1e-4 / (2440.0 * 8e-9), 1e-9);
  EXPECT_EQ(crushable::fragment_mass(cloud[2]), 3e-4);
  EXPECT_NEAR(crushable::fragment_mass(cloud[3]), 2.44, 1e-12);
  EXPECT_NEAR(crushable::fragment_count(cloud[3]), 4e-4 / 2.44, 1e-15);
  // a piece on two symmetry planes of a quarter model: a quarter of one fragment of 4 x 3e-4 kg
  CloudParticle quarter = cloud[2];
  quarter.mirror = 4.0;
  EXPECT_EQ(crushable::fragment_mass(quarter), 1.2e-3);
  EXPECT_EQ(crushable::fragment_count(quarter), 0.25);
  EXPECT_NEAR(crushable::energetic_mass_fractions({quarter}, {1e-3, 2e-3})[0], 1.0, 1e-15);
  const std::vector<double> decades = {1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, 10.0};
  const auto fm = crushable::energetic_mass_fractions(cloud, decades);
  EXPECT_NEAR(fm[1], 0.2, 1e-15);    // 3.05e-7 kg fragments
  EXPECT_NEAR(fm[3], 0.1, 1e-15);    // 1.95e-5 kg
  EXPECT_NEAR(fm[4], 0.3, 1e-15);    // 3e-4 kg
  EXPECT_NEAR(fm[8], 0.4, 1e-15);    // 2.44 kg, not the particle's 4e-4 kg
  double sum = 0.0;
  for (double f : fm) sum += f;
  EXPECT_NEAR(sum, 1.0, 1e-15);
  const std::vector<double> speeds = {0.0, 100.0, 200.0, 300.0, 1000.0};
  const auto fv = crushable::energetic_speed_fractions(cloud, speeds);
  EXPECT_NEAR(fv[0], 0.1, 1e-15);
  EXPECT_NEAR(fv[1], 0.2, 1e-15);
  EXPECT_NEAR(fv[2], 0.3, 1e-15);
  EXPECT_NEAR(fv[3], 0.0, 1e-15);    // 1250 m/s lies beyond the last edge
}

TEST(Fragments, FragmentHeavierThanItsParticleIsNotCapped)
{
  // eq. (32) gives b per material point and nothing caps rho b^3 at m: a particle of mass m with
  // rho b^3 = 4 m is a quarter of one fragment of 4 m, and its mass goes to the bin of 4 m
  const double b = 2e-3, rho = 2440.0, mf = rho * b * b * b, m = mf / 4.0;
  const CloudParticle p{m, 10.0, b, rho};
  EXPECT_NEAR(crushable::fragment_mass(p), 4.0 * m, 1e-15 * mf);
  EXPECT_NEAR(crushable::fragment_count(p), 0.25, 1e-15);
  const std::vector<double> bins = {1e-6, 1e-5, 1e-4};    // m = 4.9e-6 kg, 4 m = 1.95e-5 kg
  const auto f = crushable::energetic_mass_fractions({p}, bins);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_NEAR(f[1], 1.0, 1e-15);
  // four such particles make up one fragment of 4 m
  const std::vector<CloudParticle> four(4, p);
  double count = 0.0;
  for (const auto &q : four) count += crushable::fragment_count(q);
  EXPECT_NEAR(count, 1.0, 1e-15);
  EXPECT_NEAR(crushable::energetic_mass_fractions(four, bins)[1], 1.0, 1e-15);
}

TEST(Fragments, MixedCloudCountsSumOfMassOverFragmentMass)
{
  // particles heavier and lighter than their fragments: count = sum m / (rho b^3), every particle's
  // mass in the bin of its rho b^3, so the bins hold the whole mass and count x fragment mass = m
  const double rho = 2440.0;
  const std::vector<CloudParticle> cloud = {
      {1e-4, 0.0, 2e-3, rho},      // rho b^3 = 1.95e-5 kg < m: 5.12 fragments
      {5e-6, 0.0, 2e-3, rho},      // 1.95e-5 kg > m: 0.256 of one
      {1e-6, 0.0, 1e-2, rho},      // 2.44e-3 kg > m: 4.1e-4 of one
      {2e-5, 0.0, 0.0, rho}};      // never fragmented: one fragment of 2e-5 kg
  double expected = 0.0, M = 0.0;
  for (const auto &p : cloud) {
    const double mf = p.fragment_size > 0.0 ? rho * std::pow(p.fragment_size, 3) : p.mass;
    expected += p.mass / mf;
    M += p.mass;
    EXPECT_NEAR(crushable::fragment_mass(p), mf, 1e-15 * mf);
    EXPECT_NEAR(crushable::fragment_count(p) * crushable::fragment_mass(p), p.mass, 1e-15 * p.mass);
  }
  double count = 0.0;
  for (const auto &p : cloud) count += crushable::fragment_count(p);
  EXPECT_NEAR(count, expected, 1e-12 * expected);
  EXPECT_NEAR(count, 1e-4 / 1.952e-5 + 5e-6 / 1.952e-5 + 1e-6 / 2.44e-3 + 1.0, 1e-9);
  const std::vector<double> decades = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
  const auto f = crushable::energetic_mass_fractions(cloud, decades);
  EXPECT_NEAR(f[0], 0.0, 1e-15);
  EXPECT_NEAR(f[1], (1e-4 + 5e-6 + 2e-5) / M, 1e-15);    // the 1.95e-5 and 2e-5 kg fragments
  EXPECT_NEAR(f[3], 1e-6 / M, 1e-15);                     // the 2.44e-3 kg fragment's part
  double sum = 0.0;
  for (double x : f) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

// A crack through a point splits it in two halves along its normal, two cracks in four quarters:
// neighbours on the same side of every crack touch the same part, the others another one.
TEST(Fragments, CracksThroughAPointSplitItIntoHalvesAndQuarters)
{
  using crushable::Vec3;
  crushable::ThroughCracks none, one, two;
  one.count = 1;
  one.normal[0] = Vec3::UnitX();
  two.count = 2;
  two.normal[0] = Vec3::UnitX();
  two.normal[1] = Vec3::UnitY();
  const Vec3 ahead(1, 0.2, 0), behind(-1, 0.3, 0.1), aside(0.1, 1, 0), below(0.2, -1, 0);
  for (const Vec3 &r : {ahead, behind, aside, below}) EXPECT_EQ(crushable::crack_side(none, r), 0);
  // one crack across x: ahead and aside are beyond it, behind is not
  EXPECT_NE(crushable::crack_side(one, ahead), crushable::crack_side(one, behind));
  EXPECT_EQ(crushable::crack_side(one, ahead), crushable::crack_side(one, aside));
  EXPECT_EQ(crushable::crack_side(one, aside), crushable::crack_side(one, below));
  // a second across y separates aside from below; the four directions touch the four quarters
  EXPECT_NE(crushable::crack_side(two, aside), crushable::crack_side(two, below));
  const Vec3 back_below(-1, -1, 0);
  std::vector<int> parts;
  for (const Vec3 &r : {ahead, behind, below, back_below}) parts.push_back(crushable::crack_side(two, r));
  std::sort(parts.begin(), parts.end());
  EXPECT_EQ(parts, (std::vector<int>{0, 1, 2, 3}));
}
