// fix crushable/tet inside LAMMPS: patch test, elastic wave speed, energy conservation, the same
// answer on 1 and 2 ranks, and the errors of a wrong set-up.
#include "lammps_fixture.h"

#include "atom.h"
#include "comm.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";
const std::string kBar = CRUSHABLE_TEST_BINARY_DATA "/bar.msh";
const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";
const std::string kSteel = CRUSHABLE_POTENTIALS "/steel_4340.crushable";
const std::string kHjc = CRUSHABLE_POTENTIALS "/SAC7_hjc.crushable";

}    // namespace

class FixTet : public CrushableLammpsTest {
 protected:
  // The log of a steel mesh set up and run for 0 steps.
  std::string set_up_log(const std::string &file, const std::string &cutoff)
  {
    const std::string log = CRUSHABLE_TEST_BINARY_DATA "/set_up_np" + std::to_string(nprocs()) + ".log";
    command("log " + log);
    command("units si");
    command("atom_style sphere");
    command("atom_modify map array");
    command("boundary s s s");
    command("newton on");
    command("comm_modify vel yes cutoff " + cutoff);
    command("crushable/read_mesh " + file);
    command("fix tet crushable_elements crushable/tet material block " + kSteel);
    command("fix nve crushable_nodes nve");
    command("run 0");
    command("log none");
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  void expect_wave_speed(const std::string &material, double c);
  void expect_restart_round_trip(const std::string &material, const std::string &name);

  void mesh(const std::string &file, const std::string &cutoff = "0.012")
  {
    command("units si");
    command("atom_style sphere");
    command("atom_modify map array");
    command("boundary s s s");
    command("newton on");
    command("comm_modify vel yes cutoff " + cutoff);
    command("crushable/read_mesh " + file);
  }

  // the free elastic steel block with the velocity field of a bending-like mode, no viscosity
  void vibrating_block()
  {
    mesh(kBox);
    command("fix tet crushable_elements crushable/tet material block " + kSteel + " dt/safety 0.5 viscosity 0 0");
    command("fix nve crushable_nodes nve");
    command("variable vy atom 0.5*cos(PI*x/0.02)");
    command("velocity crushable_nodes set 0 v_vy 0");
    command("velocity crushable_nodes zero linear");
  }
};

TEST_F(FixTet, AffineVelocityGivesUniformStress)
{
  // patch test inside LAMMPS: v = A x on every node makes every element's L equal to A, so after
  // a step every element carries the same stress, whatever its shape and rank
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  command("fix nve crushable_nodes nve");
  command("variable vx atom 2.0*x+1.0*y");
  command("variable vy atom -0.5*x+0.7*z");
  command("variable vz atom 0.3*y-1.1*z");
  command("velocity crushable_nodes set v_vx v_vy v_vz");
  command("timestep 1e-9");
  command("run 1");
  command("compute hi crushable_elements reduce max f_tet[9] f_tet[10] f_tet[11] f_tet[12] f_tet[13] f_tet[14]");
  command("compute lo crushable_elements reduce min f_tet[9] f_tet[10] f_tet[11] f_tet[12] f_tet[13] f_tet[14]");
  command("run 0 post no");    // the computes exist now (setup only: no step, no state change)
  for (int col = 1; col <= 6; ++col) {
    const double hi = equal_variable("c_hi[" + std::to_string(col) + "]");
    const double lo = equal_variable("c_lo[" + std::to_string(col) + "]");
    EXPECT_NEAR(hi, lo, 1e-9 * (std::fabs(hi) + std::fabs(lo)) + 1e-6) << "stress component " << col;
  }
  // and it is the stress of that L: sigma_xy = 2 G D_xy dt = G (1.0 - 0.5) dt, G = 81.8 GPa
  const double G = 81.8e9;
  EXPECT_NEAR(equal_variable("c_hi[4]"), G * 0.5 * 1e-9, 1e-6 * G * 0.5 * 1e-9);
}

// A bar with rollers on its sides is in uniaxial strain: the front of a small velocity step at x = 0
// travels at the dilatational speed c of its material.
void FixTet::expect_wave_speed(const std::string &material, double c)
{
  mesh(kBar);
  command("fix tet crushable_elements crushable/tet material bar " + material + " dt/safety 0.5 viscosity 0 0");
  command("fix nve crushable_nodes nve");
  command("fix roll_y1 ymin setforce NULL 0 NULL");
  command("fix roll_y2 ymax setforce NULL 0 NULL");
  command("fix roll_z1 zmin setforce NULL NULL 0");
  command("fix roll_z2 zmax setforce NULL NULL 0");
  command("velocity xmin set 0.01 0 0");
  command("fix piston xmin setforce 0 0 0");
  // two stations, 0.1 m apart: their difference in arrival time removes the start-up of the front
  command("region near block 0.049 0.051 INF INF INF INF units box");
  command("region far block 0.149 0.151 INF INF INF INF units box");
  command("group near region near");
  command("group far region far");
  command("timestep 1e-8");
  // arrival time: when the station's mean velocity first reaches half the piston speed
  double t_prev = 0.0, near_prev = 0.0, far_prev = 0.0, t_near = -1.0, t_far = -1.0;
  for (int chunk = 0; chunk < 4000 && t_far < 0.0; ++chunk) {
    command("run 5 post no");
    const double t = equal_variable("time");
    const double vn = equal_variable("vcm(near,x)"), vf = equal_variable("vcm(far,x)");
    if (t_near < 0.0 && vn >= 0.005) t_near = t_prev + (0.005 - near_prev) / (vn - near_prev) * (t - t_prev);
    if (t_far < 0.0 && vf >= 0.005) t_far = t_prev + (0.005 - far_prev) / (vf - far_prev) * (t - t_prev);
    t_prev = t;
    near_prev = vn;
    far_prev = vf;
  }
  ASSERT_GT(t_near, 0.0) << "the wave never arrived";
  ASSERT_GT(t_far, t_near);
  EXPECT_NEAR(0.1 / (t_far - t_near), c, 0.01 * c);
}

TEST_F(FixTet, ElasticWaveTravelsAtTheDilatationalSpeed)
{
  // SAC-7 of Clayton's Table 1: c = sqrt((K_E + 4G/3) / rho_0) = 3829 m/s
  expect_wave_speed(kSAC7, std::sqrt((15.9e9 + 4.0 / 3.0 * 14.9e9) / 2440.0));
}

TEST_F(FixTet, ElasticWaveTravelsAtTheDilatationalSpeedOfHjcConcrete)
{
  // HJC's SAC-7: K_e = p_crush / mu_crush = 16 GPa, G = 14.86 GPa: c = 3831 m/s
  expect_wave_speed(kHjc, std::sqrt((16e9 + 4.0 / 3.0 * 14.86e9) / 2440.0));
}

TEST_F(FixTet, PistonWorkIsInTheBalance)
{
  // a bar in uniaxial strain (rollers on its sides) pushed at x = 0 at v = 0.5 m/s by nodes held
  // at that speed (setforce 0 0 0 after the fix): until the wave reflects, the piston does the work
  // rho c v^2 A t of the 1D solution, and the balance of compute crushable/energy closes with it
  mesh(kBar);
  command("fix tet crushable_elements crushable/tet material bar " + kSAC7 + " dt/safety 0.5 viscosity 0 0");
  command("fix nve crushable_nodes nve");
  for (const char *side : {"ymin", "ymax"}) command(std::string("fix roll_") + side + " " + side + " setforce NULL 0 NULL");
  for (const char *side : {"zmin", "zmax"}) command(std::string("fix roll_") + side + " " + side + " setforce NULL NULL 0");
  command("velocity xmin set 0.5 0 0");
  command("fix piston xmin setforce 0 0 0");
  command("compute e crushable_nodes crushable/energy tet");
  command("run 0 post no");
  const double e0 = equal_variable("c_e[3]");
  // 40 us: the front is at 0.15 m of the 0.2 m bar
  command("variable now equal time");
  command("fix stop all halt 1 v_now > 4e-5 error continue");
  command("run 100000 post no");
  const double t = equal_variable("time");
  ASSERT_GT(t, 4e-5);
  ASSERT_LT(t, 4.1e-5);
  const double c = std::sqrt((15.9e9 + 4.0 / 3.0 * 14.9e9) / 2440.0), v = 0.5, area = 0.005 * 0.005;
  const double expected = 2440.0 * c * v * v * area * t;
  const double work = equal_variable("c_e[12]");
  EXPECT_NEAR(work, expected, 0.03 * expected);
  // the balance closes to 1e-3 of the energy in play (what the run started with, the piston
  // nodes' kinetic energy, plus the work); without the work the error would be 1
  EXPECT_GT(work, 100.0 * e0);
  EXPECT_LT(std::fabs(equal_variable("c_e[4]")), 1e-3);
  EXPECT_NEAR(equal_variable("c_e[3]"), e0, 1e-3 * (e0 + work));
}

// A fix with forces defined before fix crushable/tet changes the forces before it sees them: its
// work cannot be booked, and the fix says so once.
TEST_F(FixTet, ForceFixesBeforeTheFixAreWarnedAbout)
{
  mesh(kBox);
  command("fix drag crushable_nodes viscous 0.02");
  const std::string log = CRUSHABLE_TEST_BINARY_DATA "/order_np" + std::to_string(nprocs()) + ".log";
  command("log " + log);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("run 1 post no");
  command("run 1 post no");
  command("log none");
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) return;
  std::ifstream in(log);
  int warnings = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find("fix drag (viscous) change(s) forces but come(s) before fix crushable/tet") != std::string::npos)
      ++warnings;
  EXPECT_EQ(warnings, 1);
}

