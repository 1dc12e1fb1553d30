// The 4-node tetrahedron of the explicit finite elements: one integration point, lumped mass.
// Geometry, velocity gradient, internal nodal forces, artificial bulk viscosity and the stable time
// step, in plain C++ (the LAMMPS element style gathers node positions and velocities, calls these,
// and scatters the forces).
#pragma once

#include "tensor.h"

#include <array>
#include <cmath>

namespace crushable {

using Vec3d = Eigen::Vector3d;

struct TetGeometry {
  double volume = 0.0;                  // signed: > 0 for a valid (Gmsh-oriented) element
  std::array<Vec3d, 4> grad;            // gradients of the shape functions N_a, current frame
  double min_altitude = 0.0;            // smallest vertex-to-opposite-face distance
};

// Geometry of the element with nodes x. For volume <= 0 the gradients are left zero.
TetGeometry tet_geometry(const std::array<Vec3d, 4> &x);

// L = sum_a v_a (x) grad N_a: exact for any linear velocity field.
Mat3 tet_velocity_gradient(const TetGeometry &g, const std::array<Vec3d, 4> &v);

// Internal nodal forces f_a = -V sigma grad N_a of the Cauchy stress sigma (sum to zero, and to zero
// moment for symmetric sigma).
std::array<Vec3d, 4> tet_internal_forces(const TetGeometry &g, const Mat3 &sigma);

// Artificial bulk viscosity (von Neumann-Richtmyer quadratic + Landshoff linear, as in explicit
// codes): q = rho l (C_quad l tr(D)^2 - C_lin c tr(D)) in compression (tr D < 0), else 0, with l the
// smallest altitude. Added to the pressure in the element's stress.
struct BulkViscosity {
  double quadratic = 1.5;    // C_quad (LS-DYNA's default Q1)
  double linear = 0.06;      // C_lin (LS-DYNA's default Q2)
};
// (this and the next inline: called for every element-step, and through the PLT of the shared
// plugin otherwise)
inline double bulk_viscosity_pressure(const BulkViscosity &bv, double rho, double length, double sound_speed,
                                      double trace_D)
{
  if (trace_D >= 0.0) return 0.0;
  return rho * length * (bv.quadratic * length * trace_D * trace_D - bv.linear * sound_speed * trace_D);
}

// Stable time step of the element: l / (Q + sqrt(Q^2 + c^2)), Q = C_lin c + C_quad l |tr D| in
// compression (0 otherwise); without viscosity it is l / c.
inline double tet_stable_time_step(const BulkViscosity &bv, double length, double sound_speed, double trace_D)
{
  const double Q = trace_D < 0.0 ? bv.linear * sound_speed + bv.quadratic * length * std::fabs(trace_D) : 0.0;
  return length / (Q + std::sqrt(Q * Q + sound_speed * sound_speed));
}

}    // namespace crushable
