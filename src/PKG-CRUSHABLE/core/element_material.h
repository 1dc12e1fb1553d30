// A material model as the element styles see it: a fixed-size state vector per integration point
// (so that LAMMPS can store it on atoms, migrate it between ranks and write it to restart files)
// and an update on that vector. One object per material file; the state lives elsewhere.
#pragma once

#include "crack_planes.h"
#include "material_constants.h"
#include "material_point.h"
#include "point_extent.h"
#include "state_layout.h"
#include "tensor.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace crushable {

// Per-point quantities every model reports (0 where a model has no such quantity).
struct PointScalars {
  double pressure = 0.0;          // Pa, positive in compression
  double damage = 0.0;            // D
  double porosity = 0.0;          // phi (concrete)
  double temperature = 0.0;       // K
  double plastic_strain = 0.0;    // cumulative effective plastic strain
  double density = 0.0;           // current mass density
  double fragment_size = 0.0;     // b of eq. (32); 0 while not fragmenting (concrete)
  double fragmentation_rate = 0.0;     // eps_dot of eq. (32): mean sqrt(D:D) while D > D_T (1/s)
  double fragmentation_start = -1.0;   // t_F, when D first exceeded D_T (s); < 0: not yet
  double failed = 0.0;            // 1 once failed
  double crack_damage = 0.0;      // the largest damage d_i of the point's oriented cracks (concrete,
                                  // cracks oriented); past 0.95 a crack is through the point: it has
                                  // not failed, but no longer holds its neighbours together
};

// PointResult::failure of an update whose velocity gradient was not finite, for every model
inline constexpr const char *kNonFiniteVelocityGradient = "the velocity gradient is not finite (a NaN velocity or position)";

// A batch of points of one material, advanced together over [t, t + dt] (ElementMaterial::advance):
// member k of the batch is entry index[k] of the arrays state, L, extent and result, so that a pass
// can hand over the members of one material among its points without copying them.
struct PointBatch {
  int size = 0;
  const int *index = nullptr;              // the members' entries in the arrays below
  double *const *state = nullptr;          // each point's packed state, updated in place
  const Mat3 *L = nullptr;                 // each point's velocity gradient over the step
  const PointExtent *extent = nullptr;     // each point's size (the crack band of softening laws)
  double dt = 0.0;
  double t = 0.0;                          // the step's start
  PointResult *result = nullptr;           // out: each point's stress, energies, rate, wave speed, failure
};

class ElementMaterial {
 public:
  virtual ~ElementMaterial() = default;
  virtual std::string model() const = 0;
  virtual double reference_density() const = 0;
  virtual int state_size() const = 0;
  // The named internal state variables in the packed state, in order (state_layout.h).
  virtual StateLayout state_layout() const = 0;
  // The undeformed, unstressed state at temperature theta0 (K).
  virtual void init_state(double *state, double theta0) const = 0;
  // One explicit step under L over [t, t + dt], state in place; `extent` is the size of the body the
  // point stands for (the crack-band width of softening laws).
  virtual PointResult update(double *state, const Mat3 &L, double dt, double t, const PointExtent &extent) const = 0;
  // The same step for a batch of points (the particles' update calls it, one batch per body, and
  // the element pass for models of batch_width() > 1); by default point by point through update.
  // A model that vectorises it across the batch must give update's results to round-off.
  virtual void advance(const PointBatch &b) const
  {
    for (int k = 0; k < b.size; ++k) {
      const int p = b.index[k];
      b.result[p] = update(b.state[p], b.L[p], b.dt, b.t, b.extent[p]);
    }
  }
  // How many points advance takes at once on vector lanes; 1: none (the element pass then updates
  // each element as it comes, the fastest for such a model).
  virtual int batch_width() const { return 1; }
  // Cauchy stress stored in the state (the result of the last update).
  virtual Mat3 stress(const double *state) const = 0;
  virtual PointScalars scalars(const double *state) const = 0;
  // The cracks that run through the point (cracks oriented of concrete); none for other models.
  virtual ThroughCracks through_cracks(const double *) const { return {}; }
  // Longitudinal wave speed of the stored state, for the time step before any update.
  virtual double sound_speed(const double *state) const = 0;
  // Heat conduction (last term of eq. 13): conductivity (W/(m K), 0 where the model has none),
  // specific heat, and the temperature change that conduction brings.
  virtual double conductivity() const = 0;
  virtual double specific_heat() const = 0;
  virtual void add_temperature(double *state, double dtheta) const = 0;

  // The model's name and every constant of the file it was read from (restart checks).
  const MaterialConstants &constants() const { return constants_; }
  void set_constants(MaterialConstants c) { constants_ = std::move(c); }

 private:
  MaterialConstants constants_;
};

// Reads a material file of any known model (InputError on a bad file).
std::unique_ptr<ElementMaterial> load_element_material(const std::string &file);

}    // namespace crushable
