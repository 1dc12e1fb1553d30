// crushable/read_mesh inside LAMMPS: nodes become atoms on the ranks that own them, bodies become
// types and groups, faces become groups, and bad input stops LAMMPS with a message that names it.
#include "lammps_fixture.h"

#include "atom.h"
#include "group.h"

#include "crushable_mesh_arrays.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

const std::string kTwoBodies = CRUSHABLE_TEST_DATA "/two_bodies.msh";
const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";

std::string slurp(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}    // namespace

class ReadMesh : public CrushableLammpsTest {
 protected:
  void SetUp() override
  {
    CrushableLammpsTest::SetUp();
    command("units si");
    command("atom_modify map array");
    command("boundary s s s");
  }

  // A mesh file in the test's working directory, written by rank 0 and seen by all.
  std::string write_mesh(const std::string &name, const std::string &text)
  {
    int me = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    const std::string path = "read_mesh_" + name + "_np" + std::to_string(nprocs()) + ".msh";
    if (me == 0) std::ofstream(path) << text;
    MPI_Barrier(MPI_COMM_WORLD);
    return path;
  }

  LAMMPS_NS::bigint group_count(const std::string &name)
  {
    const int igroup = lmp->group->find(name);
    EXPECT_GE(igroup, 0) << "no group " << name;
    return igroup < 0 ? -1 : lmp->group->count(igroup);
  }
};

TEST_F(ReadMesh, CreatesNodesTypesAndGroups)
{
  command("crushable/read_mesh " + kTwoBodies);
  EXPECT_EQ(lmp->atom->natoms, 12 + 6);    // nodes and element carriers
  EXPECT_EQ(lmp->atom->ntypes, 6);         // per body: nodes, elements, particles
  EXPECT_EQ(group_count("crushable_nodes"), 12);
  EXPECT_EQ(group_count("crushable_elements"), 6);
  EXPECT_EQ(group_count("crushable_particles"), 0);
  // a single tetrahedron (the ball) and the plate's tetrahedra each have a free face
  EXPECT_GT(group_count("crushable_surface"), 0);
  EXPECT_LE(group_count("crushable_surface"), 6);
  EXPECT_EQ(group_count("plate"), 8);
  EXPECT_EQ(group_count("ball"), 4);
  EXPECT_EQ(group_count("bottom"), 4);
  // atom IDs are the Gmsh node tags, wherever the atom lives
  EXPECT_DOUBLE_EQ(equal_variable("x[7]"), 1.0);
  EXPECT_DOUBLE_EQ(equal_variable("y[7]"), 1.0);
  EXPECT_DOUBLE_EQ(equal_variable("z[12]"), 3.0);
  EXPECT_DOUBLE_EQ(equal_variable("type[12]"), 2.0);
  EXPECT_DOUBLE_EQ(equal_variable("type[1]"), 1.0);
  // the bottom face is z = 0
  EXPECT_DOUBLE_EQ(equal_variable("bound(bottom,zmax)"), 0.0);
  // element 8 of the file (the ball's tetrahedron) is carrier 12 + 6 = 18, type 2 + 2, at its centroid
  EXPECT_DOUBLE_EQ(equal_variable("type[18]"), 4.0);
  EXPECT_DOUBLE_EQ(equal_variable("z[18]"), 2.25);
  EXPECT_DOUBLE_EQ(equal_variable("x[18]"), 0.25);
  // a system LAMMPS can run: the atoms survive setup (and, on 2 ranks, the exchange)
  command("mass * 1.0");
  command("run 0");
  EXPECT_EQ(lmp->atom->natoms, 18);
}

