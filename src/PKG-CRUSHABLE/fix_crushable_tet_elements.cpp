/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the element pass of a step.

   element_loop takes each local element through named steps: its kinematics (geometry, the checks
   that stop it or erode it before its update, the velocity gradient), its material update, its
   response (the energies of the step, the bulk viscosity, the erosion strain) and its finish (the
   forces on its nodes, the stable time step, the carrier's position, the output).

   A material whose batch runs on vector lanes (ElementMaterial::batch_width() > 1: the
   Johnson-Cook metal, HJC concrete) has its elements take their kinematics into a batch until
   batch_width of them have come, and updates them together; other elements go through one at a
   time, which measured fastest for them (doc/performance.md). Each body's elements still add their
   forces in carrier order, so the waiting changes no sum.
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"
#include "fix_crushable_tet_nodes.h"

#include "core/element_material.h"
#include "core/tet_element.h"

#include "atom.h"
#include "error.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using crushable::Mat3;
using crushable::Vec3d;
using crushable_tet::gather;
using crushable_tet::mid_step;

namespace {
// how many elements ahead the pass prefetches the nodes' data (prefetch_nodes)
constexpr int kPrefetchAhead = 8;
// an element whose stable step falls below this fraction of the first set-up's smallest one has
// flattened or been crushed without inverting: it would shrink every later step towards zero (the
// run crawls on forever instead of failing), so the run stops and names it
constexpr double kCollapseFactor = 1.0e-3;
}    // namespace

// The steps are inlined into the pass: as calls they cost about 4% of a concrete element-step (the
// element's data could no longer stay in registers across them).
#define CRUSHABLE_STEP_INLINE [[gnu::always_inline]] inline

// One pass over the local elements. advance: update the material over the step and add the
// internal forces; otherwise only the forces of the stored stresses (setup, no state change).
void FixCrushableTet::element_loop(bool advance)
{
  ElementPass pass;
  pass.advance = advance;
  pass.erosion = advance && erosion_criterion.strain > 0.0;
  pass.dt = update->dt;
  pass.t_start = update->atime + (update->ntimestep - update->atimestep - (advance ? 1 : 0)) * pass.dt;
  pass.viscosity = crushable::BulkViscosity{visc_quadratic, visc_linear};
  dt_stable = std::numeric_limits<double>::infinity();
  dt_stable_element = 0;
  eroded.clear();
  pending_forces.clear();
  waiting.count = 0;
  refresh_node_index();
  ElementStep single;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (i + kPrefetchAhead < atom->nlocal) prefetch_nodes(node_index[i + kPrefetchAhead]);
    if (!(atom->mask[i] & groupbit) || !(atom->mask[i] & elements_bit) || state[i][kMaterial] == 0.0) continue;
    const crushable::ElementMaterial &mat = *body_of(i).material;
    // an element of a model with lanes takes its kinematics straight into its batch's next slot
    const int width = advance ? mat.batch_width() : 1;
    ElementStep *slot = &single;
    if (width > 1) {
      if (waiting.count > 0 && waiting.material != &mat) update_waiting(pass);
      if (static_cast<int>(waiting.steps.size()) < width) waiting.steps.resize(width);
      slot = &waiting.steps[waiting.count];
    }
    ElementStep &e = *slot;
    if (!element_kinematics(i, pass, e)) continue;
    double *st = &state[i][kHeader];
    if (!advance) {
      e.sigma = mat.stress(st);
      e.c = mat.sound_speed(st);
      element_finish(pass, e);
      continue;
    }
    if (width > 1) {
      waiting.material = &mat;
      if (++waiting.count == width) update_waiting(pass);
      continue;
    }
    e.sigma_old = mat.stress(st);
    // X: the crack-band width of softening laws is the element's spread across the crack
    const crushable::PointResult r = mat.update(st, e.L, pass.dt, pass.t_start, crushable::PointExtent{e.X.data(), 4});
    if (element_response(pass, e, r)) element_finish(pass, e);
  }
  update_waiting(pass);
  stop_if_failed();
  if (nodal_dilatation) add_nodal_pressure_forces();
}

