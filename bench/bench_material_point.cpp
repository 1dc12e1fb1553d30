// Nanoseconds per material-point update, per model and regime (issue: material models).
//   build/bin/bench_material_point
#include "core/concrete_model.h"
#include "core/concrete_parameters.h"
#include "core/element_material.h"
#include "core/johnson_cook.h"
#include "core/johnson_cook_lanes.h"
#include "core/vector_lanes.h"

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

namespace {

using crushable::ConcreteState;
using crushable::Mat3;

const crushable::ConcreteParameters &sac7()
{
  static const auto m = crushable::concrete_parameters(
      crushable::read_parameter_file(CRUSHABLE_POTENTIALS "/SAC7.crushable", {crushable::concrete_schema()}));
  return m;
}

// Runs the update on a state prepared by `prepare`, with the velocity gradient L each step;
// the state is reset from the prepared copy every 1000 steps so the regime stays the same.
void run(benchmark::State &bs, const ConcreteState &prepared, const Mat3 &L, double dt)
{
  ConcreteState st = prepared;
  int k = 0;
  double t = 0.0;
  for (auto _ : bs) {
    auto u = crushable::concrete_update(sac7(), L, dt, t, st);
    benchmark::DoNotOptimize(u.sigma);
    t += dt;
    if (++k == 1000) {
      st = prepared;
      k = 0;
    }
  }
  bs.SetItemsProcessed(bs.iterations());
}

Mat3 shear(double rate)
{
  Mat3 L = Mat3::Zero();
  L(0, 1) = rate;
  return L;
}

void BM_ConcreteElastic(benchmark::State &bs)
{
  // below the crush pressure and the flow stress: elastic steps
  run(bs, ConcreteState{}, shear(1e-3) - 1e-3 * Mat3::Identity(), 1e-8);
}

void BM_ConcreteIntactPlastic(benchmark::State &bs)
{
  // on the flow surface under confinement (no damage), crushing each step
  ConcreteState st;
  double t = 0.0;
  while (st.p < 0.3e9) crushable::concrete_update(sac7(), -30.0 * Mat3::Identity(), 1e-6, t += 1e-6, st);
  for (int i = 0; i < 200; ++i) crushable::concrete_update(sac7(), shear(100.0), 1e-6, t += 1e-6, st);
  run(bs, st, shear(100.0) - 1.0 * Mat3::Identity(), 1e-7);
}

void BM_ConcreteFailed(benchmark::State &bs)
{
  ConcreteState st;
  double t = 0.0;
  while (!st.failed) crushable::concrete_update(sac7(), shear(1.0), 1e-6, t += 1e-6, st);
  run(bs, st, shear(100.0) - 10.0 * Mat3::Identity(), 1e-7);
}

// Johnson-Cook 4340 steel in plastic flow (shear with a little compression, fracture accumulating).
void BM_JohnsonCookPlastic(benchmark::State &bs)
{
  static const auto p = crushable::metal_parameters(crushable::read_parameter_file(
      CRUSHABLE_POTENTIALS "/steel_4340.crushable", {crushable::johnson_cook_schema()}));
  crushable::MetalState st = crushable::initial_metal_state(p);
  const Mat3 L = shear(1000.0) - 10.0 * Mat3::Identity();
  for (int i = 0; i < 100; ++i) crushable::johnson_cook_update(p, L, 1e-7, st);    // past yield
  const crushable::MetalState prepared = st;
  int k = 0;
  for (auto _ : bs) {
    auto u = crushable::johnson_cook_update(p, L, 1e-9, st);
    benchmark::DoNotOptimize(u.sigma);
    if (++k == 1000) {
      st = prepared;
      k = 0;
    }
  }
  bs.SetItemsProcessed(bs.iterations());
}

// 1 024 points of one material file through its element interface, point by point (update) and
// as one batch (advance, on the vector lanes of vector_lanes.h where the model has them). Point k
// follows L_k = shear(rate (1 + 1e-3 k)) - squeeze I, its own gradient, so that the lanes do not
// see one point 1 024 times; `prepare` steps of prepare_dt bring it into the regime first.
void run_points(benchmark::State &bs, const char *file, double rate, double squeeze, int prepare,
                double prepare_dt, double dt, bool batch)
{
  const auto mat = crushable::load_element_material(std::string(CRUSHABLE_POTENTIALS "/") + file);
  constexpr int kPoints = 1024;
  const int n = mat->state_size();
  std::vector<double> prepared(kPoints * n);
  std::vector<Mat3> L(kPoints);
  std::vector<crushable::PointExtent> extent(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    mat->init_state(&prepared[k * n], 294.0);
    L[k] = shear(rate * (1.0 + 1e-3 * k)) - squeeze * Mat3::Identity();
    for (int i = 0; i < prepare; ++i) mat->update(&prepared[k * n], L[k], prepare_dt, 0.0, extent[k]);
  }
  std::vector<double> states = prepared;
  std::vector<double *> rows(kPoints);
  std::vector<int> index(kPoints);
  for (int k = 0; k < kPoints; ++k) {
    rows[k] = &states[k * n];
    index[k] = k;
  }
  std::vector<crushable::PointResult> result(kPoints);
  crushable::PointBatch b;
  b.size = kPoints;
  b.index = index.data();
  b.state = rows.data();
  b.L = L.data();
  b.extent = extent.data();
  b.dt = dt;
  b.result = result.data();
  int k = 0;
  for (auto _ : bs) {
    if (batch) {
      mat->advance(b);
    } else {
      for (int p = 0; p < kPoints; ++p) result[p] = mat->update(rows[p], L[p], dt, 0.0, extent[p]);
    }
    benchmark::DoNotOptimize(result.data());
    if (++k == 100) {
      states = prepared;
      k = 0;
    }
  }
  bs.SetItemsProcessed(bs.iterations() * kPoints);
  bs.SetLabel(batch ? crushable::vector_lanes_isa() : "scalar");
}
// 4340 steel in plastic flow (past yield after 100 steps of 1e-7 s)
void BM_JohnsonCookPlasticPointByPoint(benchmark::State &bs)
{
  run_points(bs, "steel_4340.crushable", 1000.0, 10.0, 100, 1e-7, 1e-9, false);
}
void BM_JohnsonCookPlasticBatch(benchmark::State &bs)
{
  run_points(bs, "steel_4340.crushable", 1000.0, 10.0, 100, 1e-7, 1e-9, true);
}
// HJC concrete crushing under confinement, with shear (past the crush pressure after 200 steps of 1e-6 s)
void BM_HjcCrushingPointByPoint(benchmark::State &bs)
{
  run_points(bs, "SAC7_hjc.crushable", 100.0, 30.0, 200, 1e-6, 1e-8, false);
}
void BM_HjcCrushingBatch(benchmark::State &bs) { run_points(bs, "SAC7_hjc.crushable", 100.0, 30.0, 200, 1e-6, 1e-8, true); }

}    // namespace

BENCHMARK(BM_JohnsonCookPlasticPointByPoint);
BENCHMARK(BM_JohnsonCookPlasticBatch);
BENCHMARK(BM_HjcCrushingPointByPoint);
BENCHMARK(BM_HjcCrushingBatch);
BENCHMARK(BM_ConcreteElastic);
BENCHMARK(BM_JohnsonCookPlastic);
BENCHMARK(BM_ConcreteIntactPlastic);
BENCHMARK(BM_ConcreteFailed);
BENCHMARK_MAIN();
