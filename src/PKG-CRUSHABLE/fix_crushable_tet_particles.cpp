/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the material of the particles (the state an element had when it
   eroded goes on under the velocity gradient that pair crushable/sph measures around the particle).
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"

#include "core/element_material.h"

#include "atom.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using crushable::Mat3;

crushable::PointScalars FixCrushableTet::carrier_scalars(int i) const
{
  return body_of(i).material->scalars(&state[i][kHeader]);
}

crushable::ThroughCracks FixCrushableTet::carrier_through_cracks(int i) const
{
  return body_of(i).material->through_cracks(&state[i][kHeader]);
}

double FixCrushableTet::reference_density(int i) const
{
  return body_of(i).material->reference_density();
}

Mat3 FixCrushableTet::particle_stress(int i) const
{
  return body_of(i).material->stress(&state[i][kHeader]);
}

double FixCrushableTet::particle_density(int i) const
{
  return body_of(i).material->scalars(&state[i][kHeader]).density;
}

// The particle's quadrature weight: its current volume m / rho while compressed, its reference
// volume V_0 otherwise. With V_0 alone the kernel sums of a compressed neighbourhood, which holds
// 1/J as many particles, overestimate the velocity gradient by rho/rho_0 (an 8% faster compaction
// at rho/rho_0 = 1.47, test ContactErosion.CompressedParticlesFollowTheirDensity); in expansion the
// material's own density would count the voids between fragments, so V_0 caps it.
double FixCrushableTet::particle_volume(int i) const
{
  return std::min(atom->dvector[volume_index][i], atom->rmass[i] / particle_density(i));
}

double FixCrushableTet::particle_sound_speed(int i) const
{
  return body_of(i).material->sound_speed(&state[i][kHeader]);
}

// As element_loop does for its elements, the particles ids[k] under the velocity gradients L[k]:
// the material update as one batch per body, then in the order given the stress work by the
// trapezoidal rule, the dissipations of the model, and the per-atom output. The volume is the
// quadrature weight that pair crushable/sph summed L with (particle_volume, before this update), so
// that the work matches the SPH forces.
void FixCrushableTet::update_particles(const std::vector<int> &ids, const std::vector<Mat3> &L)
{
  const double dt = update->dt;
  const double t_start = update->atime + (update->ntimestep - update->atimestep - 1) * dt;
  const std::size_t n = ids.size();
  particle_acts.assign(n, 0);
  particle_weight.resize(n);
  particle_sigma_old.resize(n);
  particle_state.resize(n);
  particle_extent.resize(n);
  particle_result.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = ids[k];
    // a NaN position finds no SPH neighbours and would leave L finite: the particle is checked itself
    const double *x = atom->x[i], *v = atom->v[i];
    if (!std::isfinite(x[0] + x[1] + x[2] + v[0] + v[1] + v[2])) {
      fail(fmt::format("fix crushable/tet: particle {} has a non-finite position or velocity at step {}; it came "
                       "from outside the particles (an input velocity, a variable, another fix or pair): check those",
                       atom->tag[i], update->ntimestep));
      continue;
    }
    particle_acts[k] = 1;
    particle_sigma_old[k] = particle_stress(i);
    particle_weight[k] = particle_volume(i);
    particle_state[k] = &state[i][kHeader];
    // a particle's crack band is its own size
    particle_extent[k] = crushable::PointExtent{nullptr, 0, std::cbrt(particle_weight[k])};
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    batch_index.clear();
    for (std::size_t k = 0; k < n; ++k)
      if (particle_acts[k] && static_cast<std::size_t>(state[ids[k]][kMaterial]) == b + 1)
        batch_index.push_back(static_cast<int>(k));
    if (batch_index.empty()) continue;
    crushable::PointBatch batch;
    batch.size = static_cast<int>(batch_index.size());
    batch.index = batch_index.data();
    batch.state = particle_state.data();
    batch.L = L.data();
    batch.extent = particle_extent.data();
    batch.dt = dt;
    batch.t = t_start;
    batch.result = particle_result.data();
    bodies[b].material->advance(batch);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!particle_acts[k]) continue;
    const int i = ids[k];
    const crushable::PointResult &r = particle_result[k];
    if (!r.reliable) {
      fail(fmt::format("fix crushable/tet: the material update of particle {} ({}) failed at step {}: {}; {}",
                       atom->tag[i], body_of(i).file, update->ntimestep, r.failure, kMaterialFailureAdvice));
      continue;
    }
    const double volume = particle_weight[k];
    const crushable::PointScalars s = body_of(i).material->scalars(&state[i][kHeader]);
    energy[WORK] += dt * volume * crushable::ddot(0.5 * (particle_sigma_old[k] + r.sigma), crushable::sym(L[k]));
    energy[PLASTIC] += volume * r.plastic_work;
    energy[DAMAGE_HEAT] += volume * r.damage_heat;
    energy[FRACTURE] += volume * r.fracture_energy;
    energy[COMPACTION] += volume * r.compaction_work;
    write_output(i, s, r.sigma, volume);
  }
}
