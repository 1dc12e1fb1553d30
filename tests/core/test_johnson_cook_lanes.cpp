// The vector lanes of the Johnson-Cook step (johnson_cook_lanes.h) against the scalar update
// johnson_cook_update: the same step from the same state, to round-off, along random histories of
// both metals; and the cases the lanes must leave to the scalar update.
#include "core/johnson_cook.h"
#include "core/johnson_cook_lanes.h"
#include "core/vector_lanes.h"
#include "core/metal_parameters.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

using crushable::JohnsonCookLanes;
using crushable::kLanePoints;
using crushable::Mat3;
using crushable::MetalParameters;
using crushable::MetalState;

MetalParameters load(const std::string &name)
{
  return crushable::metal_parameters(crushable::read_parameter_file(
      std::string(CRUSHABLE_POTENTIALS) + "/" + name, {crushable::johnson_cook_schema()}));
}

void put(JohnsonCookLanes &io, int k, const MetalState &st, const Mat3 &L)
{
  for (int q = 0; q < 9; ++q) {
    io.L[q][k] = L.data()[q];
    io.s[q][k] = st.s.data()[q];
  }
  io.eps_p[k] = st.eps_p;
  io.theta[k] = st.theta;
  io.e[k] = st.e;
  io.D[k] = st.D;
  io.rho[k] = st.rho;
}

// |a - b| within a few ulps of the larger of the two and of `scale` (a quantity's typical size: a
// value that passes through 0 keeps the round-off of the terms that made it)
void expect_close(double a, double b, double scale, const char *what)
{
  EXPECT_LE(std::fabs(a - b), 1e-12 * std::max({std::fabs(a), std::fabs(b), scale})) << what << ": " << a << " vs " << b;
}

TEST(JohnsonCookLanes, StepEqualsTheScalarUpdateToRoundOffOnRandomHistories)
{
  std::printf("vector lanes: %s, %d lanes\n", crushable::vector_lanes_isa(),
              crushable::vector_lanes_width());
  // the copy this CPU runs and the build's baseline copy
  using Kernel = void (*)(const crushable::JohnsonCookLaneConstants &, double, JohnsonCookLanes &);
  const Kernel kernels[] = {crushable::johnson_cook_lanes, crushable::johnson_cook_lanes_baseline};
  for (int run = 0; run < 4; ++run) {
    const Kernel lanes = kernels[run / 2];
    const char *file = run % 2 ? "tungsten_alloy.crushable" : "steel_4340.crushable";
    const MetalParameters p = load(file);
    const auto c = crushable::johnson_cook_lane_constants(p);
    std::mt19937 gen(5);
    std::normal_distribution<double> rate(0.0, 3e4);    // 1/s: compression, tension, shear and spin
    MetalState st[kLanePoints];
    Mat3 base[kLanePoints];
    for (int k = 0; k < kLanePoints; ++k) {
      st[k] = crushable::initial_metal_state(p);
      for (int q = 0; q < 9; ++q) base[k].data()[q] = rate(gen);
    }
    const double dt = 5e-9;
    int lane_steps = 0, common = 0, fractured = 0;
    double eps_p_max = 0.0, p_min = 0.0, p_max = 0.0;
    for (int step = 0; step < 1500; ++step) {
      JohnsonCookLanes io;
      Mat3 L[kLanePoints];
      for (int k = 0; k < kLanePoints; ++k) {
        L[k] = base[k] * std::cos(0.01 * step + k);    // loading and unloading
        put(io, k, st[k], L[k]);
      }
      lanes(c, dt, io);
      for (int k = 0; k < kLanePoints; ++k) {
        const bool was_failed = st[k].failed;    // the adapter gives failed points to the scalar update
        const crushable::MetalUpdate u = crushable::johnson_cook_update(p, L[k], dt, st[k]);
        ASSERT_TRUE(u.reliable);
        if (was_failed) continue;
        ++lane_steps;
        if (io.scalar[k] != 0.0) {
          ++fractured;
          continue;
        }
        ++common;
        const double stress_scale = std::max(crushable::von_mises(st[k].s), std::fabs(u.pressure));
        for (int q = 0; q < 9; ++q) expect_close(io.s[q][k], st[k].s.data()[q], stress_scale, "deviator");
        expect_close(io.p[k], u.pressure, stress_scale, "pressure");
        expect_close(io.eps_p[k], st[k].eps_p, 0.0, "plastic strain");
        expect_close(io.theta[k], st[k].theta, 0.0, "temperature");
        expect_close(io.e[k], st[k].e, std::fabs(u.pressure) / p.rho_0, "internal energy");
        expect_close(io.D[k], st[k].D, 0.0, "damage");
        expect_close(io.rho[k], st[k].rho, 0.0, "density");
        expect_close(io.sound_speed[k], u.sound_speed, 0.0, "wave speed");
        expect_close(io.plastic_work[k], u.plastic_work, 0.0, "plastic work");
        expect_close(io.equivalent_rate[k], u.equivalent_rate, 0.0, "equivalent rate");
        eps_p_max = std::max(eps_p_max, st[k].eps_p);
        p_min = std::min(p_min, u.pressure);
        p_max = std::max(p_max, u.pressure);
      }
    }
    // the histories flowed plastically, in tension and compression, and the lanes carried them
    EXPECT_GT(eps_p_max, 0.01) << file;
    EXPECT_LT(p_min, -1e8) << file;
    EXPECT_GT(p_max, 1e8) << file;
    EXPECT_GE(common, 0.99 * lane_steps) << file;
    std::printf("%s, %s copy: %d of %d unfailed lane-steps on the common path, %d left to the scalar update\n", file,
                run / 2 ? "baseline" : "dispatched",
                common, lane_steps, fractured);
  }
}

TEST(JohnsonCookLanes, FailedFracturingAndFastSpinningPointsGoToTheScalarUpdate)
{
  const MetalParameters p = load("steel_4340.crushable");
  ASSERT_TRUE(p.fracture);
  const auto c = crushable::johnson_cook_lane_constants(p);
  Mat3 flow = Mat3::Zero();
  flow(0, 1) = flow(1, 0) = 1e5;    // 1/s, plastic at once from a stress on the yield surface
  MetalState yielding = crushable::initial_metal_state(p);
  for (int i = 0; i < 200; ++i) crushable::johnson_cook_update(p, flow, 1e-8, yielding);
  ASSERT_GT(yielding.eps_p, 0.0);
  ASSERT_LT(yielding.D, 1.0);

  MetalState fracturing = yielding;
  fracturing.D = 1.0 - 1e-12;    // this step's plastic strain takes it past 1
  Mat3 spin = Mat3::Zero();
  spin(0, 1) = 1e7;
  spin(1, 0) = -1e7;    // rotation of 0.1 rad in the step: beyond the series of exp(W dt)
  JohnsonCookLanes io;
  for (int k = 0; k < kLanePoints; ++k) put(io, k, yielding, flow);
  put(io, 1, fracturing, flow);
  put(io, 3, yielding, spin);
  io.L[0][5] = std::nan("");
  crushable::johnson_cook_lanes(c, 1e-8, io);
  EXPECT_EQ(io.scalar[0], 0.0);
  EXPECT_EQ(io.scalar[1], 1.0) << "fracture in the step";
  EXPECT_EQ(io.scalar[3], 1.0) << "large rotation";
  EXPECT_EQ(io.scalar[5], 1.0) << "non-finite velocity gradient";
  // (a failed point is the adapter's to route: it reads the packed flag)
  for (int k : {2, 4, 6, 7}) EXPECT_EQ(io.scalar[k], 0.0) << k;
}

}    // namespace