TEST_F(FixTet, VibratingBlockConservesEnergy)
{
  // free elastic block, initial velocity field of a bending-like mode: kinetic + internal work stays
  // constant within 0.5% over many periods
  vibrating_block();
  command("compute ke crushable_nodes ke");
  command("variable etot equal c_ke+f_tet[1]");
  command("compute balance crushable_nodes crushable/energy tet");
  command("run 0 post no");
  const double e0 = equal_variable("c_ke");
  ASSERT_GT(e0, 0.0);
  double worst = 0.0;
  for (int chunk = 0; chunk < 40; ++chunk) {
    command("run 100 post no");
    worst = std::max(worst, std::fabs(equal_variable("v_etot") - e0) / e0);
  }
  // 4000 steps of 4.4e-8 s = 0.18 ms: about 25 periods of the 2 cm steel block
  EXPECT_LT(worst, 0.005);
  // the energy compute reports the same balance
  EXPECT_NEAR(equal_variable("c_balance[3]"), equal_variable("v_etot"), 1e-12 * e0);
  EXPECT_LT(std::fabs(equal_variable("c_balance[4]")), 0.005);
  EXPECT_LT(equal_variable("c_ke"), 0.99 * e0) << "the block did not deform";
}

// The energy guard on a case built to break the balance: the vibrating block whose velocities a
// thermostat scales down (fix temp/berendsen, which changes no force, so its energy is in no tally).
// It warns when the error passes 1% and at each doubling; 'stop' stops the run; the same block
// without it says nothing, nor with a viscous drag, whose work is booked as work of other fixes.
TEST_F(FixTet, EnergyGuardWarnsAtTheBoundAndEachDoubling)
{
  vibrating_block();
  const std::string log = CRUSHABLE_TEST_BINARY_DATA "/guard_np" + std::to_string(nprocs()) + ".log";
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  auto thresholds = [&]() {
    std::vector<std::string> said;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) {
      const auto at = line.find("the energy balance error is");
      if (at == std::string::npos) continue;
      const auto past = line.find("past ", at) + 5;
      said.push_back(line.substr(past, line.find(' ', past) - past));
    }
    return said;
  };
  command("log " + log);
  command("run 1000 post no");
  command("log none");
  if (me == 0) EXPECT_TRUE(thresholds().empty()) << "a warning for a balanced run";
  command("fix drag crushable_nodes viscous 0.02");
  command("compute e crushable_nodes crushable/energy tet");
  command("log " + log);
  command("run 2000 post no");
  command("log none");
  if (me == 0) EXPECT_TRUE(thresholds().empty()) << "a warning for the booked work of fix viscous";
  EXPECT_LT(equal_variable("c_e[12]"), 0.0) << "the drag did no work";
  EXPECT_LT(std::fabs(equal_variable("c_e[4]")), 1e-3);
  command("unfix drag");
  command("compute temp_nodes crushable_nodes temp");
  command("fix cool crushable_nodes temp/berendsen 1 1 2e-4");
  command("fix_modify cool temp temp_nodes");
  command("log " + log);
  command("run 2000 post no");
  command("log none");
  if (me == 0) {
    const auto said = thresholds();
    ASSERT_GE(said.size(), 3u);
    EXPECT_EQ(said[0], "0.01");
    EXPECT_EQ(said[1], "0.02");
    EXPECT_EQ(said[2], "0.04");
  }
  command("unfix tet");
  command("fix tet crushable_elements crushable/tet material block " + kSteel +
          " dt/safety 0.5 viscosity 0 0 energy/guard 0.01 stop");
  expect_error("run 2000 post no", "the energy balance error is -?[0-9.e-]+, past 0.01 .*\\(energy/guard 0.01 stop\\)");
  expect_error("fix bad crushable_elements crushable/tet material block " + kSteel + " energy/guard 0 warn",
               "energy/guard bound must be > 0");
  expect_error("fix bad crushable_elements crushable/tet material block " + kSteel + " energy/guard 0.01 shout",
               "energy/guard action must be 'warn' or 'stop'");
}

