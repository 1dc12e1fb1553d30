// ParaView-readable output of a tetrahedral mesh: VTK XML unstructured grid (.vtu), binary
// (zlib-compressed arrays appended raw, as ParaView's own writers store them) or ASCII, with
// point vectors (node velocities) and cell fields (element state), and the .pvd collection that
// lists the time steps for ParaView's time slider.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace crushable {

struct VtuField {
  std::string name;
  int components = 1;           // 1 scalar, 3 vector, 9 tensor
  std::vector<double> values;   // components x (number of points or cells)
};

struct VtuMesh {
  std::vector<double> points;                 // 3 per point
  std::vector<std::array<long, 4>> tets;      // point indices
  std::vector<VtuField> point_fields;
  std::vector<VtuField> cell_fields;
};

// binary: the exact doubles, zlib-compressed; ascii: 9 significant digits, readable by eye
enum class VtuEncoding { binary, ascii };

// Writes the mesh; throws InputError if the file cannot be written or a field has the wrong size.
void write_vtu(const std::string &path, const VtuMesh &mesh, VtuEncoding encoding = VtuEncoding::binary);

// Writes a .pvd collection of (time, file) entries.
void write_pvd(const std::string &path, const std::vector<std::pair<double, std::string>> &frames);

}    // namespace crushable
