// Erosion of elements into particles and pair crushable/contact inside LAMMPS: conservation of mass
// and momentum by the conversion, the same particles on 1 and 2 ranks, an elastic sphere on a plate
// against Hertz theory, a high-speed projectile through a thin concrete plate, and set-up errors.
#include "lammps_fixture.h"

#include "atom.h"
#include "fix.h"
#include "modify.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kBox = CRUSHABLE_TEST_BINARY_DATA "/box.msh";
const std::string kSphereOnPlate = CRUSHABLE_TEST_BINARY_DATA "/sphere_on_plate.msh";
const std::string kProjectilePlate = CRUSHABLE_TEST_BINARY_DATA "/projectile_plate.msh";
const std::string kCube = CRUSHABLE_TEST_BINARY_DATA "/cube.msh";
const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";
const std::string kSteel = CRUSHABLE_POTENTIALS "/steel_4340.crushable";
const std::string kTungsten = CRUSHABLE_POTENTIALS "/tungsten_alloy.crushable";

// 4340 steel of steel_4340.crushable: K = rho c_0^2, G; E* = E / (2 (1 - nu^2)) of two equal bodies
double steel_estar()
{
  const double K = 7830.0 * 4578.0 * 4578.0, G = 81.8e9;
  const double E = 9.0 * K * G / (3.0 * K + G), nu = (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G));
  return E / (2.0 * (1.0 - nu * nu));
}

// set-up shared by the runs: SI units, mesh atoms, elements integrated by fix nve on the nodes and
// the particles
std::vector<std::string> set_up(const std::string &mesh, double cutoff)
{
  return {"units si", "atom_style sphere", "atom_modify map array", "boundary s s s", "newton on",
          "comm_modify vel yes cutoff " + std::to_string(cutoff), "crushable/read_mesh " + mesh};
}

// total mass and momentum of nodes and particles
const std::vector<std::string> kTotals = {
    "variable mtot equal mass(crushable_nodes)+mass(crushable_particles)",
    "variable px equal mass(crushable_nodes)*vcm(crushable_nodes,x)+mass(crushable_particles)*vcm(crushable_particles,x)",
    "variable py equal mass(crushable_nodes)*vcm(crushable_nodes,y)+mass(crushable_particles)*vcm(crushable_particles,y)",
    "variable pz equal mass(crushable_nodes)*vcm(crushable_nodes,z)+mass(crushable_particles)*vcm(crushable_particles,z)"};

// A corner of the steel box is driven into the block at 2 km/s: its elements reach the erosion
// strain (or flatten) and become particles. Returns {particles, particle mass}.
std::vector<std::string> corner_run()
{
  auto lines = set_up(kBox, 0.012);
  for (const std::string &l :
       {"fix tet crushable_elements crushable/tet material block " + kSteel,
        std::string("fix nve crushable_nodes nve"), std::string("fix pnve crushable_particles nve"),
        std::string("group corner id 1"), std::string("velocity corner set 0 0 -2000"),
        std::string("timestep 1e-8")})
    lines.push_back(l);
  for (const auto &l : kTotals) lines.push_back(l);
  return lines;
}

}    // namespace

class ContactErosion : public CrushableLammpsTest {
 protected:
  void run_lines(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) command(l);
  }
  // tungsten at 1000 m/s through 4 mm of SAC-7, with pair crushable/contact's 'bodies' choice
  void perforate_thin_plate(const std::string &bodies);
};

TEST_F(ContactErosion, ConversionConservesMassAndMomentum)
{
  run_lines(corner_run());
  command("compute e crushable_nodes crushable/energy tet");
  command("thermo_style custom step c_e[4]");
  command("run 0 post no");
  const double m0 = equal_variable("v_mtot");
  const double p0[3] = {equal_variable("v_px"), equal_variable("v_py"), equal_variable("v_pz")};
  const double natoms0 = equal_variable("count(all)");
  // momentum scale: the corner node's m |v|
  const double scale = equal_variable("mass(corner)") * 2000.0;
  ASSERT_GT(scale, 0.0);
  // the impulsive start of one node at 2 km/s costs the time integration 0.5% of the energy in the
  // first steps; the balance is taken from step 50, before the first conversion (near step 100)
  command("run 50 post no");
  ASSERT_EQ(equal_variable("f_tet[10]"), 0.0);
  const double balance0 = equal_variable("c_e[4]");
  command("run 350 post no");
  const double nparticles = equal_variable("f_tet[10]");
  EXPECT_GT(nparticles, 0.0) << "no element eroded";
  EXPECT_EQ(equal_variable("count(crushable_particles)"), nparticles);
  EXPECT_NEAR(equal_variable("v_mtot"), m0, 1e-13 * m0);
  EXPECT_NEAR(equal_variable("v_px"), p0[0], 1e-12 * scale);
  EXPECT_NEAR(equal_variable("v_py"), p0[1], 1e-12 * scale);
  EXPECT_NEAR(equal_variable("v_pz"), p0[2], 1e-12 * scale);
  // the corner node lost all its elements and was deleted; the particles carry their mass
  EXPECT_LT(equal_variable("count(all)"), natoms0);
  EXPECT_EQ(equal_variable("count(corner)"), 0.0);
  EXPECT_GT(equal_variable("mass(crushable_particles)"), 0.0);
  // what the conversions removed is reported and the rest of the energy is accounted for
  EXPECT_GT(equal_variable("c_e[10]"), 0.0);
  EXPECT_LT(std::fabs(equal_variable("c_e[4]") - balance0), 5e-4);
}

