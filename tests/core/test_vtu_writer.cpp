// The ParaView writer: a two-tetrahedron mesh written as ASCII (counts and values as text) and as
// appended zlib-compressed binary (every array decoded back from its offset, its block header and
// its blocks), and field-size checking. tests/tools/check_vtu.py reads the LAMMPS runs' files with VTK's own reader.
#include "core/input_error.h"
#include "core/vtu_writer.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

namespace {

crushable::VtuMesh two_tets()
{
  crushable::VtuMesh m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.point_fields.push_back({"velocity", 3, {0.5, -1.0 / 3.0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 1e-300}});
  m.cell_fields.push_back({"damage", 1, {0.25, 1.0}});
  return m;
}

std::string slurp(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The appended arrays of a binary file: name -> uncompressed bytes (found from each DataArray's
// offset; header: number of blocks, block size, partial last block size or 0, compressed sizes).
std::map<std::string, std::string> appended_arrays(const std::string &t)
{
  const auto data = t.find("<AppendedData encoding=\"raw\">\n_") + std::strlen("<AppendedData encoding=\"raw\">\n_");
  std::map<std::string, std::string> arrays;
  for (auto at = t.find("<DataArray"); at < data; at = t.find("<DataArray", at + 1)) {
    const auto name_at = t.find("Name=\"", at) + 6;
    const std::string name = t.substr(name_at, t.find('"', name_at) - name_at);
    const auto offset_at = t.find("offset=\"", at) + 8;
    const std::size_t offset = std::stoul(t.substr(offset_at, t.find('"', offset_at) - offset_at));
    const char *at_header = t.data() + data + offset;
    std::uint64_t head[3];
    std::memcpy(head, at_header, sizeof head);
    std::vector<std::uint64_t> sizes(head[0]);
    std::memcpy(sizes.data(), at_header + sizeof head, head[0] * sizeof(std::uint64_t));
    const char *block = at_header + sizeof head + head[0] * sizeof(std::uint64_t);
    std::string bytes;
    for (std::uint64_t b = 0; b < head[0]; ++b) {
      uLongf size = (b + 1 == head[0] && head[2] != 0) ? head[2] : head[1];
      std::string out(size, '\0');
      EXPECT_EQ(uncompress(reinterpret_cast<Bytef *>(out.data()), &size, reinterpret_cast<const Bytef *>(block),
                           sizes[b]), Z_OK);
      bytes += out.substr(0, size);
      block += sizes[b];
    }
    arrays[name] = bytes;
  }
  return arrays;
}

template <typename T> std::vector<T> decode(const std::string &bytes)
{
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), bytes.size());
  return v;
}

}    // namespace

TEST(VtuWriter, WritesCountsAndFieldsAsText)
{
  crushable::write_vtu("two_tets.vtu", two_tets(), crushable::VtuEncoding::ascii);
  const std::string t = slurp("two_tets.vtu");
  EXPECT_NE(t.find("NumberOfPoints=\"5\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(t.find("1 2 3 4\n"), std::string::npos);
  EXPECT_NE(t.find("<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n4\n8\n"), std::string::npos);
  EXPECT_NE(t.find("Name=\"damage\" NumberOfComponents=\"1\" format=\"ascii\">\n0.25\n1\n"), std::string::npos);
  EXPECT_EQ(t.find("AppendedData"), std::string::npos);
}

TEST(VtuWriter, CompressedArraysDecodeToTheValuesExactly)
{
  const crushable::VtuMesh m = two_tets();
  crushable::write_vtu("two_tets_binary.vtu", m);    // binary is the default
  const std::string t = slurp("two_tets_binary.vtu");
  EXPECT_NE(t.find("version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
                   "compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  EXPECT_NE(t.find("</AppendedData>\n</VTKFile>\n"), std::string::npos);
  const auto arrays = appended_arrays(t);
  ASSERT_EQ(arrays.size(), 6u);
  EXPECT_EQ(decode<double>(arrays.at("coordinates")), m.points);
  EXPECT_EQ(decode<std::int64_t>(arrays.at("connectivity")), (std::vector<std::int64_t>{0, 1, 2, 3, 1, 2, 3, 4}));
  EXPECT_EQ(decode<std::int64_t>(arrays.at("offsets")), (std::vector<std::int64_t>{4, 8}));
  EXPECT_EQ(decode<std::uint8_t>(arrays.at("types")), (std::vector<std::uint8_t>{10, 10}));
  EXPECT_EQ(decode<double>(arrays.at("velocity")), m.point_fields[0].values);    // bit for bit
  EXPECT_EQ(decode<double>(arrays.at("damage")), m.cell_fields[0].values);
}

TEST(VtuWriter, ArraysLongerThanABlockDecode)
{
  // 5000 points: 120 kB of coordinates, four blocks of 32 kB, the last one partial
  crushable::VtuMesh m;
  for (int k = 0; k < 15000; ++k) m.points.push_back(std::sin(0.001 * k));
  crushable::write_vtu("many_points.vtu", m);
  EXPECT_EQ(decode<double>(appended_arrays(slurp("many_points.vtu")).at("coordinates")), m.points);
}

TEST(VtuWriter, AFieldOfTheWrongSizeIsRefused)
{
  crushable::VtuMesh m = two_tets();
  m.cell_fields.push_back({"bad", 1, {1.0}});
  EXPECT_THROW(crushable::write_vtu("two_tets.vtu", m), crushable::InputError);
  EXPECT_THROW(crushable::write_vtu("two_tets.vtu", m, crushable::VtuEncoding::ascii), crushable::InputError);
}
