// Runs cut by the rank boundaries in two and three directions (4 ranks as 2 x 2 x 1, 8 as
// 2 x 2 x 2; ctest lammps_mpi4 and lammps_mpi8 oversubscribe the cores) against the same run on one
// rank: an element scene to round-off, an erosion scene by what must hold whatever the order of
// the sums (the particle count, the mass, the centre of mass). Skipped on other rank counts.
#include "lammps_fixture.h"

#include "comm.h"

#include <cmath>
#include <string>
#include <vector>

namespace {

const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";
const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";
const std::string kSteel = CRUSHABLE_POTENTIALS "/steel_4340.crushable";

// the processors command that cuts the box in 2 or 3 directions on this run's ranks ("" alone)
std::string processors(MPI_Comm comm)
{
  int n = 1;
  MPI_Comm_size(comm, &n);
  if (n == 4) return "processors 2 2 1";
  if (n == 8) return "processors 2 2 2";
  return "";
}

std::vector<std::string> set_up(MPI_Comm comm)
{
  std::vector<std::string> lines = {"units si", "atom_style sphere", "atom_modify map array", "boundary s s s",
                                    "newton on", "comm_modify vel yes cutoff 0.012"};
  if (!processors(comm).empty()) lines.push_back(processors(comm));
  lines.push_back("crushable/read_mesh " + kBox);
  return lines;
}

// Runs `lines` after the set-up on comm and returns the equal-style `probes`, and the processor grid.
std::vector<double> run(MPI_Comm comm, const std::vector<std::string> &lines, const std::vector<std::string> &probes)
{
  auto *l = new_crushable_lammps(comm);
  for (const auto &line : set_up(comm)) l->input->one(line);
  for (const auto &line : lines) l->input->one(line);
  std::vector<double> values;
  for (const auto &p : probes) {
    l->input->one("variable probe equal " + p);
    values.push_back(l->input->variable->compute_equal("v_probe"));
  }
  for (int d = 0; d < 3; ++d) values.push_back(l->comm->procgrid[d]);
  delete l;
  return values;
}

}    // namespace

class Decomposition : public CrushableLammpsTest {
 protected:
  void SetUp() override
  {
    if (nprocs() != 4 && nprocs() != 8) GTEST_SKIP() << "runs on 4 or 8 ranks (ctest lammps_mpi4, lammps_mpi8)";
    // one LAMMPS instance at a time holds the plugin: each run loads it anew
  }
  void TearDown() override {}

  void expect_cut_in_every_direction(const std::vector<double> &all)
  {
    const double *grid = &all[all.size() - 3];
    EXPECT_EQ(grid[0], 2.0);
    EXPECT_EQ(grid[1], 2.0);
    EXPECT_EQ(grid[2], nprocs() == 8 ? 2.0 : 1.0);
  }
};

TEST_F(Decomposition, ElementSceneGivesTheSerialAnswerToRoundOff)
{
  // the SAC-7 box twisted and stretched (velocity ramps), elastic-plastic, 300 steps
  const std::vector<std::string> lines = {
      "fix tet crushable_elements crushable/tet material block " + kSAC7 + " dt/safety 0.5",
      "fix nve crushable_nodes nve", "velocity crushable_nodes ramp vy -20 20 z 0 0.01",
      "velocity crushable_nodes ramp vx -10 10 x 0 0.02 sum yes", "run 300 post no"};
  const std::vector<std::string> probes = {"f_tet[1]", "f_tet[2]", "vcm(crushable_nodes,y)", "x[5]", "y[17]", "z[23]"};
  const auto [serial, all] = serial_and_all([&](MPI_Comm c) { return run(c, lines, probes); }, 9);
  expect_cut_in_every_direction(all);
  EXPECT_GT(serial[0], 0.0) << "no work: the test does not deform the box";
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(all[k], serial[k], 1e-9 * std::fabs(serial[0])) << probes[k];
  EXPECT_NEAR(all[2], serial[2], 1e-9);
  for (int k = 3; k < 6; ++k) EXPECT_NEAR(all[k], serial[k], 1e-12) << probes[k];
}

TEST_F(Decomposition, ErosionSceneKeepsItsParticlesMassAndMomentum)
{
  // a corner of the steel box driven in at 2 km/s: elements erode into particles that cross the
  // rank boundaries
  const std::vector<std::string> lines = {
      "fix tet crushable_elements crushable/tet material block " + kSteel, "fix nve crushable_nodes nve",
      "fix pnve crushable_particles nve", "group corner id 1", "velocity corner set 0 0 -2000",
      "timestep 1e-8", "compute e crushable_nodes crushable/energy tet", "thermo_style custom step c_e[4]",
      "run 400 post no"};
  const std::vector<std::string> probes = {"f_tet[10]", "mass(crushable_particles)", "xcm(crushable_particles,z)",
                                           "mass(crushable_nodes)+mass(crushable_particles)", "c_e[4]"};
  const auto [serial, all] = serial_and_all([&](MPI_Comm c) { return run(c, lines, probes); }, 8);
  expect_cut_in_every_direction(all);
  EXPECT_GT(serial[0], 0.0) << "no element eroded";
  EXPECT_EQ(all[0], serial[0]);
  EXPECT_NEAR(all[1], serial[1], 1e-12 * serial[1]);
  EXPECT_NEAR(all[2], serial[2], 1e-9);
  EXPECT_NEAR(all[3], serial[3], 1e-13 * serial[3]);
  EXPECT_LT(std::fabs(all[4]), 1e-2);
}