TEST_F(ContactErosion, SameParticlesOnOneAndAllRanks)
{
  delete lmp;
  lmp = nullptr;
  auto run = [](MPI_Comm comm) {
    auto *l = new_crushable_lammps(comm);
    for (const auto &line : corner_run()) l->input->one(line);
    l->input->one("run 400 post no");
    l->input->one("variable n equal f_tet[10]");
    l->input->one("variable m equal mass(crushable_particles)");
    l->input->one("variable z equal xcm(crushable_particles,z)");
    std::vector<double> r = {l->input->variable->compute_equal("v_n"), l->input->variable->compute_equal("v_m"),
                             l->input->variable->compute_equal("v_z")};
    delete l;
    return r;
  };
  const auto [serial, all] = serial_and_all(run, 3);
  EXPECT_GT(serial[0], 0.0);
  EXPECT_EQ(all[0], serial[0]);
  EXPECT_NEAR(all[1], serial[1], 1e-12 * serial[1]);
  EXPECT_NEAR(all[2], serial[2], 1e-9);
}

// The same corner run in a fixed box that reaches 5 cm below the block, cut in two along z on 2
// ranks: one rank holds every node, element and particle, the other none. Nothing is lost and the
// answer is the serial one.
TEST_F(ContactErosion, AllElementsOnOneRankLoseNothing)
{
  delete lmp;
  lmp = nullptr;
  auto run = [](MPI_Comm comm) {
    auto *l = new_crushable_lammps(comm);
    auto lines = corner_run();
    lines[3] = "boundary f f f";
    lines.insert(lines.begin() + 6, {"processors 1 1 *", "region tall block -0.001 0.021 -0.001 0.011 -0.05 0.011",
                                     "create_box 3 tall"});
    for (const auto &line : lines) l->input->one(line);
    int mine = l->atom->nlocal, fewest = 0;
    MPI_Allreduce(&mine, &fewest, 1, MPI_INT, MPI_MIN, comm);
    l->input->one("run 0 post no");    // the nodes' masses are set at the start of a run
    const double m0 = l->input->variable->compute_equal("v_mtot");
    l->input->one("run 400 post no");
    l->input->one("variable n equal f_tet[10]");
    l->input->one("variable z equal xcm(crushable_particles,z)");
    auto *var = l->input->variable;
    std::vector<double> r = {var->compute_equal("v_n"), var->compute_equal("v_mtot") / m0 - 1.0,
                             var->compute_equal("v_z"), static_cast<double>(fewest),
                             static_cast<double>(l->atom->natoms)};
    delete l;
    return r;
  };
  const auto [serial, all] = serial_and_all(run, 5);
  EXPECT_GT(serial[0], 0.0);
  if (nprocs() > 1) {
    EXPECT_EQ(all[3], 0.0);    // a rank began empty
  }
  EXPECT_EQ(all[0], serial[0]);
  EXPECT_NEAR(all[1], 0.0, 1e-13);    // mass, relative
  EXPECT_NEAR(all[2], serial[2], 1e-9);
  // no atom lost: the conversions delete only orphan nodes, the same on every rank count
  EXPECT_EQ(all[4], serial[4]);
}

TEST_F(ContactErosion, RestartWithParticlesEndsWhereTheStraightRunEnds)
{
  // particles (type, group, mass, state) and deleted nodes survive a restart file
  delete lmp;
  lmp = nullptr;
  const std::string restart = "erosion_np" + std::to_string(nprocs()) + ".restart";
  auto make = []() { return new_crushable_lammps(MPI_COMM_WORLD); };
  auto probe = [](LAMMPS_NS::LAMMPS *l) {
    l->input->one("variable probe equal f_tet[10]+xcm(crushable_particles,z)+vcm(crushable_particles,z)+f_tet[1]");
    return l->input->variable->compute_equal("v_probe");
  };
  auto *a = make();
  for (const auto &line : corner_run()) a->input->one(line);
  a->input->one("run 200 post no");
  a->input->one("write_restart " + restart);
  a->input->one("run 200 post no");
  const double straight = probe(a);
  a->input->one("variable n equal f_tet[10]");
  const double particles = a->input->variable->compute_equal("v_n");
  delete a;
  auto *b = make();
  for (const std::string &line :
       std::vector<std::string>{"read_restart " + restart, "comm_modify vel yes cutoff 0.012",
                                "fix tet crushable_elements crushable/tet material block " + kSteel,
                                "fix nve crushable_nodes nve", "fix pnve crushable_particles nve", "run 200 post no"})
    b->input->one(line);
  const double restarted = probe(b);
  delete b;
  EXPECT_GT(particles, 0.0);
  EXPECT_NEAR(restarted, straight, 1e-9 * std::fabs(straight));
}

