// Fragment statistics of the debris cloud (paper Secs. 3.1, 3.2, 5.1; reading notes N4, N5, N11 of
// doc/paper_notes.md): the energetic theory's fragments per particle and its mass-weighted
// distributions (eqs. 32, 64, 66), and the statistical theory's distributions from entropy
// maximisation (eqs. 52, 57, 65, 67). No LAMMPS here.
#pragma once

#include <vector>

namespace crushable {

// One particle of the cloud: its mass, its speed and the fragment dimension b of eq. (32) that its
// material computed (0 if it never passed D_T), with the solid density rho_0 of its material.
struct CloudParticle {
  double mass = 0.0;
  double speed = 0.0;
  double fragment_size = 0.0;
  double density = 0.0;
  // a piece (b = 0) of a model cut by symmetry planes: its mass in the whole body over its mass
  // here (2^k for a piece on k planes, whose mirror images join it)
  double mirror = 1.0;
};

// Energetic theory (Sec. 3.1, N4): a particle's fragments have mass rho_0 b^3 of eq. (32), uncapped
// (N11): a particle lighter than that is a part m / (rho_0 b^3) < 1 of one fragment spanning several
// particles (a cap at m would tie the distribution to the mesh). A particle that never fragmented
// (b = 0) is one fragment of its own mass (times mirror: the modelled part then holds 1/mirror of it).
double fragment_mass(const CloudParticle &p);
double fragment_count(const CloudParticle &p);    // mass / fragment_mass, below 1 for a part of one

// Bins given by their n + 1 increasing edges; what falls outside goes to no bin.
// Eq. (64): fraction of the cloud's mass in fragments with masses in each bin (each particle's mass
// in the bin of its fragment_mass).
std::vector<double> energetic_mass_fractions(const std::vector<CloudParticle> &cloud, const std::vector<double> &edges);
// Eq. (66): fraction of the cloud's mass in particles with speeds in each bin.
std::vector<double> energetic_speed_fractions(const std::vector<CloudParticle> &cloud, const std::vector<double> &edges);

// Statistical theory (Sec. 3.2): a cloud of mass M in N fragments whose mass-weighted mean speed is
// v_bar (eq. 62); its kinetic energy is E = 3 M v_bar^2 (eq. 57 with M = rho b^3 N).
struct StatisticalCloud {
  double M = 0.0;
  double N = 0.0;
  double v_bar = 0.0;
  double energy() const { return 3.0 * M * v_bar * v_bar; }
};
// Mass fraction in fragments of masses in [m1, m2] (eq. 65 corrected as in N5; m2 may be inf).
double statistical_mass_fraction(const StatisticalCloud &c, double m1, double m2);
// Number fraction of fragments with speeds in [v1, v2] (eq. 67).
double statistical_number_fraction(const StatisticalCloud &c, double v1, double v2);
// Mass fraction of fragments with speeds in [v1, v2]: (1/M) integral over [v1, v2] and all masses of
// m p(m, v) of eq. (52), in closed form (comparable with eq. 66).
double statistical_speed_mass_fraction(const StatisticalCloud &c, double v1, double v2);
// The joint density p(m, v) of eq. (52).
double joint_density(const StatisticalCloud &c, double m, double v);

}    // namespace crushable
