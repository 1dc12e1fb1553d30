// potentials/SAC7.crushable against the paper: Table 1 values in SI, and the calibration identities
// of Sec. 4.1 that tie the parameters together (reading notes N1, N3, N4 of doc/paper_notes.md).
#include "core/concrete_parameters.h"
#include "core/input_error.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

#include <cmath>
#include <fstream>
#include <sstream>

using crushable::ConcreteParameters;
using ::testing::HasSubstr;

namespace {

const std::string kSAC7 = CRUSHABLE_POTENTIALS "/SAC7.crushable";

ConcreteParameters sac7()
{
  return crushable::concrete_parameters(crushable::read_parameter_file(kSAC7, {crushable::concrete_schema()}));
}

// The text of a material file with its first `from` replaced by `to`.
std::string file_with(const std::string &path, const std::string &from, const std::string &to)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

std::string sac7_with(const std::string &from, const std::string &to) { return file_with(kSAC7, from, to); }

std::string crack_band_with(const std::string &from, const std::string &to)
{
  return file_with(CRUSHABLE_POTENTIALS "/SAC7_crack_band.crushable", from, to);
}

std::string error_of(const std::string &text)
{
  std::istringstream in(text);
  try {
    crushable::concrete_parameters(crushable::parse_parameter_file(in, "SAC7.crushable", {crushable::concrete_schema()}));
  } catch (const crushable::InputError &e) {
    return e.what();
  }
  return "";
}

ConcreteParameters crack_band_params(const std::string &text)
{
  std::istringstream in(text);
  return crushable::concrete_parameters(
      crushable::parse_parameter_file(in, "SAC7_crack_band.crushable", {crushable::concrete_schema()}));
}

}    // namespace

TEST(ConcreteParameters, Table1InSI)
{
  const auto p = sac7();
  EXPECT_DOUBLE_EQ(p.rho_0, 2440.0);
  EXPECT_DOUBLE_EQ(p.K_E, 15.9e9);
  EXPECT_DOUBLE_EQ(p.K_2_hat, -171e9);
  EXPECT_DOUBLE_EQ(p.G, 14.9e9);
  EXPECT_DOUBLE_EQ(p.p_C, 0.016e9);
  EXPECT_DOUBLE_EQ(p.p_L, 0.80e9);    // N1
  EXPECT_DOUBLE_EQ(p.sigma_0, 48e6);
  EXPECT_DOUBLE_EQ(p.K_C, 0.831e6);
  EXPECT_DOUBLE_EQ(p.omega_C, 1.7e5);
}

TEST(ConcreteParameters, AlphaHatIdentityOfN1)
{
  // alpha_hat = phi_L sigma_0 / (p_L - p_C) = 0.00612 with p_L = 0.80 GPa; Table 1 gives 0.00614
  const auto p = sac7();
  const double alpha = p.phi_L * p.sigma_0 / (p.p_L - p.p_C);
  EXPECT_NEAR(alpha, 0.006122, 1e-6);
  EXPECT_NEAR(p.alpha_hat / alpha, 1.0, 0.004);
  // the printed p_L = 0.080 GPa would give 0.075: the reader refuses it and points to N1
  EXPECT_THAT(error_of(sac7_with("p_L         0.80      GPa", "p_L         0.080     GPa")),
              HasSubstr("alpha_hat = 0.00614 disagrees with phi_L sigma_0 / (p_L - p_C) = 0.075"));
  EXPECT_THAT(error_of(sac7_with("p_L         0.80      GPa", "p_L         0.010     GPa")),
              HasSubstr("locking pressure p_L must exceed the crushing pressure p_C"));
}

TEST(ConcreteParameters, DamageCalibrationOfN3)
{
  // D = kappa_hat * lambda * (1 - pi_D p / sigma_0) at constant p (eq. 21 integrated, N3):
  // D = 1 at lambda = 0.0033 and p = 0: kappa_hat = 1/0.0033 = 303, which Table 1 rounds to 300,
  // so D = 0.99 there, past the failure threshold D > 0.95 after which D is set to 1 (N8) ...
  const auto p = sac7();
  EXPECT_NEAR(p.kappa_hat * 0.0033, 0.99, 1e-12);
  EXPECT_GT(p.kappa_hat * 0.0033, 0.95);
  // ... and at lambda = 0.01 with p / sigma_0 = 1/6, exactly
  EXPECT_NEAR(p.kappa_hat * 0.01 * (1.0 - p.pi_D / 6.0), 1.0, 1e-12);
  // tensile strength T = T_bar sigma_0 = 4.0 MPa of ref. [7]
  EXPECT_NEAR(p.T_bar * p.sigma_0, 4.0e6, 0.02e6);
}

TEST(ConcreteParameters, CrackDensityIdentityOfN4)
{
  // eq. (32) solved for omega_C with b = 9.5 mm / sqrt(3), eps_dot = 2e4 /s, D - D_T = 0.5:
  // omega_C = b^2 K_E rho eps_dot^2 / (4 K_C^2) = 1.69e5 /m; Table 1 gives 1.7e5 (2 digits)
  const auto p = sac7();
  const double b = 9.5e-3 / std::sqrt(3.0), eps_dot = 2.0e4;
  const double omega = b * b * p.K_E * p.rho_0 * eps_dot * eps_dot / (4.0 * p.K_C * p.K_C);
  EXPECT_NEAR(omega, 1.69e5, 0.005e5);
  EXPECT_NEAR(p.omega_C / omega, 1.0, 0.01);
}