// A restart file written on every rank is read on one, and one written on one rank is read on every
// rank (on 1 rank both are the same as above): the run ends where the straight run on the writing
// ranks ends, as the corner run on 1 and 2 ranks does (SameParticlesOnOneAndAllRanks)
TEST_F(ContactErosion, RestartOnAnotherRankCountEndsWhereTheStraightRunEnds)
{
  delete lmp;
  lmp = nullptr;
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  auto probe = [](LAMMPS_NS::LAMMPS *l) {
    l->input->one("variable n equal f_tet[10]");
    l->input->one("variable z equal xcm(crushable_particles,z)");
    l->input->one("variable vz equal vcm(crushable_particles,z)");
    l->input->one("variable work equal f_tet[1]");
    return std::vector<double>{l->input->variable->compute_equal("v_n"), l->input->variable->compute_equal("v_z"),
                               l->input->variable->compute_equal("v_vz"), l->input->variable->compute_equal("v_work")};
  };
  // the straight run on comm, its restart file written half-way
  auto straight = [&](MPI_Comm comm, const std::string &file) {
    auto *l = new_crushable_lammps(comm);
    for (const auto &line : corner_run()) l->input->one(line);
    l->input->one("run 200 post no");
    l->input->one("write_restart " + file);
    l->input->one("run 200 post no");
    auto r = probe(l);
    delete l;
    return r;
  };
  auto restarted = [&](MPI_Comm comm, const std::string &file) {
    auto *l = new_crushable_lammps(comm);
    for (const std::string &line :
         std::vector<std::string>{"read_restart " + file, "comm_modify vel yes cutoff 0.012",
                                  "fix tet crushable_elements crushable/tet material block " + kSteel,
                                  "fix nve crushable_nodes nve", "fix pnve crushable_particles nve", "run 200 post no"})
      l->input->one(line);
    auto r = probe(l);
    delete l;
    return r;
  };
  const std::string all_file = "erosion_all_np" + std::to_string(nprocs()) + ".restart";
  const std::string one_file = "erosion_one_np" + std::to_string(nprocs()) + ".restart";
  const auto written_on_all = straight(MPI_COMM_WORLD, all_file);
  std::vector<double> read_on_one(4, 0.0), written_on_one(4, 0.0);
  if (me == 0) {
    read_on_one = restarted(MPI_COMM_SELF, all_file);
    written_on_one = straight(MPI_COMM_SELF, one_file);
  }
  MPI_Bcast(read_on_one.data(), 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(written_on_one.data(), 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto read_on_all = restarted(MPI_COMM_WORLD, one_file);
  ASSERT_GT(written_on_all[0], 0.0) << "no particle";
  for (const auto &[got, want] : {std::pair{read_on_one, written_on_all}, std::pair{read_on_all, written_on_one}}) {
    EXPECT_EQ(got[0], want[0]);    // particles
    EXPECT_NEAR(got[1], want[1], 1e-9);    // their centre of mass (m)
    EXPECT_NEAR(got[2], want[2], 1e-9 * 2000.0);    // their velocity (m/s), the impact's 2 km/s as scale
    EXPECT_NEAR(got[3], want[3], 1e-9 * std::fabs(want[3]));    // internal work (J)
  }
}

TEST_F(ContactErosion, ElasticSphereOnPlateFollowsHertz)
{
  // steel sphere R = 5 mm at 5 m/s on a 8 mm steel plate. Hertz: t_c = 2.868 (m*^2 / (R E*^2 v))^(1/5).
  // Not elastic: Hertz's peak pressure, 6.6 GPa, is far above the 4340's onset of yield under a
  // sphere (about 1.6 A = 1.3 GPa), and the plate is finite; the 15% tolerance covers that (the mesh
  // study of an elastic sphere on a rigid block is in doc/pair_crushable_contact.rst). With the penalty modulus of the pinballs 10 x E* the
  // contact layer is stiff beside the bodies' own compliance, and the elements' time step stays
  // the limit.
  run_lines(set_up(kSphereOnPlate, 0.007));
  const double estar = steel_estar();
  command("fix tet crushable_elements crushable/tet material plate " + kSteel + " material ball " + kSteel +
          " dt/safety 0.5 viscosity 0 0");
  command("pair_style crushable/contact tet");
  command("pair_coeff * * " + std::to_string(10.0 * estar));
  command("neighbor 0.0002 bin");
  command("fix nve crushable_nodes nve");
  command("fix pnve crushable_particles nve");
  command("velocity ball set 0 0 -5.0");
  command("compute e crushable_nodes crushable/energy tet");
  command("thermo_style custom step c_e[4] c_e[11]");
  for (const auto &l : kTotals) command(l);
  command("variable dt_elements equal f_tet[7]");
  command("variable dt_contact equal f_tet[9]");
  command("run 0 post no");
  const double pz0 = equal_variable("v_pz");
  const double m = equal_variable("mass(ball)"), M = equal_variable("mass(plate)");
  double t_start = -1.0, t_end = -1.0, dt_contact_min = 1e300, dt_elements = 1e300, overlap = 0.0;
  for (int chunk = 0; chunk < 400 && t_end < 0.0; ++chunk) {
    command("run 10 post no");
    const double e_contact = equal_variable("c_e[11]");
    if (e_contact > 0.0) {
      if (t_start < 0.0) t_start = equal_variable("time");
      dt_contact_min = std::min(dt_contact_min, equal_variable("v_dt_contact"));
      dt_elements = std::min(dt_elements, equal_variable("v_dt_elements"));
      overlap = std::max(overlap, equal_variable("f_tet[11]"));
    } else if (t_start >= 0.0) {
      t_end = equal_variable("time");
    }
  }
  ASSERT_GT(t_start, 0.0) << "no contact";
  ASSERT_GT(t_end, t_start) << "the sphere did not come off";
  const double mstar = m * M / (m + M), R = 0.005, v = 5.0;
  const double t_hertz = 2.868 * std::pow(mstar * mstar / (R * estar * estar * v), 0.2);
  const double t_contact = t_end - t_start;
  std::printf("[ hertz    ] contact %.2f us, Hertz %.2f us; rebound %.3f m/s; dt elements %.3e s, contact %.3e s; "
              "largest overlap %.3f r\n", 1e6 * t_contact, 1e6 * t_hertz, equal_variable("vcm(ball,z)"), dt_elements,
              dt_contact_min, overlap);
  // contact time within 15%: the contact radius (0.46 mm) spans about one fine element (0.6 mm)
  EXPECT_NEAR(t_contact, t_hertz, 0.15 * t_hertz);
  // momentum conserved; the sphere rebounds, slower (energy left in the plate's vibrations)
  EXPECT_NEAR(equal_variable("v_pz"), pz0, 1e-12 * m * v);
  const double rebound = equal_variable("vcm(ball,z)");
  EXPECT_GT(rebound, 0.5 * v);
  EXPECT_LT(rebound, v);
  // the contact did not set the time step
  EXPECT_GT(dt_contact_min, dt_elements);
  EXPECT_LT(std::fabs(equal_variable("c_e[4]")), 5e-3);
}

void ContactErosion::perforate_thin_plate(const std::string &bodies)
{
  // tungsten sphere (r = 2.5 mm) at 1000 m/s into a 4 mm SAC-7 plate: contact, erosion and particles
  // (SPH within a body; the particles against the bodies' faces, pinballs between the bodies)
  // together; no NaN, no lost atom (LAMMPS stops on one), mass and momentum conserved exactly, and
  // the energy balance (kinetic + internal + contact + removed by conversions) closed. The raw SPH
  // gradient (correction no) is conjugate to the SPH forces, so what is left of the balance error
  // is the contact's and the conversions' (7e-5 measured; 4.6e-3 with the corrected gradient)
  run_lines(set_up(kProjectilePlate, 0.006));
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kTungsten +
          " dt/safety 0.5");
  command("pair_style hybrid/overlay crushable/contact tet bodies " + bodies + " crushable/sph tet correction no");
  command("pair_coeff * * crushable/contact 40e9");
  command("pair_coeff * * crushable/sph");
  command("neighbor 0.0002 bin");
  command("fix nve crushable_nodes nve");
  command("fix pnve crushable_particles nve");
  command("velocity ball set 1000 0 0");
  command("compute e crushable_nodes crushable/energy tet");
  // the pairs' counters (pvector): seconds, pinball pairs and face tests; seconds and SPH pairs
  command("compute contact all pair crushable/contact");
  command("compute sph all pair crushable/sph");
  command("thermo_style custom step c_e[4] c_contact[1] c_contact[2] c_contact[3] c_contact[4] c_contact[5] c_contact[6] c_sph[1] c_sph[2]");
  for (const auto &l : kTotals) command(l);
  command("run 0 post no");
  EXPECT_EQ(equal_variable("c_sph[2]"), 0.0) << "SPH pairs before the first particle";
  const double m0 = equal_variable("v_mtot"), px0 = equal_variable("v_px");
  // the contact energy the conversions released, every step: a conversion never makes contact
  // energy (a particle that a changed surface would press deeper holds the energy it held), so it
  // never falls (no conversion here would have made more than round-off: c_contact[6])
  command("fix released all vector 1 c_contact[4]");
  double overlap = 0.0;    // the contact's largest overlap, sampled every 20 steps
  for (int chunk = 0; chunk < 30; ++chunk) {
    command("run 20 post no");
    overlap = std::max(overlap, equal_variable("f_tet[11]"));
  }
  const int recorded = lmp->modify->get_fix_by_id("released")->size_vector;
  EXPECT_GE(recorded, 600);
  double fall = 0.0, previous = 0.0;
  for (int k = 1; k <= recorded; ++k) {
    const double released = equal_variable("f_released[" + std::to_string(k) + "]");
    fall = std::max(fall, previous - released);
    previous = released;
  }
  EXPECT_LE(fall, 1e-12 * previous) << "a step's conversions made contact energy";
  std::printf("[ perforate] %.4f J of contact energy released by the conversions (largest fall in a step %.3g J); "
              "%g contacts held at their energy, which would have made %.3g J; %g jumps of a nearest face, "
              "which released %.3g J\n",
              previous, fall, equal_variable("c_contact[5]"), equal_variable("c_contact[6]"),
              equal_variable("c_contact[7]"), equal_variable("c_contact[8]"));
  const double vx = equal_variable("vcm(ball,x)");
  EXPECT_TRUE(std::isfinite(vx));
  EXPECT_LT(vx, 1000.0);
  EXPECT_GT(vx, 500.0);
  EXPECT_GT(equal_variable("f_tet[10]"), 100.0) << "too few particles";
  // the counters grew: the sphere's and the plate's pinballs met (with 'bodies pinball'), particles
  // met faces, and SPH pairs were summed, in measurable time
  for (const char *c : {"c_contact[1]", "c_contact[2]", "c_contact[3]", "c_sph[1]", "c_sph[2]"})
    if (bodies == "pinball" || std::string(c) != "c_contact[2]") EXPECT_GT(equal_variable(c), 0.0) << c;
  // node on face: no pinball pair of the bodies' elements, and the particles meet no particle of
  // the other body here
  if (bodies == "faces") EXPECT_EQ(equal_variable("c_contact[2]"), 0.0);
  std::printf("[ perforate] contact %.3f s for %.0f pinball pairs and %.0f face tests; SPH %.3f s for %.0f pairs\n",
              equal_variable("c_contact[1]"), equal_variable("c_contact[2]"), equal_variable("c_contact[3]"),
              equal_variable("c_sph[1]"), equal_variable("c_sph[2]"));
  EXPECT_NEAR(equal_variable("v_mtot"), m0, 1e-13 * m0);
  EXPECT_NEAR(equal_variable("v_px"), px0, 1e-12 * px0);
  const double balance = equal_variable("c_e[4]");
  std::printf("[ perforate] bodies %s: %g particles, ball at %.1f m/s, balance error %.2e, removed by conversions %.3f J, "
              "largest overlap %.3f r\n", bodies.c_str(), equal_variable("f_tet[10]"), vx, balance, equal_variable("c_e[10]"), overlap);
  EXPECT_LT(std::fabs(balance), 1e-3);
}

TEST_F(ContactErosion, ProjectileThroughThinConcretePlate)
{
  perforate_thin_plate("pinball");
}

TEST_F(ContactErosion, ProjectileThroughThinConcretePlateNodeOnFace)
{
  // the bodies meet node on face; the nodes of converted elements leave the contact with their
  // energy counted (a node whose last element converted kept pressing on the sphere until it was
  // deleted, and the balance lost 1.6e-3), and a face exposed under a node starts at its clearance
  perforate_thin_plate("faces");
}

// An affine velocity v = A (x - c) on a steel cube; erosion 'now' turns every element into a particle
// at the first step, 'none' keeps the elements. Returns the smallest and largest sigma_xy of the
// carriers in the core (away from the surface, where every particle has a full neighbourhood).
std::vector<double> affine_core_stress(LAMMPS_NS::LAMMPS *l, bool particles)
{
  auto lines = set_up(kCube, 0.006);
  for (const std::string &line :
       {"fix tet crushable_elements crushable/tet material cube " + kSteel + (particles ? " erosion 1e-12" : " erosion none"),
        std::string("pair_style crushable/sph tet correction yes"), std::string("pair_coeff * *"),
        std::string("fix nve crushable_nodes nve"), std::string("fix pnve crushable_particles nve"),
        std::string("variable vx atom 200.0*(y-0.01)+100.0*(x-0.01)"),
        std::string("variable vy atom -50.0*(x-0.01)+70.0*(z-0.01)"),
        std::string("variable vz atom 30.0*(y-0.01)-110.0*(z-0.01)"),
        std::string("velocity crushable_nodes set v_vx v_vy v_vz"), std::string("timestep 1e-9"),
        std::string("region core block 0.007 0.013 0.007 0.013 0.007 0.013 units box"),
        std::string("group core region core"), std::string("group core_carriers intersect core crushable_elements"),
        std::string("compute hi core_carriers reduce max f_tet[12]"),
        std::string("compute lo core_carriers reduce min f_tet[12]"), std::string("thermo_style custom step c_hi c_lo"),
        // the particles spend their first step being made: they see 3 steps of L, the elements 3
        std::string(particles ? "run 4 post no" : "run 3 post no"), std::string("variable hi equal c_hi"),
        std::string("variable lo equal c_lo"), std::string("variable n equal f_tet[10]")})
    lines.push_back(line);
  for (const auto &line : lines) l->input->one(line);
  return {l->input->variable->compute_equal("v_lo"), l->input->variable->compute_equal("v_hi"),
          l->input->variable->compute_equal("v_n")};
}

TEST_F(ContactErosion, ParticlesKeepTheirMaterial)
{
  // the particles' velocity gradient is exact for a linear field, so a particle in the core takes
  // the same stress increments as an element would: sigma_xy = G (200 - 50) dt per step
  const auto elements = affine_core_stress(lmp, false);
  delete lmp;
  lmp = new_crushable_lammps(MPI_COMM_WORLD);
  const auto particles = affine_core_stress(lmp, true);
  ASSERT_GT(particles[2], 0.0) << "no particles";
  EXPECT_EQ(equal_variable("count(crushable_elements)"), 0.0);
  const double expected = 3.0 * 81.8e9 * 150.0 * 1e-9 / 2.0 * 2.0;    // 2 G D_xy dt, D_xy = 75 /s
  EXPECT_NEAR(elements[1], expected, 1e-3 * expected);
  // the core's particles agree with the elements within the velocity changes of three steps
  EXPECT_NEAR(particles[0], elements[0], 2e-3 * expected);
  EXPECT_NEAR(particles[1], elements[1], 2e-3 * expected);
}

// The change of the energy balance of a steel cube all of whose elements become particles at the
// first step, under an affine velocity, over a fixed time from step 10 on, at time-step safety factor
// safety; correction = the corrected velocity gradient.
double particle_cube_balance(LAMMPS_NS::LAMMPS *l, bool correction, double safety)
{
  auto lines = set_up(kCube, 0.006);
  for (const std::string &line :
       {"fix tet crushable_elements crushable/tet material cube " + kSteel + " erosion 1e-12 dt/safety " +
            std::to_string(safety),
        std::string("pair_style crushable/sph tet correction ") + (correction ? "yes" : "no"),
        std::string("pair_coeff * *"), std::string("fix nve crushable_nodes nve"),
        std::string("fix pnve crushable_particles nve"),
        std::string("variable vx atom 200.0*(y-0.01)+100.0*(x-0.01)"),
        std::string("variable vy atom -50.0*(x-0.01)+70.0*(z-0.01)"),
        std::string("variable vz atom 30.0*(y-0.01)-110.0*(z-0.01)"),
        std::string("velocity crushable_nodes set v_vx v_vy v_vz"), std::string("timestep 1e-9"),
        std::string("compute e crushable_nodes crushable/energy tet"), std::string("thermo_style custom step c_e[4]"),
        std::string("run 10 post no"), std::string("variable b0 equal c_e[4]"), std::string("variable b0 equal ${b0}"),
        std::string("variable t0 equal time"), std::string("variable t0 equal ${t0}"),
        std::string("variable tnow equal time"),
        std::string("fix stop all halt 1 v_tnow > $(v_t0+2e-7) error continue"),
        std::string("run 100000 post no"), std::string("variable b equal c_e[4]-v_b0")})
    lines.push_back(line);
  for (const auto &line : lines) l->input->one(line);
  return l->input->variable->compute_equal("v_b");
}

TEST_F(ContactErosion, PlainParticleGradientConservesEnergy)
{
  // with the plain SPH gradient the stress power is the forces' work (the two are conjugate); the
  // corrected gradient, exact for linear fields, gives up that identity, and the balance drifts
  // (measured: 1.1e-5 against 2.6e-3 over 0.2 us here; 6.3e-4 against 5.1e-3 in 1.4 ms of a
  // 10k-element crushing run, doc/pair_crushable_sph.rst)
  std::vector<double> b;
  for (bool correction : {false, true}) {
    delete lmp;
    lmp = new_crushable_lammps(MPI_COMM_WORLD);
    b.push_back(particle_cube_balance(lmp, correction, 0.5));
  }
  std::printf("[ particles] energy balance change over 0.2 us: plain %.2e, corrected %.2e\n", b[0], b[1]);
  EXPECT_LT(std::fabs(b[0]), 0.1 * std::fabs(b[1]));
  expect_error("pair_style crushable/sph tet correction maybe", "Expected boolean parameter");
}

// Debris in flight has no SPH stability limit: a SAC-7 cube turned into particles at its first step
// and flying apart (a uniform expansion, 10 km/s at its faces; the concrete fails in tension at
// once, so nothing holds the particles together) has a particles' stable step while they are within
// each other's support, and none once every particle has left the others' reach: then nothing sets
// the step (f_tet[13] = 0).
TEST_F(ContactErosion, ParticlesInFlightSetNoTimeStep)
{
  run_lines(set_up(kCube, 0.006));
  for (const std::string &line :
       {"fix tet crushable_elements crushable/tet material cube " + kSAC7 + " erosion 1e-12 dt/safety 0.5",
        std::string("pair_style crushable/sph tet"), std::string("pair_coeff * *"),
        std::string("fix nve crushable_nodes nve"), std::string("fix pnve crushable_particles nve"),
        std::string("variable vx atom 1e6*(x-0.01)"), std::string("variable vy atom 1e6*(y-0.01)"),
        std::string("variable vz atom 1e6*(z-0.01)"), std::string("velocity crushable_nodes set v_vx v_vy v_vz"),
        std::string("timestep 1e-9"), std::string("run 2 post no")})
    command(line);
  ASSERT_EQ(equal_variable("count(crushable_elements)"), 0.0);
  const double together = equal_variable("f_tet[9]");
  EXPECT_TRUE(std::isfinite(together) && together > 0.0) << together;
  EXPECT_EQ(equal_variable("f_tet[13]"), 3.0) << "the particles do not set the step";
  // 20 us later the cube has grown 21-fold across: the closest particles, about a quarter of an
  // element apart at the start, are several supports apart
  command("variable now equal time");
  command("fix stop all halt 1 v_now > 2e-5 error continue");
  command("run 100000 post no");
  // (read from the fix: an equal-style variable cannot hold inf)
  auto *tet = lmp->modify->get_fix_by_id("tet");
  const double apart = tet->compute_vector(8);
  EXPECT_TRUE(std::isinf(apart)) << apart;
  EXPECT_EQ(tet->compute_vector(12), 0.0);
}

TEST_F(ContactErosion, SetUpErrorsAreNamed)
{
  run_lines(set_up(kBox, 0.012));
  command("fix tet crushable_elements crushable/tet material block " + kSteel);
  expect_error("fix bad crushable_elements crushable/tet material block " + kSteel + " erosion -1",
               "erosion strain must be > 0 or 'none'");
  expect_error("fix bad crushable_elements crushable/tet material block " + kSteel + " erosion/altitude 1.5",
               "erosion/altitude must be in \\[0, 1\\)");
  expect_error("pair_style crushable/contact", "needs the ID of a fix crushable/tet");
  expect_error("pair_style crushable/contact tet bodies spheres", "unknown keyword 'bodies spheres'");
  expect_error("pair_style crushable/contact tet bodies", "unknown keyword 'bodies '");
  command("pair_style crushable/contact nothere");
  expect_error("pair_coeff * * -1", "E\\* must be > 0 Pa");
  command("pair_coeff * * 1e9");
  expect_error("run 0", "nothere is not the ID of a fix crushable/tet");
  expect_error("pair_style crushable/sph tet eta 5", "eta must be in \\[0.8, 3\\]");
  expect_error("pair_style crushable/sph tet wrong", "unknown or incomplete keyword 'wrong'");
}

TEST_F(ContactErosion, BodiesWithoutContactAreWarnedAbout)
{
  // two bodies and no contact pair: they would pass through each other; the set-up says so once
  run_lines(set_up(CRUSHABLE_TEST_DATA "/two_bodies.msh", 3.0));
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel);
  command("fix nve crushable_nodes nve");
  const std::string log = CRUSHABLE_TEST_BINARY_DATA "/no_contact_np" + std::to_string(nprocs()) + ".log";
  auto warnings = [&]() {
    std::ifstream in(log);
    std::string line;
    int n = 0;
    while (std::getline(in, line))
      n += line.find("no pair style crushable/contact, so they pass through each other") != std::string::npos;
    return n;
  };
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  command("log " + log);
  command("run 0 post no");
  command("run 0 post no");
  command("log none");
  if (me == 0) {
    EXPECT_EQ(warnings(), 1);
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_THAT(text.str(), ::testing::HasSubstr("the mesh has 2 bodies (plate, ball)"));
  }
  // with the contact pair: no warning
  command("unfix tet");
  command("fix tet crushable_elements crushable/tet material plate " + kSAC7 + " material ball " + kSteel);
  command("pair_style crushable/contact tet");
  command("pair_coeff * * 1e9");
  command("log " + log);
  command("run 0 post no");
  command("log none");
  if (me == 0) EXPECT_EQ(warnings(), 0);
}

