#include "vtu_writer.h"

#include "input_error.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <type_traits>

#include <zlib.h>

namespace crushable {
namespace {

void check_size(const VtuField &f, std::size_t count, const char *where)
{
  if (f.values.size() != count * static_cast<std::size_t>(f.components))
    throw InputError(std::string("vtu: ") + where + " field " + f.name + " has " + std::to_string(f.values.size()) +
                     " values, expected " + std::to_string(count * f.components));
}

const char *byte_order()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1 ? "LittleEndian" : "BigEndian";
}

// The arrays of one file, written either inline as text or in the appended block as ParaView's own
// writers store them: each array zlib-compressed in blocks of kBlock bytes, after a UInt64 header
// (number of blocks, block size, size of a partial last block or 0, the compressed size of each).
constexpr std::size_t kBlock = 1 << 15;

class ArrayWriter {
 public:
  ArrayWriter(std::ofstream &out, VtuEncoding encoding) : out_(out), encoding_(encoding) {}

  // components 0: a cell array (connectivity, offsets, types), written `per_line` values a line
  template <typename T>
  void array(const char *type, const std::string &name, int components, const std::vector<T> &values,
             int per_line = 0)
  {
    out_ << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (components > 0) out_ << " NumberOfComponents=\"" << components << "\"";
    if (per_line == 0) per_line = components > 0 ? components : 1;
    if (encoding_ == VtuEncoding::binary) {
      out_ << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
      compress(reinterpret_cast<const unsigned char *>(values.data()), values.size() * sizeof(T));
      return;
    }
    out_ << " format=\"ascii\">\n";
    char buf[32];
    for (std::size_t k = 0; k < values.size(); ++k) {
      if constexpr (std::is_floating_point_v<T>) std::snprintf(buf, sizeof buf, "%.9g", values[k]);
      else std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(values[k]));
      out_ << buf << ((k + 1) % per_line == 0 ? '\n' : ' ');
    }
    out_ << "</DataArray>\n";
  }

  // after </UnstructuredGrid>: the raw bytes of every appended array
  void finish()
  {
    if (encoding_ != VtuEncoding::binary) return;
    out_ << "<AppendedData encoding=\"raw\">\n_";
    out_.write(appended_.data(), static_cast<std::streamsize>(appended_.size()));
    out_ << "\n</AppendedData>\n";
  }

 private:
  void compress(const unsigned char *data, std::size_t bytes)
  {
    const std::size_t nblocks = (bytes + kBlock - 1) / kBlock;
    std::vector<std::uint64_t> header = {nblocks, kBlock, bytes % kBlock};
    std::vector<unsigned char> blocks;
    for (std::size_t b = 0; b < nblocks; ++b) {
      const std::size_t size = std::min(kBlock, bytes - b * kBlock);
      uLongf packed = compressBound(size);
      const std::size_t at = blocks.size();
      blocks.resize(at + packed);
      if (compress2(blocks.data() + at, &packed, data + b * kBlock, size, Z_DEFAULT_COMPRESSION) != Z_OK)
        throw InputError("vtu: zlib could not compress an array");
      blocks.resize(at + packed);
      header.push_back(packed);
    }
    append(header.data(), header.size() * sizeof(std::uint64_t));
    append(blocks.data(), blocks.size());
  }

  void append(const void *data, std::size_t bytes)
  {
    const auto *p = static_cast<const char *>(data);
    appended_.insert(appended_.end(), p, p + bytes);
  }
  std::ofstream &out_;
  VtuEncoding encoding_;
  std::vector<char> appended_;
};

}    // namespace

void write_vtu(const std::string &path, const VtuMesh &mesh, VtuEncoding encoding)
{
  const std::size_t npoints = mesh.points.size() / 3, ncells = mesh.tets.size();
  check_size({"coordinates", 3, mesh.points}, npoints, "point");
  for (const auto &f : mesh.point_fields) check_size(f, npoints, "point");
  for (const auto &f : mesh.cell_fields) check_size(f, ncells, "cell");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("cannot write " + path);
  const bool binary = encoding == VtuEncoding::binary;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"" << (binary ? "1.0" : "0.1") << "\" byte_order=\""
      << byte_order() << "\"" << (binary ? " header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"" : "")
      << ">\n"
      << "<UnstructuredGrid>\n"
      << "<Piece NumberOfPoints=\"" << npoints << "\" NumberOfCells=\"" << ncells << "\">\n";
  ArrayWriter arrays(out, encoding);
  out << "<Points>\n";
  arrays.array("Float64", "coordinates", 3, mesh.points);
  out << "</Points>\n<Cells>\n";
  std::vector<std::int64_t> connectivity, offsets(ncells);
  connectivity.reserve(4 * ncells);
  for (const auto &t : mesh.tets) connectivity.insert(connectivity.end(), t.begin(), t.end());
  for (std::size_t c = 0; c < ncells; ++c) offsets[c] = static_cast<std::int64_t>(4 * (c + 1));
  arrays.array("Int64", "connectivity", 0, connectivity, 4);
  arrays.array("Int64", "offsets", 0, offsets);
  arrays.array("UInt8", "types", 0, std::vector<std::uint8_t>(ncells, 10));    // VTK_TETRA
  out << "</Cells>\n<PointData>\n";
  for (const auto &f : mesh.point_fields) arrays.array("Float64", f.name, f.components, f.values);
  out << "</PointData>\n<CellData>\n";
  for (const auto &f : mesh.cell_fields) arrays.array("Float64", f.name, f.components, f.values);
  out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n";
  arrays.finish();
  out << "</VTKFile>\n";
  if (!out) throw InputError("error while writing " + path);
}

void write_pvd(const std::string &path, const std::vector<std::pair<double, std::string>> &frames)
{
  std::ofstream out(path);
  if (!out) throw InputError("cannot write " + path);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  char buf[32];
  for (const auto &[t, file] : frames) {
    std::snprintf(buf, sizeof buf, "%.9g", t);
    out << "<DataSet timestep=\"" << buf << "\" part=\"0\" file=\"" << file << "\"/>\n";
  }
  out << "</Collection>\n</VTKFile>\n";
}

}    // namespace crushable
