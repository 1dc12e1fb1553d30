// Material parameter files (potentials/*.crushable).
//
// Format, after the LAMMPS potential-file convention:
//   # DATE: 2026-12-14 UNITS: si CITATION: <the source of the values>
//   # any comment
//   model <model name>
//   <option> <choice> <source ...>     (a model's named choices, e.g. 'damage paper')
//   <name> <value> <unit> <source ...>
// one parameter per line; '#' starts a comment. The header must declare UNITS: si. Every value is
// converted to SI from the unit given beside it. Unknown, missing, duplicated and out-of-range
// parameters, and units of the wrong dimension, raise InputError naming the file, line and parameter.
#pragma once

#include "units.h"

#include <istream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace crushable {

// The physical range of a parameter: value in (min, max), with either end closed if asked.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_closed = true;
  bool max_closed = true;
  bool contains(double v) const;
  std::string describe() const;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range any() { return {}; }
  static Range unit_interval_open_top() { return {0.0, 1.0, true, false}; }
};

struct ParameterSpec {
  std::string name;
  Dimension dimension;
  Range range;
  std::string description;
  // the parameter belongs to one choice of an option only ("damage" = "paper"); empty: always
  std::string option = "";
  std::string choice = "";
};

// A named choice of a model, written '<name> <choice> <source>' on its own line; absent: the
// default. Parameters that belong to the other choices must then be absent too.
struct OptionSpec {
  std::string name;
  std::vector<std::string> choices;
  std::string default_choice;
  std::string description;
};

struct ModelSchema {
  std::string model;
  std::vector<ParameterSpec> parameters;
  std::vector<OptionSpec> options = {};
};

class ParameterSet {
 public:
  std::string file;
  std::string model;
  std::string citation;

  // Value in SI; the name must be one of the model's parameters (checked when the file was read).
  double get(const std::string &name) const;
  int line_of(const std::string &name) const;
  bool has(const std::string &name) const { return values_.count(name) != 0; }
  void set(const std::string &name, double si_value, int line);
  // The choice of an option (the file's, or the option's default), and its line (0: default).
  std::string option(const std::string &name) const;
  int option_line(const std::string &name) const;
  void set_option(const std::string &name, const std::string &choice, int line);
  // every value (SI) and every option's choice, by name
  const std::map<std::string, double> &values() const { return values_; }
  const std::map<std::string, std::string> &options() const { return options_; }

 private:
  std::map<std::string, double> values_;
  std::map<std::string, int> lines_;
  std::map<std::string, std::string> options_;
  std::map<std::string, int> option_lines_;
};

ParameterSet read_parameter_file(const std::string &path, const std::vector<ModelSchema> &models);
ParameterSet parse_parameter_file(std::istream &in, const std::string &name,
                                  const std::vector<ModelSchema> &models);

}    // namespace crushable
