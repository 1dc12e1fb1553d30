// compute crushable/fragments and crushable/fragments/atom on an exploding SAC-7 cube of particles:
// the computes against the same sums done by LAMMPS's own reductions, the distributions' sums, and
// the same numbers on 1 and 2 ranks.
#include "lammps_fixture.h"

#include "compute.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kCube = CRUSHABLE_TEST_BINARY_DATA "/cube_coarse.msh";
const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";

// every element becomes a particle at once; the cube expands at 2e5 /s, fails in tension and
// fragments (D > D_T) into pieces smaller than its particles (b ~ 1/strain rate, eq. 32)
std::vector<std::string> exploding_cube()
{
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary s s s", "newton on",
          "comm_modify vel yes cutoff 0.006", "crushable/read_mesh " + kCube,
          "fix tet crushable_elements crushable/tet material cube " + kSAC7 + " erosion 1e-12",
          "pair_style crushable/sph tet", "pair_coeff * *", "fix nve crushable_nodes nve",
          "fix pnve crushable_particles nve", "variable vx atom 2.0e5*(x-0.01)",
          "variable vy atom 2.0e5*(y-0.01)", "variable vz atom 2.0e5*(z-0.01)",
          "velocity crushable_nodes set v_vx v_vy v_vz", "timestep 1e-8",
          "compute cloud all crushable/fragments tet bins 0 1e-9 1e-8 1e-7 1e-6 1e-5 1e-4 1e-3 1e3",
          "compute speeds all crushable/fragments tet speed bins 0 500 1000 1500 2000 1e7",
          "compute frag all crushable/fragments/atom tet", "thermo_style custom step c_cloud[1]",
          "run 60 post no"};
}

}    // namespace

class Fragments : public CrushableLammpsTest {};

TEST_F(Fragments, CloudAgreesWithLammpsReductions)
{
  for (const auto &l : exploding_cube()) command(l);
  const double M = equal_variable("c_cloud[2]");
  ASSERT_GT(M, 0.0);
  EXPECT_NEAR(M, equal_variable("mass(crushable_particles)"), 1e-12 * M);
  // v_bar (62) and M_L (61) by LAMMPS's own per-atom reductions
  command("variable speed atom sqrt(vx*vx+vy*vy+vz*vz)");
  command("variable mv atom mass*v_speed");
  command("variable mD atom mass*f_tet[2]");
  command("compute sums crushable_particles reduce sum v_mv v_mD");
  // per particle: N fragments of one fragment mass make up its mass
  command("variable mismatch atom abs(c_frag[2]*c_frag[3]-mass)");
  command("compute worst crushable_particles reduce max v_mismatch");
  command("compute bmax crushable_particles reduce max c_frag[1]");
  command("run 0 post no");
  EXPECT_NEAR(equal_variable("c_cloud[3]"), equal_variable("c_sums[1]") / M, 1e-9 * equal_variable("c_cloud[3]"));
  EXPECT_NEAR(equal_variable("c_cloud[1]"), equal_variable("c_sums[2]"), 1e-9 * M);
  EXPECT_GT(equal_variable("c_cloud[1]"), 0.0) << "no damage";
  EXPECT_GT(equal_variable("c_bmax"), 0.0) << "no particle fragmented";
  EXPECT_GT(equal_variable("c_cloud[4]"), 2.0 * equal_variable("count(crushable_particles)")) << "fragments as large as particles";
  EXPECT_LT(equal_variable("c_worst"), 1e-12 * M);
  EXPECT_NEAR(equal_variable("c_cloud[5]"), 3.0 * M * std::pow(equal_variable("c_cloud[3]"), 2), 1e-9 * equal_variable("c_cloud[5]"));
  // the bins cover everything: each distribution sums to 1
  for (const std::string c : {"cloud", "speeds"}) {
    const int rows = c == "cloud" ? 8 : 5;
    double energetic = 0.0, stat_mass = 0.0, stat_number = 0.0;
    for (int r = 1; r <= rows; ++r) {
      energetic += equal_variable("c_" + c + "[" + std::to_string(r) + "][3]");
      stat_mass += equal_variable("c_" + c + "[" + std::to_string(r) + "][4]");
      stat_number += equal_variable("c_" + c + "[" + std::to_string(r) + "][5]");
    }
    EXPECT_NEAR(energetic, 1.0, 1e-12) << c;
    EXPECT_NEAR(stat_mass, 1.0, 1e-9) << c;
    // the number fraction by speed has a tail 1 - G(v) = 2 v_bar^2 / v^2 for large v (eq. 67):
    // what lies beyond the last edge, 1e7 m/s
    const double vbar = equal_variable("c_cloud[3]");
    const double tail = c == "cloud" ? 1e-12 : 2.0 * vbar * vbar / 1e14;
    EXPECT_NEAR(stat_number, 1.0 - (c == "cloud" ? 0.0 : tail), 0.01 * tail + 1e-12) << c;
  }
  std::printf("[ fragments] M = %.4g kg, v_bar = %.4g m/s, energetic fragments %.4g, statistical %.4g, "
              "M_L = %.4g kg, largest b %.3g m\n", M, equal_variable("c_cloud[3]"), equal_variable("c_cloud[4]"),
              equal_variable("c_cloud[6]"), equal_variable("c_cloud[1]"), equal_variable("c_bmax"));
}