TEST_F(ReadMesh, CarriersHoldTheirNodeTagsAndVolume)
{
  command("crushable/read_mesh " + kTwoBodies);
  const auto conn = LAMMPS_NS::CrushableMesh::find_connectivity(lmp, false);
  ASSERT_TRUE(conn.found());
  // carrier 17 is the central tetrahedron (2, 4, 5, 7) of the unit cube, volume 1/3, body 0
  const int i = lmp->atom->map(17);
  int mine = (i >= 0 && i < lmp->atom->nlocal) ? 1 : 0, owners = 0;
  MPI_Allreduce(&mine, &owners, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(owners, 1);
  if (mine) {
    const int *nodes = lmp->atom->iarray[conn.nodes][i];
    EXPECT_EQ(nodes[0], 2);
    EXPECT_EQ(nodes[1], 4);
    EXPECT_EQ(nodes[2], 5);
    EXPECT_EQ(nodes[3], 7);
    EXPECT_EQ(lmp->atom->ivector[conn.body][i], 0);
    EXPECT_NEAR(lmp->atom->dvector[conn.volume][i], 1.0 / 3.0, 1e-15);
  }
}

TEST_F(ReadMesh, AtomsAreSpreadOverRanks)
{
  if (nprocs() < 2) GTEST_SKIP() << "needs 2 ranks";
  command("crushable/read_mesh " + kTwoBodies);
  int nlocal = lmp->atom->nlocal, nmax = 0, nsum = 0;
  MPI_Allreduce(&nlocal, &nmax, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&nlocal, &nsum, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(nsum, 18);
  EXPECT_LT(nmax, 18) << "every atom landed on one rank";
}

TEST_F(ReadMesh, ReadsAMeshWrittenByGmsh)
{
  command("boundary f f f");    // shrink-wrapping would widen the box by 1e-4 of its size
  command("crushable/read_mesh " + kBox + " margin 0.001");
  const std::string text = slurp(kBox);
  // the $Nodes header's second number is the node count
  const auto at = text.find("$Nodes\n");
  long long nblocks = 0, nnodes = 0;
  std::sscanf(text.c_str() + at + 7, "%lld %lld", &nblocks, &nnodes);
  EXPECT_EQ(group_count("crushable_nodes"), nnodes);
  EXPECT_GT(group_count("crushable_elements"), 0);
  EXPECT_EQ(group_count("block"), nnodes);
  EXPECT_NEAR(equal_variable("bound(xmin,xmax)"), 0.0, 1e-15);
  EXPECT_NEAR(equal_variable("bound(xmax,xmin)"), 0.02, 1e-15);
  EXPECT_NEAR(equal_variable("xlo"), -0.001, 1e-15);
}

TEST_F(ReadMesh, AMeshWithoutPhysicalVolumesIsOneBodyWithAWarning)
{
  // the two-body mesh with its volumes' physical tags removed
  std::string text = slurp(kTwoBodies);
  for (const auto &[from, to] : {std::pair<std::string, std::string>{"1 0 0 0 1 1 1 1 1 1 1", "1 0 0 0 1 1 1 0 1 1"},
                                 {"2 0 0 2 1 1 3 1 2 0", "2 0 0 2 1 1 3 0 0"}})
    text.replace(text.find(from), from.size(), to);
  const std::string mesh = write_mesh("no_volumes", text);
  const std::string log = "read_mesh_no_volumes_np" + std::to_string(nprocs()) + ".log";
  command("log " + log);
  command("crushable/read_mesh " + mesh);
  command("log none");
  EXPECT_EQ(group_count("body_1"), group_count("crushable_nodes"));
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0)
    EXPECT_THAT(slurp(log), ::testing::HasSubstr("has no physical volumes; all its tetrahedra form one body, group body_1. "
                                      "Name the volumes in Gmsh"));
}

TEST_F(ReadMesh, IntoAnExistingBox)
{
  command("region world block -1 2 -1 2 -1 4");
  command("create_box 6 world");
  command("crushable/read_mesh " + kTwoBodies);
  EXPECT_EQ(lmp->atom->natoms, 18);
  EXPECT_EQ(group_count("ball"), 4);
}

TEST_F(ReadMesh, RejectsOtherUnits)
{
  command("units metal");
  expect_error("crushable/read_mesh " + kTwoBodies, "requires 'units si'.*'units metal'");
}

TEST_F(ReadMesh, RejectsBoxTooSmall)
{
  command("region world block -1 2 -1 2 -1 2.5");
  command("create_box 6 world");
  expect_error("crushable/read_mesh " + kTwoBodies, "extends beyond the simulation box in dimension z");
}

TEST_F(ReadMesh, RejectsTooFewTypes)
{
  command("region world block -1 2 -1 2 -1 4");
  command("create_box 5 world");
  expect_error("crushable/read_mesh " + kTwoBodies, "has 2 bodies, which need 6 atom types.*has only 5");
}

TEST_F(ReadMesh, MalformedFileStopsEveryRankWithFileAndLine)
{
  std::string text = slurp(kTwoBodies);
  text.replace(text.find("8 9 10 11 12"), 12, "8 10 9 11 12");
  const std::string path = write_mesh("inverted", text);
  expect_error("crushable/read_mesh " + path, "Gmsh file " + path + ", line 57: tetrahedron 8 is inverted");
  expect_error("crushable/read_mesh no_such_file.msh", "cannot open Gmsh file no_such_file.msh");
}

TEST_F(ReadMesh, RejectsBadArguments)
{
  expect_error("crushable/read_mesh", "Illegal crushable/read_mesh command: missing argument");
  expect_error("crushable/read_mesh " + kTwoBodies + " margin -1", "margin must be >= 0");
  expect_error("crushable/read_mesh " + kTwoBodies + " colour red", "Unknown crushable/read_mesh keyword 'colour'");
}
