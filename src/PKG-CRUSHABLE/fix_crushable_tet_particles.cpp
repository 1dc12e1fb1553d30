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
  particle_steps.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = ids[k];
    ParticleStep &p = particle_steps[k];
    // a NaN position finds no SPH neighbours and would leave L finite: the particle is checked itself
    const double *x = atom->x[i], *v = atom->v[i];
    p.acts = std::isfinite(x[0] + x[1] + x[2] + v[0] + v[1] + v[2]);
    if (!p.acts) {
      fail(fmt::format("fix crushable/tet: particle {} has a non-finite position or velocity at step {}; it came "
                       "from outside the particles (an input velocity, a variable, another fix or pair): check those",
                       atom->tag[i], update->ntimestep));
      continue;
    }
    p.sigma_old = particle_stress(i);
    p.volume = particle_volume(i);
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    batch_states.clear();
    batch_gradients.clear();
    batch_extents.clear();
    batch_members.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const int i = ids[k];
      if (!particle_steps[k].acts || static_cast<std::size_t>(state[i][kMaterial]) != b + 1) continue;
      batch_states.push_back(&state[i][kHeader]);
      batch_gradients.push_back(L[k]);
      // a particle's crack band is its own size
      batch_extents.push_back(crushable::PointExtent{nullptr, 0, std::cbrt(particle_steps[k].volume)});
      batch_members.push_back(static_cast<int>(k));
    }
    if (batch_members.empty()) continue;
    batch_results.resize(batch_members.size());
    crushable::PointBatch batch;
    batch.size = static_cast<int>(batch_members.size());
    batch.state = batch_states.data();
    batch.L = batch_gradients.data();
    batch.extent = batch_extents.data();
    batch.dt = dt;
    batch.t = t_start;
    batch.result = batch_results.data();
    bodies[b].material->advance(batch);
    for (std::size_t m = 0; m < batch_members.size(); ++m) particle_steps[batch_members[m]].r = batch_results[m];
  }
  for (std::size_t k = 0; k < n; ++k) {
    const ParticleStep &p = particle_steps[k];
    if (!p.acts) continue;
    const int i = ids[k];
    const crushable::PointResult &r = p.r;
    if (!r.reliable) {
      fail(fmt::format("fix crushable/tet: the material update of particle {} ({}) failed at step {}: {}; {}",
                       atom->tag[i], body_of(i).file, update->ntimestep, r.failure, kMaterialFailureAdvice));
      continue;
    }
    const crushable::PointScalars s = body_of(i).material->scalars(&state[i][kHeader]);
    energy[WORK] += dt * p.volume * crushable::ddot(0.5 * (p.sigma_old + r.sigma), crushable::sym(L[k]));
    energy[PLASTIC] += p.volume * r.plastic_work;
    energy[DAMAGE_HEAT] += p.volume * r.damage_heat;
    energy[FRACTURE] += p.volume * r.fracture_energy;
    energy[COMPACTION] += p.volume * r.compaction_work;
    write_output(i, s, r.sigma, p.volume);
  }
}