TEST_F(Fragments, SameCloudOnOneAndAllRanks)
{
  delete lmp;
  lmp = nullptr;
  auto run = [](MPI_Comm comm) {
    auto *l = new_crushable_lammps(comm);
    for (const auto &line : exploding_cube()) l->input->one(line);
    std::vector<double> r;
    for (const std::string v : {"c_cloud[1]", "c_cloud[2]", "c_cloud[3]", "c_cloud[4]", "c_cloud[4][3]", "c_speeds[2][3]"}) {
      l->input->one("variable q equal " + v);
      r.push_back(l->input->variable->compute_equal("v_q"));
    }
    delete l;
    return r;
  };
  const auto [serial, all] = serial_and_all(run, 6);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(all[k], serial[k], 1e-9 * std::fabs(serial[k]) + 1e-15) << "value " << k;
}

TEST_F(Fragments, RecordsForThePostProcessingTool)
{
  // the records of fix crushable/fragments/output: one event per conversion, snapshots every 30
  // steps; the computes' numbers go beside them for tests/tools/check_fragments_tool.py
  const std::string base = "fragments_np" + std::to_string(nprocs());
  auto lines = exploding_cube();
  lines.insert(lines.end() - 1, "fix out all crushable/fragments/output tet 30 " + base + ".csv");
  for (const auto &l : lines) command(l);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  std::vector<double> values;
  for (const std::string v : {"c_cloud[2]", "c_cloud[3]", "c_cloud[4]", "c_cloud[5]", "c_cloud[6]"}) values.push_back(equal_variable(v));
  for (int r = 1; r <= 8; ++r)
    for (int c = 3; c <= 5; ++c) values.push_back(equal_variable("c_cloud[" + std::to_string(r) + "][" + std::to_string(c) + "]"));
  for (int r = 1; r <= 5; ++r)
    for (int c = 3; c <= 5; ++c) values.push_back(equal_variable("c_speeds[" + std::to_string(r) + "][" + std::to_string(c) + "]"));
  const double particles = equal_variable("count(crushable_particles)");
  command("write_dump crushable_particles custom " + base + ".dump id type mass vx vy vz c_frag[1] c_frag[3]");
  if (me != 0) return;
  std::ofstream out(base + "_compute.txt");
  out.precision(17);
  for (double v : values) out << v << "\n";
  std::ifstream in(base + ".csv");
  std::string line;
  int events = 0, snapshot_lines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("0,", 0) == 0) ++events;
    if (line.rfind("1,60,", 0) == 0) ++snapshot_lines;
  }
  EXPECT_EQ(events, particles);    // each conversion once
  EXPECT_EQ(snapshot_lines, particles);
}

