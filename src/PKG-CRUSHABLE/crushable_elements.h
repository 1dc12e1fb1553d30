/* -*- c++ -*- ----------------------------------------------------------
   crushable: what the package's pair styles, computes and output fixes need of fix crushable/tet,
   and nothing more. fix crushable/tet implements it; they include this header, not the fix's, and
   find the fix by its ID (dynamic_cast<CrushableElements *>).
------------------------------------------------------------------------- */
#ifndef LMP_CRUSHABLE_ELEMENTS_H
#define LMP_CRUSHABLE_ELEMENTS_H

#include "lmptype.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace crushable {
struct PointScalars;
struct ThroughCracks;
}    // namespace crushable

namespace LAMMPS_NS {

// Relative energy balance error of compute crushable/energy and the energy guard: the change of the
// balance over the energy in play, what the bodies started with plus the work done on them (as an
// explicit code's energy ratio divides by the initial energy plus the external work); the work a
// drag takes out does not shrink it. 0 while nothing is in play.
double crushable_balance_error(double total, double reference, double external_work);

// Told by fix crushable/tet, on every rank together, when the step's conversions are done (the
// new particles and the newly exposed surface flagged on the ghosts too, the positions those of
// the step's forces): pair crushable/contact counts the contact energy they released then.
class CrushableConversionListener {
 public:
  virtual void conversions_done() = 0;

 protected:
  ~CrushableConversionListener() = default;    // never deleted through this
};

class CrushableElements {
 public:
  // ---- the carriers: elements and the particles they became ----
  // Mass of element or particle i (rho_0 V_0), its reference volume V_0 and density rho_0.
  virtual double carrier_mass(int i) const = 0;
  virtual double reference_volume(int i) const = 0;
  virtual double reference_density(int i) const = 0;
  virtual crushable::PointScalars carrier_scalars(int i) const = 0;
  virtual crushable::ThroughCracks carrier_through_cracks(int i) const = 0;    // the cracks through element i
  // Step at which particle i was made (-1: an element); particles made so far (the same on every rank).
  virtual bigint conversion_step(int i) const = 0;
  virtual bigint particle_count() const = 0;
  // output/state: the state variables of per-atom columns 17, 18, ... (fix crushable/vtk names them)
  virtual const std::vector<std::string> &state_output_names() const = 0;
  // Bodies of crushable/read_mesh: nodes of body b (0-based) have atom type b + 1, its elements
  // nbodies + b + 1, its particles 2 nbodies + b + 1 (CrushableMesh). Collective; pair styles
  // call it from init_style, before the fix's init.
  virtual int body_count() = 0;
  // The atom indices of local element i's nodes (the images nearest to it), from the fix's cache;
  // false (and nothing recorded) when one is not known on this rank.
  virtual bool cached_nodes(int i, int *j) = 0;
  // Moves element i's carrier (local or ghost) to the centroid of its nodes node[] (atom indices)
  // and returns the distance of its farthest node from there. The fix moves its carriers after
  // the forces; the contact needs this step's centroids before.
  virtual double centre_carrier(int i, const int node[4]) = 0;
  // The same for a ghost carrier i, at the position x its owner gave it.
  virtual void place_carrier(int i, const double *x) = 0;

  // ---- the particles' material, for pair crushable/sph ----
  virtual Eigen::Matrix3d particle_stress(int i) const = 0;
  virtual double particle_volume(int i) const = 0;    // quadrature weight: min(V_0, m / rho)
  virtual double particle_sound_speed(int i) const = 0;
  // Advances the material of particles ids[k] over this step under L[k] (one batch per body);
  // their stress work goes to the balance.
  virtual void update_particles(const std::vector<int> &ids, const std::vector<Eigen::Matrix3d> &L) = 0;
  // Work of the particles' artificial viscosity (dissipated).
  virtual void add_particle_dissipation(double e) = 0;
  virtual void report_particle_time_step(double dt) = 0;

  // ---- what pair crushable/contact keeps on the atoms (the fix migrates and restarts it) ----
  // Contact radius of particle or surface element i within its body; kNewParticle until the
  // contact first sets it. release_radius: a new particle's radius as an element (to count the
  // contact energy the conversion releases).
  static constexpr double kNewParticle = -1.0e300;
  virtual double &contact_radius(int i) = 0;
  virtual double release_radius(int i) const = 0;
  // particle i's contact energy on the bodies' surfaces at the last force computation (a
  // conversion that changes a surface releases it)
  virtual double &surface_contact_energy(int i) = 0;
  // node i on a body's surface, for 'bodies faces': its penalty length (0: never on a surface yet)
  // and its offset (<= 0, the depth at which its contact begins); its contact energy is
  // surface_contact_energy(i)
  virtual double &node_contact_length(int i) = 0;
  virtual double &node_contact_offset(int i) = 0;
  // particle i's offset (<= 0) against the bodies' surfaces: its contact with them begins at the
  // depth -offset below its contact radius (a conversion that would press a surface into it sets it)
  virtual double &particle_surface_offset(int i) = 0;

  // ---- the contact's bookings: time step, overlap, energy (every step, this rank's carriers) ----
  virtual void report_contact_time_step(double dt) = 0;
  // largest pinball overlap of the step, delta / min(r_i, r_j)
  virtual void report_contact_overlap(double ratio) = 0;
  virtual void report_contact_energy(double e) = 0;
  virtual double contact_energy_total() = 0;    // collective
  // contact energy that a conversion releases (counted with the conversions' kinetic energy)
  virtual void add_conversion_energy(double e) = 0;

  // ---- conversion events ----
  virtual void listen_to_conversions(CrushableConversionListener *l) = 0;
  virtual void stop_listening(CrushableConversionListener *l) = 0;

 protected:
  ~CrushableElements() = default;    // the fix is deleted as a Fix
};

}    // namespace LAMMPS_NS

#endif
