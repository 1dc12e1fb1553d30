// Clayton's crushable-solid model for concrete: the constitutive update of the paper's Table 2.
//
// (velocity gradient L, time step dt, start state) -> (Cauchy stress, end state, energies).
// Equation numbers are the paper's; N1..N9 are the checked readings in the project's reading notes.
// Documented choices where the paper is silent are marked CHOICE and collected in doc/concrete.md.
#pragma once

#include "concrete_parameters.h"
#include "tensor.h"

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
// Flow stress of eq. (20) with the tension branch and rate factor of N7 and the S_max cap.
double hjc_flow_stress(const ConcreteParameters &m, double p, double D, double eps_dot);
// Mean fragment dimension (32), N4.
double fragment_dimension(const ConcreteParameters &m, double D, double rho, double eps_dot);

// One explicit step of Table 2. `t` is the time at the start of the step.
ConcreteUpdate concrete_update(const ConcreteParameters &m, const Mat3 &L, double dt, double t,
                               ConcreteState &state);

// Current mass density rho = rho_0 (1 + phi) / J^E (balance of mass (6) with J^D = 1/(1+phi), (3)).
double concrete_density(const ConcreteParameters &m, const ConcreteState &state);

// Failure threshold of N8: once D exceeds it, the next cycle sets D = 1.
constexpr double kFailureDamage = 0.95;

}    // namespace crushable