TEST_F(FixTet, NormalisedThermoKeepsTheRelativeBalanceError)
{
  // with thermo_modify norm yes the energies are printed per atom, the relative balance error as it is
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("velocity crushable_nodes ramp vy -1 1 x 0 0.02");
  command("compute e crushable_nodes crushable/energy tet");
  const std::string log = CRUSHABLE_TEST_BINARY_DATA "/norm_np" + std::to_string(nprocs()) + ".log";
  command("log " + log);
  command("thermo_style custom step c_e[1] c_e[4]");
  command("thermo_modify norm yes format float %.12g");
  command("run 200 post no");
  command("log none");
  const double ke = equal_variable("c_e[1]"), error = equal_variable("c_e[4]");
  const double natoms = static_cast<double>(lmp->atom->natoms);
  ASSERT_NE(error, 0.0) << "a zero error cannot tell a normalised value from a raw one";
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("       200 ", 0) == 0) last = line;
  double step = 0.0, ke_printed = 0.0, error_printed = 0.0;
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf %lf %lf", &step, &ke_printed, &error_printed), 3) << last;
  EXPECT_NEAR(ke_printed, ke / natoms, 1e-9 * ke / natoms);
  EXPECT_NEAR(error_printed, error, 1e-9 * std::fabs(error));
}

TEST_F(FixTet, RigidTranslationHasNoStress)
{
  mesh(kBar);
  command("fix tet crushable_elements crushable/tet material bar " + kSAC7);
  command("fix nve crushable_nodes nve");
  command("velocity crushable_nodes set 0.01 0 0");
  command("timestep 5e-8");
  command("run 200 post no");
  // lumped masses add up to the body's mass; a rigid translation stays one, with no stress
  const double mass = equal_variable("mass(crushable_nodes)");
  EXPECT_NEAR(mass, 2440.0 * 0.2 * 0.005 * 0.005, 1e-9 * mass);
  EXPECT_NEAR(equal_variable("vcm(crushable_nodes,x)"), 0.01, 1e-12);
  command("compute smax crushable_elements reduce max f_tet[9]");
  command("run 0 post no");
  EXPECT_LT(std::fabs(equal_variable("c_smax")), 1e-3);
}

