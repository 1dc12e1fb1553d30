#include "material_constants.h"

#include "input_error.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace crushable {

namespace {
// The shortest of 15 to 17 digits that reads back as v (17 round-trip every double; fewer keep
// messages readable: 0.79, not 0.79000000000000004).
std::string exact(double v)
{
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}
}    // namespace

MaterialConstants material_constants(const ParameterSet &set)
{
  MaterialConstants c;
  c.model = set.model;
  for (const auto &[name, value] : set.values()) c.entries.push_back({name, exact(value)});
  for (const auto &[name, choice] : set.options()) c.entries.push_back({name, choice});
  std::sort(c.entries.begin(), c.entries.end(), [](const auto &a, const auto &b) { return a.name < b.name; });
  return c;
}

std::string MaterialConstants::serialise() const
{
  std::string text = model + "\n";
  for (const auto &e : entries) text += e.name + " " + e.value + "\n";
  return text;
}

MaterialConstants MaterialConstants::parse(const std::string &text)
{
  std::istringstream in(text);
  MaterialConstants c;
  if (!std::getline(in, c.model) || c.model.empty()) throw InputError("material record without a model name");
  for (std::string line; std::getline(in, line);) {
    const auto space = line.find(' ');
    if (space == std::string::npos || space == 0)
      throw InputError("material record of " + c.model + ": malformed line '" + line + "'");
    c.entries.push_back({line.substr(0, space), line.substr(space + 1)});
  }
  return c;
}

std::vector<ConstantChange> constant_changes(const MaterialConstants &before, const MaterialConstants &now)
{
  std::vector<ConstantChange> changes;
  if (before.model != now.model) changes.push_back({"model", before.model, now.model});
  std::map<std::string, std::pair<std::string, std::string>> both;
  for (const auto &e : before.entries) both[e.name].first = e.value;
  for (const auto &e : now.entries) both[e.name].second = e.value;
  for (const auto &[name, values] : both)
    if (values.first != values.second) changes.push_back({name, values.first, values.second});
  return changes;
}

}    // namespace crushable