// A particle given a NaN velocity between reneighbourings (LAMMPS's skin check never fires on a
// NaN displacement, and a NaN position finds no SPH neighbours, so its velocity gradient stays
// finite): the run stops naming the particle, instead of carrying NaN until the next reneighbouring.
TEST_F(ContactErosion, NonFiniteParticleIsNamed)
{
  run_lines(set_up(kCube, 0.006));
  for (const std::string &line :
       {"fix tet crushable_elements crushable/tet material cube " + kSteel + " erosion 1e-12",
        std::string("pair_style crushable/sph tet"), std::string("pair_coeff * *"),
        std::string("fix nve crushable_nodes nve"), std::string("fix pnve crushable_particles nve"),
        std::string("variable vx atom 200.0*(y-0.01)"), std::string("velocity crushable_nodes set v_vx 0 0"),
        std::string("timestep 1e-9"), std::string("run 5 post no")})
    command(line);
  ASSERT_GT(equal_variable("count(crushable_particles)"), 0.0);
  command("variable nan equal 1e300*1e300-1e300*1e300");    // inf - inf
  command("velocity crushable_particles set v_nan NULL NULL");
  expect_error("run 5 post no", "fix crushable/tet: particle [0-9]+ has a non-finite position or velocity at step 6; "
                                "it came from outside the particles");
}

