/* ----------------------------------------------------------------------
   crushable: compute ID group crushable/fragments fix-ID keyword value ...
     mass | speed           bins of fragment mass (default) or of speed
     bins e0 e1 ... en      bin edges (kg or m/s); default: mass decades 1e-8 ... 1e-1 kg (Fig. 11a),
                            speeds 0, 100, ..., 1500 m/s (Fig. 11b)
     sieve                  mass bins of Fig. 13 (the sieve classes of ref. [3] as masses), the edges
                            the paper's Sec. 5.2 names: 0, 5.2e-6, 4e-5, 2.5e-3, 0.02, 1.3 kg
     nominal b              nominal fragment dimension of the statistical theory (m), default the
                            aggregate size 9.5 mm / sqrt(3) (paper Sec. 4.1)
     pieces yes|no          also count the intact pieces: connected groups of the group's
                            unconverted elements, linked through shared faces of two elements that
                            have neither failed nor been cracked through (cracks oriented) (paper
                            Sec. 5.2, Fig. 13); default no
     mirror group-ID        (repeatable, with pieces) the nodes of a symmetry plane of the model: a
                            piece with a node on k such planes joins its mirror images, and is
                            binned at 2^k times its mass here (its weight stays its mass)

   The cloud is the particles of the group (fix crushable/tet fix-ID); the group's elements and
   particles also give the mass loss. Global vector (8): 1 mass loss M_L = integral of rho D dV
   (eq. 61) = sum of m D over the group's elements and particles (kg), 2 eroded mass M (kg), 3 v_bar
   of eq. (62), the mass-weighted mean particle speed (m/s), 4 fragments by the energetic theory,
   sum of m / (rho_0 b^3) (uncapped, eq. 32: a particle lighter than rho_0 b^3 adds its part of one),
   5 E = 3 M v_bar^2 (eq. 57, J), 6 fragments N = M / (rho_0 b^3) of the statistical theory,
   7 intact pieces, 8 their mass (kg) (0 without pieces). With pieces, the energetic distribution
   (column 3) is over the particles and the pieces, each piece one fragment at its centre-of-mass
   speed; the statistical theory stays that of the eroded cloud.
   Global array, one row per bin: 1 lower edge, 2 upper edge, 3 energetic mass fraction (eq. 64 or
   66), 4 statistical mass fraction (eq. 65 corrected as in reading note N5 of doc/paper_notes.md;
   by speed: of eq. 52 integrated over all masses), 5 statistical number fraction (by speed:
   eq. 67; by mass: of n(m) of eq. 42).
------------------------------------------------------------------------- */

#include "compute_crushable_fragments.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "core/concrete_model.h"
#include "core/crack_planes.h"
#include "core/element_material.h"
#include "core/fragments.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

using namespace LAMMPS_NS;

namespace {
enum Column { LO = 0, HI, ENERGETIC, STATISTICAL_MASS, STATISTICAL_NUMBER, NCOLUMNS };
}