// Element i's nodes, its geometry now and at mid-step, and its velocity gradient over the step.
// False when it does not go on to its update: not an element of this fix, stopped (a failure was
// recorded), or eroding before its update (inverted or flattened; added to `eroded`).
CRUSHABLE_STEP_INLINE bool FixCrushableTet::element_kinematics(int i, const ElementPass &pass, ElementStep &e)
{
  e.i = i;
  e.own_trace = 0.0;
  e.q = 0.0;
  e.erodes = false;
  if (!element_nodes(i, e.j)) return false;
  gather(atom->x, atom->v, e.j, e.X, e.V);
  e.g = crushable::tet_geometry(e.X);
  // a NaN from elsewhere must stop the run here, not erode into a particle and spread
  if (!std::isfinite(e.g.volume)) {
    fail(non_finite_node(i, e.j, e.X, "position"));
    return false;
  }
  if (pass.erosion && erodes(i, e.g, atom->dvector[volume_index][i])) {    // inverted or flattened
    eroded.push_back(i);
    return false;
  }
  if (!(e.g.volume > 0.0)) {
    fail(fmt::format("fix crushable/tet: element {} is inverted (volume {:.3e} m^3) at step {}; "
                     "the time step is too large or the mesh too distorted", atom->tag[i], e.g.volume,
                     update->ntimestep));
    return false;
  }
  if (!pass.advance) return true;
  e.gm = crushable::tet_geometry(mid_step(e.X, e.V, pass.dt));
  if (!std::isfinite(e.gm.volume)) {
    fail(non_finite_node(i, e.j, e.V, "velocity"));
    return false;
  }
  if (pass.erosion && !(e.gm.volume > 0.0)) {
    eroded.push_back(i);
    return false;
  }
  if (!(e.gm.volume > 0.0)) {
    fail(fmt::format("fix crushable/tet: element {} inverted during step {}; reduce the time step",
                     atom->tag[i], update->ntimestep));
    return false;
  }
  e.L = crushable::tet_velocity_gradient(e.gm, e.V);
  e.own_trace = e.L.trace();
  if (nodal_dilatation) {
    const int *j = e.j;
    const double trbar = 0.25 * (nodal_mean[j[0]] + nodal_mean[j[1]] + nodal_mean[j[2]] + nodal_mean[j[3]]);
    e.L += nodal_blend * (trbar - e.own_trace) / 3.0 * Mat3::Identity();
  }
  return true;
}

// The waiting elements' material update as one batch (ElementMaterial::advance), then each one's
// response and finish in carrier order.
void FixCrushableTet::update_waiting(const ElementPass &pass)
{
  const int n = waiting.count;
  if (n == 0) return;
  const crushable::ElementMaterial &mat = *waiting.material;
  waiting.state.resize(n);
  waiting.L.resize(n);
  waiting.extent.resize(n);
  waiting.index.resize(n);
  waiting.result.resize(n);
  for (int k = 0; k < n; ++k) {
    ElementStep &e = waiting.steps[k];
    double *st = &state[e.i][kHeader];
    e.sigma_old = mat.stress(st);
    waiting.state[k] = st;
    waiting.L[k] = e.L;
    waiting.extent[k] = crushable::PointExtent{e.X.data(), 4};
    waiting.index[k] = k;
  }
  crushable::PointBatch b;
  b.size = n;
  b.index = waiting.index.data();
  b.state = waiting.state.data();
  b.L = waiting.L.data();
  b.extent = waiting.extent.data();
  b.dt = pass.dt;
  b.t = pass.t_start;
  b.result = waiting.result.data();
  mat.advance(b);
  for (int k = 0; k < n; ++k)
    if (element_response(pass, waiting.steps[k], waiting.result[k])) element_finish(pass, waiting.steps[k]);
  waiting.count = 0;
}

// What the update r of element e gives the step: its stress and wave speed, the bulk viscosity,
// the energies, and the erosion strain (an element that reaches it still acts this step and
// becomes a particle at the end of the step, end_of_step). False: the update failed (recorded).
CRUSHABLE_STEP_INLINE bool FixCrushableTet::element_response(const ElementPass &pass, ElementStep &e, const crushable::PointResult &r)
{
  const int i = e.i;
  const BodyMaterial &body = body_of(i);
  if (!r.reliable) {
    fail(fmt::format("fix crushable/tet: the material update of element {} ({}) failed at step {}: {}; {}",
                     atom->tag[i], body.file, update->ntimestep, r.failure, kMaterialFailureAdvice));
    return false;
  }
  e.sigma = r.sigma;
  e.c = r.sound_speed;
  const double vol0 = atom->dvector[volume_index][i];
  const double rho = body.material->reference_density() * vol0 / e.gm.volume;
  // the bulk viscosity acts on the element's own dilatation (with volumetric nodal too: it then
  // damps the elements' checkerboard modes, which the averaged pressure does not see)
  e.q = crushable::bulk_viscosity_pressure(pass.viscosity, rho, e.gm.min_altitude, e.c, e.own_trace);
  const Mat3 D = crushable::sym(e.L);
  const double dt = pass.dt, volume = e.gm.volume;
  // stress work by the trapezoidal rule: exact for a linear elastic step, so that kinetic
  // energy + work is conserved by an elastic body up to the O(dt^2) of the time integration
  energy[WORK] += dt * volume * (crushable::ddot(0.5 * (e.sigma_old + e.sigma), D) - e.q * e.own_trace);
  energy[VISCOUS] -= dt * volume * e.q * e.own_trace;
  energy[PLASTIC] += volume * r.plastic_work;
  energy[DAMAGE_HEAT] += volume * r.damage_heat;
  energy[FRACTURE] += volume * r.fracture_energy;
  energy[COMPACTION] += volume * r.compaction_work;
  if (pass.erosion) {
    accumulate_erosion_strain(i, r.equivalent_rate * dt);
    // a failed metal element keeps no shear strength and would flatten: it goes on as a particle
    // (Johnson-Cook's element deletion at D = 1, but keeping mass and momentum)
    if (erodes(i, e.g, vol0) ||
        (erosion_criterion.failed && body.material->scalars(&state[i][kHeader]).failed != 0.0)) {
      eroded.push_back(i);
      e.erodes = true;
    }
  }
  return true;
}