// The steel cube squeezed uniformly at the rate k (1/s): its nodes held at v = -k (x - centre)
// for one step of 2e-8 s, in which every element becomes a particle (erosion 1e-12), then the
// particles held at the velocities they took from their nodes, linear in x (SPH correction yes|no).
std::vector<std::string> squeezed_particle_cube(const std::string &k, const std::string &correction)
{
  auto lines = set_up(kCube, 0.006);
  for (const std::string &line :
       {"fix tet crushable_elements crushable/tet material cube " + kSteel + " erosion 1e-12",
        "pair_style crushable/sph tet correction " + correction, std::string("pair_coeff * *"),
        std::string("fix nve crushable_nodes nve"), std::string("fix pnve crushable_particles nve"),
        "variable vx atom -" + k + "*(x-0.01)", "variable vy atom -" + k + "*(y-0.01)",
        "variable vz atom -" + k + "*(z-0.01)", std::string("velocity crushable_nodes set v_vx v_vy v_vz"),
        std::string("fix hold_nodes crushable_nodes setforce 0 0 0"), std::string("timestep 2e-8"),
        std::string("run 1 post no"), std::string("fix hold crushable_particles setforce 0 0 0")})
    lines.push_back(line);
  return lines;
}

// Every element of the cube a particle from the first step, then the particles squeezed uniformly
// (held at the velocity -k (x - centre); the corrected SPH gradient is exact for it,
// L = -k/(1 - k t) I) past the density at which the Us-up Hugoniot of 4340 steel is singular,
// rho/rho_0 = s/(s - 1) = 4.03: the run stops naming a particle, the material and why, instead of
// writing NaN.
TEST_F(ContactErosion, ParticlesCompressedBeyondTheEquationOfStateAreNamed)
{
  run_lines(squeezed_particle_cube("1e6", "yes"));
  ASSERT_EQ(equal_variable("count(crushable_elements)"), 0.0);
  // the linear size falls as 1 - 1e6 t; the particles began at rho_0 at the end of step 1 (their
  // elements eroded before updating), so their density is ((1 - k t_1) / (1 - k t))^3, 4.03 at
  // t = 0.384 us: in step 20
  expect_error("run 100 post no", "fix crushable/tet: the material update of particle [0-9]+ \\(.*steel_4340.crushable\\) "
                                  "failed at step 20: compression beyond the Us-up Hugoniot limit");
}

