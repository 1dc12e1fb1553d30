/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the element pass of a step.

   element_loop takes the local elements in blocks of kBlock, and each block through named steps:
   kinematics (geometry, the checks that stop or erode an element, the velocity gradient), the
   material update of the block as one batch per body (ElementMaterial::advance), then, element by
   element in carrier order, the energies of the step, erosion, the forces, the stable time step,
   the carrier's position and the output. Blocks keep the scratch small enough for the cache; the
   order of every sum is that of the carriers, so results do not depend on the block size.
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"
#include "fix_crushable_tet_nodes.h"

#include "core/element_material.h"
#include "core/tet_element.h"

#include "atom.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using crushable::Mat3;
using crushable_tet::centroid;
using crushable_tet::gather;
using crushable_tet::mid_step;

namespace {
// how many elements ahead the kinematics prefetches the nodes' data (prefetch_nodes)
constexpr int kPrefetchAhead = 8;
// an element whose stable step falls below this fraction of the first set-up's smallest one has
// flattened or been crushed without inverting: it would shrink every later step towards zero (the
// run crawls on forever instead of failing), so the run stops and names it
constexpr double kCollapseFactor = 1.0e-3;
}    // namespace

// One pass over the local elements. advance: update the material over the step and add the
// internal forces; otherwise only the forces of the stored stresses (setup, no state change).
void FixCrushableTet::element_loop(bool advance)
{
  const double dt = update->dt;
  ElementPass pass;
  pass.advance = advance;
  pass.erosion = advance && erosion_criterion.strain > 0.0;
  pass.t_start = update->atime + (update->ntimestep - update->atimestep - (advance ? 1 : 0)) * dt;
  pass.viscosity = crushable::BulkViscosity{visc_quadratic, visc_linear};
  dt_stable = std::numeric_limits<double>::infinity();
  dt_stable_element = 0;
  eroded.clear();
  pending_forces.clear();
  refresh_node_index();
  block.resize(kBlock);
  const int nlocal = atom->nlocal;
  for (int first = 0; first < nlocal; first += kBlock) {
    const int last = std::min(nlocal, first + kBlock);
    for (int i = first; i < last; ++i) {
      if (i + kPrefetchAhead < nlocal) prefetch_nodes(node_index[i + kPrefetchAhead]);
      element_kinematics(i, pass, block[i - first]);
    }
    if (advance) element_materials(pass, last - first);
    for (int k = 0; k < last - first; ++k) element_finish(pass, block[k]);
  }
  stop_if_failed();
  if (nodal_dilatation) add_nodal_pressure_forces();
}

// The geometry of element i now and at mid-step, and its velocity gradient over the step; the
// element's fate: not an element of this fix, stopped (a failure recorded), eroding before its
// update (inverted or flattened), or acting.
void FixCrushableTet::element_kinematics(int i, const ElementPass &pass, ElementStep &e)
{
  e.i = i;
  e.fate = ElementStep::Fate::None;
  if (!element_nodes(i, e.j)) return;
  gather(atom->x, atom->v, e.j, e.X, e.V);
  e.g = crushable::tet_geometry(e.X);
  e.fate = ElementStep::Fate::Stopped;
  // a NaN from elsewhere must stop the run here, not erode into a particle and spread
  if (!std::isfinite(e.g.volume)) {
    fail(non_finite_node(i, e.j, e.X, "position"));
    return;
  }
  if (pass.erosion && erodes(i, e.g, atom->dvector[volume_index][i])) {    // inverted or flattened
    e.fate = ElementStep::Fate::ErodesNow;
    return;
  }
  if (!(e.g.volume > 0.0)) {
    fail(fmt::format("fix crushable/tet: element {} is inverted (volume {:.3e} m^3) at step {}; "
                     "the time step is too large or the mesh too distorted", atom->tag[i], e.g.volume,
                     update->ntimestep));
    return;
  }
  e.fate = ElementStep::Fate::Acts;
  e.own_trace = 0.0;
  if (!pass.advance) return;
  const double dt = update->dt;
  e.gm = crushable::tet_geometry(mid_step(e.X, e.V, dt));
  if (!std::isfinite(e.gm.volume)) {
    fail(non_finite_node(i, e.j, e.V, "velocity"));
    e.fate = ElementStep::Fate::Stopped;
    return;
  }
  if (!(e.gm.volume > 0.0)) {
    if (pass.erosion) {
      e.fate = ElementStep::Fate::ErodesNow;
    } else {
      fail(fmt::format("fix crushable/tet: element {} inverted during step {}; reduce the time step",
                       atom->tag[i], update->ntimestep));
      e.fate = ElementStep::Fate::Stopped;
    }
    return;
  }
  e.L = crushable::tet_velocity_gradient(e.gm, e.V);
  e.own_trace = e.L.trace();
  if (nodal_dilatation) {
    const int *j = e.j;
    const double trbar = 0.25 * (nodal_mean[j[0]] + nodal_mean[j[1]] + nodal_mean[j[2]] + nodal_mean[j[3]]);
    e.L += nodal_blend * (trbar - e.own_trace) / 3.0 * Mat3::Identity();
  }
}