// Element e's forces on its nodes, its stable time step, its carrier's position and its output.
CRUSHABLE_STEP_INLINE void FixCrushableTet::element_finish(const ElementPass &pass, const ElementStep &e)
{
  const int i = e.i;
  const crushable::TetGeometry &g = e.g;
  const Mat3 acting = e.sigma - e.q * Mat3::Identity();
  if (nodal_dilatation)    // the pressure waits for its nodal average (add_nodal_pressure_forces)
    pending_forces.push_back({i, {e.j[0], e.j[1], e.j[2], e.j[3]}, acting, -e.sigma.trace() / 3.0, g});
  else
    add_element_forces(g, e.j, acting);
  element_time_step(pass, e);
  // the carrier follows its element, so that it migrates with it
  double **x = atom->x, **v = atom->v;
  for (int d = 0; d < 3; ++d) {
    x[i][d] = 0.25 * (e.X[0][d] + e.X[1][d] + e.X[2][d] + e.X[3][d]);
    v[i][d] = 0.25 * (e.V[0][d] + e.V[1][d] + e.V[2][d] + e.V[3][d]);
  }
  write_output(i, body_of(i).material->scalars(&state[i][kHeader]), e.sigma, g.volume);
}

// Element e's stable step: the pass's smallest, the stop on a collapsed element, and at the set-up
// the statistics that check_step_limit reports.
CRUSHABLE_STEP_INLINE void FixCrushableTet::element_time_step(const ElementPass &pass, const ElementStep &e)
{
  const crushable::TetGeometry &g = e.g;
  const double dt_element = crushable::tet_stable_time_step(pass.viscosity, g.min_altitude, e.c, e.own_trace);
  if (dt_element < dt_stable) {
    dt_stable = dt_element;
    dt_stable_element = atom->tag[e.i];
  }
  const auto &X = e.X;
  // (an element that becomes a particle at the end of this step is exempt)
  if (pass.advance && dt_element < kCollapseFactor * dt_reference && !e.erodes)
    fail(fmt::format("fix crushable/tet: at step {} element {} at ({:.4g}, {:.4g}, {:.4g}) m needs a time step "
                     "of {:.3e} s, {:.0f} times below the run's first {:.3e} s (smallest altitude {:.3e} m, wave "
                     "speed {:.0f} m/s): it has flattened or been crushed, and the run would crawl; let such "
                     "elements erode (keywords erosion and erosion/altitude, and erosion/failed yes for failed "
                     "metal; 'erosion none' keeps them) or refine the mesh there",
                     update->ntimestep, atom->tag[e.i], 0.25 * (X[0][0] + X[1][0] + X[2][0] + X[3][0]),
                     0.25 * (X[0][1] + X[1][1] + X[2][1] + X[3][1]), 0.25 * (X[0][2] + X[1][2] + X[2][2] + X[3][2]),
                     dt_element, dt_reference / dt_element, dt_reference, g.min_altitude, e.c));
  if (pass.advance) return;
  if (step_limit.count == 0 || dt_element < step_limit.dt) {
    step_limit.dt = dt_element;
    step_limit.altitude = g.min_altitude;
    step_limit.speed = e.c;
    step_limit.element = atom->tag[e.i];
    for (int d = 0; d < 3; ++d) step_limit.centroid[d] = 0.25 * (X[0][d] + X[1][d] + X[2][d] + X[3][d]);
  }
  step_limit.log_sum += std::log(dt_element);
  ++step_limit.count;
}

// Internal forces of an element's stress on its four nodes j (rows as in gather).
void FixCrushableTet::add_element_forces(const crushable::TetGeometry &g, const int *j, const Mat3 &stress)
{
  const auto fe = crushable::tet_internal_forces(g, stress);
  for (int k = 0; k < 4; ++k) Eigen::Map<Vec3d>(atom->f[0] + 3 * j[k]) += fe[k];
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
