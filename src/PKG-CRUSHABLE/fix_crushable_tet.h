/* -*- c++ -*- ----------------------------------------------------------
   crushable: fix crushable/tet, explicit 4-node tetrahedra whose nodes are atoms.

   Each element is a carrier atom (created by crushable/read_mesh) that holds its node tags and its
   material state; the state migrates with the carrier. Internal forces are added to the node atoms
   (local or ghost) in pre_reverse, so LAMMPS's reverse communication sums them onto the owners.
   An element that reaches its erosion strain, or is about to invert, becomes a particle: the same
   atom, now in group crushable_particles, with the element's mass, momentum and state
   (fix_crushable_tet_erosion.cpp).
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(crushable/tet,FixCrushableTet);
// clang-format on
#else

#ifndef LMP_FIX_CRUSHABLE_TET_H
#define LMP_FIX_CRUSHABLE_TET_H

#include "crushable_elements.h"
#include "fix.h"

#include <array>
#include <utility>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/energy_guard.h"
#include "core/erosion.h"
#include "core/material_constants.h"
#include "core/material_point.h"
#include "core/point_extent.h"
#include "core/tet_element.h"

namespace crushable {
class ElementMaterial;
struct PointScalars;
struct ThroughCracks;
}

namespace LAMMPS_NS {

class FixCrushableTet : public Fix, public CrushableElements {
 public:
  FixCrushableTet(class LAMMPS *, int, char **);
  ~FixCrushableTet() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_reverse(int, int) override;
  void pre_reverse(int, int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void end_of_step() override;
  void post_run() override;
  void pre_exchange() override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // ---- CrushableElements (crushable_elements.h): for the pairs, computes and output fixes ----
  double carrier_mass(int i) const override;
  double reference_volume(int i) const override;
  double reference_density(int i) const override;
  crushable::PointScalars carrier_scalars(int i) const override;
  crushable::ThroughCracks carrier_through_cracks(int i) const override;
  bigint conversion_step(int i) const override { return static_cast<bigint>(state[i][kConversionStep]); }
  bigint particle_count() const override { return nparticles; }
  const std::vector<std::string> &state_output_names() const override { return output_names; }
  int body_count() override;
  bool cached_nodes(int i, int *j) override;
  double centre_carrier(int i, const int node[4]) override;
  void place_carrier(int i, const double *x) override;
  // (fix_crushable_tet_particles.cpp)
  Eigen::Matrix3d particle_stress(int i) const override;
  double particle_volume(int i) const override;
  double particle_sound_speed(int i) const override;
  void update_particles(const std::vector<int> &ids, const std::vector<Eigen::Matrix3d> &L) override;
  void add_particle_dissipation(double e) override
  {
    energy[WORK] += e;
    energy[VISCOUS] += e;
  }
  void report_particle_time_step(double dt) override { dt_particles = dt; }
  // the contact's values live in the carrier's state header (a node's row holds no material, so its
  // length takes the altitude's slot)
  double &contact_radius(int i) override { return state[i][kContactRadius]; }
  double release_radius(int i) const override { return state[i][kReleaseRadius]; }
  double &surface_contact_energy(int i) override { return state[i][kSurfaceEnergy]; }
  double &node_contact_length(int i) override { return state[i][kAltitude0]; }
  double &node_contact_offset(int i) override { return state[i][kContactRadius]; }
  double &particle_surface_offset(int i) override { return state[i][kSurfaceOffset]; }
  void report_contact_time_step(double dt) override { dt_contact = dt; }
  void report_contact_overlap(double ratio) override { contact_overlap = ratio; }
  void report_contact_energy(double e) override { contact_energy = e; }
  double contact_energy_total() override;
  void add_conversion_energy(double e) override { energy[EROSION] += e; }
  void listen_to_conversions(CrushableConversionListener *l) override { conversion_listener = l; }
  void stop_listening(CrushableConversionListener *l) override
  {
    if (conversion_listener == l) conversion_listener = nullptr;
  }

  // what to do when a material update cannot go on (element or particle)
  static constexpr const char *kMaterialFailureAdvice =
      "the point was driven out of its model's range: let crushed elements erode earlier (keywords erosion, "
      "erosion/altitude), lower dt/safety, or check the material file and the impact speed against the "
      "range its constants were fitted for";

  // layout of a carrier's state: a header, then the material's own state
  enum Header {
    kMaterial = 0,
    kErosionStrain,
    kAltitude0,
    kContactRadius,    // pair crushable/contact's radius within the body (kNewParticle: not yet set)
    kReleaseRadius,    // that radius of a new particle while it was an element
    kConversionStep,
    kSurfaceEnergy,    // pair crushable/contact: a particle's contact energy on the bodies' surfaces
    kSurfaceOffset,    // pair crushable/contact: a particle's offset (<= 0) against the bodies' surfaces
    kHeader
  };

 private:
  struct BodyMaterial {
    std::string group;    // node group of the body
    std::string file;
    int body = -1;        // body index of crushable/read_mesh
    std::shared_ptr<crushable::ElementMaterial> material;
    std::vector<int> output_offsets;    // output/state: each name's slot in this model's state, or -1
  };
  std::vector<BodyMaterial> bodies;
  // the body of carrier i (its material number, 1-based, is the state's first value)
  const BodyMaterial &body_of(int i) const { return bodies[static_cast<int>(state[i][kMaterial]) - 1]; }
  std::vector<int> material_of_body;    // body index -> index into bodies, -1 if none
  std::vector<std::string> body_names;  // the group read_mesh named after each body (find_body_names)
  // a material as the restart file recorded it (write_restart)
  struct RestartMaterial {
    int body = -1;
    std::string group, file;
    double density = 0.0;
    crushable::MaterialConstants constants;
  };
  // the energy guard (fix_crushable_tet_energy_guard.cpp)
  struct EnergyTerms {
    double kinetic = 0.0, work = 0.0, removed = 0.0, contact = 0.0, external = 0.0;
    double total() const;    // kinetic + work + removed + contact - external
  };
  crushable::EnergyGuard guard{0.01};
  bool guard_stop = false;
  bool guard_reference_set = false;
  EnergyTerms guard_reference, guard_last;
  bigint guard_last_step = 0;
  EnergyTerms energy_terms();
  void guard_energy(bool end_of_run);
  std::vector<int> restart_material_map;    // written material index -> this fix's
  bool new_constants = false;               // restart: go on from the state with changed constants

  int nstate;           // doubles per carrier: [0] material + 1 (0: not initialised), then state
  double **state;       // per-atom element state
  double **peratom;     // per-atom output (array_atom)
  std::vector<std::string> output_names;    // output/state, in column order
  double theta0;        // initial temperature (K)
  double safety;        // time-step safety factor; 0: the fix does not set the time step
  double visc_quadratic, visc_linear;
  int nodes_index, body_index, volume_index;    // custom per-atom arrays of crushable/read_mesh

  double dt_stable;                  // smallest stable time step of the local elements, last step
  tagint dt_stable_element = 0;     // the local element that has it (atom ID of its carrier)
  // what sets the step over all ranks (1 an element, 2 the contact, 3 the particles, 4 conduction)
  // and the element with the smallest stable step: values 13 and 14 of the global vector
  std::pair<int, tagint> step_limiter();
  // the element that sets the stable step at the set-up, and the mesh's typical step, reported once
  struct StepLimit {
    double dt = 0.0, altitude = 0.0, speed = 0.0, log_sum = 0.0, centroid[3] = {0.0, 0.0, 0.0};
    tagint element = 0;
    bigint count = 0;
  } step_limit;
  bool step_limit_reported = false;
  double dt_reference = 0.0;    // the elements' smallest stable step at the first set-up (s)
  bool step_exceeded_warned = false;    // a fixed time step above the stable one, said once
  CrushableConversionListener *conversion_listener = nullptr;
  // local energy accumulators (J), see compute_vector; EROSION: kinetic energy of the nodes' motion
  // relative to the particle, which a conversion removes
  // EXTERNAL: work done on the nodes and particles by the forces of the fixes after this one
  // (setforce on moving nodes, walls, drag), see book_external_work
  enum Energy { WORK = 0, PLASTIC, DAMAGE_HEAT, FRACTURE, COMPACTION, VISCOUS, EROSION, EXTERNAL, NENERGY };
  double energy[NENERGY];
  // the external work: each step's forces of this fix, the pairs and the elements (post_force, run
  // before the fixes defined after this one), and the power of what the later fixes added, on this rank
  std::vector<double> own_forces;
  double external_power = 0.0;
  bool external_power_known = false;    // false until the run's P_0 is known
  void book_external_work();
  double external_power_now() const;    // this rank's sum (f - f_own) . v
  void finish_step();                   // conversions, the energy guard and the time step
  void warn_earlier_force_fixes();
  bool force_fixes_warned = false;
  enum class CommPass { Mass, NodalSums, Temperature, Exposed, NodeState, Flags };
  CommPass comm_pass;                // what the fix's own reverse/forward communication carries
  bool nodal_dilatation;             // volumetric strain rate averaged over the nodes (anti-locking)
  double nodal_blend;                // beta: the share of the nodal average in tr L and the pressure
  // per local+ghost node: sum V/4 and sum V/4 x (an element value), then the mean: tr L before the
  // material update, the pressure after it
  std::vector<double> nodal_weight, nodal_mean;
  void average_dilatation();
  void sum_over_nodes();                           // reverse then forward comm of the two sums
  // the elements of the pass whose forces wait for the nodal pressures (volumetric nodal)
  struct PendingForce {
    int element;
    int nodes[4];
    Eigen::Matrix3d stress;    // sigma - q I of the element
    double pressure;           // the element's own material pressure
    crushable::TetGeometry geometry;    // at the current positions
  };
  std::vector<PendingForce> pending_forces;
  void add_element_forces(const crushable::TetGeometry &g, const int *j, const Eigen::Matrix3d &stress);
  void add_nodal_pressure_forces();
  std::string theta_variable;                      // atom-style variable for the initial temperature
  bool conduction;                                 // heat conduction between elements (eq. 13)
  int faces_index;                                 // custom array: neighbour element across each face
  std::vector<double> element_temperature;         // per local+ghost element carrier
  double dt_conduction;                            // stable step of the explicit conduction
  void conduct();

  // erosion (fix_crushable_tet_erosion.cpp)
  // the equivalent strain at which an element erodes (<= 0: never), and the fraction of its
  // initial smallest altitude below which it erodes
  crushable::ErosionCriterion erosion_criterion;
  std::vector<int> eroded;    // local elements to convert at the end of this step's element loop
  std::vector<double> exposed;    // per local+ghost carrier: 1 if a face neighbour eroded this step
  bool orphans_pending;           // local nodes left without element, deleted at the next reneighbouring
  bigint nparticles;              // particles made by this fix so far (global)
  double dt_contact;              // stable step of the contact pair on this rank (infinite: none)
  double dt_particles;            // stable step of the particles' SPH on this rank (infinite: none)
  double contact_overlap;         // largest overlap of the contact on this rank, last step
  double contact_energy;          // the contact's potential energy on this rank, last step
  void write_output(int i, const crushable::PointScalars &s, const Eigen::Matrix3d &sigma, double volume);
  void resolve_state_outputs();
  void report_state_outputs() const;
  int nodes_bit, elements_bit, particles_bit, surface_bit;
  bool erodes(int i, const crushable::TetGeometry &g, double vol0) const;
  void accumulate_erosion_strain(int i, double increment);
  void convert_eroded();
  void expose_neighbours();

  void assign_materials(bool at_definition);
  bool unresolved_materials() const;
  void warn_without_contact();
  bool contact_warned = false;
  std::string body_name(int body);
  std::string mesh_body_list();
  void find_body_names();
  void read_material_records(std::string text, int nrecords, std::vector<RestartMaterial> &written);
  void check_restart_materials(const std::vector<RestartMaterial> &written);
  void initialise_states();
  void lumped_masses(bool during_run);
  // the element pass (fix_crushable_tet_elements.cpp)
  void element_loop(bool advance);
  struct ElementPass {
    bool advance = false;    // update the materials (false: set-up, the stored stresses' forces)
    bool erosion = false;
    double dt = 0.0, t_start = 0.0;
    crushable::BulkViscosity viscosity;
  };
  // one element between the named steps of the pass
  struct ElementStep {
    int i = -1;    // the carrier
    int j[4];      // its nodes' atom indices
    std::array<Eigen::Vector3d, 4> X, V;    // their positions and velocities
    crushable::TetGeometry g, gm;          // now and at mid-step
    Eigen::Matrix3d L, sigma_old, sigma;    // velocity gradient; stress before and after the update
    double own_trace = 0.0;    // the element's own tr L (before the nodal average)
    double c = 0.0, q = 0.0;   // wave speed and bulk viscosity pressure
    bool erodes = false;       // becomes a particle at the end of this step
  };
  // elements of a material with vector lanes, waiting for their batch (update_waiting)
  struct WaitingElements {
    const crushable::ElementMaterial *material = nullptr;
    std::vector<ElementStep> steps;    // the first `count` wait (the vector only grows)
    int count = 0;
    std::vector<double *> state;
    std::vector<Eigen::Matrix3d> L;
    std::vector<crushable::PointExtent> extent;
    std::vector<int> index;
    std::vector<crushable::PointResult> result;
  } waiting;
  bool element_kinematics(int i, const ElementPass &pass, ElementStep &e);
  void update_waiting(const ElementPass &pass);
  bool element_response(const ElementPass &pass, ElementStep &e, const crushable::PointResult &r);
  void element_finish(const ElementPass &pass, const ElementStep &e);
  void element_time_step(const ElementPass &pass, const ElementStep &e);
  // the particles' batch (update_particles): entry k is particle ids[k]
  std::vector<char> particle_acts;    // false: a failure was recorded before the update
  std::vector<double> particle_weight;    // the SPH quadrature weight before the update
  std::vector<Eigen::Matrix3d> particle_sigma_old;
  std::vector<double *> particle_state;
  std::vector<crushable::PointExtent> particle_extent;
  std::vector<crushable::PointResult> particle_result;
  std::vector<int> batch_index;    // one body's particles among them
  double particle_density(int i) const;    // the particle's material's current density
  void check_step_limit();
  bool find_nodes(int i, int *j);
  // The nodes' atom indices of each local element, looked up once per reneighbouring: between two,
  // LAMMPS keeps every local and ghost atom at its index (conversions only change masks), and the
  // look-ups (atom->map, Domain::closest_image) took 12% of an element step. Refilled after every
  // neighbour build ((setup_)post_neighbor: exchange, sorting and new ghosts move atoms) and when
  // the local or ghost count has changed (pre_exchange's deletions, commands between runs).
  std::vector<std::array<int, 4>> node_index;    // -1: not known on this rank
  int node_index_nlocal = -1, node_index_nghost = -1;    // -1: to be refilled
  void refresh_node_index();
  bool look_up_nodes(int i, int *j);
  void prefetch_nodes(const std::array<int, 4> &nodes) const;
  bool element_nodes(int i, int *j);    // an element of this fix, with its 4 nodes found
  // A rank that meets a bad element records why and goes on; then every rank stops together with
  // that message (error->one on one rank would leave the others waiting).
  std::string failure;
  std::string non_finite_node(int i, const int *j, const std::array<Eigen::Vector3d, 4> &values,
                              const char *what) const;
  void fail(const std::string &why);
  void stop_if_failed();
};

}    // namespace LAMMPS_NS

#endif
#endif
