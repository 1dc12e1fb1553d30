// fix crushable/tet's materials checked where they are given: at the fix's definition against the
// mesh's bodies, and after read_restart against the materials the restart file was written with
// (model, reference density and every constant, body by body), with the element states following
// their body when the 'material' keywords come in another order.
#include "lammps_fixture.h"

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kTwoBodies = CRUSHABLE_TEST_DATA "/two_bodies.msh";
const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";
const std::string kSteel = CRUSHABLE_POTENTIALS "/steel_4340.crushable";

// A copy of a material file with one parameter line's value replaced, in the test's binary folder
// (written by rank 0; every rank reads it after the barrier).
std::string variant(const std::string &file, const std::string &parameter, const std::string &value,
                    const std::string &name)
{
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::regex line("(\n" + parameter + " +)[^ ]+");
  const std::string changed = std::regex_replace(text.str(), line, "$01" + value);
  const std::string path = CRUSHABLE_TEST_BINARY_DATA "/" + name;
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) std::ofstream(path) << changed;
  MPI_Barrier(MPI_COMM_WORLD);
  return path;
}

const std::vector<std::string> kSetUp = {"units si", "atom_style sphere", "atom_modify map array",
                                         "boundary s s s", "newton on", "comm_modify vel yes cutoff 3.0",
                                         "crushable/read_mesh " + kTwoBodies};

// both bodies deformed (velocity ramps), far apart for the whole run: no contact needed
const std::vector<std::string> kMotion = {"fix nve crushable_nodes nve", "velocity plate ramp vx 0 2 z 0 1",
                                          "velocity ball ramp vz -12 -8 z 2 3"};

}    // namespace

class RestartMaterials : public CrushableLammpsTest {
 protected:
  std::string restart_file(const std::string &name) const
  {
    return CRUSHABLE_TEST_BINARY_DATA "/" + name + "_np" + std::to_string(nprocs()) + ".restart";
  }

  // The two-body mesh with `materials`, 50 steps, a restart file, 50 more steps; returns the probe.
  double write_and_continue(const std::string &materials, const std::string &restart)
  {
    for (const auto &line : kSetUp) command(line);
    command("fix tet crushable_elements crushable/tet " + materials + " dt/safety 0.5");
    for (const auto &line : kMotion) command(line);
    command("run 50 post no");
    command("write_restart " + restart);
    command("run 50 post no");
    return probe();
  }

  // A new LAMMPS instance that has read `restart` (the fixture's instance is replaced).
  void read_back(const std::string &restart)
  {
    delete lmp;
    lmp = new_crushable_lammps(MPI_COMM_WORLD);
    command("read_restart " + restart);
    command("comm_modify vel yes cutoff 3.0");
  }

  // After read_back: the fix with `materials` (and keywords), 50 steps; returns the probe.
  double continue_with(const std::string &materials)
  {
    command("fix tet crushable_elements crushable/tet " + materials + " dt/safety 0.5");
    command("fix nve crushable_nodes nve");
    command("run 50 post no");
    return probe();
  }

  // work of the stresses (both materials), the ball's motion and one plate node's position
  double probe() { return equal_variable("f_tet[1]+vcm(ball,z)+x[7]"); }
};

TEST_F(RestartMaterials, AMaterialForAGroupThatIsNoBodyIsRefusedAtTheFixCommand)
{
  for (const auto &line : kSetUp) command(line);
  expect_error("fix tet crushable_elements crushable/tet material slab " + kSAC7 + " material ball " + kSteel,
               "material for unknown group slab; the mesh's bodies are plate, ball");
}

TEST_F(RestartMaterials, ABodyWithoutMaterialIsRefusedAtTheFixCommand)
{
  for (const auto &line : kSetUp) command(line);
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7,
               "body ball of the mesh has no material; add 'material ball <file>' \\(the mesh's bodies are "
               "plate, ball\\)");
}

TEST_F(RestartMaterials, MaterialKeywordsInAnotherOrderEndWhereTheStraightRunEnds)
{
  const std::string restart = restart_file("order");
  const double straight = write_and_continue("material plate " + kSAC7 + " material ball " + kSteel, restart);
  read_back(restart);
  EXPECT_NEAR(continue_with("material ball " + kSteel + " material plate " + kSAC7), straight,
              1e-9 * std::fabs(straight));
}

TEST_F(RestartMaterials, BodiesGivenEachOthersMaterialAreRefused)
{
  const std::string restart = restart_file("swap");
  write_and_continue("material plate " + kSAC7 + " material ball " + kSteel, restart);
  read_back(restart);
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSteel + " material ball " + kSAC7,
               "body plate was written to the restart file as a clayton_concrete .* and is now given a "
               "johnson_cook_metal .* a restart cannot change it");
}

TEST_F(RestartMaterials, OtherConstantsAreRefusedUnlessNewConstantsIsAsked)
{
  const std::string restart = restart_file("constants");
  const double straight = write_and_continue("material plate " + kSAC7 + " material ball " + kSteel, restart);
  const std::string weaker = variant(kSAC7, "A", "0.5", "SAC7_A05.crushable");
  read_back(restart);
  expect_error("fix tet crushable_elements crushable/tet material plate " + weaker + " material ball " + kSteel,
               "body plate: material .*SAC7_A05.crushable differs from the one the restart file was written "
               "with \\(.*SAC7.crushable\\): A 0.5 \\(restart file: 0.79\\)\\. Use that file, or add "
               "'new_constants yes'");
  // asked for, the run goes on from the written state; this plate stays elastic (the probe is the
  // straight run's) while the constant is in the new material
  EXPECT_NEAR(continue_with("material plate " + weaker + " material ball " + kSteel + " new_constants yes"),
              straight, 1e-9 * std::fabs(straight));
}

TEST_F(RestartMaterials, AnotherReferenceDensityIsRefusedEvenWithNewConstants)
{
  const std::string restart = restart_file("density");
  write_and_continue("material plate " + kSAC7 + " material ball " + kSteel, restart);
  const std::string lighter = variant(kSAC7, "rho_0", "2000", "SAC7_rho2000.crushable");
  read_back(restart);
  expect_error("fix tet crushable_elements crushable/tet material plate " + lighter + " material ball " + kSteel +
                   " new_constants yes",
               "body plate: the reference density of .*SAC7_rho2000.crushable is 2000 kg/m\\^3, the restart "
               "file's material .* had 2440; the nodes' masses were lumped from the written one");
}

TEST_F(RestartMaterials, AnotherModelOfTheSameBodyIsRefused)
{
  const std::string restart = restart_file("model");
  write_and_continue("material plate " + kSAC7 + " material ball " + kSteel, restart);
  read_back(restart);
  expect_error("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSAC7,
               "body ball was written to the restart file as a johnson_cook_metal .*steel_4340.crushable.* is "
               "now given a clayton_concrete");
}
