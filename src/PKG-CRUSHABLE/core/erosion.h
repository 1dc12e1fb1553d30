// Erosion of an element into a meshless particle (paper Sec. 4.2, reading note N8 of
// doc/paper_notes.md): the criterion and the conservative hand-over of mass and momentum. No
// LAMMPS here.
#pragma once

#include "tensor.h"

#include <array>
#include <cmath>

namespace crushable {

using Vec3d = Eigen::Vector3d;

// Erosion strain, following EPIC [47,62]: the larger of the accumulated equivalent total strain
// eps_eq = integral of sqrt(2/3 D':D') dt (D' the deviator of the rate of deformation) and the
// magnitude of the volumetric (logarithmic) strain |ln(V/V0)|.
// |ln(V/V0)| >= strain is tested as V/V0 outside [exp(-strain), exp(strain)], bounds taken once,
// instead of a logarithm in each of the two tests of every element-step (CHANGELOG.md).
// So a new strain goes through the constructor (the bounds follow it); altitude may be set alone.
struct ErosionCriterion {
  ErosionCriterion(double strain_ = 0.5, double altitude_ = 0.1)
      : strain(strain_), altitude(altitude_), volume_ratio_low(std::exp(-strain_)),
        volume_ratio_high(std::exp(strain_))
  {
  }
  double strain;       // erosion strain (paper Sec. 4.2: 0.5, after [62]); <= 0: never
  double altitude;     // erode once the smallest altitude is below this x its initial value
  bool failed = false;    // erode once the material has failed (the fix tests it; with strain > 0)
  double volume_ratio_low, volume_ratio_high;    // exp(-strain), exp(strain)
};

// Increment of eps_eq over a step with velocity gradient L. fix crushable/tet takes it as
// PointResult::equivalent_rate x dt, the rate the material update has taken anyway (the same value).
inline double equivalent_strain_increment(const Mat3 &L, double dt) { return effective_rate(dev(sym(L))) * dt; }

// Whether an element erodes: its erosion strain reached, or about to invert (volume <= 0, or its
// smallest altitude below criterion.altitude x the initial one).
bool element_erodes(const ErosionCriterion &criterion, double eps_eq, double volume, double volume0,
                    double min_altitude, double min_altitude0);

// The particle an element of mass m becomes, from the velocities of its four nodes, each of which
// gives up m/4 (the lumped share): mass m, velocity the mass average, and the kinetic energy of the
// nodes' motion relative to it, which the conversion removes (>= 0). Momentum is conserved exactly.
struct ParticleFromElement {
  double mass = 0.0;
  Vec3d velocity = Vec3d::Zero();
  double kinetic_energy_removed = 0.0;
};
ParticleFromElement particle_from_element(double m, const std::array<Vec3d, 4> &node_velocity);

}    // namespace crushable
