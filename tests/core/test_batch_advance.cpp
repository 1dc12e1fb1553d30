// ElementMaterial::advance (a batch of points, the particles' update's entry point) against
// update point by point, for every registered model along random histories: the same states and
// results to the bit (to round-off once a model vectorises its batch).
#include "core/element_material.h"
#include "core/material_registry.h"

#include "gtest/gtest.h"

#include <random>
#include <string>
#include <vector>

namespace {

using crushable::Mat3;

TEST(BatchAdvance, EqualsPointByPointUpdatesOnRandomHistories)
{
  const char *const files[] = {"SAC7_oriented_cracks_friction.crushable", "SAC7.crushable", "tungsten_alloy.crushable",
                               "steel_4340.crushable", "SAC7_hjc.crushable"};
  constexpr int kPoints = 11, kSteps = 300;
  const double dt = 2e-8;
  for (const char *f : files) {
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
      for (int k = 0; k < kPoints; ++k) {
        const crushable::PointResult r = mat->update(&single[k * n], L[k], dt, step * dt, extents[k]);
        ASSERT_EQ(r.reliable, results[k].reliable) << f << " point " << k << " step " << step;
        EXPECT_EQ(r.sigma, results[k].sigma) << f;
        EXPECT_EQ(r.sound_speed, results[k].sound_speed) << f;
        EXPECT_EQ(r.plastic_work, results[k].plastic_work) << f;
        EXPECT_EQ(r.damage_heat, results[k].damage_heat) << f;
        EXPECT_EQ(r.fracture_energy, results[k].fracture_energy) << f;
        EXPECT_EQ(r.compaction_work, results[k].compaction_work) << f;
        EXPECT_EQ(r.equivalent_rate, results[k].equivalent_rate) << f;
      }
      ASSERT_EQ(batched, single) << f << " step " << step;
    }
    // the histories reached past the elastic range
    double damage = 0.0;
    for (int k = 0; k < kPoints; ++k) damage = std::max(damage, mat->scalars(&batched[k * n]).damage);
    EXPECT_GT(damage, 0.0) << f;
  }
}

}    // namespace