TEST_F(Fragments, RecordsByTimeAndAtTheEndOfTheRun)
{
  // snapshots each 0.15 us of simulated time (steps of 10 ns: steps 15, 30, 45, 60), and, in a run
  // shorter than N = 1000 steps, the final snapshot at the end of the run
  const std::string base = "fragments_by_time_np" + std::to_string(nprocs());
  auto lines = exploding_cube();
  lines.insert(lines.end() - 1, "fix by_time all crushable/fragments/output tet 0 " + base + "_time.csv every 1.5e-7");
  lines.insert(lines.end() - 1, "fix by_step all crushable/fragments/output tet 1000 " + base + "_step.csv");
  for (const auto &l : lines) command(l);
  expect_error("fix bad all crushable/fragments/output tet 10 bad.csv every 1e-6", "not both; give N = 0 with every T");
  expect_error("fix bad all crushable/fragments/output tet 0 bad.csv every 0", "needs a simulated time T > 0 s");
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const double particles = equal_variable("count(crushable_particles)");
  if (me != 0) return;
  auto snapshot_steps = [](const std::string &file) {
    std::ifstream in(file);
    std::map<long, int> rows;
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("1,", 0) == 0) ++rows[std::stol(line.substr(2, line.find(',', 2) - 2))];
    return rows;
  };
  const auto by_time = snapshot_steps(base + "_time.csv");
  EXPECT_EQ(by_time.size(), 4u);
  for (long step : {15L, 30L, 45L, 60L}) {
    ASSERT_TRUE(by_time.count(step)) << "no snapshot at step " << step;
    EXPECT_GT(by_time.at(step), 0);
  }
  EXPECT_EQ(by_time.at(60), particles);
  const auto by_step = snapshot_steps(base + "_step.csv");
  ASSERT_EQ(by_step.size(), 1u);
  EXPECT_EQ(by_step.begin()->first, 60);
  EXPECT_EQ(by_step.begin()->second, particles);
}

TEST_F(Fragments, IntactPiecesAreConnectedElements)
{
  // two bodies, nothing eroded or failed: two intact pieces, each with its mass and its centre-of-mass
  // speed, on any number of ranks
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("newton on");
  command("comm_modify vel yes cutoff 3.0");
  command("crushable/read_mesh " CRUSHABLE_TEST_DATA "/two_bodies.msh");
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSAC7);
  command("velocity ball set 0 0 -12");
  command("compute pieces all crushable/fragments tet speed pieces yes bins 0 5 20");
  command("compute masses all crushable/fragments tet pieces yes bins 0 1e3 1e4 1e5");
  command("thermo_style custom step c_pieces[7]");
  command("run 0 post no");
  EXPECT_EQ(equal_variable("c_pieces[7]"), 2.0);
  const double plate = equal_variable("mass(plate)"), ball = equal_variable("mass(ball)");
  EXPECT_NEAR(equal_variable("c_pieces[8]"), plate + ball, 1e-12 * (plate + ball));
  EXPECT_NEAR(equal_variable("c_pieces[1][3]"), plate / (plate + ball), 1e-12);    // at rest
  EXPECT_NEAR(equal_variable("c_pieces[2][3]"), ball / (plate + ball), 1e-12);     // at 12 m/s
  // each piece is one fragment of its own mass, in the bin of that mass: together all the mass
  double sum = 0.0;
  for (int r = 1; r <= 3; ++r) sum += equal_variable("c_masses[" + std::to_string(r) + "][3]");
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST_F(Fragments, PiecesOnSymmetryPlanesJoinTheirMirrorImages)
{
  // the box as a model cut by the planes x = 0 and x = 0.02: its one intact piece of mass m is, in
  // the whole body, a piece of 2 m with one mirror plane and of 4 m with two
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("newton on");
  command("comm_modify vel yes cutoff 0.01");
  command("crushable/read_mesh " CRUSHABLE_TEST_BINARY_DATA "/box.msh");
  command("fix tet crushable_elements crushable/tet material block " + kSAC7);
  command("compute plain all crushable/fragments tet pieces yes bins 0 1 2 3 4 5");
  command("run 0 post no");
  const double m = equal_variable("c_plain[8]");
  ASSERT_GT(m, 0.0);
  const std::string bins = " bins 0 " + std::to_string(1.5 * m) + " " + std::to_string(3.0 * m) + " " + std::to_string(5.0 * m);
  command("compute none all crushable/fragments tet pieces yes" + bins);
  command("compute one all crushable/fragments tet pieces yes mirror xmin" + bins);
  command("compute two all crushable/fragments tet pieces yes mirror xmin mirror xmax" + bins);
  command("run 0 post no");
  for (const char *c : {"none", "one", "two"}) {
    EXPECT_EQ(equal_variable(std::string("c_") + c + "[7]"), 1.0) << c;    // still one piece here
    EXPECT_NEAR(equal_variable(std::string("c_") + c + "[8]"), m, 1e-12 * m) << c;
  }
  EXPECT_NEAR(equal_variable("c_none[1][3]"), 1.0, 1e-12);    // at m
  EXPECT_NEAR(equal_variable("c_one[2][3]"), 1.0, 1e-12);     // at 2 m
  EXPECT_NEAR(equal_variable("c_two[3][3]"), 1.0, 1e-12);     // at 4 m
  expect_error("compute bad all crushable/fragments tet mirror xmin", "mirror applies to intact pieces");
  expect_error("compute bad all crushable/fragments tet pieces yes mirror nowhere", "mirror group nowhere does not exist");
}

