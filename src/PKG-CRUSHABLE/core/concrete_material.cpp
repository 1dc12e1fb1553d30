// The concrete model (concrete_model.h) as an ElementMaterial: its state packed into 49 doubles by
// name (state_layout.h).
#include "element_material.h"
#include "parameter_file.h"

#include "concrete_model.h"
#include "state_layout.h"

#include <algorithm>
#include <cmath>

namespace crushable {
namespace {

// ConcreteState in packing order (the order of restart files)
constexpr auto kState = state_codec<ConcreteState>(
    state_field("elastic_deformation", "F^E of F = F^E F^D (1)", [](auto &s) -> auto & { return s.FE; }),
    state_field("deviatoric_stress", "deviatoric Cauchy stress, rate form (58) (Pa)", [](auto &s) -> auto & { return s.s; }),
    state_field("pressure", "Cauchy pressure, positive in compression (Pa)", [](auto &s) -> auto & { return s.p; }),
    state_field("porosity", "porosity reduction phi (3)", [](auto &s) -> auto & { return s.phi; }),
    state_field("damage", "damage D (21), or the plastic part's with crack_band", [](auto &s) -> auto & { return s.D; }),
    state_field("plastic_strain", "cumulative effective plastic strain", [](auto &s) -> auto & { return s.lambda; }),
    state_field("temperature", "temperature (K)", [](auto &s) -> auto & { return s.theta; }),
    state_field("failed", "1 once D reached 1", [](auto &s) -> auto & { return s.failed; }),
    state_field("fragmentation_start", "t_F, when D first exceeded D_T (s); < 0 before", [](auto &s) -> auto & { return s.t_F; }),
    state_field("fragmentation_strain", "integral of sqrt(D:D) dt since t_F", [](auto &s) -> auto & { return s.eps_frag; }),
    state_field("fragmentation_rate", "eps_dot of (32) (1/s)", [](auto &s) -> auto & { return s.eps_dot_frag; }),
    state_field("fragment_size", "mean fragment size b of (32) (m)", [](auto &s) -> auto & { return s.b; }),
    state_field("peak_tension", "most tensile pressure reached (Pa, <= 0)", [](auto &s) -> auto & { return s.p_peak_tension; }),
    state_field("crack_strain", "inelastic dilatation of open cracks", [](auto &s) -> auto & { return s.crack_strain; }),
    state_field("crack_band_width", "crack-band width h, fixed at the first crack (m)", [](auto &s) -> auto & { return s.crack_width; }),
    state_field("crack_strength", "T_dyn when the point first cracked (Pa)", [](auto &s) -> auto & { return s.crack_strength; }),
    state_field("tension_strain", "largest principal stretch over the current tension", [](auto &s) -> auto & { return s.tension_strain; }),
    state_field("tension_time", "duration of the current tension (s)", [](auto &s) -> auto & { return s.tension_time; }),
    state_field("crack_normal_1", "normal n_1 of the first oriented crack", [](auto &s) -> auto & { return s.crack_normal1; }),
    state_field("crack_normal_2", "normal n_2 of the second oriented crack", [](auto &s) -> auto & { return s.crack_normal2; }),
    state_field("crack_opening", "opening strain of each oriented crack", [](auto &s) -> auto & { return s.crack_opening; }),
    state_field("crack_damage", "damage d_i of each oriented crack", [](auto &s) -> auto & { return s.crack_damage; }),
    state_field("crack_widths", "crack-band width of each oriented crack (m)", [](auto &s) -> auto & { return s.crack_widths; }));
static_assert(kState.size() == 49, "restart files of clayton_concrete hold 49 doubles a point");
// the slots read without unpacking (every element, every step)
constexpr int kFE = kState.offset("elastic_deformation"), kDeviator = kState.offset("deviatoric_stress"),
              kPressure = kState.offset("pressure"), kPorosity = kState.offset("porosity"),
              kDamage = kState.offset("damage"), kPlasticStrain = kState.offset("plastic_strain"),
              kTemperature = kState.offset("temperature"), kFailed = kState.offset("failed"),
              kFragmentStart = kState.offset("fragmentation_start"), kFragmentRate = kState.offset("fragmentation_rate"),
              kFragmentSize = kState.offset("fragment_size"), kCrackStrain = kState.offset("crack_strain"),
              kCrackNormal1 = kState.offset("crack_normal_1"), kCrackNormal2 = kState.offset("crack_normal_2"),
              kCrackDamage = kState.offset("crack_damage");

class ConcreteMaterial : public ElementMaterial {
 public:
  explicit ConcreteMaterial(const ConcreteParameters &p) : m_(p) {}
  std::string model() const override { return concrete_schema().model; }
  double reference_density() const override { return m_.rho_0; }
  int state_size() const override { return kState.size(); }
  StateLayout state_layout() const override { return kState.layout(); }
  void init_state(double *state, double theta0) const override
  {
    ConcreteState s;
    s.theta = theta0;
    kState.pack(s, state);
  }
  PointResult update(double *state, const Mat3 &L, double dt, double t, const PointExtent &extent) const override
  {
    ConcreteState s = kState.unpack(state);
    const ConcreteUpdate u = concrete_update(m_, L, dt, t, s, extent);
    kState.pack(s, state);
    PointResult r;
    r.sigma = u.sigma;
    r.sound_speed = u.sound_speed;
    r.plastic_work = u.plastic_work;
    r.damage_heat = u.damage_heat;
    r.fracture_energy = u.fracture_energy;
    r.compaction_work = u.compaction_work;
    r.stored_energy = u.stored_energy;
    r.equivalent_rate = u.equivalent_rate;
    r.crack_work = u.crack_work;
    r.reliable = u.reliable;
    if (!u.reliable)
      r.failure = !L.allFinite() ? kNonFiniteVelocityGradient
                                 : "the elastic volume ratio J^E or the pressure, temperature or stress "
                                   "is no longer a positive finite number";
    return r;
  }
  // stress and scalars read the packed state without unpacking it: they are called for every
  // element every step (the old stress of the work, the per-atom output)
  Mat3 stress(const double *state) const override
  {
    return Eigen::Map<const Mat3>(state + kDeviator) - state[kPressure] * Mat3::Identity();
  }
  PointScalars scalars(const double *v) const override
  {
    PointScalars o;
    o.pressure = v[kPressure];
    o.damage = v[kDamage];
    o.porosity = v[kPorosity];
    o.temperature = v[kTemperature];
    o.plastic_strain = v[kPlasticStrain];
    // concrete_density; called for every element every step: no exp where no crack is open
    const double cracks = v[kCrackStrain] > 0.0 ? std::exp(v[kCrackStrain]) : 1.0;
    o.density = m_.rho_0 * (1.0 + v[kPorosity]) / (Eigen::Map<const Mat3>(v + kFE).determinant() * cracks);
    o.fragment_size = v[kFragmentSize];
    o.fragmentation_rate = v[kFragmentRate];
    o.fragmentation_start = v[kFragmentStart];
    o.failed = v[kFailed];
    o.crack_damage = std::max({v[kCrackDamage], v[kCrackDamage + 1], v[kCrackDamage + 2]});
    return o;
  }
  ThroughCracks through_cracks(const double *v) const override
  {
    // the crack frame n_1, n_2, n_3 = n_1 x n_2 (crack i > 0 exists only once n_2 is set)
    const Vec3 n1(v[kCrackNormal1], v[kCrackNormal1 + 1], v[kCrackNormal1 + 2]);
    const Vec3 n2(v[kCrackNormal2], v[kCrackNormal2 + 1], v[kCrackNormal2 + 2]);
    const std::array<Vec3, 3> frame{n1, n2, n1.cross(n2)};
    ThroughCracks out;
    for (int i = 0; i < 3; ++i)
      if (v[kCrackDamage + i] > kFailureDamage && frame[i].squaredNorm() > 0.0) out.normal[out.count++] = frame[i];
    return out;
  }
  double sound_speed(const double *state) const override
  {
    const ConcreteState s = kState.unpack(state);
    const double JE = s.FE.determinant();
    // Beyond 1% of elastic dilatation the concrete has failed in tension (D = 1 at p = -T_bar
    // sigma_0 comes at a dilatation near 1e-4) and carries no pressure; the cubic of (59) then says
    // nothing about wave speed, and its mu_bar^2 term grows without bound as a particle of debris
    // spreads (its density m / V, pores included, falling with it): such material has the wave
    // speed of the intact matrix, sqrt((K_E + 4/3 G (1 - D)) / rho_0).
    if (JE > 1.01) return std::sqrt((m_.K_E + 4.0 / 3.0 * m_.G * (1.0 - s.D)) / m_.rho_0);
    const double K = std::max(concrete_tangent_bulk(m_, JE, s.phi), m_.K_E);
    return std::sqrt((K + 4.0 / 3.0 * m_.G * (1.0 - s.D)) / concrete_density(m_, s));
  }
  double conductivity() const override { return m_.kappa; }
  double specific_heat() const override { return m_.c_hat; }
  void add_temperature(double *state, double dtheta) const override { state[kTemperature] += dtheta; }

 private:
  ConcreteParameters m_;
};

}    // namespace

std::unique_ptr<ElementMaterial> make_concrete_material(const ParameterSet &set)
{
  return std::make_unique<ConcreteMaterial>(concrete_parameters(set));
}

}    // namespace crushable