// The material update of the block's acting elements over the step: one batch per body.
void FixCrushableTet::element_materials(const ElementPass &pass, int count)
{
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    batch_states.clear();
    batch_gradients.clear();
    batch_extents.clear();
    batch_steps.clear();
    for (int k = 0; k < count; ++k) {
      ElementStep &e = block[k];
      if (e.fate != ElementStep::Fate::Acts || static_cast<std::size_t>(state[e.i][kMaterial]) != b + 1) continue;
      double *st = &state[e.i][kHeader];
      e.sigma_old = bodies[b].material->stress(st);
      batch_states.push_back(st);
      batch_gradients.push_back(e.L);
      // the crack-band width of softening laws is the element's spread across the crack
      batch_extents.push_back(crushable::PointExtent{e.X.data(), 4});
      batch_steps.push_back(&e);
    }
    if (batch_steps.empty()) continue;
    batch_results.resize(batch_steps.size());
    crushable::PointBatch batch;
    batch.size = static_cast<int>(batch_steps.size());
    batch.state = batch_states.data();
    batch.L = batch_gradients.data();
    batch.extent = batch_extents.data();
    batch.dt = update->dt;
    batch.t = pass.t_start;
    batch.result = batch_results.data();
    bodies[b].material->advance(batch);
    for (std::size_t k = 0; k < batch_steps.size(); ++k) batch_steps[k]->r = batch_results[k];
  }
}