TEST_F(FixTet, StateMigratesWithItsElements)
{
  // the bar flies 5 cm through a fixed box, so on 2 ranks most nodes and elements change rank;
  // their state (here the initial temperature) and the lumped masses travel with them
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary f f f");
  command("newton on");
  command("comm_modify vel yes cutoff 0.012");
  command("crushable/read_mesh " + kBar + " margin 0.1");
  // initial temperature from an atom-style variable, uniform here so that min = max = 310 K
  command("variable T0 atom 300.0+10.0*(x>-1.0)");
  command("fix tet crushable_elements crushable/tet material bar " + kSAC7 + " temperature v_T0 dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("velocity crushable_nodes set 500 0 0");
  command("compute th crushable_elements reduce min f_tet[4]");
  command("compute thmax crushable_elements reduce max f_tet[4]");
  command("variable xc equal xcm(crushable_nodes,x)");
  command("timestep 1e-7");
  command("run 0 post no");
  const double x0 = equal_variable("v_xc"), mass0 = equal_variable("mass(crushable_nodes)");
  const int nlocal0 = lmp->atom->nlocal;
  command("run 1000 post no");
  int moved = std::abs(lmp->atom->nlocal - nlocal0), most = 0;
  MPI_Allreduce(&moved, &most, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (nprocs() > 1) EXPECT_GT(most, 100) << "no atoms changed rank: the test does not test migration";
  EXPECT_NEAR(equal_variable("v_xc") - x0, 500.0 * equal_variable("time"), 1e-9);
  EXPECT_GT(equal_variable("v_xc") - x0, 0.04);
  EXPECT_NEAR(equal_variable("mass(crushable_nodes)"), mass0, 1e-12 * mass0);
  EXPECT_EQ(equal_variable("c_th"), 310.0);
  EXPECT_EQ(equal_variable("c_thmax"), 310.0);
  EXPECT_EQ(lmp->atom->natoms, equal_variable("count(all)"));
}

// A piston run of the bar of `material`, 600 steps straight and 300 + 300 through a restart file:
// the same end to round-off.
void FixTet::expect_restart_round_trip(const std::string &material, const std::string &name)
{
  delete lmp;    // one LAMMPS instance at a time holds the plugin
  lmp = nullptr;
  const std::string restart = name + "_np" + std::to_string(nprocs()) + ".restart";
  const std::vector<std::string> setup = {
      "plugin load " CRUSHABLE_PLUGIN_FILE, "units si", "atom_style sphere", "atom_modify map array",
      "boundary s s s", "newton on", "comm_modify vel yes cutoff 0.012", "crushable/read_mesh " + kBar,
      "fix tet crushable_elements crushable/tet material bar " + material + " dt/safety 0.5",
      "fix nve crushable_nodes nve", "velocity xmin set 50.0 0 0", "fix piston xmin setforce 0 0 0",
      "timestep 1e-8"};
  auto make = []() {
    LAMMPS_NS::LAMMPS::argv args = {"crushable_test", "-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
    return new LAMMPS_NS::LAMMPS(args, MPI_COMM_WORLD);
  };
  auto probe = [](LAMMPS_NS::LAMMPS *l) {
    l->input->one("variable probe equal vcm(crushable_nodes,x)+f_tet[1]+x[300]");
    return l->input->variable->compute_equal("v_probe");
  };
  // straight run of 600 steps, writing a restart after 300
  auto *a = make();
  for (const auto &line : setup) a->input->one(line);
  a->input->one("run 300 post no");
  a->input->one("write_restart " + restart);
  a->input->one("run 300 post no");
  const double straight = probe(a);
  a->input->one("variable work equal f_tet[1]");
  const double work_straight = a->input->variable->compute_equal("v_work");
  a->input->one("variable piston_work equal f_tet[12]");
  const double piston_straight = a->input->variable->compute_equal("v_piston_work");
  delete a;
  // the same 300 last steps from the restart file
  auto *b = make();
  for (const std::string &line : std::vector<std::string>{"plugin load " CRUSHABLE_PLUGIN_FILE, "read_restart " + restart,
                                 "comm_modify vel yes cutoff 0.012",
                                 "fix tet crushable_elements crushable/tet material bar " + material + " dt/safety 0.5",
                                 "fix nve crushable_nodes nve", "fix piston xmin setforce 0 0 0",
                                 "run 300 post no"})
    b->input->one(line);
  const double restarted = probe(b);
  // the piston's work goes on from the restart file's
  b->input->one("variable piston_work equal f_tet[12]");
  const double piston_restarted = b->input->variable->compute_equal("v_piston_work");
  delete b;
  EXPECT_GT(work_straight, 0.0);
  EXPECT_GT(piston_straight, 0.0);
  EXPECT_NEAR(piston_restarted, piston_straight, 1e-6 * piston_straight);
  EXPECT_NEAR(restarted, straight, 1e-9 * std::fabs(straight));
}

TEST_F(FixTet, RestartEndsWhereTheStraightRunEnds) { expect_restart_round_trip(kSAC7, "fix_tet"); }

// the same with HJC concrete, whose 50 m/s piston crushes the bar's end (p > p_crush)
TEST_F(FixTet, RestartOfHjcConcreteEndsWhereTheStraightRunEnds) { expect_restart_round_trip(kHjc, "fix_tet_hjc"); }

// The probe velocity and one node's position after a piston run of the bar, on `comm`.
std::pair<double, double> piston_run(MPI_Comm comm)
{
  LAMMPS_NS::LAMMPS::argv args = {"crushable_test", "-log", "none", "-echo", "none", "-screen", "none", "-nocite"};
  auto *l = new LAMMPS_NS::LAMMPS(args, comm);
  for (const std::string &line : std::vector<std::string>{"plugin load " CRUSHABLE_PLUGIN_FILE, "units si", "atom_style sphere", "atom_modify map array",
        "boundary s s s", "newton on", "comm_modify vel yes cutoff 0.012", "crushable/read_mesh " + kBar,
        "fix tet crushable_elements crushable/tet material bar " + kSAC7 + " dt/safety 0.5",
        "fix nve crushable_nodes nve", "velocity xmin set 5.0 0 0", "fix piston xmin setforce 0 0 0",
        "timestep 1e-8", "run 400 post no", "variable v equal vcm(crushable_nodes,x)",
        "variable x equal x[300]"})
    l->input->one(line);
  const double v = l->input->variable->compute_equal("v_v"), x = l->input->variable->compute_equal("v_x");
  delete l;
  return {v, x};
}

TEST_F(FixTet, SameAnswerOnOneAndAllRanks)
{
  // a run on this test's ranks against the same run on rank 0 alone: round-off only. LAMMPS keeps
  // one global plugin list, so the fixture's instance goes first and each run loads the plugin anew.
  delete lmp;
  lmp = nullptr;
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  double serial[2] = {0.0, 0.0};
  if (me == 0) {
    const auto r = piston_run(MPI_COMM_SELF);
    serial[0] = r.first;
    serial[1] = r.second;
  }
  MPI_Bcast(serial, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const auto all = piston_run(MPI_COMM_WORLD);
  EXPECT_GT(serial[0], 0.0);
  EXPECT_NEAR(all.first, serial[0], 1e-10 * serial[0]);
  EXPECT_NEAR(all.second, serial[1], 1e-12);
}

TEST_F(FixTet, SetUpErrors)
{
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("comm_modify cutoff 0.012");
  command("crushable/read_mesh " + kBox);
  expect_error("fix tet crushable_elements crushable/tet", "missing argument");
  expect_error("fix tet crushable_elements crushable/tet material block no_such.crushable", "cannot open material file no_such.crushable");
  expect_error("fix tet crushable_elements crushable/tet material block " + kSAC7 + " dt/safety 2", "dt/safety must be in \\(0, 1\\]");
  command("fix tet crushable_elements crushable/tet material block " + kSAC7);
  command("fix nve crushable_nodes nve");
  expect_error("run 1", "needs the velocities of ghost nodes: add 'comm_modify vel yes'");
  command("comm_modify vel yes cutoff 0.012");
  command("unfix tet");
  command("fix tet crushable_elements crushable/tet material xmin " + kSAC7);
  command("run 0 post no");
}

TEST_F(FixTet, WrongSetUpsAreNamed)
{
  // each wrong set-up stops with a message that says what to change (doc/errors.md)
  const std::string two = CRUSHABLE_TEST_DATA "/two_bodies.msh";
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("comm_modify vel yes cutoff 3.0");
  command("newton off");
  command("crushable/read_mesh " + two);
  command("fix nve crushable_nodes nve");
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel);
  expect_error("run 0 post no", "needs 'newton on'");
  command("newton on off");    // pair newton on; the bond setting cannot change once the box exists
  command("unfix tet");
  // the materials are checked against the mesh's bodies at the fix's own command
  expect_error("fix tet crushable_elements crushable/tet material nosuchgroup " + kSAC7,
               "material for unknown group nosuchgroup; the mesh's bodies are plate, ball");
  command("unfix tet");
  expect_error("fix tet crushable_elements crushable/tet material crushable_nodes " + kSAC7,
               "group crushable_nodes spans several bodies");
  command("unfix tet");
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7,
               "body ball of the mesh has no material");
  command("unfix tet");
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material plate " + kSteel,
               "body plate has two materials");
  command("unfix tet");
  expect_error("compute e all crushable/energy", "needs exactly one argument");
  command("compute e all crushable/energy nve");
  expect_error("run 0 post no", "nve is not the ID of a fix crushable/tet");
}

// output/state: internal state variables by name as per-atom columns 17, 18, ... of each body's
// model (0 on a body whose model has no such variable), and a name no model has is refused with
// the names the models do have
TEST_F(FixTet, StateVariablesAreOutputByName)
{
  const std::string two = CRUSHABLE_TEST_DATA "/two_bodies.msh";
  mesh(two, "3.0");
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel +
          " output/state temperature output/state internal_energy output/state deviatoric_stress[1] dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("variable vx atom 20.0*x+5.0*y");    // expansion and shear in both bodies
  command("velocity crushable_nodes set v_vx 0 0");
  command("run 20 post no");
  command("variable metal atom f_tet[7]>5000");    // steel, not concrete, by its density
  command("variable dT atom abs(f_tet[17]-f_tet[4])");
  command("variable e_concrete atom (1-v_metal)*abs(f_tet[18])");
  command("variable e_metal atom v_metal*(f_tet[18]!=0)");
  command("variable ds atom abs(f_tet[19]-(f_tet[9]+f_tet[1]))/(abs(f_tet[1])+abs(f_tet[9])+1)");
  command("compute dT crushable_elements reduce max v_dT");
  command("compute ec crushable_elements reduce max v_e_concrete");
  command("compute em crushable_elements reduce sum v_e_metal");
  command("compute nm crushable_elements reduce sum v_metal");
  command("compute ds crushable_elements reduce max v_ds");
  command("compute sxx crushable_elements reduce max f_tet[19]");
  command("run 0 post no");
  EXPECT_EQ(equal_variable("c_dT"), 0.0);
  EXPECT_EQ(equal_variable("c_ec"), 0.0) << "concrete has no internal_energy: its column is 0";
  EXPECT_GT(equal_variable("c_nm"), 0.0);
  EXPECT_EQ(equal_variable("c_em"), equal_variable("c_nm")) << "every steel element has a specific internal energy";
  EXPECT_LT(equal_variable("c_ds"), 1e-12) << "s_xx = sigma_xx + p";
  EXPECT_GT(equal_variable("c_sxx"), 1e5) << "the shear should stress the bodies";
  command("unfix tet");
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel +
                   " output/state no_such",
               "no material of this fix has a state variable 'no_such'.*clayton_concrete \\(plate\\):.* porosity .*"
               "johnson_cook_metal \\(ball\\):.* internal_energy");
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " output/state crack_damage",
               "state variable 'crack_damage'.*crack_damage\\[1..3\\]");
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " output/state", "missing argument");
}

