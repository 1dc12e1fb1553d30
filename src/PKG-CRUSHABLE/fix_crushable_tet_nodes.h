/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the nodes of an element as its update reads them.
------------------------------------------------------------------------- */
#ifndef LMP_FIX_CRUSHABLE_TET_NODES_H
#define LMP_FIX_CRUSHABLE_TET_NODES_H

#include <Eigen/Core>

#include <array>

namespace LAMMPS_NS {
namespace crushable_tet {

using Vec3d = Eigen::Vector3d;

// Positions and velocities of the nodes j of an element. LAMMPS allocates x and v as one contiguous
// block each (Memory::create), so node j's row starts at x[0] + 3 j: read so, the load of the row
// pointer x[j] does not stand between the node index and its data (see prefetch_nodes).
inline void gather(double **x, double **v, const int *j, std::array<Vec3d, 4> &X, std::array<Vec3d, 4> &V)
{
  const double *x0 = x[0], *v0 = v[0];
  for (int k = 0; k < 4; ++k) {
    X[k] = Eigen::Map<const Vec3d>(x0 + 3 * j[k]);
    V[k] = Eigen::Map<const Vec3d>(v0 + 3 * j[k]);
  }
}

// The mid-step geometry x(n+1/2) = x(n+1) - dt/2 v(n+1/2), on which the velocity gradient is taken.
inline std::array<Vec3d, 4> mid_step(const std::array<Vec3d, 4> &X, const std::array<Vec3d, 4> &V, double dt)
{
  std::array<Vec3d, 4> Xm;
  for (int k = 0; k < 4; ++k) Xm[k] = X[k] - 0.5 * dt * V[k];
  return Xm;
}

}    // namespace crushable_tet
}    // namespace LAMMPS_NS

#endif
