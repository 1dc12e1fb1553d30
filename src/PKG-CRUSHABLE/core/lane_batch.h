// ElementMaterial::advance through a vector-lane kernel (johnson_cook_lanes.h, hjc_lanes.h), the
// part every such model shares: the batch in chunks of Points, the columns past the batch's end
// filled with its last member, and the members the kernel leaves (its `scalar` flag) or the model
// keeps off the lanes given to the model's point-by-point update.
#pragma once

#include "element_material.h"

#include <algorithm>

namespace crushable {

// Io: the kernel's structure of arrays (with a `scalar` column). load(io, k, state, L) fills column
// k; run(io) runs the kernel; off_lanes(state) is true for a point the lanes must not take;
// store(io, k, state, result) writes column k's end-of-step state and result; update(p) is the
// point-by-point update of batch entry p.
template <int Points, class Io, class Load, class Run, class OffLanes, class Store, class Update>
void advance_on_lanes(const PointBatch &b, Load load, Run run, OffLanes off_lanes, Store store, Update update)
{
  Io io;
  int member[Points];
  for (int first = 0; first < b.size; first += Points) {
    const int n = std::min(Points, b.size - first);
    for (int k = 0; k < Points; ++k) {
      member[k] = b.index[first + std::min(k, n - 1)];
      load(io, k, b.state[member[k]], b.L[member[k]]);
    }
    run(io);
    for (int k = 0; k < n; ++k) {
      const int p = member[k];
      if (io.scalar[k] != 0.0 || off_lanes(b.state[p]))
        b.result[p] = update(p);
      else
        store(io, k, b.state[p], b.result[p]);
    }
  }
}

}    // namespace crushable
