/* ----------------------------------------------------------------------
   crushable: pair crushable/sph fix-ID keyword value ... (see doc/pair_crushable_sph.rst).

   The particles of one body (group crushable_particles, fix crushable/tet fix-ID) form a continuum
   of smoothed particles, as the particles of EPIC's GPA do: each keeps the material state its
   element had, the cubic-spline kernel of support 2h with h = eta V_0^(1/3) (V_0 the element's
   reference volume) gives it a velocity gradient, normalised so that it is exact for any linear
   velocity field (core/sph_kernel.h), and the material model advances its state under that L as it
   did in the element: failed concrete carries pressure only, intact material keeps its strength.
   The quadrature weight of a particle is V = min(V_0, m / rho) (fix crushable/tet's particle_volume):
   its current volume while compressed, where weights V_0 would overestimate the kernel sums by
   rho / rho_0, and its reference volume V_0 in expansion, where the density of spreading debris
   falls towards zero and weights m / rho would blow the sums up. The forces are the symmetric SPH
   form in volumes,
       f_i = sum_j V_i V_j (sigma_i + sigma_j - q_ij I) grad_i W_ij(h_ij),   h_ij = (h_i + h_j)/2,
   with Monaghan's artificial viscosity as a pressure q_ij = rho (-alpha c mu + beta mu^2) of the
   pair's mean density rho of m / V; each pair's two forces are equal and opposite, so linear
   momentum is conserved, and with the particles' work V sigma : D (fix crushable/tet) the
   uncorrected gradient would conserve energy exactly in continuous time. Particles of different
   bodies, and particles and elements, touch through pair crushable/contact (pair_style
   hybrid/overlay).
   Each pair is visited once over all ranks (half lists) and gives both particles their shares.
   Order in a step: the kernel sums of the velocity gradients (the ghosts' shares summed on their
   owners by a reverse communication), the material update of the local particles, a forward
   communication of stress, V, mass and sound speed, then the forces.
------------------------------------------------------------------------- */

#include "pair_crushable_sph.h"

#include "crushable_mesh_arrays.h"

#include "core/sph_kernel.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using crushable::Mat3;
using Vec3 = Eigen::Vector3d;

namespace {
// V_0^(1/3) of the pinball radius r = (3 V_0 / 4 pi)^(1/3) of read_mesh: (4 pi / 3)^(1/3) r
constexpr double kVolumeOfRadius = 1.6119919540164696;
}

PairCrushableSph::PairCrushableSph(LAMMPS *lmp) :
    Pair(lmp), elements(nullptr), eta(1.3), alpha(1.0), beta(2.0), correction(false), nbodies(1), hmax(0.0),
    particles_bit(0), comm_size(kData)
{
  single_enable = 0;
  restartinfo = 0;
  comm_forward = kData;
  comm_reverse = kSums;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;    // inputs may still say 'neighbor multi' with 'collection/interval'
  nextra = kCounters;
  pvector = new double[kCounters]();
}

PairCrushableSph::~PairCrushableSph()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  delete[] pvector;
}

void PairCrushableSph::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) setflag[i][j] = 0;
}

// pair_style crushable/sph fix-ID [eta value] [viscosity alpha beta]
void PairCrushableSph::settings(int narg, char **arg)
{
  if (narg < 1) error->all(FLERR, "pair_style crushable/sph needs the ID of a fix crushable/tet");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "pair_style crushable/sph requires 'units si' (the crushable package works in SI "
                      "units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[0];
  for (int iarg = 1; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "eta" && iarg + 1 < narg) {
      eta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(eta >= 0.8 && eta <= 3.0))
        error->all(FLERR, "pair_style crushable/sph: eta must be in [0.8, 3] (h = eta V0^(1/3)), got {}", eta);
      iarg += 2;
    } else if (key == "viscosity" && iarg + 2 < narg) {
      alpha = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      beta = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (alpha < 0.0 || beta < 0.0)
        error->all(FLERR, "pair_style crushable/sph: viscosity coefficients must be >= 0");
      iarg += 3;
    } else if (key == "correction" && iarg + 1 < narg) {
      correction = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else {
      error->all(FLERR, "pair_style crushable/sph: unknown or incomplete keyword '{}'; expected "
                        "'eta value', 'viscosity alpha beta' or 'correction yes|no'", key);
    }
  }
}