// The rest of an element's step, in carrier order: what the update dissipated and the work done
// on it, its erosion, its forces on the nodes, its stable time step, its carrier and its output.
void FixCrushableTet::element_finish(const ElementPass &pass, ElementStep &e)
{
  if (e.fate == ElementStep::Fate::None || e.fate == ElementStep::Fate::Stopped) return;
  const int i = e.i;
  if (e.fate == ElementStep::Fate::ErodesNow) {
    eroded.push_back(i);
    return;
  }
  const auto &mat = *body_of(i).material;
  const double *st = &state[i][kHeader];
  Mat3 sigma;
  double c, q = 0.0;
  if (pass.advance) {
    const crushable::PointResult &r = e.r;
    if (!r.reliable) {
      fail(fmt::format("fix crushable/tet: the material update of element {} ({}) failed at step {}: {}; "
                       "{}", atom->tag[i], body_of(i).file, update->ntimestep, r.failure, kMaterialFailureAdvice));
      return;
    }
    sigma = r.sigma;
    c = r.sound_speed;
    const double rho = mat.reference_density() * atom->dvector[volume_index][i] / e.gm.volume;
    // the bulk viscosity acts on the element's own dilatation (with volumetric nodal too: it then
    // damps the elements' checkerboard modes, which the averaged pressure does not see)
    q = crushable::bulk_viscosity_pressure(pass.viscosity, rho, e.gm.min_altitude, c, e.own_trace);
    book_element_energies(e, q);
    // an element that reaches its erosion strain still acts this step; it becomes a particle at
    // the end of the step (end_of_step)
    if (pass.erosion) {
      accumulate_erosion_strain(i, r.equivalent_rate * update->dt);
      // a failed metal element keeps no shear strength and would flatten: it goes on as a
      // particle (Johnson-Cook's element deletion at D = 1, but keeping mass and momentum)
      if (erodes(i, e.g, atom->dvector[volume_index][i]) || (erosion_criterion.failed && mat.scalars(st).failed != 0.0))
        eroded.push_back(i);
    }
  } else {
    sigma = mat.stress(st);
    c = mat.sound_speed(st);
  }
  if (nodal_dilatation)    // the pressure waits for its nodal average (add_nodal_pressure_forces)
    pending_forces.push_back({i, {e.j[0], e.j[1], e.j[2], e.j[3]}, sigma - q * Mat3::Identity(), -sigma.trace() / 3.0, e.g});
  else
    add_element_forces(e.g, e.j, sigma - q * Mat3::Identity());
  element_time_step(pass, e, c);
  // the carrier follows its element, so that it migrates with it
  const crushable_tet::Vec3d xc = centroid(e.X), vc = centroid(e.V);
  for (int d = 0; d < 3; ++d) {
    atom->x[i][d] = xc[d];
    atom->v[i][d] = vc[d];
  }
  write_output(i, mat.scalars(st), sigma, e.g.volume);
}

// Stress work by the trapezoidal rule, exact for a linear elastic step (so that kinetic energy +
// work is conserved by an elastic body up to the O(dt^2) of the time integration), the bulk
// viscosity's work and the dissipations the update returned, all per element volume at mid-step.
void FixCrushableTet::book_element_energies(const ElementStep &e, double q)
{
  const double dt = update->dt, volume = e.gm.volume;
  const crushable::PointResult &r = e.r;
  const Mat3 D = crushable::sym(e.L);
  energy[WORK] += dt * volume * (crushable::ddot(0.5 * (e.sigma_old + r.sigma), D) - q * e.own_trace);
  energy[VISCOUS] -= dt * volume * q * e.own_trace;
  energy[PLASTIC] += volume * r.plastic_work;
  energy[DAMAGE_HEAT] += volume * r.damage_heat;
  energy[FRACTURE] += volume * r.fracture_energy;
  energy[COMPACTION] += volume * r.compaction_work;
}

// The element's stable step (with its wave speed c): the pass's smallest, the collapse check, and
// at set-up the statistics of check_step_limit.
void FixCrushableTet::element_time_step(const ElementPass &pass, const ElementStep &e, double c)
{
  const int i = e.i;
  const double dt_element = crushable::tet_stable_time_step(pass.viscosity, e.g.min_altitude, c, e.own_trace);
  if (dt_element < dt_stable) {
    dt_stable = dt_element;
    dt_stable_element = atom->tag[i];
  }
  const crushable_tet::Vec3d xc = centroid(e.X);
  // (an element that becomes a particle at the end of this step is exempt)
  if (pass.advance && dt_element < kCollapseFactor * dt_reference && (eroded.empty() || eroded.back() != i))
    fail(fmt::format("fix crushable/tet: at step {} element {} at ({:.4g}, {:.4g}, {:.4g}) m needs a time step "
                     "of {:.3e} s, {:.0f} times below the run's first {:.3e} s (smallest altitude {:.3e} m, wave "
                     "speed {:.0f} m/s): it has flattened or been crushed, and the run would crawl; let such "
                     "elements erode (keywords erosion and erosion/altitude, and erosion/failed yes for failed "
                     "metal; 'erosion none' keeps them) or refine the mesh there",
                     update->ntimestep, atom->tag[i], xc[0], xc[1], xc[2], dt_element, dt_reference / dt_element,
                     dt_reference, e.g.min_altitude, c));
  if (pass.advance) return;
  if (step_limit.count == 0 || dt_element < step_limit.dt) {
    step_limit.dt = dt_element;
    step_limit.altitude = e.g.min_altitude;
    step_limit.speed = c;
    step_limit.element = atom->tag[i];
    for (int d = 0; d < 3; ++d) step_limit.centroid[d] = xc[d];
  }
  step_limit.log_sum += std::log(dt_element);
  ++step_limit.count;
}

