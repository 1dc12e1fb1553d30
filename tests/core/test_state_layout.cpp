// The named internal state of every registered model (core/state_layout.h): each layout tiles its
// packed state exactly, names are unique, pack and unpack are inverse, and the slot a name addresses
// holds what the model reports under that name.
#include "core/element_material.h"
#include "core/material_registry.h"
#include "core/state_layout.h"

#include "gtest/gtest.h"

#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <set>
#include <string>
#include <vector>

namespace {

using crushable::Mat3;

// one material file of each registered model
const char *const kFiles[] = {"SAC7_oriented_cracks_friction.crushable", "tungsten_alloy.crushable", "SAC7_hjc.crushable"};

std::unique_ptr<crushable::ElementMaterial> load(const char *file)
{
  return crushable::load_element_material(std::string(CRUSHABLE_POTENTIALS "/") + file);
}

TEST(StateLayout, EveryModelHasOneFile)
{
  std::set<std::string> models;
  for (const char *f : kFiles) models.insert(load(f)->model());
  EXPECT_EQ(models.size(), crushable::registered_models().size());
}

TEST(StateLayout, TilesThePackedStateWithUniqueNames)
{
  for (const char *f : kFiles) {
    const auto mat = load(f);
    const crushable::StateLayout layout = mat->state_layout();
    std::set<std::string> names;
    int next = 0;
    for (const auto &v : layout) {
      EXPECT_EQ(v.offset, next) << f << " " << v.name;
      EXPECT_GE(v.size, 1) << f << " " << v.name;
      EXPECT_FALSE(v.meaning.empty()) << f << " " << v.name;
      EXPECT_TRUE(names.insert(v.name).second) << f << ": " << v.name << " twice";
      next += v.size;
    }
    EXPECT_EQ(next, mat->state_size()) << f;
  }
}

struct Sample {
  Mat3 m = Mat3::Zero();
  double x = 0.0;
  bool flag = false;
  crushable::Vec3 n = crushable::Vec3::Zero();
  std::array<double, 3> a{};
};
constexpr auto kSample = crushable::state_codec<Sample>(
    crushable::state_field("m", "a tensor", [](auto &s) -> auto & { return s.m; }),
    crushable::state_field("x", "a scalar", [](auto &s) -> auto & { return s.x; }),
    crushable::state_field("flag", "a flag", [](auto &s) -> auto & { return s.flag; }),
    crushable::state_field("n", "a vector", [](auto &s) -> auto & { return s.n; }),
    crushable::state_field("a", "an array", [](auto &s) -> auto & { return s.a; }));
static_assert(kSample.size() == 17 && kSample.offset("x") == 9 && kSample.offset("a") == 14 && kSample.offset("z") == -1,
              "offsets are known at compile time");

// pack(unpack(v)) == v for any v whose flags are 0 or 1: nothing is dropped or moved; tensors column-major
TEST(StateLayout, PackingIsInverseToUnpacking)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<double> v(kSample.size()), w(kSample.size());
  for (double &x : v) x = u(gen);
  v[kSample.offset("flag")] = 1.0;
  const Sample s = kSample.unpack(v.data());
  EXPECT_EQ(s.m(1, 0), v[1]);
  EXPECT_EQ(s.m(0, 1), v[3]);
  EXPECT_EQ(s.x, v[9]);
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.n[2], v[13]);
  EXPECT_EQ(s.a[0], v[14]);
  kSample.pack(s, w.data());
  EXPECT_EQ(v, w);
  const crushable::StateLayout layout = kSample.layout();
  ASSERT_EQ(layout.size(), 5u);
  EXPECT_EQ(layout[3].name, "n");
  EXPECT_EQ(layout[3].offset, 11);
  EXPECT_EQ(layout[3].size, 3);
  EXPECT_EQ(crushable::state_offset(layout, "n[3]"), 13);
}

