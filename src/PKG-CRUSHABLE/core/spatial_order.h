// Order of points along a Morton (Z-order) curve: points close in space come close in the order.
// crushable/read_mesh creates its atoms in this order, nodes and element carriers interleaved, so
// that an element's nodes lie near it in LAMMPS's per-atom arrays (the gather of node positions
// and the scatter of forces were the element loop's cache misses).
#pragma once

#include <cstddef>
#include <vector>

namespace crushable {

// Indices 0..n-1 of the n points xyz (x0 y0 z0 x1 ...) sorted by their Morton key on a 2^21 grid
// over the bounding box [lo, hi]; ties keep their input order.
std::vector<std::size_t> morton_order(const std::vector<double> &xyz, const double lo[3], const double hi[3]);

}    // namespace crushable