// Internal forces of an element's stress on its four nodes j (rows as in gather).
void FixCrushableTet::add_element_forces(const crushable::TetGeometry &g, const int *j, const Mat3 &stress)
{
  const auto fe = crushable::tet_internal_forces(g, stress);
  for (int k = 0; k < 4; ++k) Eigen::Map<crushable_tet::Vec3d>(atom->f[0] + 3 * j[k]) += fe[k];
}

// volumetric nodal, the forces' half: each element's forces take, in place of its own pressure p_e,
//   p~_e = beta mean over its 4 nodes of p_a + (1 - beta) p_e,  p_a = sum_e (V_e / 4) p_e / sum_e V_e / 4,
// the transpose of the averaging that gave the material its tr L (average_dilatation). Then the
// power of the forces, sum_e V_e p~_e tr L_e = sum_a p_a W_a tr_a (beta part), equals the work the
// material was given, sum_e V_e p_e tr~_e, up to the half step between the volumes weighing the two
// averages (mid-step there, current here): the averaged pressure is energy-conjugate.
void FixCrushableTet::add_nodal_pressure_forces()
{
  const int nall = atom->nlocal + atom->nghost;
  nodal_weight.assign(nall, 0.0);
  nodal_mean.assign(nall, 0.0);
  for (const PendingForce &e : pending_forces)
    for (const int a : e.nodes) {
      nodal_weight[a] += 0.25 * e.geometry.volume;
      nodal_mean[a] += 0.25 * e.geometry.volume * e.pressure;
    }
  sum_over_nodes();
  for (int a = 0; a < nall; ++a)
    if (nodal_weight[a] > 0.0) nodal_mean[a] /= nodal_weight[a];
  for (const PendingForce &e : pending_forces) {
    const int *j = e.nodes;
    const double p_nodal = 0.25 * (nodal_mean[j[0]] + nodal_mean[j[1]] + nodal_mean[j[2]] + nodal_mean[j[3]]);
    const double p_used = nodal_blend * p_nodal + (1.0 - nodal_blend) * e.pressure;
    add_element_forces(e.geometry, j, e.stress + (e.pressure - p_used) * Mat3::Identity());
    // the output columns give the stress the element acts with (pressure and normal stresses)
    double *o = peratom[e.element];
    o[0] += p_used - e.pressure;
    for (int d = 8; d < 11; ++d) o[d] += e.pressure - p_used;
  }
  pending_forces.clear();
}

// Asks the cache for the positions, velocities and forces of the nodes of an element a few ahead
// in the element loop: they are scattered over the per-atom arrays, and the loop waited on them.
// LAMMPS allocates x, v and f as one contiguous block each (Memory::create), so the address of node
// j's data is &x[0][3 j] without loading the row pointer x[j].
void FixCrushableTet::prefetch_nodes(const std::array<int, 4> &nodes) const
{
  double *x0 = atom->x[0], *v0 = atom->v[0], *f0 = atom->f[0];
  for (const int j : nodes) {
    if (j < 0) continue;
    __builtin_prefetch(x0 + 3 * j);
    __builtin_prefetch(v0 + 3 * j);
    __builtin_prefetch(f0 + 3 * j, 1);
  }
}
