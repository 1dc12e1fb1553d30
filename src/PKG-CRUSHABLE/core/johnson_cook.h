// Johnson-Cook metal: hypoelastic-plastic update with Mie-Gruneisen pressure, adiabatic heating and
// Johnson-Cook fracture. MGIS-style: the state at the start of the step goes in, the state at the
// end comes out, and a status says whether the result can be trusted. Equations and every choice
// made where the sources are silent: doc/metals.md.
//
//   sigma_y = (A + B eps_p^n) (1 + C ln max(eps_dot/eps_dot_0, 1)) (1 - T*^m),
//   T* = (theta - T_room) / (T_melt - T_room) clamped to [0, 1],
//   eps_f = [D1 + D2 exp(D3 sigma*)] [1 + D4 ln max(eps_dot/eps_dot_0, 1)] [1 + D5 T*],
//   sigma* = -p / sigma_eq,  D += d eps_p / eps_f.
#pragma once

#include "metal_parameters.h"
#include "mie_gruneisen.h"
#include "tensor.h"

namespace crushable {

struct MetalState {
  Mat3 s = Mat3::Zero();    // deviatoric Cauchy stress
  double eps_p = 0.0;       // equivalent plastic strain
  double theta = 0.0;       // temperature (K); initial_metal_state() sets T_room
  double e = 0.0;           // specific internal energy (J/kg) relative to the reference state
  double D = 0.0;           // Johnson-Cook damage (accumulated also when fracture is off)
  double rho = 0.0;         // mass density; initial_metal_state() sets rho_0
  bool failed = false;      // D reached 1 with fracture on: no deviatoric stress, no tension
};

// The undeformed, unstressed state at room temperature: s = 0, theta = T_room, rho = rho_0.
MetalState initial_metal_state(const MetalParameters &p);

struct MetalUpdate {
  Mat3 sigma = Mat3::Zero();    // Cauchy stress at the end of the step: s - p I
  double sound_speed = 0.0;     // elastic longitudinal wave speed sqrt(c_b^2 + 4G/(3 rho)), c_b the
                                // Mie-Gruneisen bulk sound speed; c_b alone once failed. For h/c.
  double plastic_work = 0.0;    // sigma_y d eps_p of this step (J/m^3, per current volume)
  double equivalent_rate = 0.0;    // sqrt(2/3 D':D') of L (the erosion strain's rate)
  bool reliable = false;        // false: the state was left unchanged; cut the step or stop
  double pressure = 0.0;        // p at the end of the step (positive in compression)
  EosStatus eos = EosStatus::ok;    // why the step is unreliable, when the EOS is the reason
};

// One step of length dt under the velocity gradient L (constant over the step), in place on state.
MetalUpdate johnson_cook_update(const MetalParameters &p, const Mat3 &L, double dt, MetalState &state);

// The pieces of the update, for tests and diagnostics.
double homologous_temperature(const MetalParameters &p, double theta);    // T* in [0, 1]
double johnson_cook_flow_stress(const MetalParameters &p, double eps_p, double eps_dot, double theta);
double johnson_cook_fracture_strain(const MetalParameters &p, double triaxiality, double eps_dot,
                                    double theta);
MieGruneisen mie_gruneisen_of(const MetalParameters &p);

// Smallest fracture strain used in D += d eps_p / eps_f (guards eps_f <= 0 from negative D1..D5).
constexpr double kMinFractureStrain = 1e-12;

}    // namespace crushable
