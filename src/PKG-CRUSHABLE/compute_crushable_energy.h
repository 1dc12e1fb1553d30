/* -*- c++ -*- ----------------------------------------------------------
   crushable: compute crushable/energy, the global energy balance of the crushable bodies.
------------------------------------------------------------------------- */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crushable/energy,ComputeCrushableEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRUSHABLE_ENERGY_H
#define LMP_COMPUTE_CRUSHABLE_ENERGY_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeCrushableEnergy : public Compute {
 public:
  ComputeCrushableEnergy(class LAMMPS *, int, char **);
  ~ComputeCrushableEnergy() override;
  void init() override;
  void compute_vector() override;

 private:
  std::string fix_id;
  class Fix *elements;
  bool have_reference;
  double reference;             // total energy at the first evaluation
  double reference_external;    // work of other fixes at the first evaluation
};

}    // namespace LAMMPS_NS

#endif
#endif
