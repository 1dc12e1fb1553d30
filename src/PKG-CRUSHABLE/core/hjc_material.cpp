// The Holmquist-Johnson-Cook concrete (hjc_model.h) as an ElementMaterial: its state packed into 17
// doubles by name (state_layout.h).
#include "element_material.h"
#include "parameter_file.h"

#include "hjc_lanes.h"
#include "lane_batch.h"
#include "hjc_model.h"
#include "state_layout.h"

#include <algorithm>
#include <cmath>

namespace crushable {
namespace {

// HjcState in packing order (the order of restart files)
constexpr auto kState = state_codec<HjcState>(
    state_field("deviatoric_stress", "deviatoric Cauchy stress (Pa)", [](auto &s) -> auto & { return s.s; }),
    state_field("density", "mass density (kg/m^3)", [](auto &s) -> auto & { return s.rho; }),
    state_field("mu_max", "largest volumetric strain rho/rho_0 - 1 reached", [](auto &s) -> auto & { return s.mu_max; }),
    state_field("mu_plastic", "plastic volumetric strain of crushing", [](auto &s) -> auto & { return s.mu_p; }),
    state_field("pressure", "pressure, positive in compression (Pa)", [](auto &s) -> auto & { return s.p; }),
    state_field("damage", "damage D", [](auto &s) -> auto & { return s.D; }),
    state_field("plastic_strain", "equivalent plastic strain", [](auto &s) -> auto & { return s.eps_p; }),
    state_field("temperature", "temperature (K)", [](auto &s) -> auto & { return s.theta; }),
    state_field("failed", "1 once D reached 1", [](auto &s) -> auto & { return s.failed; }));
static_assert(kState.size() == 17, "restart files of hjc_concrete hold 17 doubles a point");
// the slots read without unpacking (every element, every step)
constexpr int kDeviator = kState.offset("deviatoric_stress"), kDensity = kState.offset("density"),
              kMuMax = kState.offset("mu_max"), kMuPlastic = kState.offset("mu_plastic"),
              kPressure = kState.offset("pressure"), kDamage = kState.offset("damage"),
              kPlasticStrain = kState.offset("plastic_strain"), kTemperature = kState.offset("temperature"),
              kFailed = kState.offset("failed");

class HjcMaterial : public ElementMaterial {
 public:
  explicit HjcMaterial(const HjcParameters &p) : m_(p), lanes_(hjc_lane_constants(p)) {}
  std::string model() const override { return hjc_schema().model; }
  double reference_density() const override { return m_.rho_0; }
  int state_size() const override { return kState.size(); }
  StateLayout state_layout() const override { return kState.layout(); }
  void init_state(double *state, double theta0) const override { kState.pack(initial_hjc_state(m_, theta0), state); }
  PointResult update(double *state, const Mat3 &L, double dt, double, const PointExtent &) const override
  {
    HjcState s = kState.unpack(state);
    const HjcUpdate u = hjc_update(m_, L, dt, s);
    kState.pack(s, state);
    PointResult r;
    r.sigma = u.sigma;
    r.sound_speed = u.sound_speed;
    r.plastic_work = u.plastic_work;
    r.compaction_work = u.compaction_work;
    r.stored_energy = u.stored_energy;
    r.equivalent_rate = u.equivalent_rate;
    r.reliable = u.reliable;
    if (!u.reliable)
      r.failure = !L.allFinite() ? kNonFiniteVelocityGradient
                                 : "the density, pressure, temperature or stress is no longer a finite number";
    return r;
  }
  int batch_width() const override { return kHjcLanePoints; }
  // kHjcLanePoints points at a time through the vector lanes (hjc_lanes.h); a point whose step
  // leaves the lanes' common path takes update
  void advance(const PointBatch &b) const override
  {
    if (!(b.dt > 0.0) || !std::isfinite(b.dt)) return ElementMaterial::advance(b);
    auto load = [](HjcLanes &io, int k, const double *st, const Mat3 &L) {
      for (int q = 0; q < 9; ++q) {
        io.L[q][k] = L.data()[q];
        io.s[q][k] = st[kDeviator + q];
      }
      io.rho[k] = st[kDensity];
      io.mu_max[k] = st[kMuMax];
      io.mu_p[k] = st[kMuPlastic];
      io.p[k] = st[kPressure];
      io.D[k] = st[kDamage];
      io.eps_p[k] = st[kPlasticStrain];
      io.theta[k] = st[kTemperature];
    };
    auto store = [this](const HjcLanes &io, int k, double *st, PointResult &r) {
      for (int q = 0; q < 9; ++q) st[kDeviator + q] = io.s[q][k];
      st[kDensity] = io.rho[k];
      st[kMuMax] = io.mu_max[k];
      st[kMuPlastic] = io.mu_p[k];
      st[kPressure] = io.p[k];
      st[kDamage] = io.D[k];
      st[kPlasticStrain] = io.eps_p[k];
      st[kTemperature] = io.theta[k];
      st[kFailed] = io.D[k] >= 1.0 ? 1.0 : 0.0;
      r = PointResult{};
      r.sigma = stress(st);
      r.sound_speed = io.sound_speed[k];
      r.plastic_work = io.plastic_work[k];
      r.compaction_work = io.compaction_work[k];
      r.stored_energy = io.stored_energy[k];
      r.equivalent_rate = io.equivalent_rate[k];
    };
    advance_on_lanes<kHjcLanePoints, HjcLanes>(
        b, load, [&](HjcLanes &io) { hjc_lanes(lanes_, b.dt, io); }, [](const double *) { return false; },
        store, [&](int p) { return update(b.state[p], b.L[p], b.dt, b.t, b.extent[p]); });
  }
  Mat3 stress(const double *state) const override
  {
    return Eigen::Map<const Mat3>(state + kDeviator) - state[kPressure] * Mat3::Identity();
  }
  PointScalars scalars(const double *v) const override
  {
    PointScalars o;
    o.pressure = v[kPressure];
    o.damage = v[kDamage];
    o.porosity = v[kMuPlastic];    // the crushing's plastic volumetric strain (doc/hjc_concrete.md)
    o.temperature = v[kTemperature];
    o.plastic_strain = v[kPlasticStrain];
    o.density = v[kDensity];
    o.failed = v[kFailed];
    return o;    // no fragment size: HJC has no fragment theory
  }
  double sound_speed(const double *v) const override
  {
    const double mu = v[kDensity] / m_.rho_0 - 1.0;
    const HjcVolumetric vol = hjc_pressure(m_, mu, v[kMuMax]);
    return std::sqrt((vol.bulk + 4.0 / 3.0 * m_.G) / v[kDensity]);
  }
  // HJC has no heat conduction: the temperature is adiabatic (doc/hjc_concrete.md)
  double conductivity() const override { return 0.0; }
  double specific_heat() const override { return m_.c_hat; }
  void add_temperature(double *state, double dtheta) const override { state[kTemperature] += dtheta; }

 private:
  HjcParameters m_;
  HjcLaneConstants lanes_;
};

}    // namespace

std::unique_ptr<ElementMaterial> make_hjc_material(const ParameterSet &set)
{
  return std::make_unique<HjcMaterial>(hjc_parameters(set));
}

}    // namespace crushable
