// The Johnson-Cook metal (johnson_cook.h) as an ElementMaterial: its state packed into 16 doubles by
// name (state_layout.h).
#include "element_material.h"
#include "parameter_file.h"

#include "johnson_cook.h"
#include "johnson_cook_lanes.h"
#include "lane_batch.h"
#include "state_layout.h"

#include <algorithm>
#include <cmath>

namespace crushable {
namespace {

// What a metal point stores: its MetalState and the pressure of its last update (for stress()).
struct MetalPoint {
  MetalState state;
  double p = 0.0;
};

// MetalPoint in packing order (the order of restart files), the pressure last
constexpr auto kState = state_codec<MetalPoint>(
    state_field("deviatoric_stress", "deviatoric Cauchy stress (Pa)", [](auto &m) -> auto & { return m.state.s; }),
    state_field("plastic_strain", "equivalent plastic strain", [](auto &m) -> auto & { return m.state.eps_p; }),
    state_field("temperature", "temperature (K)", [](auto &m) -> auto & { return m.state.theta; }),
    state_field("internal_energy", "specific internal energy from the reference state (J/kg)", [](auto &m) -> auto & { return m.state.e; }),
    state_field("damage", "Johnson-Cook damage D", [](auto &m) -> auto & { return m.state.D; }),
    state_field("density", "mass density (kg/m^3)", [](auto &m) -> auto & { return m.state.rho; }),
    state_field("failed", "1 once D reached 1 with fracture on", [](auto &m) -> auto & { return m.state.failed; }),
    state_field("pressure", "pressure, positive in compression (Pa)", [](auto &m) -> auto & { return m.p; }));
static_assert(kState.size() == 16, "restart files of johnson_cook_metal hold 16 doubles a point");
// the slots read without unpacking (every element, every step)
constexpr int kDeviator = kState.offset("deviatoric_stress"), kPlasticStrain = kState.offset("plastic_strain"),
              kTemperature = kState.offset("temperature"), kEnergy = kState.offset("internal_energy"),
              kDamage = kState.offset("damage"),
              kDensity = kState.offset("density"), kFailed = kState.offset("failed"),
              kPressure = kState.offset("pressure");

MetalState unpack_metal(const double *v) { return kState.unpack(v).state; }

class MetalMaterial : public ElementMaterial {
 public:
  explicit MetalMaterial(const MetalParameters &p) : m_(p), lanes_(johnson_cook_lane_constants(p)) {}
  std::string model() const override { return johnson_cook_schema().model; }
  double reference_density() const override { return m_.rho_0; }
  int state_size() const override { return kState.size(); }
  StateLayout state_layout() const override { return kState.layout(); }
  void init_state(double *state, double theta0) const override
  {
    MetalPoint m{initial_metal_state(m_), 0.0};
    m.state.theta = theta0;
    kState.pack(m, state);
  }
  PointResult update(double *state, const Mat3 &L, double dt, double, const PointExtent &) const override
  {
    MetalPoint m = kState.unpack(state);
    const MetalUpdate u = johnson_cook_update(m_, L, dt, m.state);
    m.p = u.pressure;
    kState.pack(m, state);
    PointResult r;
    r.sigma = u.sigma;
    r.sound_speed = u.sound_speed;
    r.plastic_work = u.plastic_work;
    r.equivalent_rate = u.equivalent_rate;
    r.reliable = u.reliable;
    if (!u.reliable)
      r.failure = u.eos != EosStatus::ok ? describe(u.eos)
                                         : "the velocity gradient or the time step is not finite (a NaN velocity "
                                           "or position)";
    return r;
  }
  int batch_width() const override { return kLanePoints; }
  // kLanePoints points at a time through the vector lanes (johnson_cook_lanes.h); a point whose step
  // leaves the lanes' common path, or that has failed, takes update
  void advance(const PointBatch &b) const override
  {
    if (!(b.dt > 0.0) || !std::isfinite(b.dt)) return ElementMaterial::advance(b);
    auto load = [](JohnsonCookLanes &io, int k, const double *st, const Mat3 &L) {
      for (int q = 0; q < 9; ++q) {
        io.L[q][k] = L.data()[q];
        io.s[q][k] = st[kDeviator + q];
      }
      io.eps_p[k] = st[kPlasticStrain];
      io.theta[k] = st[kTemperature];
      io.e[k] = st[kEnergy];
      io.D[k] = st[kDamage];
      io.rho[k] = st[kDensity];
    };
    auto store = [this](const JohnsonCookLanes &io, int k, double *st, PointResult &r) {
      for (int q = 0; q < 9; ++q) st[kDeviator + q] = io.s[q][k];
      st[kPlasticStrain] = io.eps_p[k];
      st[kTemperature] = io.theta[k];
      st[kEnergy] = io.e[k];
      st[kDamage] = io.D[k];
      st[kDensity] = io.rho[k];
      st[kPressure] = io.p[k];
      r = PointResult{};
      r.sigma = stress(st);
      r.sound_speed = io.sound_speed[k];
      r.plastic_work = io.plastic_work[k];
      r.equivalent_rate = io.equivalent_rate[k];
    };
    advance_on_lanes<kLanePoints, JohnsonCookLanes>(
        b, load, [&](JohnsonCookLanes &io) { johnson_cook_lanes(lanes_, b.dt, io); },
        [](const double *st) { return st[kFailed] != 0.0; }, store,
        [&](int p) { return update(b.state[p], b.L[p], b.dt, b.t, b.extent[p]); });
  }
  // stress and scalars read the packed state without unpacking it: they are called for every
  // element every step (the old stress of the work, the per-atom output)
  Mat3 stress(const double *state) const override
  {
    return Eigen::Map<const Mat3>(state + kDeviator) - state[kPressure] * Mat3::Identity();
  }
  PointScalars scalars(const double *state) const override
  {
    PointScalars o;
    o.pressure = state[kPressure];
    o.damage = state[kDamage];
    o.temperature = state[kTemperature];
    o.plastic_strain = state[kPlasticStrain];
    o.density = state[kDensity];
    o.failed = state[kFailed] != 0.0 ? 1.0 : 0.0;
    return o;
  }
  double sound_speed(const double *state) const override
  {
    const MetalState s = unpack_metal(state);
    const EosResult eos = mie_gruneisen(mie_gruneisen_of(m_), s.rho, s.e);
    const double shear = s.failed ? 0.0 : 4.0 * m_.G / (3.0 * s.rho);
    return std::sqrt(eos.sound_speed * eos.sound_speed + shear);
  }
  // johnson_cook_metal files have no conductivity: metals do not conduct (doc/metals.md)
  double conductivity() const override { return 0.0; }
  double specific_heat() const override { return m_.c_hat; }
  void add_temperature(double *state, double dtheta) const override { state[kTemperature] += dtheta; }

 private:
  MetalParameters m_;
  JohnsonCookLaneConstants lanes_;
};

}    // namespace

std::unique_ptr<ElementMaterial> make_metal_material(const ParameterSet &set)
{
  return std::make_unique<MetalMaterial>(metal_parameters(set));
}

}    // namespace crushable