TEST_F(Fragments, FailedElementsArePiecesOfTheirOwn)
{
  // the exploding cube without erosion: one piece at first; every element fails in tension and is
  // then a piece of its own
  auto lines = exploding_cube();
  for (auto &l : lines)
    if (l.find("erosion 1e-12") != std::string::npos) l.replace(l.find("erosion 1e-12"), 13, "erosion none");
  lines.insert(lines.end() - 1, "compute pieces all crushable/fragments tet pieces yes");
  lines.insert(lines.end() - 1, "compute failed crushable_elements reduce sum f_tet[8]");
  lines.back() = "run 0 post no";
  for (const auto &l : lines) command(l);
  EXPECT_EQ(equal_variable("c_pieces[7]"), 1.0) << "the intact cube is one piece, on every rank count";
  command("run 20 post no");
  const double elements = equal_variable("count(crushable_elements)") / 1.0;
  ASSERT_GT(elements, 0.0);
  EXPECT_EQ(equal_variable("c_failed"), elements) << "not every element failed";
  EXPECT_EQ(equal_variable("c_pieces[7]"), elements);
}

TEST_F(Fragments, BadArgumentsAreNamed)
{
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("crushable/read_mesh " + kCube);
  expect_error("compute f all crushable/fragments tet bins 1 0.5", "bin edges must increase");
  expect_error("compute f all crushable/fragments tet bins 1", "bins needs at least two edges");
  expect_error("compute f all crushable/fragments tet nominal -1", "nominal fragment size must be > 0 m");
  expect_error("compute f all crushable/fragments tet colour", "unknown or incomplete keyword 'colour'");
  command("compute sieve all crushable/fragments tet sieve");
  EXPECT_EQ(lmp->modify->get_compute_by_id("sieve")->size_array_rows, 5);    // Fig. 13's five classes
  expect_error("compute f all crushable/fragments/atom", "needs exactly one argument");
  expect_error("fix f all crushable/fragments/output tet -1 x.csv", "N must be >= 0");
  expect_error("fix f all crushable/fragments/output tet 10", "needs: fix-ID N file");
}

// compute crushable/crater on the x = 0.02 face (0.01 x 0.01 m) of the SAC-7 box: nothing while
// intact; the whole face once every element has failed (crater) or eroded (hole); areas times 2^n
// with n symmetry planes; the same on 1 and 2 ranks.
namespace {
const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";
std::vector<std::string> box_under_tension(const std::string &erosion)
{
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary s s s", "newton on",
          "comm_modify vel yes cutoff 0.006", "crushable/read_mesh " + kBox,
          "fix tet crushable_elements crushable/tet material block " + kSAC7 + " erosion " + erosion,
          "fix nve crushable_nodes nve", "variable vx atom 2.0e5*(x-0.01)",
          "variable vy atom 2.0e5*(y-0.005)", "variable vz atom 2.0e5*(z-0.005)",
          "velocity crushable_nodes set v_vx v_vy v_vz", "timestep 1e-8",
          "compute crater all crushable/crater tet xmax centre 0.005 0.005",
          "compute half all crushable/crater tet xmax centre 0.005 0.005 symmetry 1 cells 200",
          "compute dmin crushable_elements reduce min f_tet[2]", "thermo_style custom step c_crater[3] c_half[3]",
          "run 0 post no"};
}
}    // namespace