TEST_F(FixTet, UnmappedAtomIdsAreNamed)
{
  command("units si");
  command("atom_style sphere");
  command("boundary s s s");
  command("comm_modify vel yes cutoff 0.012");
  command("crushable/read_mesh " + kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  command("fix nve crushable_nodes nve");
  expect_error("run 0 post no", "finds nodes by atom ID: add 'atom_modify map array'");
}

TEST_F(FixTet, TooSmallGhostCutoffIsNamed)
{
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("newton on");
  command("comm_modify vel yes cutoff 0.0001");
  command("crushable/read_mesh " + kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  command("fix nve crushable_nodes nve");
  if (nprocs() == 1) {
    // one rank holds every atom: nothing is missing, whatever the cut-off
    command("run 0 post no");
  } else {
    expect_error("run 0 post no", "node [0-9]+ of element [0-9]+ is not known on rank [0-9]+; increase 'comm_modify cutoff'");
  }
}

TEST_F(FixTet, WritesParaViewFiles)
{
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " output/state internal_energy");
  command("fix nve crushable_nodes nve");
  command("velocity crushable_nodes set 0 0 1.0");
  const std::string prefix = "vtk_np" + std::to_string(nprocs());
  command("fix out all crushable/vtk 5 " + prefix + " tet");
  command("timestep 1e-8");
  command("run 10 post no");
  const double nodes = equal_variable("count(crushable_nodes)");
  const double cells = equal_variable("count(crushable_elements)");
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    for (int step : {0, 5, 10}) {
      std::ifstream in(prefix + "_" + std::to_string(step) + ".vtu");
      ASSERT_TRUE(in.good()) << "no frame at step " << step;
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string text = ss.str();
      EXPECT_NE(text.find("NumberOfPoints=\"" + std::to_string(static_cast<long>(nodes)) + "\""), std::string::npos);
      EXPECT_NE(text.find("NumberOfCells=\"" + std::to_string(static_cast<long>(cells)) + "\""), std::string::npos);
      for (const char *name : {"velocity", "pressure", "damage", "temperature", "stress", "internal_energy"})
        EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
      EXPECT_NE(text.find("</VTKFile>"), std::string::npos) << "truncated file";
    }
    std::ifstream pvd(prefix + ".pvd");
    std::stringstream ss;
    ss << pvd.rdbuf();
    int frames = 0;
    for (auto at = ss.str().find("<DataSet"); at != std::string::npos; at = ss.str().find("<DataSet", at + 1)) ++frames;
    EXPECT_EQ(frames, 3);
  }
}

