// One material point of any crushable material model, behind one interface: what the
// material-point driver (and later the element styles) need without knowing the model.
#pragma once

#include "tensor.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace crushable {

struct PointResult {
  Mat3 sigma = Mat3::Zero();
  double sound_speed = 0.0;
  double plastic_work = 0.0;       // J/m^3 over the step
  double damage_heat = 0.0;
  double fracture_energy = 0.0;
  double compaction_work = 0.0;
  double stored_energy = 0.0;      // J/m^3 at the end of the step
  // sqrt(2/3 D':D') of the step's L, which the update takes anyway: the erosion strain's rate
  // (equivalent_strain_increment took it again, 2-3% of an element-step; CHANGELOG.md)
  double equivalent_rate = 0.0;
  double crack_work = 0.0;         // J/m^3 over the step: opening cracks (part of damage_heat + fracture_energy)
  bool reliable = true;
  const char *failure = "";        // when not reliable: why, in words a user can act on
};

class MaterialPoint {
 public:
  virtual ~MaterialPoint() = default;
  virtual std::string model() const = 0;
  // one explicit step: velocity gradient L over [t, t + dt]
  virtual PointResult update(const Mat3 &L, double dt, double t) = 0;
  // named scalar state (porosity, damage, temperature, ...) for output
  virtual std::vector<std::pair<std::string, double>> scalars() const = 0;
  virtual std::unique_ptr<MaterialPoint> clone() const = 0;
};

// Reads a material file (any known model) and returns a point in its initial state at
// temperature theta0 (K), standing for a body of size `length` (m; the crack-band width of softening
// laws: 0, a point without size, softens at once). Throws InputError for a bad file.
std::unique_ptr<MaterialPoint> load_material_point(const std::string &file, double theta0, double length = 0.0);

}    // namespace crushable
