// The vector lanes of the Holmquist-Johnson-Cook step (hjc_lanes.h) against the scalar update
// hjc_update: the same step from the same state, to round-off, along random histories that crush,
// lock, crack in tension and fail; both copies of the kernel.
#include "core/hjc_lanes.h"
#include "core/hjc_model.h"
#include "core/hjc_parameters.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

using crushable::HjcLanes;
using crushable::HjcState;
using crushable::kHjcLanePoints;
using crushable::Mat3;

crushable::HjcParameters sac7_hjc()
{
  return crushable::hjc_parameters(
      crushable::read_parameter_file(std::string(CRUSHABLE_POTENTIALS) + "/SAC7_hjc.crushable", {crushable::hjc_schema()}));
}

void put(HjcLanes &io, int k, const HjcState &st, const Mat3 &L)
{
  for (int q = 0; q < 9; ++q) {
    io.L[q][k] = L.data()[q];
    io.s[q][k] = st.s.data()[q];
  }
  io.rho[k] = st.rho;
  io.mu_max[k] = st.mu_max;
  io.mu_p[k] = st.mu_p;
  io.p[k] = st.p;
  io.D[k] = st.D;
  io.eps_p[k] = st.eps_p;
  io.theta[k] = st.theta;
}

// |a - b| within round-off of the larger of the two and of `scale`, the quantity's typical size
void expect_close(double a, double b, double scale, const char *what)
{
  EXPECT_LE(std::fabs(a - b), 1e-12 * std::max({std::fabs(a), std::fabs(b), scale})) << what << ": " << a << " vs " << b;
}

TEST(HjcLanes, StepEqualsTheScalarUpdateToRoundOffOnRandomHistories)
{
  const crushable::HjcParameters m = sac7_hjc();
  const auto c = crushable::hjc_lane_constants(m);
  using Kernel = void (*)(const crushable::HjcLaneConstants &, double, HjcLanes &);
  const Kernel kernels[] = {crushable::hjc_lanes, crushable::hjc_lanes_baseline};
  for (int run = 0; run < 2; ++run) {
    std::mt19937 gen(7);
    std::normal_distribution<double> rate(0.0, 3e4);    // 1/s
    HjcState st[kHjcLanePoints];
    Mat3 base[kHjcLanePoints];
    for (int k = 0; k < kHjcLanePoints; ++k) {
      st[k] = crushable::initial_hjc_state(m, 294.0);
      for (int q = 0; q < 9; ++q) base[k].data()[q] = rate(gen);
      // a compressive bias on half of the points, so that they crush and lock
      if (k % 2 == 0) base[k] -= 4e4 * Mat3::Identity();
    }
    const double dt = 5e-9;
    int lane_steps = 0, common = 0;
    double mu_max = 0.0, p_min = 0.0, work = 0.0, compaction = 0.0;
    int failed = 0;
    for (int step = 0; step < 1500; ++step) {
      HjcLanes io;
      Mat3 L[kHjcLanePoints];
      for (int k = 0; k < kHjcLanePoints; ++k) {
        L[k] = base[k] * std::cos(0.01 * step + k);    // loading and unloading
        put(io, k, st[k], L[k]);
      }
      kernels[run](c, dt, io);
      for (int k = 0; k < kHjcLanePoints; ++k) {
        const crushable::HjcUpdate u = crushable::hjc_update(m, L[k], dt, st[k]);
        ASSERT_TRUE(u.reliable);
        ++lane_steps;
        if (io.scalar[k] != 0.0) continue;
        ++common;
        const double stress = std::max(crushable::von_mises(st[k].s), std::fabs(st[k].p));
        // the step's work |sigma| eps_dot dt and the stored energy: the scales of the energies
        const double step_work = std::max(stress * u.equivalent_rate, stress * std::fabs(L[k].trace())) * dt;
        for (int q = 0; q < 9; ++q) expect_close(io.s[q][k], st[k].s.data()[q], stress, "deviator");
        expect_close(io.p[k], st[k].p, stress, "pressure");
        expect_close(io.rho[k], st[k].rho, 0.0, "density");
        expect_close(io.mu_max[k], st[k].mu_max, 1e-3, "mu_max");
        expect_close(io.mu_p[k], st[k].mu_p, 1e-3, "mu_p");
        expect_close(io.D[k], st[k].D, 0.0, "damage");
        expect_close(io.eps_p[k], st[k].eps_p, 0.0, "plastic strain");
        expect_close(io.theta[k], st[k].theta, 0.0, "temperature");
        expect_close(io.sound_speed[k], u.sound_speed, 0.0, "wave speed");
        expect_close(io.plastic_work[k], u.plastic_work, step_work, "plastic work");
        expect_close(io.compaction_work[k], u.compaction_work, step_work, "compaction work");
        expect_close(io.stored_energy[k], u.stored_energy, 0.0, "stored energy");
        expect_close(io.equivalent_rate[k], u.equivalent_rate, 0.0, "equivalent rate");
        mu_max = std::max(mu_max, st[k].mu_max);
        p_min = std::min(p_min, st[k].p);
        work += u.plastic_work;
        compaction += u.compaction_work;
      }
    }
    for (const HjcState &s : st) failed += s.failed ? 1 : 0;
    // the histories crushed past locking, pulled to the cut-off, flowed, and some points failed
    EXPECT_GT(mu_max, m.mu_plock);
    EXPECT_LT(p_min, -0.5 * m.T);
    EXPECT_GT(work, 0.0);
    EXPECT_GT(compaction, 0.0);
    EXPECT_GT(failed, 0);
    EXPECT_GE(common, 0.99 * lane_steps);
    std::printf("hjc lanes, %s copy: %d of %d lane-steps on the common path, %d of %d points failed\n",
                run ? "baseline" : "dispatched", common, lane_steps, failed, kHjcLanePoints);
  }
}

TEST(HjcLanes, FastSpinningAndNonFinitePointsGoToTheScalarUpdate)
{
  const crushable::HjcParameters m = sac7_hjc();
  const auto c = crushable::hjc_lane_constants(m);
  const HjcState st = crushable::initial_hjc_state(m, 294.0);
  Mat3 squeeze = -1e3 * Mat3::Identity();
  Mat3 spin = Mat3::Zero();
  spin(0, 1) = 1e7;
  spin(1, 0) = -1e7;    // 0.1 rad in a step of 1e-8 s: beyond the series of exp(W dt)
  HjcLanes io;
  for (int k = 0; k < kHjcLanePoints; ++k) put(io, k, st, squeeze);
  put(io, 2, st, spin);
  io.L[4][6] = std::nan("");
  crushable::hjc_lanes(c, 1e-8, io);
  EXPECT_EQ(io.scalar[2], 1.0) << "large rotation";
  EXPECT_EQ(io.scalar[6], 1.0) << "non-finite velocity gradient";
  for (int k : {0, 1, 3, 4, 5, 7}) EXPECT_EQ(io.scalar[k], 0.0) << k;
}

}    // namespace