TEST_F(FixTet, ParaViewFramesByTimeOfOneBody)
{
  // the plate of the two-body mesh only, into a folder the fix creates, a frame whenever the time
  // passes a multiple of 25 ns (steps of 10 ns: steps 3, 5, 8, 10, 13), one at the start and one at
  // the end of each run unless that step has one (the frame at step 14 comes from 'final')
  mesh(CRUSHABLE_TEST_DATA "/two_bodies.msh", "3.0");
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel);
  command("fix nve crushable_nodes nve");
  command("velocity plate set 0 0 1.0");
  const std::string folder = CRUSHABLE_TEST_BINARY_DATA "/vtk_by_time_np" + std::to_string(nprocs());
  const std::string prefix = folder + "/frames/plate";
  expect_error("fix out plate crushable/vtk 5 " + prefix + " tet every 1e-8", "not both; give N = 0 with every T");
  expect_error("fix out plate crushable/vtk 0 " + prefix + " tet", "N = 0 needs 'every T'");
  command("fix out plate crushable/vtk 0 " + prefix + " tet every 2.5e-8 format ascii");
  command("timestep 1e-8");
  command("run 10 post no");
  command("run 4 post no");
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me != 0) return;
  for (int step : {0, 3, 5, 8, 10, 13, 14}) {
    std::ifstream in(prefix + "_" + std::to_string(step) + ".vtu");
    ASSERT_TRUE(in.good()) << "no frame at step " << step;
    std::stringstream ss;
    ss << in.rdbuf();
    // the plate: 8 nodes, 5 tetrahedra (the ball's 4 nodes and 1 tetrahedron left out)
    EXPECT_NE(ss.str().find("NumberOfPoints=\"8\" NumberOfCells=\"5\""), std::string::npos) << "step " << step;
    EXPECT_NE(ss.str().find("format=\"ascii\""), std::string::npos);
  }
  for (int step : {1, 2, 4, 6, 7, 9, 11, 12})
    EXPECT_FALSE(std::ifstream(prefix + "_" + std::to_string(step) + ".vtu").good()) << "a frame at step " << step;
  std::ifstream pvd(prefix + ".pvd");
  std::stringstream ss;
  ss << pvd.rdbuf();
  int frames = 0;
  for (auto at = ss.str().find("<DataSet"); at != std::string::npos; at = ss.str().find("<DataSet", at + 1)) ++frames;
  EXPECT_EQ(frames, 7);    // each step once, though step 10 ends one run and starts the next
}