TEST_F(Fragments, CraterOfAnIntactThenFailedFace)
{
  for (const auto &l : box_under_tension("none")) command(l);
  EXPECT_EQ(equal_variable("c_crater[1]"), 0.0);
  EXPECT_EQ(equal_variable("c_crater[2]"), 0.0);
  command("run 60 post no");
  ASSERT_GE(equal_variable("c_dmin"), 0.95) << "not every element failed in tension";
  EXPECT_EQ(equal_variable("c_crater[3]"), 0.0) << "no element eroded: no hole";
  // the failed face is all crater: the raster window, the face's rectangle at the first evaluation
  const double face = 1e-4;
  EXPECT_NEAR(equal_variable("c_crater[4]"), face, 1e-9 * face);
  EXPECT_NEAR(equal_variable("c_half[4]"), 2.0 * face, 1e-9 * face);
  EXPECT_NEAR(equal_variable("c_crater[2]"), 2.0 * std::sqrt(face / M_PI), 1e-9);
}

TEST_F(Fragments, HoleOfAnErodedFaceOnOneAndAllRanks)
{
  delete lmp;
  lmp = nullptr;
  // every element erodes at the first step: the face is all hole, on any number of ranks
  auto run = [](MPI_Comm comm) {
    auto *l = new_crushable_lammps(comm);
    for (const auto &line : box_under_tension("1e-12")) l->input->one(line);
    l->input->one("run 2 post no");
    std::vector<double> r;
    for (const std::string v : {"c_crater[3]", "c_crater[4]", "c_half[3]", "count(crushable_elements)", "c_crater[6]"}) {
      l->input->one("variable q equal " + v);
      r.push_back(l->input->variable->compute_equal("v_q"));
    }
    delete l;
    return r;
  };
  const auto [serial, all] = serial_and_all(run, 5);
  const double face = 1e-4;
  EXPECT_EQ(serial[3], 0.0) << "elements left";
  for (const auto *r : {&serial, &all}) {
    EXPECT_NEAR((*r)[0], face, 1e-9 * face);
    EXPECT_NEAR((*r)[1], face, 1e-9 * face) << "the crater includes the hole";
    EXPECT_NEAR((*r)[2], 2.0 * face, 1e-9 * face);
    EXPECT_NEAR((*r)[4], face, 1e-9 * face) << "nothing left: the see-through hole is the whole shadow";
  }
}

// Only the elements near the face erode (stretched along x beyond x = 0.015; those behind stand
// still): the face is open, but the elements behind it still cover its shadow, so nothing is seen
// through the box (value 6), until they erode too.
TEST_F(Fragments, SeeThroughHoleNeedsEveryLayerGone)
{
  for (const auto &l : box_under_tension("0.05")) command(l);
  EXPECT_EQ(equal_variable("c_crater[6]"), 0.0);
  command("variable vx atom 2.0e6*(x-0.015)*(x>0.015)");
  command("velocity crushable_nodes set v_vx 0 0");
  command("run 20 post no");
  const double face = 1e-4;
  ASSERT_GT(equal_variable("count(crushable_elements)"), 0.0);
  EXPECT_GT(equal_variable("c_crater[3]"), 0.5 * face) << "the face's elements should have eroded";
  EXPECT_EQ(equal_variable("c_crater[6]"), 0.0) << "the elements behind the face hide the hole";
  EXPECT_EQ(equal_variable("c_crater[5]"), 0.0);
  command("variable vx atom 2.0e6*(x-0.01)");
  command("velocity crushable_nodes set v_vx 0 0");
  command("run 40 post no");
  EXPECT_EQ(equal_variable("count(crushable_elements)"), 0.0);
  EXPECT_NEAR(equal_variable("c_crater[6]"), face, 1e-9 * face) << "all gone: seen through everywhere";
  EXPECT_NEAR(equal_variable("c_crater[5]"), 2.0 * std::sqrt(face / M_PI), 1e-9);
}

TEST_F(Fragments, CraterErrorsAreNamed)
{
  for (const auto &l : box_under_tension("none")) command(l);
  expect_error("compute bad all crushable/crater tet", "needs the ID of a fix crushable/tet and a face group");
  expect_error("compute bad all crushable/crater tet xmax symmetry 3", "symmetry is the number of symmetry planes");
  expect_error("compute bad all crushable/crater tet xmax damage 0", "damage must be in \\(0, 1\\]");
  command("compute bad all crushable/crater tet nowhere");
  expect_error("run 0 post no", "face group nowhere does not exist");
}

