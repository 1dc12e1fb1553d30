#include "concrete_parameters.h"

#include "input_error.h"

#include <cmath>
#include <sstream>

namespace crushable {

const ModelSchema &concrete_schema()
{
  using D = Dimension;
  static const ModelSchema schema = {
      "clayton_concrete",
      {
          {"rho_0", D::Density, Range::positive(), "reference mass density"},
          {"kappa", D::Conductivity, Range::non_negative(), "thermal conductivity"},
          {"c_hat", D::SpecificHeat, Range::positive(), "specific heat capacity"},
          {"K_E", D::Pressure, Range::positive(), "initial elastic bulk modulus"},
          {"K_1", D::Pressure, Range::positive(), "compressed first-order bulk modulus"},
          {"K_2", D::Pressure, Range::any(), "compressed second-order bulk modulus"},
          {"K_3", D::Pressure, Range::any(), "compressed third-order bulk modulus"},
          {"K_2_hat", D::Pressure, Range::any(), "modified second-order bulk modulus"},
          {"G", D::Pressure, Range::positive(), "shear modulus"},
          {"phi_L", D::Dimensionless, Range::unit_interval_open_top(), "maximum porosity reduction"},
          {"p_C", D::Pressure, Range::non_negative(), "crushing pressure"},
          {"p_L", D::Pressure, Range::positive(), "locking pressure"},
          {"A", D::Dimensionless, Range::non_negative(), "HJC strength parameter"},
          {"B", D::Dimensionless, Range::non_negative(), "HJC pressure parameter"},
          {"C", D::Dimensionless, Range::non_negative(), "HJC strain-rate parameter"},
          {"N", D::Dimensionless, Range::positive(), "HJC pressure exponent"},
          {"eps_dot_0", D::Rate, Range::positive(), "reference strain rate"},
          {"sigma_0", D::Pressure, Range::positive(), "static compressive strength"},
          {"T_bar", D::Dimensionless, Range::non_negative(), "normalised maximum tensile pressure"},
          {"S_max", D::Dimensionless, Range::positive(), "cap on normalised strength"},
          {"K_C", D::Toughness, Range::positive(), "fracture toughness"},
          {"omega_C", D::InverseLength, Range::positive(), "maximum crack density"},
          {"alpha_hat", D::Dimensionless, Range::non_negative(), "porosity evolution parameter"},
          {"kappa_hat", D::Dimensionless, Range::non_negative(), "damage evolution parameter", "damage", "paper"},
          {"pi_D", D::Dimensionless, Range::non_negative(), "damage pressure sensitivity", "damage", "paper"},
          {"D_T", D::Dimensionless, Range::unit_interval_open_top(), "damage threshold of fragmentation"},
          {"tension_peak_only", D::Dimensionless, {0.0, 1.0, true, true},
           "1: tensile damage only past the previous peak tension, 0: on every growth of tension", "damage", "paper"},
          {"D_1", D::Dimensionless, Range::positive(), "HJC failure strain coefficient", "damage", "crack_band"},
          {"D_2", D::Dimensionless, Range::non_negative(), "HJC failure strain exponent", "damage", "crack_band"},
          {"EFMIN", D::Dimensionless, Range::positive(), "HJC minimum failure strain", "damage", "crack_band"},
          {"G_F", D::FractureEnergy, Range::positive(), "fracture energy", "damage", "crack_band"},
          {"dif_f_c0", D::Pressure, Range::positive(), "reference strength of the tensile DIF law", "damage",
           "crack_band"},
          {"dif_rate_s", D::Rate, Range::positive(), "quasi-static rate of the tensile DIF law", "damage", "crack_band"},
          {"dif_rate_t", D::Rate, Range::positive(), "rate where the tensile DIF turns to the 1/3 power", "damage",
           "crack_band"},
          {"dif_rate_max", D::Rate, Range::positive(), "highest rate of the tensile DIF law's data", "damage",
           "crack_band"},
      },
      {{"damage", {"paper", "crack_band"}, "paper",
        "paper: eq. (21) of the paper; crack_band: HJC failure strain, rate-dependent tensile cut-off and "
        "crack-band softening (doc/damage_laws.md)"},
       {"tension_cutoff", {"principal", "mean"}, "principal",
        "damage crack_band's tensile cut-off: on the largest principal stress, or on the mean tension -p (HJC)"},
       {"cracks", {"isotropic", "oriented"}, "isotropic",
        "damage crack_band's cracks: their damage is the point's scalar D (isotropic), or each of up to three "
        "orthogonal cracks has its own damage acting across its plane (oriented)"},
       {"friction", {"none", "closed_cracks", "hjc"}, "none",
        "damage crack_band: shear across a crack's plane in proportion to 1 - d and none where the concrete has "
        "failed (none); under compression, shear up to HJC's strength of fully damaged concrete, B P*^N, across "
        "closed cracks (closed_cracks, with cracks oriented) and also where it has failed (hjc)"}}};
  return schema;
}

ConcreteParameters concrete_parameters(const ParameterSet &s)
{
  ConcreteParameters p{};
  p.rho_0 = s.get("rho_0");
  p.kappa = s.get("kappa");
  p.c_hat = s.get("c_hat");
  p.K_E = s.get("K_E");
  p.K_1 = s.get("K_1");
  p.K_2 = s.get("K_2");
  p.K_3 = s.get("K_3");
  p.K_2_hat = s.get("K_2_hat");
  p.G = s.get("G");
  p.phi_L = s.get("phi_L");
  p.p_C = s.get("p_C");
  p.p_L = s.get("p_L");
  p.A = s.get("A");
  p.B = s.get("B");
  p.C = s.get("C");
  p.N = s.get("N");
  p.eps_dot_0 = s.get("eps_dot_0");
  p.sigma_0 = s.get("sigma_0");
  p.T_bar = s.get("T_bar");
  p.S_max = s.get("S_max");
  p.K_C = s.get("K_C");
  p.omega_C = s.get("omega_C");
  p.alpha_hat = s.get("alpha_hat");
  p.D_T = s.get("D_T");
  const std::string where = "material file " + s.file + ", line ";
  p.damage_law = s.option("damage") == "paper" ? DamageLaw::paper : DamageLaw::crack_band;
  double peak_only = 1.0;
  p.tension_cutoff = s.option("tension_cutoff") == "mean" ? TensionCutoff::mean : TensionCutoff::principal;
  if (p.damage_law == DamageLaw::paper && s.option_line("tension_cutoff") > 0)
    throw InputError(where + std::to_string(s.option_line("tension_cutoff")) +
                     ": tension_cutoff belongs to 'damage crack_band'; the file uses 'damage paper'");
  p.cracks = s.option("cracks") == "oriented" ? CrackDamage::oriented : CrackDamage::isotropic;
  if (p.damage_law == DamageLaw::paper && s.option_line("cracks") > 0)
    throw InputError(where + std::to_string(s.option_line("cracks")) +
                     ": cracks belongs to 'damage crack_band'; the file uses 'damage paper'");
  if (p.cracks == CrackDamage::oriented && p.tension_cutoff == TensionCutoff::mean)
    throw InputError(where + std::to_string(s.option_line("cracks")) +
                     ": 'cracks oriented' needs 'tension_cutoff principal' (a crack has a normal; line " +
                     std::to_string(s.option_line("tension_cutoff")) + " asks for mean)");
  const std::string friction = s.option("friction");
  p.friction = friction == "hjc" ? Friction::hjc : (friction == "closed_cracks" ? Friction::closed_cracks : Friction::none);
  if (p.damage_law == DamageLaw::paper && s.option_line("friction") > 0)
    throw InputError(where + std::to_string(s.option_line("friction")) +
                     ": friction belongs to 'damage crack_band'; the file uses 'damage paper' (failed points carry no "
                     "deviatoric stress there)");
  if (p.friction == Friction::closed_cracks && p.cracks != CrackDamage::oriented)
    throw InputError(where + std::to_string(s.option_line("friction")) +
                     ": 'friction closed_cracks' needs 'cracks oriented' (isotropic cracks have no plane to slide on)");
  if (p.damage_law == DamageLaw::paper) {
    p.kappa_hat = s.get("kappa_hat");
    p.pi_D = s.get("pi_D");
    peak_only = s.get("tension_peak_only");
    p.tension_peak_only = peak_only == 1.0;
  } else {
    p.D_1 = s.get("D_1");
    p.D_2 = s.get("D_2");
    p.EFMIN = s.get("EFMIN");
    p.G_F = s.get("G_F");
    p.dif_f_c0 = s.get("dif_f_c0");
    p.dif_rate_s = s.get("dif_rate_s");
    p.dif_rate_t = s.get("dif_rate_t");
    p.dif_rate_max = s.get("dif_rate_max");
    if (!(p.T_bar > 0.0))
      throw InputError(where + std::to_string(s.line_of("T_bar")) +
                       ": damage crack_band needs a tensile strength T_bar > 0 (its cut-off is T_bar sigma_0 DIF (1 - D))");
    if (!(p.dif_rate_t > p.dif_rate_s))
      throw InputError(where + std::to_string(s.line_of("dif_rate_t")) +
                       ": dif_rate_t must exceed dif_rate_s (line " + std::to_string(s.line_of("dif_rate_s")) + ")");
    if (!(p.dif_rate_max >= p.dif_rate_t))
      throw InputError(where + std::to_string(s.line_of("dif_rate_max")) +
                       ": dif_rate_max must be at least dif_rate_t (line " + std::to_string(s.line_of("dif_rate_t")) + ")");
  }

  if (!(p.p_L > p.p_C))
    throw InputError(where + std::to_string(s.line_of("p_L")) + ": the locking pressure p_L must exceed "
                     "the crushing pressure p_C (line " + std::to_string(s.line_of("p_C")) + ")");
  if (p.damage_law == DamageLaw::paper && peak_only != 0.0 && peak_only != 1.0)
    throw InputError(where + std::to_string(s.line_of("tension_peak_only")) +
                     ": tension_peak_only must be 0 or 1 (reading note N3, choice C7 of doc/concrete.md)");
  const double alpha_expected = p.phi_L * p.sigma_0 / (p.p_L - p.p_C);
  if (std::fabs(p.alpha_hat - alpha_expected) > kAlphaHatTolerance * alpha_expected) {
    std::ostringstream msg;
    msg << where << s.line_of("alpha_hat") << ": alpha_hat = " << p.alpha_hat
        << " disagrees with phi_L sigma_0 / (p_L - p_C) = " << alpha_expected
        << " (paper Sec. 4.1); check p_L (reading note N1: 0.80 GPa, not 0.080 GPa)";
    throw InputError(msg.str());
  }
  return p;
}

}    // namespace crushable
