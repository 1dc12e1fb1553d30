// Parameters of Clayton's crushable-solid concrete model (paper Table 1, with reading note N1 of
// doc/paper_notes.md), as read from a material file of model "clayton_concrete". All values in SI.
#pragma once

#include "parameter_file.h"

namespace crushable {

// Damage law of the material file's 'damage' line (doc/damage_laws.md).
enum class DamageLaw {
  paper,         // eq. (21) as read in doc/paper_notes.md: plastic term and threshold-free tension
  crack_band,    // HJC failure strain, tensile cut-off with rate-dependent strength, crack-band softening
};

// Tensile cut-off of damage crack_band: on the largest principal stress, or on the mean tension.
enum class TensionCutoff { principal, mean };

// Cracks of damage crack_band: their damage is the point's one scalar D (isotropic), or each of up
// to three orthogonal cracks fixed in the material has its own damage d_i that acts across its
// plane only, while D is the plastic part's (oriented; doc/damage_laws.md).
enum class CrackDamage { isotropic, oriented };

// Friction of broken concrete under damage crack_band, up to HJC's strength of fully damaged
// concrete, B P*^N, under compression (doc/damage_laws.md): none (a crack's plane carries shear in
// proportion to 1 - d, open or closed; a failed point carries no deviatoric stress, the paper's
// failure rule), closed_cracks (cracks oriented: a closed crack pressed shut slides on friction;
// failed points as none), or hjc (closed cracks, and failed points are rubble with that strength).
enum class Friction { none, closed_cracks, hjc };

struct ConcreteParameters {
  double rho_0;        // reference mass density
  double kappa;        // thermal conductivity (eq. 13, last term)
  double c_hat;        // specific heat
  double K_E;          // initial elastic bulk modulus (eq. 15)
  double K_1, K_2, K_3;    // fully-compacted cubic bulk response (eq. 18)
  double K_2_hat;      // second-order modulus in mu_bar of eq. (59) (Sec. 4.2, N6)
  double G;            // shear modulus (eq. 19)
  double phi_L;        // maximum porosity reduction
  double p_C, p_L;     // crushing and locking pressures (N1: p_L = 0.80 GPa)
  double A, B, C, N;   // HJC strength (eq. 20)
  double eps_dot_0;    // reference strain rate (eq. 20)
  double sigma_0;      // static compressive strength (eq. 20)
  double T_bar;        // normalised maximum tensile pressure (eq. 20, N3)
  double S_max;        // cap on normalised strength (ref. [7], N7)
  double K_C;          // fracture toughness (eqs. 16, 32)
  double omega_C;      // maximum crack density (eq. 32, N4)
  double alpha_hat;    // porosity evolution (eq. 21, N1, N2)
  double kappa_hat;    // damage evolution (eq. 21, N3)
  double pi_D;         // damage evolution, pressure sensitivity (eq. 21, N3)
  double D_T;          // damage threshold of fragmentation (Sec. 3.1)
  // CHOICE C7 (N3): the tensile term of (21) acts only where the tension passes its previous peak
  // (true), or on every growth of tension, ringing included (false, the rate form taken literally).
  bool tension_peak_only;
  DamageLaw damage_law;
  TensionCutoff tension_cutoff;    // damage crack_band's 'tension_cutoff' line
  CrackDamage cracks;              // damage crack_band's 'cracks' line
  Friction friction;               // damage crack_band's 'friction' line
  // damage crack_band (doc/damage_laws.md)
  double D_1, D_2;       // HJC failure strain D_1 (P* + T*)^D_2 (Holmquist et al. 1993)
  double EFMIN;          // HJC minimum failure strain
  double G_F;            // fracture energy (J/m^2), dissipated per unit crack area
  double dif_f_c0;       // Malvar-Ross tensile DIF: reference strength f'_co
  double dif_rate_s;     // quasi-static reference strain rate
  double dif_rate_t;     // rate where the DIF's exponent changes from delta to 1/3
  double dif_rate_max;   // upper end of the rates the DIF law was fitted to: held constant beyond
};

const ModelSchema &concrete_schema();

// Builds the parameters from a file read with concrete_schema(), after the checks that involve
// several parameters: p_L > p_C, and alpha_hat = phi_L sigma_0 / (p_L - p_C) (Sec. 4.1, N1) to 1%.
ConcreteParameters concrete_parameters(const ParameterSet &set);

// Relative tolerance of the alpha_hat identity: Table 1's 0.00614 is 0.3% from 0.00612 (N1).
constexpr double kAlphaHatTolerance = 0.01;

}    // namespace crushable