// pair_coeff I J: no coefficients, the material files of fix crushable/tet say everything
void PairCrushableSph::coeff(int narg, char **arg)
{
  if (narg != 2) error->all(FLERR, "pair_coeff for crushable/sph takes only the two type ranges I J");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) setflag[i][j] = 1;
}

void PairCrushableSph::init_style()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "pair_style crushable/sph: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<CrushableElements *>(fix);
  if (!force->newton_pair) error->all(FLERR, "pair_style crushable/sph needs 'newton on'");
  if (!comm->ghost_velocity) error->all(FLERR, "pair_style crushable/sph needs 'comm_modify vel yes'");
  if (group->find(CrushableMesh::kParticlesGroup) < 0)
    error->all(FLERR, "pair_style crushable/sph: no mesh; use crushable/read_mesh first");
  particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  const int carriers_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)] | particles_bit;
  double vmine = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & carriers_bit) vmine = std::max(vmine, elements->reference_volume(i));
  nbodies = std::max(1, elements->body_count());
  double vmax = 0.0;
  MPI_Allreduce(&vmine, &vmax, 1, MPI_DOUBLE, MPI_MAX, world);
  hmax = eta * std::cbrt(vmax);
  // no list from LAMMPS: the pair searches the particles alone, once there are any
  lists.invalidate();
}

double PairCrushableSph::init_one(int i, int j)
{
  using CrushableMesh::AtomKind;
  const bool particles = CrushableMesh::kind_of_type(i, nbodies) == AtomKind::Particle &&
                         CrushableMesh::kind_of_type(j, nbodies) == AtomKind::Particle;
  return particles ? 2.0 * hmax : 0.0;
}

double PairCrushableSph::radii2cut(double ri, double rj)
{
  return eta * kVolumeOfRadius * (ri + rj);
}

// this step's values of local particle i
void PairCrushableSph::fill(int i)
{
  double *d = &data[kData * i];
  crushable::to_voigt(elements->particle_stress(i), d);
  d[6] = elements->particle_volume(i);
  d[7] = atom->rmass[i];
  d[8] = elements->particle_sound_speed(i);
  d[9] = eta * std::cbrt(elements->reference_volume(i));
}

// This step's interacting pairs, each once over all ranks (half lists), with |x_i - x_j| and
// W'/r of grad_i W_ij: positions and smoothing lengths do not change within the step, so both
// passes of compute() use them. Pairs interact when both are particles of one body and lie
// within their support 2 h_ij, h_ij = (h_i + h_j)/2: about a third of the listed pairs (the lists
// reach 2 h_ij + skin), so this test is one loop with i's values at hand (as a call per listed
// pair it was 10% of the coarse perforation's samples; CHANGELOG.md).
void PairCrushableSph::find_near()
{
  near.clear();
  near_start.assign(lists.inum() + 1, 0);
  double **x = atom->x, **v = atom->v;
  const int nall = atom->nlocal + atom->nghost;
  rows.resize(nall);
  for (int i = 0; i < nall; ++i)
    if (particle_body[i] >= 0) {
      const double *d = &data[kData * i];
      rows[i] = {Vec3(x[i][0], x[i][1], x[i][2]), d[9], Vec3(v[i][0], v[i][1], v[i][2]), d[6]};
    }
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const int body = particle_body[i];
    const Neighbour &pi = rows[i];
    const int *jlist = lists.neighbours(ii);
    const int count = body >= 0 ? lists.count(ii) : 0;
    for (int jj = 0; jj < count; ++jj) {
      const int j = jlist[jj];
      if (particle_body[j] != body) continue;
      const Neighbour &pj = rows[j];
      const Vec3 xij = pi.x - pj.x;
      const double h = 0.5 * (pi.h + pj.h), r2 = xij.squaredNorm();
      if (!(r2 > 0.0) || r2 >= 4.0 * h * h) continue;
      const double r = std::sqrt(r2);
      near.push_back({j, r, crushable::cubic_spline_derivative(r, h) / r});
    }
    near_start[ii + 1] = static_cast<int>(near.size());
  }
}

