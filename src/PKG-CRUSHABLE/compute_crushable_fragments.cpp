/* ----------------------------------------------------------------------
   crushable: compute ID group crushable/fragments fix-ID keyword value ...
     mass | speed           bins of fragment mass (default) or of speed
     bins e0 e1 ... en      bin edges (kg or m/s); default: mass decades 1e-8 ... 1e-1 kg (Fig. 11a),
                            speeds 0, 100, ..., 1500 m/s (Fig. 11b)
     nominal b              nominal fragment dimension of the statistical theory (m), default the
                            aggregate size 9.5 mm / sqrt(3) (paper Sec. 4.1)

   The cloud is the particles of the group (fix crushable/tet fix-ID); the group's elements and
   particles also give the mass loss. Global vector (6): 1 mass loss M_L = integral of rho D dV
   (eq. 61) = sum of m D over the group's elements and particles (kg), 2 eroded mass M (kg), 3 v_bar
   of eq. (62), the mass-weighted mean particle speed (m/s), 4 fragments by the energetic theory,
   5 E = 3 M v_bar^2 (eq. 57, J), 6 fragments N = M / (rho_0 b^3) of the statistical theory.
   Global array, one row per bin: 1 lower edge, 2 upper edge, 3 energetic mass fraction (eq. 64 or
   66), 4 statistical mass fraction (eq. 65 corrected as in N5; by speed: of eq. 52 integrated over
   all masses), 5 statistical number fraction (by speed: eq. 67; by mass: of n(m) of eq. 42).
------------------------------------------------------------------------- */

#include "compute_crushable_fragments.h"

#include "crushable_mesh_arrays.h"
#include "fix_crushable_tet.h"

#include "core/element_material.h"
#include "core/fragments.h"

#include "atom.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

namespace {
enum Column { LO = 0, HI, ENERGETIC, STATISTICAL_MASS, STATISTICAL_NUMBER, NCOLUMNS };
}

ComputeCrushableFragments::ComputeCrushableFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), elements(nullptr), by_speed(false), nominal_size(9.5e-3 / std::sqrt(3.0)),
    table(nullptr)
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
                        "speed, 'bins e0 e1 ...' or 'nominal b'", key);
    }
  }
  if (edges.empty()) {
    if (by_speed)
      for (int k = 0; k <= 15; ++k) edges.push_back(100.0 * k);
    else
      for (int k = -8; k <= -1; ++k) edges.push_back(std::pow(10.0, k));
  }
  vector_flag = 1;
  size_vector = 6;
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
  elements = dynamic_cast<FixCrushableTet *>(fix);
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
  double local_mass = mine[1];
  const auto f = by_speed ? crushable::energetic_speed_fractions(cloud, edges)
                          : crushable::energetic_mass_fractions(cloud, edges);
  for (int k = 0; k < nbins; ++k) mine[5 + k] = f[k] * local_mass;    // masses in the bins
  MPI_Allreduce(mine.data(), all.data(), 5 + nbins, MPI_DOUBLE, MPI_SUM, world);
  const double M = all[1];
  const double v_bar = M > 0.0 ? all[2] / M : 0.0;
  const double rho = all[4] > 0.0 ? M / all[4] : 0.0;    // mass-weighted solid density of the cloud
  const double N = rho > 0.0 ? M / (rho * nominal_size * nominal_size * nominal_size) : 0.0;
  out[0] = all[0];
  out[1] = M;
  out[2] = v_bar;
  out[3] = all[3];
  out[4] = 3.0 * M * v_bar * v_bar;
  out[5] = N;
  for (int k = 0; k < nbins; ++k) {
    table[k][LO] = edges[k];
    table[k][HI] = edges[k + 1];
    table[k][ENERGETIC] = M > 0.0 ? all[5 + k] / M : 0.0;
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
