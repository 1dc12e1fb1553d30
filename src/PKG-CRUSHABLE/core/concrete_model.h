// Clayton's crushable-solid model for concrete: the constitutive update of the paper's Table 2.
//
// (velocity gradient L, time step dt, start state) -> (Cauchy stress, end state, energies).
// Equation numbers are the paper's; N1..N11 are the project's readings of the paper's ambiguous
// places, with their evidence, in doc/paper_notes.md.
// Documented choices where the paper is silent are marked CHOICE and collected in doc/concrete.md.
#pragma once

#include "concrete_parameters.h"
#include "point_extent.h"
#include "tensor.h"

#include <array>

namespace crushable {

struct ConcreteState {
  Mat3 FE = Mat3::Identity();    // elastic deformation gradient, F = FE FD (1), updated by (60)
  Mat3 s = Mat3::Zero();         // deviatoric Cauchy stress, rate form (58)
  double p = 0.0;                // Cauchy pressure, positive in compression (Pa)
  double phi = 0.0;              // porosity reduction (3), 0 <= phi <= phi_L
  double D = 0.0;                // damage (21), 0 <= D <= 1
  double lambda = 0.0;           // cumulative effective plastic strain (integral of lambda dt)
  double theta = 294.0;          // temperature (K)
  bool failed = false;           // D reached 1 (N8): no deviatoric stress, no tension
  // fragmentation bookkeeping (Table 2, Sec. 3.1, N8)
  double t_F = -1.0;             // time at which D first exceeded D_T; < 0 while it has not
  double eps_frag = 0.0;         // integral of sqrt(D:D) dt while D > D_T
  double eps_dot_frag = 0.0;     // eps_frag / (t - t_F)
  double b = 0.0;                // mean fragment dimension (32); 0 while not fragmenting
  double p_peak_tension = 0.0;    // most tensile pressure reached so far (<= 0), for choice C7
  // damage crack_band (doc/damage_laws.md)
  double crack_strain = 0.0;     // inelastic dilatation of open cracks, ln of the volume they add
  double crack_width = 0.0;      // crack-band width h, fixed when the point first cracks (m)
  double crack_strength = 0.0;   // T_dyn when the point first cracked (Pa); 0 while it has not
  double tension_strain = 0.0;   // integral of the largest principal stretch rate over the current tension
  double tension_time = 0.0;     // duration of the current tension (s); both reset once the point
                                 // is out of tension (sigma_1 <= 0, or p >= 0 with tension_cutoff mean)
  // cracks oriented: up to three orthogonal cracks fixed in the material (rotating with it), with
  // normals n_1, n_2 and n_3 = n_1 x n_2; n_1 = 0 while the point has not cracked, n_2 = 0 until
  // its second crack opens (normal to the largest principal stress in the first one's plane)
  Vec3 crack_normal1 = Vec3::Zero();
  Vec3 crack_normal2 = Vec3::Zero();
  std::array<double, 3> crack_opening{};    // opening strain of each crack (>= 0; 0 when closed)
  std::array<double, 3> crack_damage{};     // damage d_i of each crack, acting across its plane
  std::array<double, 3> crack_widths{};     // crack-band width of each, fixed when it first opens (m)
};

// What one update returns besides the new state. Energies are per unit current volume over the
// step (J/m^3); multiplied by the element volume they enter the global energy balance.
struct ConcreteUpdate {
  Mat3 sigma;                      // Cauchy stress at the end of the step
  double sound_speed = 0.0;        // longitudinal wave speed for the stable time step (m/s)
  double plastic_work = 0.0;       // (25): deviatoric stress times plastic strain increment
  double damage_heat = 0.0;        // (22)/(26): released energy of damage that becomes heat
  double fracture_energy = 0.0;    // (28): K_C^2 omega_C dD / (2 K_E) once D > D_T, to fragments
  double compaction_work = 0.0;    // (24) with (23): dissipation of pore collapse
  double stored_energy = 0.0;      // elastic free energy density at the end of the step (14)
  double equivalent_rate = 0.0;    // sqrt(2/3 D':D') of L, the rate of eq. (20) (and of erosion)
  double crack_work = 0.0;         // damage crack_band: work of opening cracks at the tensile cut-off,
                                   // part of damage_heat + fracture_energy (J/m^3)
  bool reliable = true;            // false if the step produced a non-physical state (J^E <= 0, NaN)
};

// Pressure of the porous or compacted material as a function of the elastic volume ratio J^E and
// the porosity phi: eqs. (15), (18) while phi < phi_L, the cubic in mu_bar (59) once phi = phi_L (N6).
double concrete_pressure(const ConcreteParameters &m, double JE, double phi);
// Tangent bulk modulus -J^E dp/dJ^E of the same curve (for the wave speed).
double concrete_tangent_bulk(const ConcreteParameters &m, double JE, double phi);
// Pressure on the crush curve at porosity phi: phi_dot = alpha_hat <p_dot> / sigma_0 integrated
// from phi = 0 at p_C (N2).
double crush_curve_pressure(const ConcreteParameters &m, double phi);
// Flow stress of eq. (20) with the tension branch and rate factor of N7 and the S_max cap; the
// tension branch closes at p = -T_bar sigma_0.
double hjc_flow_stress(const ConcreteParameters &m, double p, double D, double eps_dot);
// damage crack_band: tensile dynamic increase factor of Malvar and Ross (1998) at strain rate
// `rate`, held constant above dif_rate_max (the data's range) and never below 1.
double tensile_dif(const ConcreteParameters &m, double rate);
// damage crack_band: HJC failure strain max(EFMIN, D_1 (P* + T*)^D_2) at pressure p.
double hjc_failure_strain(const ConcreteParameters &m, double p);
// Mean fragment dimension (32), N4.
double fragment_dimension(const ConcreteParameters &m, double D, double rho, double eps_dot);

// One explicit step of Table 2. `t` is the time at the start of the step; `extent` gives the
// crack-band width of damage crack_band (unused by damage paper).
ConcreteUpdate concrete_update(const ConcreteParameters &m, const Mat3 &L, double dt, double t,
                               ConcreteState &state, const PointExtent &extent = {});

// Current mass density rho = rho_0 (1 + phi) / (J^E exp(crack_strain)) (balance of mass (6) with
// J^D = exp(crack_strain)/(1+phi): (3) and the open cracks of damage crack_band).
double concrete_density(const ConcreteParameters &m, const ConcreteState &state);

// Failure threshold of N8: once D exceeds it, the next cycle sets D = 1.
constexpr double kFailureDamage = 0.95;

}    // namespace crushable