ComputeCrushableFragments::ComputeCrushableFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), elements(nullptr), by_speed(false), nominal_size(9.5e-3 / std::sqrt(3.0)),
    table(nullptr), pieces(false), comm_values(2)
{
  if (narg < 4) error->all(FLERR, "compute crushable/fragments needs the ID of a fix crushable/tet");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "compute crushable/fragments requires 'units si' (the crushable package works in SI "
                      "units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[3];
  for (int iarg = 4; iarg < narg;) {
    const std::string key = arg[iarg];
    if (key == "mass" || key == "speed") {
      by_speed = key == "speed";
      ++iarg;
    } else if (key == "nominal" && iarg + 1 < narg) {
      nominal_size = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(nominal_size > 0.0))
        error->all(FLERR, "compute crushable/fragments: nominal fragment size must be > 0 m, got {}", nominal_size);
      iarg += 2;
    } else if (key == "pieces" && iarg + 1 < narg) {
      pieces = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
      iarg += 2;
    } else if (key == "mirror" && iarg + 1 < narg) {
      const int g = group->find(arg[iarg + 1]);
      if (g < 0) error->all(FLERR, "compute crushable/fragments: mirror group {} does not exist", arg[iarg + 1]);
      if (mirror_bits.size() == kMaxMirrors)
        error->all(FLERR, "compute crushable/fragments: at most {} mirror planes", kMaxMirrors);
      mirror_bits.push_back(group->bitmask[g]);
      iarg += 2;
    } else if (key == "sieve") {
      by_speed = false;
      edges = {0.0, 5.2e-6, 4.0e-5, 2.5e-3, 0.02, 1.3};
      ++iarg;
    } else if (key == "bins") {
      ++iarg;
      while (iarg < narg && utils::is_double(arg[iarg])) edges.push_back(utils::numeric(FLERR, arg[iarg++], false, lmp));
      if (edges.size() < 2) error->all(FLERR, "compute crushable/fragments: bins needs at least two edges");
      for (std::size_t k = 1; k < edges.size(); ++k)
        if (!(edges[k] > edges[k - 1]))
          error->all(FLERR, "compute crushable/fragments: bin edges must increase ({} after {})", edges[k], edges[k - 1]);
      if (edges.front() < 0.0) error->all(FLERR, "compute crushable/fragments: bin edges must be >= 0");
    } else {
      error->all(FLERR, "compute crushable/fragments: unknown or incomplete keyword '{}'; expected mass, "
                        "speed, sieve, 'bins e0 e1 ...', 'nominal b', 'pieces yes|no' or 'mirror group-ID'", key);
    }
  }
  if (!mirror_bits.empty() && !pieces)
    error->all(FLERR, "compute crushable/fragments: mirror applies to intact pieces; add 'pieces yes'");
  if (edges.empty()) {
    if (by_speed)
      for (int k = 0; k <= 15; ++k) edges.push_back(100.0 * k);
    else
      for (int k = -8; k <= -1; ++k) edges.push_back(std::pow(10.0, k));
  }
  vector_flag = 1;
  size_vector = 8;
  comm_forward = kParts + 2 + 6;    // labels of the parts, broken, the cracks through (two at most)
  extvector = 0;
  vector = new double[size_vector];
  array_flag = 1;
  size_array_rows = static_cast<int>(edges.size()) - 1;
  size_array_cols = NCOLUMNS;
  extarray = 0;
  memory->create(table, size_array_rows, size_array_cols, "crushable/fragments:table");
  array = table;
}

ComputeCrushableFragments::~ComputeCrushableFragments()
{
  delete[] vector;
  memory->destroy(table);
}

void ComputeCrushableFragments::init()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "compute crushable/fragments: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<CrushableElements *>(fix);
}

