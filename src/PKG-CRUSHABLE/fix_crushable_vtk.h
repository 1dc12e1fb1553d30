/* -*- c++ -*- ----------------------------------------------------------
   crushable: fix crushable/vtk, ParaView output of the tetrahedral mesh and its element fields.
------------------------------------------------------------------------- */
#ifdef FIX_CLASS
// clang-format off
FixStyle(crushable/vtk,FixCrushableVtk);
// clang-format on
#else

#ifndef LMP_FIX_CRUSHABLE_VTK_H
#define LMP_FIX_CRUSHABLE_VTK_H

#include "fix.h"

#include "core/output_schedule.h"
#include "core/vtu_writer.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixCrushableVtk : public Fix {
 public:
  FixCrushableVtk(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;

 private:
  std::string prefix, tet_id;
  class Fix *tet;                       // fix crushable/tet: its per-atom array
  class CrushableElements *tet_state;    // the same fix: the names of its output/state columns
  int nodes_index;
  bigint last_written;
  crushable::OutputSchedule schedule;    // frames every N steps or every T of simulated time
  bool final_frame = true;               // a frame at the end of each run
  crushable::VtuEncoding encoding = crushable::VtuEncoding::binary;
  double simulated_time() const;
  bool node_in_group(tagint tag) const;
  std::vector<std::pair<double, std::string>> frames;
  void write_frame();
};

}    // namespace LAMMPS_NS

#endif
#endif
