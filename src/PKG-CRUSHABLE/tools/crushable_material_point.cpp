// crushable-material-point: drives one material point of a crushable material file along a
// prescribed deformation history and writes one CSV row per step.
//
//   crushable-material-point MATERIAL HISTORY [--compression|--tension] [--rate R] [--strain E]
//                            [--steps N] [--theta T] [--length H] [--out FILE]
//   HISTORY = uniaxial_strain | uniaxial_stress | simple_shear | hydrostatic | file=PATH
//   (file=PATH: rows "t F11 F12 F13 F21 F22 F23 F31 F32 F33"; --steps then sets the time steps)
//   crushable-material-point MATERIAL dense_curves   (clayton_concrete only)
//   prints the fully compacted pressure of (18) and of (59) against chi, F^E = (1 - chi) 1 (Fig. 2)
//   crushable-material-point MATERIAL state_variables
//   lists the model's named internal state variables: name, offset, size, meaning (the names of
//   fix crushable/tet's output/state)
#include "core/concrete_model.h"
#include "core/deformation_history.h"
#include "core/element_material.h"
#include "core/input_error.h"
#include "core/material_point.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace {

[[noreturn]] void usage(const std::string &why)
{
  std::cerr << "crushable-material-point: " << why << "\n"
            << "usage: crushable-material-point MATERIAL HISTORY [--compression|--tension] [--rate R]\n"
            << "       [--strain E] [--steps N] [--theta T] [--length H] [--out FILE]\n"
            << "HISTORY: uniaxial_strain | uniaxial_stress | simple_shear | hydrostatic | file=PATH\n"
            << "       crushable-material-point MATERIAL dense_curves | state_variables\n";
  std::exit(2);
}

double number(const std::string &flag, const char *text)
{
  char *end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') usage(flag + " needs a number, got '" + text + "'");
  return v;
}

void write_csv(std::ostream &out, const std::vector<crushable::HistoryRow> &rows)
{
  out << "t,strain,F11,F22,F33,F12,sigma11,sigma22,sigma33,sigma12,p,q,sound_speed,"
         "plastic_work,damage_heat,fracture_energy,compaction_work,stored_energy";
  if (!rows.empty())
    for (const auto &[name, value] : rows.front().scalars) out << "," << name;
  out << "\n";
  out.precision(10);
  for (const auto &r : rows) {
    const auto &s = r.result.sigma;
    out << r.t << "," << r.strain << "," << r.F(0, 0) << "," << r.F(1, 1) << "," << r.F(2, 2) << ","
        << r.F(0, 1) << "," << s(0, 0) << "," << s(1, 1) << "," << s(2, 2) << "," << s(0, 1) << ","
        << crushable::pressure(s) << "," << crushable::von_mises(crushable::dev(s)) << ","
        << r.result.sound_speed << "," << r.result.plastic_work << "," << r.result.damage_heat << ","
        << r.result.fracture_energy << "," << r.result.compaction_work << "," << r.result.stored_energy;
    for (const auto &[name, value] : r.scalars) out << "," << value;
    out << "\n";
  }
}

// Fig. 2: pressure of the fully crushed material against the elastic volume change chi.
void write_dense_curves(std::ostream &out, const std::string &material)
{
  const auto m = crushable::concrete_parameters(
      crushable::read_parameter_file(material, {crushable::concrete_schema()}));
  out << "chi,JE,p_eq18,p_eq59\n";
  out.precision(10);
  for (int k = 0; k <= 200; ++k) {
    const double chi = 0.2 * k / 200.0, JE = std::pow(1.0 - chi, 3);
    out << chi << "," << JE << "," << crushable::concrete_pressure(m, JE, m.phi_L * (1.0 - 1e-9)) << ","
        << crushable::concrete_pressure(m, JE, m.phi_L) << "\n";
  }
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc < 3) usage("needs a material file and a history");
  const std::string material = argv[1], history = argv[2];
  crushable::HistorySpec spec;
  double theta0 = 294.0, length = 1e-3;    // length: the crack-band width of softening laws (m)
  std::string out_file;
  try {
    if (history == "dense_curves") {
      write_dense_curves(std::cout, material);
      return 0;
    }
    if (history == "state_variables") {
      const auto m = crushable::load_element_material(material);
      std::cout << "# " << m->model() << ": " << m->state_size() << " doubles a point\n# name offset size meaning\n";
      for (const auto &v : m->state_layout())
        std::cout << v.name << " " << v.offset << " " << v.size << " " << v.meaning << "\n";
      return 0;
    }
    if (history == "uniaxial_strain") spec.kind = crushable::HistoryKind::UniaxialStrain;
    else if (history == "uniaxial_stress") spec.kind = crushable::HistoryKind::UniaxialStress;
    else if (history == "simple_shear") spec.kind = crushable::HistoryKind::SimpleShear;
    else if (history == "hydrostatic") spec.kind = crushable::HistoryKind::Hydrostatic;
    else if (history.rfind("file=", 0) == 0) crushable::read_tabulated_history(history.substr(5), spec);
    else usage("unknown history '" + history + "'");
    for (int i = 3; i < argc; ++i) {
      const std::string flag = argv[i];
      auto value = [&]() -> const char * {
        if (i + 1 >= argc) usage(flag + " needs a value");
        return argv[++i];
      };
      if (flag == "--compression") spec.sign = -1.0;
      else if (flag == "--tension") spec.sign = 1.0;
      else if (flag == "--rate") spec.rate = number(flag, value());
      else if (flag == "--strain") spec.max_strain = number(flag, value());
      else if (flag == "--steps") spec.steps = static_cast<int>(number(flag, value()));
      else if (flag == "--theta") theta0 = number(flag, value());
      else if (flag == "--length") length = number(flag, value());
      else if (flag == "--out") out_file = value();
      else usage("unknown option '" + flag + "'");
    }
    if (!(spec.rate > 0.0) || !(spec.max_strain > 0.0) || spec.steps < 1)
      usage("--rate and --strain must be > 0 and --steps >= 1");
    if (spec.sign < 0.0 && spec.max_strain >= 1.0 && spec.kind != crushable::HistoryKind::SimpleShear)
      usage("a compressive nominal strain must stay below 1");
    if (!(length >= 0.0)) usage("--length must be >= 0");
    auto point = crushable::load_material_point(material, theta0, length);
    const auto rows = crushable::run_history(*point, spec);
    if (out_file.empty()) {
      write_csv(std::cout, rows);
    } else {
      std::ofstream out(out_file);
      if (!out) usage("cannot write " + out_file);
      write_csv(out, rows);
    }
  } catch (const crushable::InputError &e) {
    std::cerr << "crushable-material-point: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
