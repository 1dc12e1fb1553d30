#include "erosion.h"

#include <algorithm>
#include <cmath>

namespace crushable {

bool element_erodes(const ErosionCriterion &criterion, double eps_eq, double volume, double volume0,
                    double min_altitude, double min_altitude0)
{
  if (!(criterion.strain > 0.0)) return false;
  if (!(volume > 0.0)) return true;    // inverted (or NaN): it can only go on as a particle
  if (min_altitude < criterion.altitude * min_altitude0) return true;
  // max(eps_eq, |ln(V/V0)|) >= strain, the volumetric part without a logarithm
  return eps_eq >= criterion.strain || volume <= criterion.volume_ratio_low * volume0 ||
         volume >= criterion.volume_ratio_high * volume0;
}

ParticleFromElement particle_from_element(double m, const std::array<Vec3d, 4> &node_velocity)
{
  ParticleFromElement p;
  p.mass = m;
  for (const auto &v : node_velocity) p.velocity += 0.25 * v;
  for (const auto &v : node_velocity) p.kinetic_energy_removed += 0.125 * m * (v - p.velocity).squaredNorm();
  return p;
}

}    // namespace crushable
