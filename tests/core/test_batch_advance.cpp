// ElementMaterial::advance (a batch of points, the particles' update's entry point) against
// update point by point, for every registered model along random histories: the same states and
// results, to the bit for the models whose batch is the point-by-point loop, to round-off for
// Johnson-Cook's and HJC's, whose batches run on vector lanes (test_*_lanes.cpp).
#include "core/element_material.h"
#include "core/material_registry.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using crushable::Mat3;

// a and b, values of the same quantity, equal to the bit (exact) or within round-off of its size
void expect_same(double a, double b, double size, bool exact, const char *what, const char *file)
{
  if (exact)
    EXPECT_EQ(a, b) << what << " of " << file;
  else
    EXPECT_LE(std::fabs(a - b), 1e-11 * std::max({std::fabs(a), std::fabs(b), size})) << what << " of " << file;
}

TEST(BatchAdvance, EqualsPointByPointUpdatesOnRandomHistories)
{
  struct Case {
    const char *file;
    bool exact;
  };
  const Case cases[] = {{"SAC7_oriented_cracks_friction.crushable", true}, {"SAC7.crushable", true},
                        {"tungsten_alloy.crushable", false}, {"steel_4340.crushable", false},
                        {"SAC7_hjc.crushable", false}};
  constexpr int kPoints = 11, kSteps = 300;
  const double dt = 2e-8;
  for (const auto &[f, exact] : cases) {
    const auto mat = crushable::load_element_material(std::string(CRUSHABLE_POTENTIALS "/") + f);
    const int n = mat->state_size();
    std::vector<double> batched(kPoints * n), single(kPoints * n);
    for (int k = 0; k < kPoints; ++k) mat->init_state(&batched[k * n], 294.0);
    single = batched;
    std::mt19937 gen(11);
    std::normal_distribution<double> rate(0.0, 2000.0);    // 1/s: compression, tension and shear
    std::vector<Mat3> L(kPoints);
    std::vector<double *> states(kPoints);
    std::vector<crushable::PointExtent> extents(kPoints, crushable::PointExtent{nullptr, 0, 2e-3});
    std::vector<crushable::PointResult> results(kPoints);
    std::vector<int> index(kPoints);
    for (int k = 0; k < kPoints; ++k) {
      states[k] = &batched[k * n];
      index[k] = kPoints - 1 - k;    // members in another order than the arrays
    }
    std::vector<Mat3> base(kPoints);
    for (Mat3 &b : base)
      for (int c = 0; c < 9; ++c) b(c % 3, c / 3) = rate(gen);
    for (int step = 0; step < kSteps; ++step) {
      // each point's history: its own random gradient, turning over the steps (loading and unloading)
      for (int k = 0; k < kPoints; ++k) L[k] = base[k] * std::cos(0.02 * step + k);
      crushable::PointBatch b;
      b.size = kPoints;
      b.index = index.data();
      b.state = states.data();
      b.L = L.data();
      b.extent = extents.data();
      b.dt = dt;
      b.t = step * dt;
      b.result = results.data();
      mat->advance(b);
      std::vector<crushable::PointResult> expected(kPoints);
      for (int k = 0; k < kPoints; ++k) expected[k] = mat->update(&single[k * n], L[k], dt, step * dt, extents[k]);
      for (int k = 0; k < kPoints; ++k) {
        const crushable::PointResult &r = expected[k], &got = results[k];
        ASSERT_EQ(r.reliable, got.reliable) << f << " point " << k << " step " << step;
        const double stress = std::max(r.sigma.norm(), got.sigma.norm());
        for (int q = 0; q < 9; ++q) expect_same(got.sigma.data()[q], r.sigma.data()[q], stress, exact, "stress", f);
        expect_same(got.sound_speed, r.sound_speed, 0.0, exact, "wave speed", f);
        // the energies of a step within round-off of the step's stress work |sigma| eps_dot dt (the
        // plastic work sigma_y (q - sigma_y) / 3G of a point just past yield is a difference)
        const double work = stress * r.equivalent_rate * dt;
        expect_same(got.plastic_work, r.plastic_work, work, exact, "plastic work", f);
        expect_same(got.damage_heat, r.damage_heat, work, exact, "damage heat", f);
        expect_same(got.fracture_energy, r.fracture_energy, work, exact, "fracture energy", f);
        expect_same(got.compaction_work, r.compaction_work, work, exact, "compaction work", f);
        expect_same(got.equivalent_rate, r.equivalent_rate, 0.0, exact, "equivalent rate", f);
      }
      if (exact) {
        ASSERT_EQ(batched, single) << f << " step " << step;
      } else {
        // each state variable within round-off of its largest size over the points
        for (int q = 0; q < n; ++q) {
          double size = 0.0;
          for (int k = 0; k < kPoints; ++k)
            size = std::max({size, std::fabs(batched[k * n + q]), std::fabs(single[k * n + q])});
          for (int k = 0; k < kPoints; ++k)
            ASSERT_LE(std::fabs(batched[k * n + q] - single[k * n + q]), 1e-11 * size)
                << f << " state slot " << q << " point " << k << " step " << step;
        }
      }
    }
    // the histories reached past the elastic range
    double damage = 0.0;
    for (int k = 0; k < kPoints; ++k) damage = std::max(damage, mat->scalars(&batched[k * n]).damage);
    EXPECT_GT(damage, 0.0) << f;
  }
}

}    // namespace
