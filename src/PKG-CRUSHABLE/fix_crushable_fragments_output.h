/* -*- c++ -*- ----------------------------------------------------------
   crushable: fix crushable/fragments/output, fragment records written to a CSV file as the run goes
   (doc/fix_crushable_fragments_output.rst).
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(crushable/fragments/output,FixCrushableFragmentsOutput);
// clang-format on
#else

#ifndef LMP_FIX_CRUSHABLE_FRAGMENTS_OUTPUT_H
#define LMP_FIX_CRUSHABLE_FRAGMENTS_OUTPUT_H

#include "fix.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCrushableFragmentsOutput : public Fix {
 public:
  FixCrushableFragmentsOutput(class LAMMPS *, int, char **);
  ~FixCrushableFragmentsOutput() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;

 private:
  std::string fix_id, file;
  class FixCrushableTet *elements;
  int snapshot_every;
  FILE *fp;
  bigint events_done;    // conversion events up to this step are written
  void write(bool snapshot);
  void add_record(std::vector<double> &buf, int i, int kind);
};

}    // namespace LAMMPS_NS

#endif
#endif
