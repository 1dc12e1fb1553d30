/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the energy guard. The balance of compute crushable/energy (kinetic
   energy of the nodes and particles + internal work + energy removed by conversions + contact
   energy) is checked every kGuardEvery steps and at the end of each run against its value at the
   fix's first set-up; when its relative error passes the bound, and again at each doubling, the
   fix warns (or, with 'energy/guard B stop', stops the run) naming the step and the terms' changes.
   A run whose balance drifts is otherwise as quiet as a good one (an eroded metal bar ended at an
   error of 0.55 without a word).
------------------------------------------------------------------------- */

#include "fix_crushable_tet.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "update.h"

#include <array>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
constexpr bigint kGuardEvery = 100;    // steps between checks: two reductions, nothing per element
}

double FixCrushableTet::EnergyTerms::total() const
{
  return kinetic + work + removed + contact;
}

// Collective: the terms of the balance on all ranks.
FixCrushableTet::EnergyTerms FixCrushableTet::energy_terms()
{
  double ke = 0.0;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & (nodes_bit | particles_bit))
      ke += 0.5 * atom->rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  const std::array<double, 3> mine = {ke, energy[WORK], energy[EROSION]};
  std::array<double, 3> all{};
  MPI_Allreduce(mine.data(), all.data(), 3, MPI_DOUBLE, MPI_SUM, world);
  return {all[0] * force->mvv2e, all[1], all[2], contact_energy_total()};
}

void FixCrushableTet::guard_energy(bool end_of_run)
{
  if (!guard.active()) return;
  if (guard_reference_set && !end_of_run && update->ntimestep % kGuardEvery != 0) return;
  const EnergyTerms now = energy_terms();
  if (!guard_reference_set) {
    guard_reference = guard_last = now;
    guard_last_step = update->ntimestep;
    guard_reference_set = true;
    return;
  }
  const double reference = guard_reference.total();
  const double relative = reference != 0.0 ? (now.total() - reference) / std::fabs(reference) : 0.0;
  if (guard.check(relative)) {
    // what moved since the last check: the term that changed most leads
    const char *names[4] = {"kinetic energy", "internal work", "energy removed by conversions", "contact energy"};
    const double change[4] = {now.kinetic - guard_last.kinetic, now.work - guard_last.work,
                              now.removed - guard_last.removed, now.contact - guard_last.contact};
    int most = 0;
    for (int k = 1; k < 4; ++k)
      if (std::fabs(change[k]) > std::fabs(change[most])) most = k;
    const std::string message = fmt::format(
        "fix crushable/tet: at step {} (t = {:.4g} s) the energy balance error is {:.3g}, past {:.3g} (bound "
        "{:.3g}); since step {} the balance changed by {:+.4g} J (of {:.4g} J), most in the {} ({:+.4g} J; "
        "kinetic {:+.4g} J, internal work {:+.4g} J, removed by conversions {:+.4g} J, contact {:+.4g} J). "
        "Work of other fixes (setforce on moving nodes, walls, viscous, thermostats) is not in the balance; "
        "otherwise lower dt/safety, let crushed elements erode earlier, or check the contact penalty",
        update->ntimestep, update->atime + (update->ntimestep - update->atimestep) * update->dt, relative,
        guard.passed(), guard.bound(), guard_last_step, now.total() - guard_last.total(), reference, names[most],
        change[most], change[0], change[1], change[2], change[3]);
    if (guard_stop) error->all(FLERR, "{} (energy/guard {} stop)", message, guard.bound());
    if (comm->me == 0) error->warning(FLERR, "{}", message);
  }
  guard_last = now;
  guard_last_step = update->ntimestep;
}

void FixCrushableTet::post_run()
{
  guard_energy(true);
}
