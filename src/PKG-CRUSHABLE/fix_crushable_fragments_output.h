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

#include "core/output_schedule.h"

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
  void post_run() override;

 private:
  std::string fix_id, file;
  class CrushableElements *elements;    // fix crushable/tet
  crushable::OutputSchedule schedule;    // snapshots every N steps or every T of simulated time
  bool final_snapshot = true;            // a snapshot at the end of each run
  bigint last_snapshot = -1;             // step of the last snapshot written
  FILE *fp;
  bigint events_done;    // conversion events up to this step are written
  double simulated_time() const;
  void write(bool snapshot);
  void add_record(std::vector<double> &buf, int i, int kind);
};

}    // namespace LAMMPS_NS

#endif
#endif