TEST(ConcreteParameters, BadSAC7Variants)
{
  EXPECT_THAT(error_of(sac7_with("G           14.9      GPa", "G           14.9      kg/m^3")),
              HasSubstr("line 16: 'G' is a pressure; unit 'kg/m^3' is not"));
  EXPECT_THAT(error_of(sac7_with("phi_L       0.10", "phi_L       1.10")), HasSubstr("'phi_L' = 1.1 (SI) is outside"));
  EXPECT_THAT(error_of(sac7_with("D_T         0.50      1          Table 1 (Sec. 4.1)\n", "")),
              HasSubstr("missing parameter(s) of model clayton_concrete: D_T"));
  EXPECT_THAT(error_of(sac7_with("tension_peak_only 1 ", "tension_peak_only 0.5 ")),
              HasSubstr("line 34: tension_peak_only must be 0 or 1"));
}

TEST(ConcreteParameters, TheDamageLineChoosesTheLawAndItsParameters)
{
  EXPECT_EQ(sac7().damage_law, crushable::DamageLaw::paper);
  // without a damage line the paper's law applies (files written before the line existed)
  std::istringstream without(sac7_with("damage      paper", "# no damage line"));
  EXPECT_EQ(crushable::concrete_parameters(
                crushable::parse_parameter_file(without, "SAC7.crushable", {crushable::concrete_schema()}))
                .damage_law,
            crushable::DamageLaw::paper);
  EXPECT_THAT(error_of(sac7_with("damage      paper ", "damage      papers ")),
              HasSubstr("line 7: 'damage' must be one of: paper, crack_band"));
  // the paper's law with a crack_band parameter, and crack_band without its own
  EXPECT_THAT(error_of(sac7_with("D_T         0.50", "G_F 146.6 N/m fib\nD_T         0.50")),
              HasSubstr("'G_F' is a parameter of 'damage crack_band', but the file uses 'damage paper' (line 7)"));
  EXPECT_THAT(error_of(sac7_with("damage      paper ", "damage      crack_band ")),
              HasSubstr("'kappa_hat' is a parameter of 'damage paper', but the file uses 'damage crack_band'"));
}

TEST(ConcreteParameters, CrackBandCrossChecks)
{
  EXPECT_EQ(error_of(crack_band_with("G_F ", "G_F ")), "");
  EXPECT_THAT(error_of(crack_band_with("T_bar       0.083", "T_bar       0.0")),
              HasSubstr("damage crack_band needs a tensile strength T_bar > 0"));
  EXPECT_THAT(error_of(crack_band_with("dif_rate_t  1.0 ", "dif_rate_t  1.0e-7 ")),
              HasSubstr("dif_rate_t must exceed dif_rate_s"));
  EXPECT_THAT(error_of(crack_band_with("dif_rate_max 157 ", "dif_rate_max 0.5 ")),
              HasSubstr("dif_rate_max must be at least dif_rate_t"));
  EXPECT_THAT(error_of(crack_band_with("G_F         146.6     N/m", "G_F         146.6     MPa")),
              HasSubstr("'G_F' is a fracture energy (energy per unit crack area); unit 'MPa' is not (use one of: "
                        "J/m^2, N/m, N/mm)"));
  EXPECT_THAT(error_of(sac7_with("damage      paper ", "damage      paper x\ntension_cutoff mean x\n#")),
              HasSubstr("tension_cutoff belongs to 'damage crack_band'"));
  // cracks: isotropic by default, oriented on request; only with crack_band's principal cut-off
  EXPECT_EQ(crack_band_params(crack_band_with("G_F ", "G_F ")).cracks, crushable::CrackDamage::isotropic);
  EXPECT_EQ(crack_band_params(crack_band_with("tension_cutoff principal", "cracks oriented x\ntension_cutoff principal"))
                .cracks,
            crushable::CrackDamage::oriented);
  EXPECT_THAT(error_of(crack_band_with("tension_cutoff principal", "cracks sideways x\ntension_cutoff principal")),
              HasSubstr("'cracks' must be one of: isotropic, oriented"));
  EXPECT_THAT(error_of(crack_band_with("tension_cutoff principal", "cracks oriented x\ntension_cutoff mean")),
              HasSubstr("'cracks oriented' needs 'tension_cutoff principal'"));
  EXPECT_THAT(error_of(sac7_with("damage      paper ", "damage      paper x\ncracks oriented x\n#")),
              HasSubstr("cracks belongs to 'damage crack_band'"));
  // friction: none by default, hjc on request with either cracks, closed_cracks only with oriented
  // ones; not with the paper's law, whose failure rule leaves failed points no deviatoric stress
  EXPECT_EQ(crack_band_params(crack_band_with("G_F ", "G_F ")).friction, crushable::Friction::none);
  EXPECT_EQ(crack_band_params(crack_band_with("G_F ", "friction hjc x\nG_F ")).friction, crushable::Friction::hjc);
  EXPECT_EQ(crack_band_params(crack_band_with("tension_cutoff principal",
                                              "cracks oriented x\nfriction closed_cracks x\ntension_cutoff principal"))
                .friction,
            crushable::Friction::closed_cracks);
  EXPECT_THAT(error_of(crack_band_with("G_F ", "friction closed_cracks x\nG_F ")),
              HasSubstr("'friction closed_cracks' needs 'cracks oriented'"));
  EXPECT_THAT(error_of(crack_band_with("G_F ", "friction sand x\nG_F ")),
              HasSubstr("'friction' must be one of: none, closed_cracks, hjc"));
  EXPECT_THAT(error_of(sac7_with("damage      paper ", "damage      paper x\nfriction hjc x\n#")),
              HasSubstr("friction belongs to 'damage crack_band'"));
}
