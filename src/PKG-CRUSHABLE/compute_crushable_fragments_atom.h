/* -*- c++ -*- ----------------------------------------------------------
   crushable: compute crushable/fragments/atom, the fragments of each particle by the energetic
   theory (paper Sec. 3.1, eq. 32, reading notes N4, N11 of doc/paper_notes.md;
   doc/compute_crushable_fragments_atom.rst).
------------------------------------------------------------------------- */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(crushable/fragments/atom,ComputeCrushableFragmentsAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_CRUSHABLE_FRAGMENTS_ATOM_H
#define LMP_COMPUTE_CRUSHABLE_FRAGMENTS_ATOM_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeCrushableFragmentsAtom : public Compute {
 public:
  ComputeCrushableFragmentsAtom(class LAMMPS *, int, char **);
  ~ComputeCrushableFragmentsAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  std::string fix_id;
  class CrushableElements *elements;    // fix crushable/tet
  int nmax;
  double **values;
};

}    // namespace LAMMPS_NS

#endif
#endif