// The slot a name addresses holds what the model reports: a point loaded in tension and shear until
// it damages, then its damage, temperature, plastic strain, pressure and flag read by name
TEST(StateLayout, NamedSlotsHoldWhatTheModelReports)
{
  for (const char *f : kFiles) {
    const auto mat = load(f);
    const crushable::StateLayout layout = mat->state_layout();
    std::vector<double> v(mat->state_size());
    mat->init_state(v.data(), 300.0);
    Mat3 L = Mat3::Zero();
    L(0, 0) = 1000.0;    // uniaxial strain extension at 1000 /s
    L(1, 0) = 3000.0;    // with shear, to 0.04 and 0.12: past yield of all three
    for (int step = 0; step < 400; ++step) ASSERT_TRUE(mat->update(v.data(), L, 1e-7, step * 1e-7, {}).reliable) << f;
    const crushable::PointScalars s = mat->scalars(v.data());
    EXPECT_EQ(v[crushable::state_offset(layout, "damage")], s.damage) << f;
    EXPECT_EQ(v[crushable::state_offset(layout, "temperature")], s.temperature) << f;
    EXPECT_EQ(v[crushable::state_offset(layout, "plastic_strain")], s.plastic_strain) << f;
    EXPECT_EQ(v[crushable::state_offset(layout, "pressure")], s.pressure) << f;
    EXPECT_EQ(v[crushable::state_offset(layout, "failed")], s.failed) << f;
    EXPECT_GT(s.damage, 0.0) << f << ": the history should damage the point";
  }
}

// Each model's doc page has a section "Internal state variables of `MODEL`" whose table lists the
// variables in packing order with their sizes (a user's names for output/state).
TEST(StateLayout, DocPagesListEveryModelsState)
{
  const char *const pages[] = {"concrete.md", "metals.md", "hjc_concrete.md"};
  std::string docs;
  for (const char *page : pages) {
    std::ifstream in(std::string(CRUSHABLE_DOC "/") + page);
    ASSERT_TRUE(in) << page;
    std::stringstream text;
    text << in.rdbuf();
    docs += text.str() + "\n";
  }
  for (const char *f : kFiles) {
    const auto mat = load(f);
    const std::string heading = "## Internal state variables of `" + mat->model() + "`";
    const std::size_t at = docs.find(heading);
    ASSERT_NE(at, std::string::npos) << "no section '" << heading << "' in doc/{concrete,metals,hjc_concrete}.md";
    std::istringstream section(docs.substr(at + heading.size()));
    const std::regex row(R"(^\| `([a-z_0-9]+)` \| ([0-9]+) \|.*)");
    crushable::StateLayout listed;
    std::string line;
    while (std::getline(section, line) && line.rfind("## ", 0) != 0) {
      std::smatch m;
      if (std::regex_match(line, m, row)) listed.push_back({m[1], "", 0, std::stoi(m[2])});
    }
    const crushable::StateLayout layout = mat->state_layout();
    ASSERT_EQ(listed.size(), layout.size()) << mat->model();
    for (std::size_t k = 0; k < layout.size(); ++k) {
      EXPECT_EQ(listed[k].name, layout[k].name) << mat->model() << " row " << k + 1;
      EXPECT_EQ(listed[k].size, layout[k].size) << mat->model() << " " << layout[k].name;
    }
  }
}

TEST(StateLayout, NamesAddressVariablesAndComponents)
{
  const crushable::StateLayout layout = {{"a", "", 0, 1}, {"v", "", 1, 3}, {"b", "", 4, 1}};
  EXPECT_EQ(crushable::state_offset(layout, "a"), 0);
  EXPECT_EQ(crushable::state_offset(layout, "a[1]"), 0);
  EXPECT_EQ(crushable::state_offset(layout, "v[1]"), 1);
  EXPECT_EQ(crushable::state_offset(layout, "v[3]"), 3);
  EXPECT_EQ(crushable::state_offset(layout, "b"), 4);
  EXPECT_EQ(crushable::state_offset(layout, "v"), -1);       // which component?
  EXPECT_EQ(crushable::state_offset(layout, "v[4]"), -1);
  EXPECT_EQ(crushable::state_offset(layout, "v[0]"), -1);
  EXPECT_EQ(crushable::state_offset(layout, "v[x]"), -1);
  EXPECT_EQ(crushable::state_offset(layout, "v[2"), -1);
  EXPECT_EQ(crushable::state_offset(layout, "c"), -1);
  EXPECT_EQ(crushable::state_offset(layout, "v[]"), -1);
}

}    // namespace
