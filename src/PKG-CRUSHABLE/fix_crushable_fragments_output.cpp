/* ----------------------------------------------------------------------
   crushable: fix ID group crushable/fragments/output fix-ID N file [every T] [final yes|no]

   Writes, as the run goes, one CSV line per conversion of an element of the group into a particle
   (kind 0, the step it happened) and one line per particle of the group (kind 1, a snapshot) every
   N steps, or each time the simulated time passes a multiple of T (every T, with N = 0), and at the
   end of each run (final yes, the default). Columns (SI units):
     kind,step,time,id,type,x,y,z,vx,vy,vz,mass,b,fragments,fragment_mass,D,strain_rate,t_F,rho_0
   b, fragments, fragment_mass, strain_rate and t_F as compute crushable/fragments/atom (energetic
   theory, eq. 32); rho_0 the reference density of the particle's material. Rank 0 writes and flushes after every step it writes, so a run that stops or
   crashes leaves a file readable up to its last full step (scripts/crushable-fragments reads it).
------------------------------------------------------------------------- */

#include "fix_crushable_fragments_output.h"

#include "crushable_mesh_arrays.h"
#include "crushable_elements.h"

#include "core/element_material.h"
#include "core/fragments.h"
#include "core/output_schedule.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
constexpr int kRecord = 19;    // values per line
}

FixCrushableFragmentsOutput::FixCrushableFragmentsOutput(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), elements(nullptr), fp(nullptr), events_done(-1)
{
  if (narg < 6) error->all(FLERR, "fix crushable/fragments/output needs: fix-ID N file [every T] [final yes|no]");
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "fix crushable/fragments/output requires 'units si' (the crushable package works in "
                      "SI units throughout); the input has 'units {}'", update->unit_style);
  fix_id = arg[3];
  const int snapshot_every = utils::inumeric(FLERR, arg[4], false, lmp);
  if (snapshot_every < 0)
    error->all(FLERR, 4, "fix crushable/fragments/output: N must be >= 0 (0: no snapshots by step), got {}",
               snapshot_every);
  if (snapshot_every > 0) schedule = crushable::OutputSchedule::every_steps(snapshot_every);
  file = arg[5];
  for (int iarg = 6; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix crushable/fragments/output " + key, error);
    if (key == "every") {
      const double interval = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(interval > 0.0))
        error->all(FLERR, iarg + 1, "fix crushable/fragments/output: every T needs a simulated time T > 0 s, got {}",
                   interval);
      if (snapshot_every > 0)
        error->all(FLERR, iarg, "fix crushable/fragments/output: snapshots every {} steps or every {} s, not both; "
                                "give N = 0 with every T", snapshot_every, interval);
      schedule = crushable::OutputSchedule::every_time(interval);
    } else if (key == "final") {
      final_snapshot = utils::logical(FLERR, arg[iarg + 1], false, lmp) != 0;
    } else {
      error->all(FLERR, iarg, "fix crushable/fragments/output: unknown keyword '{}'; expected every or final", key);
    }
  }
  nevery = 1;
  if (comm->me == 0) {
    fp = fopen(file.c_str(), "w");
    if (!fp) error->one(FLERR, "fix crushable/fragments/output: cannot open {} for writing: {}", file, utils::getsyserror());
    fputs("# crushable fragment records (fix crushable/fragments/output); kind 0 = conversion event, "
          "1 = snapshot; SI units\n", fp);
    fputs("kind,step,time,id,type,x,y,z,vx,vy,vz,mass,b,fragments,fragment_mass,D,strain_rate,t_F,rho_0\n", fp);
    fflush(fp);
  }
}

FixCrushableFragmentsOutput::~FixCrushableFragmentsOutput()
{
  if (fp) fclose(fp);
}

int FixCrushableFragmentsOutput::setmask()
{
  return FixConst::END_OF_STEP;
}

void FixCrushableFragmentsOutput::init()
{
  auto *fix = modify->get_fix_by_id(fix_id);
  if (!fix || strcmp(fix->style, "crushable/tet") != 0)
    error->all(FLERR, "fix crushable/fragments/output: {} is not the ID of a fix crushable/tet", fix_id);
  elements = dynamic_cast<CrushableElements *>(fix);
  if (group->find(CrushableMesh::kParticlesGroup) < 0)
    error->all(FLERR, "fix crushable/fragments/output: no mesh; use crushable/read_mesh first");
}

void FixCrushableFragmentsOutput::setup(int)
{
  if (events_done < 0) events_done = update->ntimestep;    // earlier conversions are not events of this run
  schedule.start(simulated_time());
}

void FixCrushableFragmentsOutput::end_of_step()
{
  write(false);
  if (schedule.due(update->ntimestep, simulated_time())) write(true);
}

// the state at the end of every run, which the post-processing takes by default
void FixCrushableFragmentsOutput::post_run()
{
  if (final_snapshot && last_snapshot != update->ntimestep) write(true);
}

double FixCrushableFragmentsOutput::simulated_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

void FixCrushableFragmentsOutput::add_record(std::vector<double> &buf, int i, int kind)
{
  const crushable::PointScalars s = elements->carrier_scalars(i);
  crushable::CloudParticle p;
  p.mass = atom->rmass[i];
  p.fragment_size = s.fragment_size;
  p.density = elements->reference_density(i);
  const double time = simulated_time();
  const double values[kRecord] = {static_cast<double>(kind), static_cast<double>(update->ntimestep), time,
                                  static_cast<double>(atom->tag[i]), static_cast<double>(atom->type[i]),
                                  atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->v[i][0], atom->v[i][1],
                                  atom->v[i][2], p.mass, s.fragment_size, crushable::fragment_count(p),
                                  crushable::fragment_mass(p), s.damage, s.fragmentation_rate,
                                  s.fragmentation_start, p.density};
  buf.insert(buf.end(), values, values + kRecord);
}

// Events: particles made after the last written step. Snapshot: every particle of the group.
void FixCrushableFragmentsOutput::write(bool snapshot)
{
  const int particles_bit = group->bitmask[group->find(CrushableMesh::kParticlesGroup)];
  std::vector<double> mine;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit) || !(atom->mask[i] & particles_bit)) continue;
    if (snapshot || elements->conversion_step(i) > events_done) add_record(mine, i, snapshot ? 1 : 0);
  }
  if (!snapshot) events_done = update->ntimestep;
  else last_snapshot = update->ntimestep;
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(comm->nprocs), offsets(comm->nprocs, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    int total = 0;
    for (int r = 0; r < comm->nprocs; ++r) {
      offsets[r] = total;
      total += counts[r];
    }
    all.resize(total);
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, world);
  if (comm->me != 0 || all.empty()) return;
  for (std::size_t r = 0; r < all.size(); r += kRecord) {
    const double *v = &all[r];
    fmt::print(fp, "{},{},{:.9g},{},{}", static_cast<int>(v[0]), static_cast<bigint>(v[1]), v[2],
               static_cast<bigint>(v[3]), static_cast<int>(v[4]));
    for (int c = 5; c < kRecord; ++c) fmt::print(fp, ",{:.9g}", v[c]);
    fputc('\n', fp);
  }
  fflush(fp);
}
