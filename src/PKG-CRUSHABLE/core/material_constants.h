// What a material file defines, written so that two loads can be compared: the model's name, every
// parameter's SI value to 17 digits and every option's choice. A restart file keeps it per body so
// that a restart with other constants is refused instead of read as the old state (fix crushable/tet).
#pragma once

#include "parameter_file.h"

#include <string>
#include <vector>

namespace crushable {

struct MaterialConstants {
  struct Entry {
    std::string name, value;    // value: the SI number as text, or an option's choice
  };
  std::string model;
  std::vector<Entry> entries;    // sorted by name

  // One line per entry after the model's name; parse() reads it back (InputError if malformed).
  std::string serialise() const;
  static MaterialConstants parse(const std::string &text);
};

MaterialConstants material_constants(const ParameterSet &set);

// Where `now` differs from `before`: one entry per parameter or option whose value differs or that
// only one of them has (a missing value is empty); the model's name under the name "model".
struct ConstantChange {
  std::string name, before, now;
};
std::vector<ConstantChange> constant_changes(const MaterialConstants &before, const MaterialConstants &now);

}    // namespace crushable