TEST_F(Fragments, AnOrientedCrackThroughABarSplitsItIntoPieces)
{
  // a SAC-7 bar 0.2 m long pulled from both ends at 3 m/s: each end's tensile wave carries about
  // rho c v = 27 MPa, below the strength the DIF allows (at most 30.5 MPa); where the two meet, in the
  // middle, the tension doubles and a crack opens normal to the bar. With cracks oriented the
  // concrete on both sides of it is intact (D = 0, nothing failed), but the crack through the
  // elements separates the bar into pieces.
  command("units si");
  command("atom_style sphere");
  command("atom_modify map array");
  command("boundary s s s");
  command("newton on");
  command("comm_modify vel yes cutoff 0.01");
  command("crushable/read_mesh " CRUSHABLE_TEST_BINARY_DATA "/bar.msh");
  command("fix tet crushable_elements crushable/tet material bar " CRUSHABLE_POTENTIALS
          "/SAC7_oriented_cracks.crushable dt/safety 0.5");
  command("fix nve crushable_nodes nve");
  command("region left block INF 1e-4 INF INF INF INF units box");
  command("region right block 0.1999 INF INF INF INF INF units box");
  command("group left_end region left");
  command("group right_end region right");
  command("group left_nodes intersect left_end crushable_nodes");
  command("group right_nodes intersect right_end crushable_nodes");
  command("velocity left_nodes set -3 0 0");
  command("velocity right_nodes set 3 0 0");
  command("fix hold_left left_nodes setforce 0 0 0");
  command("fix hold_right right_nodes setforce 0 0 0");
  command("compute pieces all crushable/fragments tet pieces yes");

  command("variable through atom f_tet[16]>0.95");
  command("variable through_x atom (f_tet[16]>0.95)*x");
  command("compute through crushable_elements reduce sum v_through v_through_x");
  command("compute most crushable_elements reduce max f_tet[2] f_tet[8]");
  command("thermo_style custom step c_pieces[7] c_through[1] c_most[1]");
  command("run 0 post no");
  EXPECT_EQ(equal_variable("c_pieces[7]"), 1.0) << "one bar before the crack";
  // pieces by mass, in fractions of the bar's (the nodes have their masses once the fix has run):
  // below 0.1, 0.1-0.3, above 0.3 (a half)
  command("variable m_bar equal mass(crushable_nodes)");
  command("compute halves all crushable/fragments tet pieces yes bins 0 $(0.1*v_m_bar) $(0.3*v_m_bar) "
          "$(1.1*v_m_bar)");
  command("run 400 post no");
  const double through = equal_variable("c_through[1]");
  std::printf("elements cracked through: %g, at mean x %.4f m; pieces %g\n", through,
              equal_variable("c_through[2]") / std::max(through, 1.0), equal_variable("c_pieces[7]"));
  ASSERT_GE(through, 1.0) << "no element cracked through";
  // the cracks lie about the middle, where the waves first meet
  EXPECT_NEAR(equal_variable("c_through[2]") / through, 0.1, 0.01);
  EXPECT_EQ(equal_variable("c_most[1]"), 0.0) << "a crack leaves D = 0";
  EXPECT_EQ(equal_variable("c_most[2]"), 0.0) << "nothing failed";
  EXPECT_GE(equal_variable("c_pieces[7]"), 2.0) << "the crack separates the two halves";
  // an element cracked through is split, not isolated: each side of its crack stays with the
  // segment of the bar on that side. The bar cracks across in a few planes (the waves reflected
  // from the pulled ends meet more than once), and the segments between them hold the mass:
  // pieces lighter than 0.1 of the bar hold less than 2% of it (the 62 elements cracked through,
  // each a crumb of its own if it were isolated, are 62 of the bar's 1 543 elements)
  const double crumbs = equal_variable("c_halves[1][3]");
  std::printf("mass in pieces below 0.1 of the bar: %.4f, 0.1-0.3: %.4f, above 0.3: %.4f\n", crumbs,
              equal_variable("c_halves[2][3]"), equal_variable("c_halves[3][3]"));
  EXPECT_LT(crumbs, 0.02);
}