// The kernel sums of the velocity gradient, both sides of each pair: for particle i,
//     A_i = sum_j V_j (v_j - v_i) grad_i W_ij^T,   K_i = -sum_j V_j (x_i - x_j) grad_i W_ij^T,
// and since grad_j W_ji = -grad_i W_ij, the pair adds the same outer products to j, weighted by
// V_i. A ghost's share goes to its owner by the reverse communication.
void PairCrushableSph::sum_velocity_gradients()
{
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    double *si = &sums[kSums * i];
    const Neighbour &pi = rows[i];
    const double Vi = pi.volume;
    for (int k = near_start[ii]; k < near_start[ii + 1]; ++k) {
      const int j = near[k].j;
      double *sj = &sums[kSums * j];
      const Neighbour &pj = rows[j];
      const double Vj = pj.volume;
      const Vec3 xij = pi.x - pj.x;
      const Vec3 grad = near[k].dw * xij;
      const Vec3 vji = pj.v - pi.v;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double p = vji[a] * grad[b];
          si[3 * a + b] += Vj * p;
          sj[3 * a + b] += Vi * p;
        }
      if (correction) {    // only the corrected gradient needs K
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const double p = xij[a] * grad[b];
            si[9 + 3 * a + b] -= Vj * p;
            sj[9 + 3 * a + b] -= Vi * p;
          }
      }
      si[18] += 1.0;
      sj[18] += 1.0;
    }
  }
  comm->reverse_comm(this);
}

void PairCrushableSph::compute(int eflag, int vflag)
{
  const double start = MPI_Wtime();
  ev_init(eflag, vflag);
  if (elements->particle_count() == 0) {    // nothing to search for, nothing to compute
    elements->report_particle_time_step(std::numeric_limits<double>::infinity());
    return;
  }
  const int nall = atom->nlocal + atom->nghost;
  // after a reneighbouring: the particles' lists, a pair within h_i + h_j (= 2 h_ij) and the skin;
  // h = eta V_0^(1/3) from the particle's radius (3 V_0 / 4 pi)^(1/3), known on the ghosts too
  reach.resize(nall);
  particle_body.resize(nall);
  for (int i = 0; i < nall; ++i) {
    const bool particle = atom->mask[i] & particles_bit;
    reach[i] = particle ? eta * kVolumeOfRadius * atom->radius[i] : -1.0;
    particle_body[i] = particle ? CrushableMesh::body_of_type(atom->type[i], nbodies) : -1;
  }
  lists.update(lmp, reach);
  // per-atom rows, written (and communicated) for the particles only: the other rows are not read
  if (data.size() < static_cast<std::size_t>(kData) * nall) data.resize(static_cast<std::size_t>(kData) * nall);
  if (sums.size() < static_cast<std::size_t>(kSums) * nall) sums.resize(static_cast<std::size_t>(kSums) * nall);
  vmax2.resize(nall);
  for (int ii = 0; ii < lists.inum(); ++ii) fill(lists.atom(ii));
  comm_size = kData;
  comm->forward_comm(this);
  for (int i = 0; i < nall; ++i)
    if (particle_body[i] >= 0) {
      std::fill_n(&sums[kSums * i], kSums, 0.0);
      vmax2[i] = kNoNeighbour;
    }

  find_near();
  pvector[kPairs] += static_cast<double>(near.size());
  // 1. velocity gradient and material update of the local particles; at the set-up of a run
  // (update->setupflag) only the forces of the stored stresses, as fix crushable/tet does
  const bool advance = update->setupflag == 0;
  if (advance) {
    sum_velocity_gradients();
    update_ids.resize(lists.inum());
    update_gradients.resize(lists.inum());
    for (int ii = 0; ii < lists.inum(); ++ii) {
      const int i = lists.atom(ii);
      const double *si = &sums[kSums * i];
      Mat3 A, K;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          A(a, b) = si[3 * a + b];
          K(a, b) = si[9 + 3 * a + b];
        }
      // the corrected gradient is exact for a linear field; the plain one is the force's conjugate,
      // so that the forces' work equals the stress power (energy conserved; doc/pair_crushable_sph.rst)
      const int count = static_cast<int>(si[18]);
      update_ids[ii] = i;
      update_gradients[ii] = correction ? crushable::corrected_velocity_gradient(A, K, count) : A;
    }
    elements->update_particles(update_ids, update_gradients);
    for (int ii = 0; ii < lists.inum(); ++ii) fill(lists.atom(ii));
    comm->forward_comm(this);
  }

  // 2. forces and artificial viscosity, both sides of each pair (LAMMPS sums the ghosts' forces
  // on their owners, newton on); the largest relative speed of each particle for its stable step
  double dissipated = 0.0;
  const double dt = update->dt;
  double **f = atom->f;
  for (int ii = 0; ii < lists.inum(); ++ii) {
    const int i = lists.atom(ii);
    const double *di = &data[kData * i];
    const Neighbour &pi = rows[i];
    const Mat3 si = crushable::from_voigt(di);
    Vec3 fi = Vec3::Zero();
    for (int k = near_start[ii]; k < near_start[ii + 1]; ++k) {
      const int j = near[k].j;
      const Neighbour &pj = rows[j];
      const Vec3 xij = pi.x - pj.x;
      const Vec3 grad = near[k].dw * xij;
      const double *dj = &data[kData * j];
      const double r = near[k].r, h = 0.5 * (di[9] + dj[9]);
      const Mat3 sj = crushable::from_voigt(dj);
      const Vec3 vij = pi.v - pj.v;
      const double approach = vij.dot(xij);
      double q = 0.0;
      if (approach < 0.0) {
        const double mu = h * approach / (r * r + 0.01 * h * h);
        const double rho = 0.5 * (di[7] / di[6] + dj[7] / dj[6]);
        q = rho * (-alpha * 0.5 * (di[8] + dj[8]) * mu + beta * mu * mu);
      }
      const double vv = di[6] * dj[6];
      const Vec3 fij = vv * ((si + sj) * grad - q * grad);
      fi += fij;
      for (int d = 0; d < 3; ++d) f[j][d] -= fij[d];
      // the pair's viscous work over the step, dt q_ij V_i V_j v_ij . grad_i W_ij (the same from
      // either side)
      dissipated += dt * vv * q * vij.dot(grad);
      const double v2 = vij.squaredNorm();
      vmax2[i] = std::max(vmax2[i], v2);
      vmax2[j] = std::max(vmax2[j], v2);
    }
    for (int d = 0; d < 3; ++d) f[i][d] += fi[d];
  }
  if (advance) elements->add_particle_dissipation(dissipated);
  // CFL: 0.6 h / (c + |v_ij|); with fix crushable/tet's dt/safety 0.5, Monaghan's 0.3. Each pair
  // is seen on one rank, which knows both particles (a ghost's h and c came with the forward
  // communication), so the smallest over all ranks of the steps of their local and ghost
  // particles is the smallest over the particles' whole neighbourhoods. A particle with no
  // neighbour within its support has no SPH force and no velocity gradient: debris in flight has
  // no SPH stability limit (a step moves it far less than h, so it meets its next neighbour
  // gradually, and its CFL counts from that step on).
  double dt_min = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nall; ++i)
    if (particle_body[i] >= 0 && vmax2[i] != kNoNeighbour) {
      const double *di = &data[kData * i];
      dt_min = std::min(dt_min, 0.6 * di[9] / (di[8] + std::sqrt(vmax2[i])));
    }
  elements->report_particle_time_step(dt_min);
  pvector[kSeconds] += MPI_Wtime() - start;
}