TEST_F(FixTet, HeatConductionFollowsTheErfSolution)
{
  // a temperature step of 100 K in the middle of the bar, nothing moving: with conduction on, the
  // profile is T = 350 - 50 erf((x - 0.1) / (2 sqrt(alpha t))); heat is conserved. SAC-7 with kappa
  // raised to 1e6 W/(m K) (alpha = 0.63 m^2/s) so that 1e-4 s spreads it over a few elements.
  const std::string material = "conducting_np" + std::to_string(nprocs()) + ".crushable";
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) {
    std::ifstream in(kSAC7);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("kappa       1.76");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 16, "kappa       1.0e6");
    std::ofstream(material) << text;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  mesh(kBar);
  command("variable T0 atom 300.0+100.0*(x<0.1)");
  command("fix tet crushable_elements crushable/tet material bar " + material +
          " temperature v_T0 conduction yes dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("variable heat atom f_tet[4]*f_tet[15]");    // theta V (rho c uniform, V constant)
  command("compute heat crushable_elements reduce sum v_heat");
  command("timestep 1e-7");
  command("run 0 post no");
  const double heat0 = equal_variable("c_heat");
  command("run 1500 post no");
  const double t = equal_variable("time"), alpha = 1.0e6 / (2440.0 * 654.0);
  EXPECT_GT(t, 5e-5);
  EXPECT_NEAR(equal_variable("c_heat"), heat0, 1e-9 * heat0) << "conduction lost or made heat";
  // every element against the erf profile at its centroid, for the true alpha and two wrong ones
  double **out = lmp->modify->get_fix_by_id("tet")->array_atom;
  const int elements_bit = lmp->group->bitmask[lmp->group->find("crushable_elements")];
  const double factors[3] = {1.0, 0.8, 1.25};
  double sums[5] = {0.0, 0.0, 0.0, 0.0, 0.0};    // squared errors (3 alphas), step, count
  for (int i = 0; i < lmp->atom->nlocal; ++i) {
    if (!(lmp->atom->mask[i] & elements_bit)) continue;
    const double x = lmp->atom->x[i][0];
    for (int f = 0; f < 3; ++f) {
      const double exact = 350.0 - 50.0 * std::erf((x - 0.1) / (2.0 * std::sqrt(factors[f] * alpha * t)));
      sums[f] += (out[i][3] - exact) * (out[i][3] - exact);
      if (f == 0) sums[3] += ((x < 0.1 ? 400.0 : 300.0) - exact) * ((x < 0.1 ? 400.0 : 300.0) - exact);
    }
    sums[4] += 1.0;
  }
  double all[5];
  MPI_Allreduce(sums, all, 5, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  const double rms = std::sqrt(all[0] / all[4]), rms_step = std::sqrt(all[3] / all[4]);
  // measured: 0.35 K against 10.9 K for the unconducted step
  EXPECT_LT(rms, 0.1 * rms_step) << "rms " << rms << " K";
  // and the profile fits the true diffusivity better than 0.8 or 1.25 times it
  EXPECT_LT(all[0], all[1]);
  EXPECT_LT(all[0], all[2]);
}

// The set-up names the element that sets the stable time step; a sliver (altitude 1 mm against
// 1 m edges) that sets it far below the mesh's typical step is warned about, with its place.
TEST_F(FixTet, SliverThatSetsTheTimeStepIsNamed)
{
  const std::string text = set_up_log(CRUSHABLE_TEST_DATA "/sliver.msh", "2.0");
  // and the global vector says so: an element sets the step (13), this one (14)
  const double limiter = equal_variable("f_tet[13]"), element = equal_variable("f_tet[14]");
  if (lmp->comm->me != 0) return;
  EXPECT_EQ(limiter, 1.0);
  EXPECT_EQ(element, 7.0);
  // the sliver is the second tetrahedron (atom ID 7 after the 5 nodes and the first carrier); its
  // altitude over the face it sits on is 1e-3 m
  EXPECT_THAT(text, ::testing::ContainsRegex("stable time step [0-9.e+-]+ s \\(before dt/safety\\), set by "
                                             "element 7 at \\(0.3335, 0.3335, 0.3335\\) m \\(smallest "
                                             "altitude 1.000e-03 m"));
  EXPECT_THAT(text, ::testing::ContainsRegex("WARNING: fix crushable/tet: element 7 at .* limits the time step"));
}

TEST_F(FixTet, EvenMeshSetsTheTimeStepWithoutWarning)
{
  const std::string text = set_up_log(kBox, "0.012");
  if (lmp->comm->me != 0) return;
  EXPECT_THAT(text, ::testing::ContainsRegex("stable time step [0-9.e+-]+ s \\(before dt/safety\\), set by element"));
  EXPECT_THAT(text, ::testing::Not(::testing::HasSubstr("WARNING: fix crushable/tet")));
}

TEST_F(FixTet, InvertedElementStopsEveryRankWithItsName)
{
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " erosion none");
  command("fix nve crushable_nodes nve");
  // one corner node thrown 1 cm through its elements in one step (within the stable step, 8.8e-8 s)
  command("group corner id 1");
  command("velocity corner set 0 0 -2e5");    // node 1 is the corner (0, 0, 0.01): down, into the block
  command("timestep 5e-8");
  expect_error("run 1", "fix crushable/tet: element [0-9]+ (is inverted \\(volume -[0-9.e+-]+ m\\^3\\) at step 1|inverted during step 1)");
}

