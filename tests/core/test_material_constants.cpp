// MaterialConstants: a material file's model, values and options, written and read back, and the
// differences between two of them (what fix crushable/tet checks after read_restart).
#include "core/material_constants.h"

#include "core/concrete_parameters.h"
#include "core/input_error.h"
#include "core/metal_parameters.h"
#include "core/parameter_file.h"

#include <gtest/gtest.h>

using namespace crushable;

namespace {
MaterialConstants read(const std::string &name)
{
  return material_constants(read_parameter_file(std::string(CRUSHABLE_POTENTIALS) + "/" + name,
                                                {concrete_schema(), johnson_cook_schema()}));
}
}    // namespace

TEST(MaterialConstants, RoundTripsThroughItsText)
{
  const MaterialConstants c = read("SAC7_crack_band.crushable");
  EXPECT_EQ(c.model, "clayton_concrete");
  const MaterialConstants back = MaterialConstants::parse(c.serialise());
  EXPECT_EQ(back.serialise(), c.serialise());
  EXPECT_TRUE(constant_changes(c, back).empty());
  // the values are written to the digits that read back exactly, and no more
  bool found = false;
  for (const auto &e : c.entries)
    if (e.name == "A") {
      EXPECT_EQ(e.value, "0.79");
      found = true;
    }
  EXPECT_TRUE(found);
}

TEST(MaterialConstants, ChangesNameTheParameterAndBothValues)
{
  const MaterialConstants paper = read("SAC7.crushable"), crack_band = read("SAC7_crack_band.crushable");
  const auto changes = constant_changes(paper, crack_band);
  bool damage = false, fracture_energy = false;
  for (const auto &c : changes) {
    if (c.name == "damage") {
      EXPECT_EQ(c.before, "paper");
      EXPECT_EQ(c.now, "crack_band");
      damage = true;
    }
    if (c.name == "G_F") {
      EXPECT_TRUE(c.before.empty());    // only the crack-band file has it
      EXPECT_FALSE(c.now.empty());
      fracture_energy = true;
    }
  }
  EXPECT_TRUE(damage);
  EXPECT_TRUE(fracture_energy);
  const auto model = constant_changes(paper, read("steel_4340.crushable"));
  ASSERT_FALSE(model.empty());
  EXPECT_EQ(model[0].name, "model");
  EXPECT_EQ(model[0].before, "clayton_concrete");
  EXPECT_EQ(model[0].now, "johnson_cook_metal");
}

TEST(MaterialConstants, MalformedTextIsRefused)
{
  EXPECT_THROW(MaterialConstants::parse(""), InputError);
  EXPECT_THROW(MaterialConstants::parse("clayton_concrete\nA"), InputError);
}
