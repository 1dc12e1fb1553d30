// Metal plasticity with fix crushable/tet: homogeneous compression reproduces the material-point
// response exactly, and the nodal-averaged volumetric strain rate removes the volumetric locking
// of linear tetrahedra in isochoric plastic flow.
#include "lammps_fixture.h"

#include "core/deformation_history.h"
#include "core/material_point.h"

#include <cmath>
#include <string>

namespace {

const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";
const std::string kSteel = CRUSHABLE_POTENTIALS "/steel_4340.crushable";

// mean sigma_xx, pressure scatter and nominal strain after compressing the 20 mm block at 20 m/s
struct Compression {
  double sxx, scatter, strain;
};

}    // namespace

class FixTetPlasticity : public CrushableLammpsTest {
 protected:
  Compression compress(const std::string &volumetric, bool sticking)
  {
    for (const std::string &line :
         {std::string("units si"), std::string("atom_style sphere"), std::string("atom_modify map array"),
          std::string("boundary s s s"), std::string("newton on"), std::string("comm_modify vel yes cutoff 0.012"),
          "crushable/read_mesh " + kBox,
          "fix tet crushable_elements crushable/tet material block " + kSteel + " dt/safety 0.5 volumetric " + volumetric,
          std::string("fix nve crushable_nodes nve"), std::string("velocity xmax set -20 0 0"),
          std::string(sticking ? "fix hold xmin setforce 0 0 0" : "fix hold xmin setforce 0 NULL NULL"),
          std::string(sticking ? "fix push xmax setforce 0 0 0" : "fix push xmax setforce 0 NULL NULL"),
          std::string("compute pave crushable_elements reduce ave f_tet[1]"),
          std::string("variable p2 atom f_tet[1]^2"), std::string("compute p2ave crushable_elements reduce ave v_p2"),
          std::string("compute sxx crushable_elements reduce ave f_tet[9]"), std::string("timestep 1e-8"),
          std::string("run 3500 post no")})
      command(line);
    const double p = equal_variable("c_pave"), p2 = equal_variable("c_p2ave");
    return {equal_variable("c_sxx"), std::sqrt(std::fabs(p2 - p * p)) / std::fabs(p),
            20.0 * equal_variable("time") / 0.02};
  }
};

TEST_F(FixTetPlasticity, HomogeneousCompressionMatchesTheMaterialPoint)
{
  // frictionless platens: uniform uniaxial stress, which linear tetrahedra represent exactly, so the
  // mesh must give the one-point response of doc/materials.md at the same strain and rate
  for (const char *mode : {"element", "nodal"}) {
    TearDown();    // a fresh instance per run (one instance at a time holds the plugin)
    SetUp();
    const Compression c = compress(mode, false);
    auto point = crushable::load_material_point(kSteel, 294.0);
    crushable::HistorySpec spec;
    spec.kind = crushable::HistoryKind::UniaxialStress;
    spec.rate = 1000.0;
    spec.max_strain = c.strain;
    spec.steps = 3000;
    const double reference = crushable::run_history(*point, spec).back().result.sigma(0, 0);
    EXPECT_NEAR(c.sxx, reference, 0.005 * std::fabs(reference)) << mode;
    EXPECT_GT(c.strain, 0.14);
  }
}

TEST_F(FixTetPlasticity, NodalDilatationRemovesVolumetricLocking)
{
  // sticking platens barrel the block: inhomogeneous, nearly isochoric plastic flow, where
  // constant-strain tetrahedra lock (over-stiff, checkerboard pressures)
  const Compression element = compress("element", true);
  TearDown();
  SetUp();
  const Compression nodal = compress("nodal", true);
  // the homogeneous (frictionless) response at this strain is 1.19 GPa; sticking adds the friction
  // hill, about 10% for this 2:1 block by the slab method
  EXPECT_GT(element.scatter, 2.0 * nodal.scatter) << "pressure checkerboard not reduced";
  EXPECT_GT(-element.sxx, 1.15 * -nodal.sxx) << "no locking to remove?";
  EXPECT_LT(-nodal.sxx, 1.15 * 1.19e9);
  EXPECT_GT(-nodal.sxx, 1.19e9);
}

TEST_F(FixTetPlasticity, NodalPressureIsEnergyConjugate)
{
  // a free steel block sheared apart (v = a (x - xc), -a (y - yc), 0; 100 m/s at its faces), so that
  // it flows plastically without supports: kinetic energy + internal work is conserved. With the
  // nodal-averaged pressure the element forces take the transpose of the averaging that gave the
  // material its dilatation, so its work is the forces' work (forces with each element's own
  // pressure instead give -1.25e-3 here)
  double balance[2] = {0.0, 0.0}, plastic[2] = {0.0, 0.0};
  const char *modes[2] = {"element", "nodal"};
  for (int m = 0; m < 2; ++m) {
    TearDown();
    SetUp();
    for (const std::string &line :
         {std::string("units si"), std::string("atom_style sphere"), std::string("atom_modify map array"),
          std::string("boundary s s s"), std::string("newton on"), std::string("comm_modify vel yes cutoff 0.012"),
          "crushable/read_mesh " + kBox,
          "fix tet crushable_elements crushable/tet material block " + kSteel + " dt/safety 0.5 volumetric " +
              std::string(modes[m]),
          std::string("fix nve crushable_nodes nve"), std::string("variable xc equal xcm(crushable_nodes,x)"),
          std::string("variable yc equal xcm(crushable_nodes,y)"), std::string("variable vx atom 1e4*(x-v_xc)"),
          std::string("variable vy atom -1e4*(y-v_yc)"),
          std::string("velocity crushable_nodes set v_vx v_vy 0.0"),
          std::string("compute e crushable_nodes crushable/energy tet"), std::string("thermo_style custom step c_e[4]"),
          std::string("run 2000 post no")})
      command(line);
    balance[m] = equal_variable("c_e[4]");
    plastic[m] = equal_variable("c_e[5]") / equal_variable("c_e[3]");
  }
  std::printf("[ nodal    ] energy balance error: element %.2e, nodal %.2e; plastic work %.3f / %.3f of the total\n",
              balance[0], balance[1], plastic[0], plastic[1]);
  EXPECT_GT(plastic[1], 0.05) << "the block did not flow";
  EXPECT_LT(std::fabs(balance[1]), 3e-4);    // the own-dilatation forces: -1.25e-3
}
