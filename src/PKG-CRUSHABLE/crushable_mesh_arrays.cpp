#include "crushable_mesh_arrays.h"

#include "atom.h"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <string>

namespace LAMMPS_NS {
namespace CrushableMesh {

Connectivity find_connectivity(LAMMPS *lmp, bool create)
{
  // node tags are stored in an int array: the build's atom IDs must be int (LAMMPS_SMALLBIG)
  static_assert(sizeof(tagint) == sizeof(int), "crushable stores node tags in i2_ arrays");
  if (create && !lmp->modify->get_fix_by_id(kArraysFixId))
    lmp->input->one(std::string("fix ") + kArraysFixId +
                    " all property/atom i2_crushable_nodes 4 i_crushable_body d_crushable_vol0"
                                  " i2_crushable_faces 4 ghost yes");
  Connectivity c;
  int flag = 0, cols = 0;
  c.nodes = lmp->atom->find_custom("crushable_nodes", flag, cols);
  if (c.nodes >= 0 && (flag != 0 || cols != 4)) c.nodes = -1;
  c.body = lmp->atom->find_custom("crushable_body", flag, cols);
  if (c.body >= 0 && (flag != 0 || cols != 0)) c.body = -1;
  c.volume = lmp->atom->find_custom("crushable_vol0", flag, cols);
  if (c.volume >= 0 && (flag != 1 || cols != 0)) c.volume = -1;
  c.faces = lmp->atom->find_custom("crushable_faces", flag, cols);
  if (c.faces >= 0 && (flag != 0 || cols != 4)) c.faces = -1;
  return c;
}

}    // namespace CrushableMesh
}    // namespace LAMMPS_NS