// A corner node driven at a constant speed into the block, every other node held, no erosion: the
// corner's elements are crushed ever flatter and stiffer, and with dt/safety each step is a fixed
// fraction of a stable step that shrinks with them, so they need not invert and the run would crawl
// on. It stops instead, naming the element, once its stable step falls 1000 times below the first.
TEST_F(FixTet, CrushedElementStopsTheRunInsteadOfCrawling)
{
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " erosion none dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("group corner id 1");
  command("group others subtract crushable_nodes corner");
  command("velocity corner set 0 0 -2000");    // node 1 is the corner (0, 0, 0.01): down, into the block
  command("fix drive corner setforce 0 0 0");  // its elements' forces do not stop it
  command("fix hold others setforce 0 0 0");
  command("timestep 1e-9");
  expect_error("run 100000", "fix crushable/tet: at step [0-9]+ element [0-9]+ at \\(.*\\) m needs a time step of "
                             "[0-9.e+-]+ s, [0-9]+ times below the run's first [0-9.e+-]+ s \\(smallest altitude "
                             "[0-9.e+-]+ m, wave speed [0-9]+ m/s\\): it has flattened or been crushed");
  EXPECT_LT(lmp->update->ntimestep, 1000);
}

// A node given a NaN velocity (an overflowing variable, a stray fix): LAMMPS's own checks miss it
// (a NaN displacement never exceeds the neighbour skin), so its element stops the run naming the
// node, instead of eroding into a particle or spreading NaN through the forces.
TEST_F(FixTet, NonFiniteNodeIsNamed)
{
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  command("fix nve crushable_nodes nve");
  command("group corner id 1");
  command("variable nan equal 1e300*1e300-1e300*1e300");    // inf - inf
  command("velocity corner set v_nan 0 0");
  command("timestep 1e-9");
  expect_error("run 10", "fix crushable/tet: node 1 of element [0-9]+ has a non-finite (position|velocity) at step 1; "
                         "it came from outside the elements");
}

// The whole block squeezed uniformly (every node held at the velocity -k (x - centre)) past the
// density at which the Us-up Hugoniot of 4340 steel is singular, rho/rho_0 = s/(s - 1) = 4.03: the
// equation of state has no pressure there, and the run stops naming the element, the material and
// why, instead of writing NaN.
TEST_F(FixTet, CompressionBeyondTheEquationOfStateIsNamed)
{
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel + " erosion none");
  command("fix nve crushable_nodes nve");
  command("variable vx atom -1e6*(x-0.01)");
  command("variable vy atom -1e6*(y-0.005)");
  command("variable vz atom -1e6*(z-0.005)");
  command("velocity crushable_nodes set v_vx v_vy v_vz");
  command("fix hold crushable_nodes setforce 0 0 0");
  command("timestep 2e-8");
  // the linear size falls as 1 - 1e6 t: rho/rho_0 = 4.03 at t = 0.372 us, step 19
  expect_error("run 100", "fix crushable/tet: the material update of element [0-9]+ \\(.*steel_4340.crushable\\) "
                           "failed at step 19: compression beyond the Us-up Hugoniot limit");
}

TEST_F(FixTet, FixedTimeStepAboveTheStableOneIsRefused)
{
  // no dt/safety: the user's timestep must not exceed the elements' stable step (8.8e-8 s here)
  mesh(kBox);
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  command("fix nve crushable_nodes nve");
  command("timestep 1e-6");
  expect_error("run 1", "fix crushable/tet: timestep 1.000e-06 s exceeds the elements' stable step [0-9.e+-]+ s, set "
                        "by element [0-9]+ at \\(.*\\) m; use a smaller 'timestep' or let the fix choose it with "
                        "'dt/safety 0.5'");
  command("timestep 5e-8");
  command("run 10");    // below it, the run goes
  EXPECT_EQ(lmp->update->ntimestep, 10);
}