// Every element of the cube a particle from the first step, then the particles squeezed uniformly
// and slowly (held at the velocity -k (x - centre), k = 1e5 /s) to rho/rho_0 = 1.47, with the raw
// SPH gradient of the examples: the particles' own density (the material's continuity,
// exp(-tr L dt)) must follow the geometric one. With reference volumes as kernel weights the mean
// of the core's particles overshot by 8.1% (1.588 against 1.469); with the current volumes of
// compressed particles it is -0.3% (each particle within about 4%: the raw gradient on the
// irregular points of a tetrahedral mesh's centroids).
TEST_F(ContactErosion, CompressedParticlesFollowTheirDensity)
{
  run_lines(squeezed_particle_cube("1e5", "no"));
  ASSERT_EQ(equal_variable("count(crushable_elements)"), 0.0);
  // the core: particles more than 2 smoothing lengths (1.1 mm each) inside every face at the end
  command("region core block 0.006 0.014 0.006 0.014 0.006 0.014");
  command("compute core_rho crushable_particles reduce/region core ave f_tet[7]");
  command("thermo_style custom step c_core_rho");
  command("run 60 post no");
  // the particles began at rho_0 at the end of step 1 (their elements eroded before updating), so
  // the geometric density since then is ((1 - k t_1) / (1 - k t))^3
  const double t = equal_variable("time"), t1 = 2e-8;
  const double expected = std::pow((1.0 - 1e5 * t1) / (1.0 - 1e5 * t), 3.0);
  ASSERT_GT(expected, 1.45);
  EXPECT_NEAR(equal_variable("c_core_rho") / 7830.0, expected, 0.01 * expected);
}