// Sums over the local particles and carriers, reduced over the ranks; also the energetic bins.
void ComputeCrushableFragments::totals(double *out)
{
  const int particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  const int elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  const int nbins = size_array_rows;
  // local: 0 M_L, 1 M, 2 sum m |v|, 3 fragments, 4 sum m / rho_0 (for the mean solid density), bins
  std::vector<double> mine(5 + nbins, 0.0), all(5 + nbins, 0.0);
  std::vector<crushable::CloudParticle> cloud;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i) {
    const int mask = atom->mask[i];
    if (!(mask & groupbit) || !(mask & (particles_bit | elements_bit))) continue;
    const crushable::PointScalars s = elements->carrier_scalars(i);
    const double m = elements->carrier_mass(i);
    mine[0] += m * s.damage;
    if (!(mask & particles_bit)) continue;
    crushable::CloudParticle p;
    p.mass = atom->rmass[i];
    p.speed = std::sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    p.fragment_size = s.fragment_size;
    p.density = elements->reference_density(i);
    mine[1] += p.mass;
    mine[2] += p.mass * p.speed;
    mine[3] += crushable::fragment_count(p);
    mine[4] += p.mass / p.density;
    cloud.push_back(p);
  }
  double piece_count = 0.0, piece_mass = 0.0;
  if (pieces) {
    const auto found = find_pieces();    // the same list on every rank: rank 0 adds it to the cloud
    piece_count = static_cast<double>(found.size());
    for (const auto &q : found) {
      piece_mass += q.mass;
      if (comm->me != 0) continue;
      crushable::CloudParticle p;
      p.mass = q.mass;
      p.speed = q.speed;
      p.mirror = q.mirror;
      cloud.push_back(p);    // b = 0: one fragment of its own mass (times its mirror images)
    }
  }
  double local_mass = 0.0;
  for (const auto &p : cloud) local_mass += p.mass;
  const auto f = by_speed ? crushable::energetic_speed_fractions(cloud, edges)
                          : crushable::energetic_mass_fractions(cloud, edges);
  for (int k = 0; k < nbins; ++k) mine[5 + k] = f[k] * local_mass;    // masses in the bins
  MPI_Allreduce(mine.data(), all.data(), 5 + nbins, MPI_DOUBLE, MPI_SUM, world);
  const double M = all[1], binned_total = M + piece_mass;
  const double v_bar = M > 0.0 ? all[2] / M : 0.0;
  const double rho = all[4] > 0.0 ? M / all[4] : 0.0;    // mass-weighted solid density of the cloud
  const double N = rho > 0.0 ? M / (rho * nominal_size * nominal_size * nominal_size) : 0.0;
  out[0] = all[0];
  out[1] = M;
  out[2] = v_bar;
  out[3] = all[3];
  out[4] = 3.0 * M * v_bar * v_bar;
  out[5] = N;
  out[6] = piece_count;
  out[7] = piece_mass;
  for (int k = 0; k < nbins; ++k) {
    table[k][LO] = edges[k];
    table[k][HI] = edges[k + 1];
    table[k][ENERGETIC] = binned_total > 0.0 ? all[5 + k] / binned_total : 0.0;
    table[k][STATISTICAL_MASS] = table[k][STATISTICAL_NUMBER] = 0.0;
    if (!(M > 0.0 && N > 0.0 && v_bar > 0.0)) continue;
    const crushable::StatisticalCloud c{M, N, v_bar};
    if (by_speed) {
      table[k][STATISTICAL_MASS] = crushable::statistical_speed_mass_fraction(c, edges[k], edges[k + 1]);
      table[k][STATISTICAL_NUMBER] = crushable::statistical_number_fraction(c, edges[k], edges[k + 1]);
    } else {
      table[k][STATISTICAL_MASS] = crushable::statistical_mass_fraction(c, edges[k], edges[k + 1]);
      table[k][STATISTICAL_NUMBER] = std::exp(-N * edges[k] / M) - std::exp(-N * edges[k + 1] / M);
    }
  }
}

void ComputeCrushableFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  totals(vector);
}

void ComputeCrushableFragments::compute_array()
{
  invoked_array = update->ntimestep;
  totals(vector);
}