// Forward: this step's data of the particles among the atoms sent (the receiver knows which of its
// ghosts are particles: their masks came with the conversions' communication).
int PairCrushableSph::pack_forward_comm(int n, int *list_, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int i = list_[k];
    if (particle_body[i] < 0) continue;
    for (int c = 0; c < comm_size; ++c) buf[m++] = data[kData * i + c];
  }
  return m;
}

void PairCrushableSph::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; ++k) {
    if (particle_body[k] < 0) continue;
    for (int c = 0; c < comm_size; ++c) data[kData * k + c] = buf[m++];
  }
}

// Reverse: the ghost particles' shares of the velocity gradient sums, added on their owners.
int PairCrushableSph::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = first; k < first + n; ++k) {
    if (particle_body[k] < 0) continue;
    for (int c = 0; c < kSums; ++c) buf[m++] = sums[kSums * k + c];
  }
  return m;
}

void PairCrushableSph::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int i = list_[k];
    if (particle_body[i] < 0) continue;
    for (int c = 0; c < kSums; ++c) sums[kSums * i + c] += buf[m++];
  }
}

double PairCrushableSph::memory_usage()
{
  return static_cast<double>(data.capacity() + sums.capacity() + vmax2.capacity() + reach.capacity()) *
             sizeof(double) + lists.memory_usage() +
         static_cast<double>(particle_body.capacity() * sizeof(int) + rows.capacity() * sizeof(Neighbour)) +
         static_cast<double>(near.capacity() * sizeof(Near) + near_start.capacity() * sizeof(int));
}
