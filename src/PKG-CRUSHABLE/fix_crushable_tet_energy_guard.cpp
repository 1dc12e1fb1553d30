/* ----------------------------------------------------------------------
   crushable: fix crushable/tet, the energy guard. The balance of compute crushable/energy (kinetic
   energy of the nodes and particles + internal work + energy removed by conversions + contact
   energy - work of the fixes after this one) is checked every kGuardEvery steps and at the end of each run against its value at the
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

#include <algorithm>
#include <array>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
constexpr bigint kGuardEvery = 100;    // steps between checks: two reductions, nothing per element
}

double LAMMPS_NS::crushable_balance_error(double total, double reference, double external_work)
{
  const double in_play = std::fabs(reference) + std::max(external_work, 0.0);
  return in_play != 0.0 ? (total - reference) / in_play : 0.0;
}

double FixCrushableTet::EnergyTerms::total() const
{
  return kinetic + work + removed + contact - external;
}

// Collective: the terms of the balance on all ranks.
FixCrushableTet::EnergyTerms FixCrushableTet::energy_terms()
{
  double ke = 0.0;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; ++i)
    if (atom->mask[i] & (nodes_bit | particles_bit))
      ke += 0.5 * atom->rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
  const std::array<double, 4> mine = {ke, energy[WORK], energy[EROSION], energy[EXTERNAL]};
  std::array<double, 4> all{};
  MPI_Allreduce(mine.data(), all.data(), 4, MPI_DOUBLE, MPI_SUM, world);
  return {all[0] * force->mvv2e, all[1], all[2], contact_energy_total(), all[3]};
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
  const double relative = crushable_balance_error(now.total(), reference, now.external - guard_reference.external);
  if (guard.check(relative)) {
    // what moved since the last check: the term that changed most leads
    const char *names[5] = {"kinetic energy", "internal work", "energy removed by conversions", "contact energy",
                            "work of other fixes"};
    const double change[5] = {now.kinetic - guard_last.kinetic, now.work - guard_last.work,
                              now.removed - guard_last.removed, now.contact - guard_last.contact,
                              now.external - guard_last.external};
    int most = 0;
    for (int k = 1; k < 5; ++k)
      if (std::fabs(change[k]) > std::fabs(change[most])) most = k;
    const std::string message = fmt::format(
        "fix crushable/tet: at step {} (t = {:.4g} s) the energy balance error is {:.3g}, past {:.3g} (bound "
        "{:.3g}); since step {} the balance changed by {:+.4g} J (of {:.4g} J), most in the {} ({:+.4g} J; "
        "kinetic {:+.4g} J, internal work {:+.4g} J, removed by conversions {:+.4g} J, contact {:+.4g} J, work "
        "of other fixes {:+.4g} J). Velocities changed outside the forces (velocity, thermostats that rescale) "
        "are not in the balance; otherwise lower dt/safety, let crushed elements erode earlier, or check the "
        "contact penalty",
        update->ntimestep, update->atime + (update->ntimestep - update->atimestep) * update->dt, relative,
        guard.passed(), guard.bound(), guard_last_step, now.total() - guard_last.total(), reference, names[most],
        change[most], change[0], change[1], change[2], change[3], change[4]);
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