// Intact pieces: an element split by k cracks through it (cracks oriented) is 2^k parts, each with
// its own label, starting at 4 tag + part; an element without a crack through is one part. Across
// every face, the part of each element on the other's side (crack_side, from centre to centre)
// takes the lower label of the two: a crack through an element keeps what lies on its two sides
// apart, while each side stays joined to its own neighbours. Failed elements join nothing. Ghosts'
// labels are refreshed by forward communication until no label changes on any rank. Then each
// piece's mass and momentum are summed over the ranks (an element's parts share its mass evenly).
std::vector<ComputeCrushableFragments::Piece> ComputeCrushableFragments::find_pieces()
{
  const auto conn = CrushableMesh::find_connectivity(lmp, false);
  const int elements_bit = group->bitmask[group->find(CrushableMesh::kElementsGroup)];
  const int nall = atom->nlocal + atom->nghost;
  label.assign(static_cast<std::size_t>(nall) * kParts, 0.0);
  broken.assign(nall, 1.0);
  cracks.assign(nall, crushable::ThroughCracks{});
  auto is_element = [&](int i) { return (atom->mask[i] & groupbit) && (atom->mask[i] & elements_bit); };
  for (int i = 0; i < atom->nlocal; ++i)
    if (is_element(i)) {
      cracks[i] = elements->carrier_through_cracks(i);
      broken[i] = elements->carrier_scalars(i).failed > 0.5 || cracks[i].count > 2 ? 1.0 : 0.0;
      for (int k = 0; k < (1 << cracks[i].count) && k < kParts; ++k)
        label[i * kParts + k] = kParts * static_cast<double>(atom->tag[i]) + k;
    }
  comm_values = 2;
  comm->forward_comm(this);
  comm_values = 1;
  double **x = atom->x;
  auto side = [&](int a, int b) {    // the part of a that touches b
    return crushable::crack_side(cracks[a], crushable::Vec3(x[b][0] - x[a][0], x[b][1] - x[a][1], x[b][2] - x[a][2]));
  };
  while (true) {
    int changed = 0, any = 0;
    for (int i = 0; i < atom->nlocal; ++i) {
      if (!is_element(i) || broken[i] > 0.5) continue;
      for (int k = 0; k < 4; ++k) {
        const int tag_n = atom->iarray[conn.faces][i][k];
        const int n = tag_n > 0 ? atom->map(tag_n) : -1;
        if (n < 0 || !is_element(n) || broken[n] > 0.5) continue;
        const double there = label[n * kParts + side(n, i)];
        double &here = label[i * kParts + side(i, n)];
        if (there != 0.0 && there < here) {
          here = there;
          changed = 1;
        }
      }
    }
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) break;
    comm->forward_comm(this);
  }
  // per label: mass, momentum and whether it has a node on each mirror plane, gathered on every rank
  constexpr int kValues = 4 + kMaxMirrors, kStride = 1 + kValues;
  std::map<double, std::array<double, kValues>> mine;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!is_element(i)) continue;
    const int parts = broken[i] > 0.5 ? 1 : 1 << cracks[i].count;
    const double m = elements->carrier_mass(i) / parts;
    for (int part = 0; part < parts; ++part) {
      // a broken element is a piece of its own (label 0 would merge them all: its tag instead)
      auto &q = mine[broken[i] > 0.5 ? kParts * static_cast<double>(atom->tag[i]) : label[i * kParts + part]];
      q[0] += m;
      for (int d = 0; d < 3; ++d) q[1 + d] += m * v[i][d];
      for (std::size_t g = 0; g < mirror_bits.size(); ++g)
        for (int k = 0; k < 4; ++k) {
          const int n = atom->map(atom->iarray[conn.nodes][i][k]);    // nodes are local or ghosts (comm cutoff)
          if (n >= 0 && (atom->mask[n] & mirror_bits[g])) q[4 + g] = 1.0;
        }
    }
  }
  std::vector<double> flat;
  for (const auto &e : mine) {
    flat.push_back(e.first);
    flat.insert(flat.end(), e.second.begin(), e.second.end());
  }
  int n = static_cast<int>(flat.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int r = 0; r < comm->nprocs; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<double> all(total);
  MPI_Allgatherv(flat.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, world);
  std::map<double, std::array<double, kValues>> merged;
  for (int k = 0; k + kStride <= total; k += kStride) {
    auto &q = merged[all[k]];
    for (int c = 0; c < 4; ++c) q[c] += all[k + 1 + c];
    for (int c = 4; c < kValues; ++c) q[c] = std::max(q[c], all[k + 1 + c]);
  }
  std::vector<Piece> out;
  for (const auto &e : merged) {
    const auto &q = e.second;
    const double speed = std::sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) / q[0];
    double mirror = 1.0;
    for (int c = 4; c < kValues; ++c) mirror *= q[c] > 0.5 ? 2.0 : 1.0;
    out.push_back({q[0], speed, mirror});
  }
  return out;
}

int ComputeCrushableFragments::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int i = list[k];
    for (int part = 0; part < kParts; ++part) buf[m++] = label[i * kParts + part];
    if (comm_values == 2) {
      buf[m++] = broken[i];
      buf[m++] = cracks[i].count;
      for (int c = 0; c < 2; ++c)
        for (int d = 0; d < 3; ++d) buf[m++] = cracks[i].normal[c][d];
    }
  }
  return m;
}

void ComputeCrushableFragments::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int part = 0; part < kParts; ++part) label[i * kParts + part] = buf[m++];
    if (comm_values == 2) {
      broken[i] = buf[m++];
      cracks[i].count = static_cast<int>(buf[m++]);
      for (int c = 0; c < 2; ++c)
        for (int d = 0; d < 3; ++d) cracks[i].normal[c][d] = buf[m++];
    }
  }
}
