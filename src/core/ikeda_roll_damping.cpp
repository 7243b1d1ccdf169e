// Viscous roll damping: Ikeda's component method and the fraction-of-critical model.
// Formulas, sources and the choices made for the doubtful items: docs/theory/ROLL_DAMPING.md.
// Abbreviations of the sources cited below:
//   [H81]  Himeno, Y. (1981) Prediction of ship roll damping - state of the art. Univ. Michigan
//          NAME report 239.
//   [IHT]  Ikeda, Y., Himeno, Y., Tanaka, N. (1978) Components of roll damping of ship at forward
//          speed. J. SNAJ 143.
//   [I78]  Ikeda, Y. (1978) On eddy making component of roll damping force on naked hull. J. SNAJ 142.
//   [IKHT] Ikeda, Y., Komatsu, K., Himeno, Y., Tanaka, N. (1976/77) On roll damping force of ship:
//          effects of friction of hull and normal force of bilge keels / hull surface pressure
//          created by bilge keels. J. Kansai SNA 161, 165.
//   [ITTC] ITTC Recommended Procedure 7.5-02-07-04.5 (2011) Numerical estimation of roll damping.
//   [J92]  Journee, J.M.J. (1992) Quick strip theory calculations in ship design (Lewis bounds).
#include "drift_seakeeping/ikeda_roll_damping.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace drift_seakeeping::core {

namespace {

constexpr double kQuarterPi = 0.25 * kPi;
/// (8/(3 pi)): ratio of the equivalent linear to the quadratic coefficient per unit omega phi_a.
constexpr double kEightThirdPi = 8.0 / (3.0 * kPi);
constexpr double kFourThirdPi = 4.0 / (3.0 * kPi);

// Checks run on every ikedaRollDamping() call: the names are C strings so that nothing is
// allocated unless a check fails.
void requirePositive(const char* name, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("roll damping: ") + name + " must be finite and > 0 (got " +
                                std::to_string(value) + ")");
}

void requireFinite(const char* name, double value) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string("roll damping: ") + name + " must be finite");
}

void validateInput(const IkedaInput& in) {
  requirePositive("length", in.length);
  requirePositive("breadth", in.breadth);
  requirePositive("draft", in.draft);
  requirePositive("block_coefficient", in.block_coefficient);
  requirePositive("midship_coefficient", in.midship_coefficient);
  requireFinite("roll_axis_below_waterline", in.roll_axis_below_waterline);
  requireFinite("speed", in.speed);
  if (in.speed < 0.0) throw std::invalid_argument("roll damping: speed must be >= 0");
  requirePositive("water.density", in.water.density);
  requirePositive("water.kinematic_viscosity", in.water.kinematic_viscosity);
}

bool usableSection(const RollDampingSection& s) {
  return std::isfinite(s.spacing) && std::isfinite(s.waterline_breadth) && std::isfinite(s.draft) &&
         std::isfinite(s.area) && s.waterline_breadth > 0.0 && s.draft > 0.0 && s.area > 0.0 && s.spacing >= 0.0;
}

double areaCoefficient(const RollDampingSection& s) { return s.area / (s.waterline_breadth * s.draft); }

// ---- Friction [H81 eqs. 2.3-2.6; ITTC 2.2.3; Kato 1958; speed factor IHT] ----------------------

/// Kato's laminar constant: (4/(3 pi)) 1.328 / sqrt(3.22/(2 pi)) = 0.787. It is the same formula as
/// B_F = (4/(3 pi)) rho S_f r_f^3 phi_a omega C_f, C_f = 1.328 Rn^-1/2, Rn = 3.22 r_f^2 phi_a^2 /
/// (T nu) = 0.512 (r_f phi_a)^2 omega / nu, written so that phi_a = 0 is regular.
double katoLaminarConstant() { return kFourThirdPi * 1.328 / std::sqrt(3.22 / (2.0 * kPi)); }

double frictionDamping(const IkedaInput& in, double omega, double roll_amplitude) {
  const double wetted_surface = in.length * (1.7 * in.draft + in.block_coefficient * in.breadth);  // Kato
  const double mean_radius =
      ((0.887 + 0.145 * in.block_coefficient) * (wetted_surface / in.length) - 2.0 * in.roll_axis_below_waterline) /
      kPi;  // r_f, OG positive downward [H81 eq. 2.5]
  if (!(mean_radius > 0.0))
    throw std::invalid_argument("roll damping: roll axis too far below the waterline (Kato's r_f <= 0)");
  const double nu = in.water.kinematic_viscosity;
  double zero_speed =
      katoLaminarConstant() * in.water.density * wetted_surface * mean_radius * mean_radius * std::sqrt(omega * nu);
  if (in.turbulent_friction) {
    const double reynolds = mean_radius * mean_radius * roll_amplitude * roll_amplitude * omega / nu;
    zero_speed *= 1.0 + 0.00814 * std::pow(reynolds, 0.386);  // Kato's turbulent term [H81 eq. 2.4]
  }
  return zero_speed * (1.0 + 4.1 * in.speed / (omega * in.length));  // [IHT]
}

// ---- Hull lift [IHT; H81 eq. 2.23; ITTC 2.2.2] --------------------------------------------------

/// kappa of k_N by midship coefficient, the step table of [IHT]/[ITTC] (C_M > 0.99 uses 0.3).
double liftMidshipFactor(double midship_coefficient) {
  if (midship_coefficient <= 0.92) return 0.0;
  if (midship_coefficient <= 0.97) return 0.1;
  return 0.3;
}

double liftDamping(const IkedaInput& in) {
  if (in.speed <= 0.0) return 0.0;
  const double d = in.draft;
  const double lift_slope =
      2.0 * kPi * d / in.length + liftMidshipFactor(in.midship_coefficient) * (4.1 * in.breadth / in.length - 0.045);
  const double l0 = 0.3 * d;  // lever of the lift force about O
  const double lR = 0.5 * d;  // lever of the lift force (centre of pressure)
  const double og = in.roll_axis_below_waterline;
  return 0.5 * in.water.density * in.length * d * in.speed * lift_slope * l0 * lR *
         (1.0 - 1.4 * og / lR + 0.7 * og * og / (l0 * lR));
}

// ---- Eddy making [I78; H81 eqs. 2.12-2.19, appendix] -------------------------------------------

double lewisRadius(const LewisForm& f, double psi) {  // distance from O of the contour point psi [m]
  const double y = (1.0 + f.a1) * std::sin(psi) - f.a3 * std::sin(3.0 * psi);
  const double z = (1.0 - f.a1) * std::cos(psi) + f.a3 * std::cos(3.0 * psi);
  return f.scale * std::hypot(y, z);
}

/// psi of the largest radius: 0 (keel) or 1/2 acos(a1 (1 + a3) / (4 a3)) [I78 eq. A-6].
double psiOfMaximumRadius(const LewisForm& f) {
  if (f.a3 == 0.0) return 0.0;
  const double argument = f.a1 * (1.0 + f.a3) / (4.0 * f.a3);
  if (std::fabs(argument) > 1.0) return 0.0;
  const double psi2 = 0.5 * std::acos(argument);
  return lewisRadius(f, psi2) > lewisRadius(f, 0.0) ? psi2 : 0.0;
}

/// gamma = V_max / V_mean of the potential flow round the rolling Lewis section [I78 eq. A-10]:
/// sqrt(pi) f3 (r_max + (2M/H) sqrt(A^2 + B^2)) / (2d (1 - OG/d) sqrt(H0' sigma')). The grouping
/// (2M/H) sqrt(A^2+B^2) is the one for which a semicircle rolling about its centre gives gamma = 1
/// (uniform slip, no separation), see docs.
double velocityRatio(const LewisForm& f, double draft, double og_ratio) {
  const double a1 = f.a1, a3 = f.a3;
  const double psi = psiOfMaximumRadius(f);
  const double coef_a = -2.0 * a3 * std::cos(5.0 * psi) + a1 * (1.0 - a3) * std::cos(3.0 * psi) +
                        ((6.0 - 3.0 * a1) * a3 * a3 + (a1 * a1 - 3.0 * a1) * a3 + a1 * a1) * std::cos(psi);
  const double coef_b = -2.0 * a3 * std::sin(5.0 * psi) + a1 * (1.0 - a3) * std::sin(3.0 * psi) +
                        ((6.0 + 3.0 * a1) * a3 * a3 + (3.0 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(psi);
  const double h = 1.0 + a1 * a1 + 9.0 * a3 * a3 + 2.0 * a1 * (1.0 - 3.0 * a3) * std::cos(2.0 * psi) -
                   6.0 * a3 * std::cos(4.0 * psi);
  const double sigma = f.area_coefficient;
  const double f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  const double h0_rel = f.half_breadth_ratio / (1.0 - og_ratio);   // H0'
  const double sigma_rel = (sigma - og_ratio) / (1.0 - og_ratio);  // sigma'
  const double v_max = lewisRadius(f, psi) + 2.0 * f.scale / h * std::hypot(coef_a, coef_b);
  return std::sqrt(kPi) * f3 * v_max / (2.0 * draft * (1.0 - og_ratio) * std::sqrt(h0_rel * sigma_rel));
}

/// C_R, or nothing when the section is outside the method (sigma > 1, axis below the keel).
std::optional<double> eddyCoefficient(double breadth, double draft, double area, double og) {
  const double og_ratio = og / draft;
  if (area > breadth * draft || og_ratio >= 1.0) return std::nullopt;
  const LewisForm form = lewisForm(breadth, draft, area);
  const double sigma = area / (breadth * draft);  // f1, f2 and R_b use the true sigma
  const double gamma = velocityRatio(form, draft, og_ratio);
  const double pressure = 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);  // C_P [I78 eq. 14]
  const double f1 = 0.5 * (1.0 + std::tanh(20.0 * (sigma - 0.7)));                                 // [I78 eq. 12]
  const double f2 = 0.5 * (1.0 - std::cos(kPi * sigma)) -
                    1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * std::pow(std::sin(kPi * sigma), 2);  // [I78 eq. 15]
  const double h0 = breadth / (2.0 * draft);
  const double rb = f1 * bilgeRadius(breadth, draft, area) / draft;
  const double r_max = lewisRadius(form, psiOfMaximumRadius(form)) / draft;
  const double c_r =
      r_max * r_max * pressure * ((1.0 - rb) * (1.0 - og_ratio - rb) + f2 * (h0 - rb) * (h0 - rb));  // [I78 eq. 10]
  return std::max(0.0, c_r);
}

/// B'_E0 = (4/(3 pi)) rho d^4 omega phi_a C_R [N m s/rad per m] at zero speed [I78].
double eddyDampingPerLength(double draft, double eddy_coefficient, double omega, double roll_amplitude,
                            double density) {
  return kFourThirdPi * density * std::pow(draft, 4) * omega * roll_amplitude * eddy_coefficient;
}

/// The cached C_R of IkedaInput, valid for the current sections (by count) and roll axis.
bool eddyCacheValid(const IkedaInput& in) {
  return in.eddy_coefficients.size() == in.sections.size() &&
         in.eddy_coefficients_roll_axis == in.roll_axis_below_waterline;
}

// ---- Bilge keels [IKHT; H81 eqs. 2.26-2.33; ITTC 2.2.5.1] -------------------------------------

/// Velocity increase at the bilge, f = 1 + 0.3 exp(-160 (1 - sigma)) [H81 eq. 2.27].
double bilgeVelocityFactor(double area_coefficient) {
  return 1.0 + 0.3 * std::exp(-160.0 * (1.0 - std::min(area_coefficient, 1.0)));
}

/// r_b [m] of a strip with a keel: the given root distance, else the 45-degree bilge point.
double bilgeKeelRadius(const RollDampingSection& s, double og) {
  if (s.bilge_keel_radius > 0.0) return s.bilge_keel_radius;
  return bilgeKeelRadiusEstimate(s.waterline_breadth, s.draft, s.area, og);
}

// ---- Sum over the strips -------------------------------------------------------------------------

/// The strip-integrated components, sum of B'(x) spacing [N m s/rad].
struct StripSums {
  double eddy_zero_speed = 0.0;  ///< B_E0, before Ikeda's speed factor
  double bilge_keel_normal = 0.0, bilge_keel_hull_pressure = 0.0;
  int skipped = 0;  ///< strips left out (see RollDampingComponents::skipped_sections)
};

void addBilgeKeels(const IkedaInput& in, const RollDampingSection& s, double omega, double roll_amplitude,
                   StripSums& sums) {
  const double og = in.roll_axis_below_waterline, rho = in.water.density;
  const double radius = bilgeKeelRadius(s, og);
  sums.bilge_keel_normal +=
      bilgeKeelNormalDampingPerLength(s.bilge_keel_width, radius, areaCoefficient(s), omega, roll_amplitude, rho) *
      s.spacing;
  sums.bilge_keel_hull_pressure += bilgeKeelHullPressureDampingPerLength(s.waterline_breadth, s.draft, s.area,
                                                                         s.bilge_keel_width, radius, og, omega,
                                                                         roll_amplitude, rho) *
                                   s.spacing;
}

/// One pass over the strips; every skipped strip is counted here and only here.
StripSums sumOverStrips(const IkedaInput& in, double omega, double roll_amplitude) {
  const bool cached = eddyCacheValid(in);
  StripSums sums;
  for (size_t i = 0; i < in.sections.size(); ++i) {
    const RollDampingSection& s = in.sections[i];
    if (!usableSection(s)) {  // no geometry: left out of every component
      ++sums.skipped;
      continue;
    }
    const std::optional<double> c_r =
        cached ? in.eddy_coefficients[i]
               : eddyCoefficient(s.waterline_breadth, s.draft, s.area, in.roll_axis_below_waterline);
    if (c_r) {
      sums.eddy_zero_speed += eddyDampingPerLength(s.draft, *c_r, omega, roll_amplitude, in.water.density) * s.spacing;
    } else {
      ++sums.skipped;  // outside the eddy method; its bilge keels still count
    }
    if (s.bilge_keel_width > 0.0) addBilgeKeels(in, s, omega, roll_amplitude, sums);
  }
  return sums;
}

/// A bracket [lo, hi] of the root of a decreasing residual: r(lo) > 0 >= r(hi).
struct RootBracket {
  double lo, r_lo, hi, r_hi;
};

/// Upper end: A(D(0)) when finite (then r <= 0 by monotonicity), else doubled from 1 rad.
/// `iterations` counts the residual evaluations (incremented here for each one made).
void expandBracket(RootBracket& b, const std::function<double(double)>& residual, int max_iterations,
                   int& iterations) {
  b.hi = std::isfinite(b.r_lo) ? b.r_lo : 1.0;
  b.r_hi = residual(b.hi), ++iterations;
  while (b.r_hi > 0.0 && iterations < max_iterations) {
    b.lo = b.hi, b.r_lo = b.r_hi;
    b.hi *= 2.0, b.r_hi = residual(b.hi), ++iterations;
  }
}

/// Illinois variant of regula falsi; bisection while r(lo) is infinite. `iterations` as above.
void refineRoot(RootBracket& b, const std::function<double(double)>& residual, double tolerance, int max_iterations,
                int& iterations) {
  int side = 0;
  while (iterations < max_iterations && b.hi - b.lo > tolerance * b.hi) {
    const double mid =
        std::isfinite(b.r_lo) ? (b.lo * b.r_hi - b.hi * b.r_lo) / (b.r_hi - b.r_lo) : 0.5 * (b.lo + b.hi);
    const double r_mid = residual(mid);
    ++iterations;
    if (r_mid > 0.0) {
      b.lo = mid, b.r_lo = r_mid;
      if (side == +1) b.r_hi *= 0.5;
      side = +1;
    } else {
      b.hi = mid, b.r_hi = r_mid;
      if (side == -1) b.r_lo *= 0.5;
      side = -1;
    }
    if (std::fabs(r_mid) <= 0.1 * tolerance * mid) b.lo = b.hi = mid;
  }
}

}  // namespace

// ---- Public functions ------------------------------------------------------------------------

double RollDampingComponents::total() const {
  return friction + eddy + lift + bilge_keel_normal + bilge_keel_hull_pressure + bilge_keel_wave;
}

IkedaInput withEddyCoefficients(IkedaInput input) {
  const double og = input.roll_axis_below_waterline;
  input.eddy_coefficients.clear();
  for (const RollDampingSection& s : input.sections)
    input.eddy_coefficients.push_back(usableSection(s) ? eddyCoefficient(s.waterline_breadth, s.draft, s.area, og)
                                                       : std::nullopt);
  input.eddy_coefficients_roll_axis = og;
  return input;
}

RollDampingComponents ikedaRollDamping(const IkedaInput& input, double omega, double roll_amplitude) {
  requirePositive("omega", omega);
  if (std::isnan(roll_amplitude)) throw std::invalid_argument("roll damping: roll_amplitude is NaN");
  validateInput(input);
  const double amplitude = std::max(0.0, roll_amplitude);
  RollDampingComponents c;
  c.friction = frictionDamping(input, omega, amplitude);
  c.lift = liftDamping(input);
  const StripSums strips = sumOverStrips(input, omega, amplitude);
  c.eddy = strips.eddy_zero_speed * eddySpeedFactor(omega, input.length, input.speed);  // [IHT]
  c.bilge_keel_normal = strips.bilge_keel_normal;
  c.bilge_keel_hull_pressure = strips.bilge_keel_hull_pressure;
  c.skipped_sections = strips.skipped;
  return c;
}

double fractionOfCriticalRollDamping(double kappa, double c44, double inertia_plus_added_inertia, double wave_damping) {
  if (!(kappa >= 0.0 && kappa < 1.0)) throw std::invalid_argument("roll damping: kappa must be in [0, 1)");
  requirePositive("c44", c44);
  requirePositive("inertia_plus_added_inertia", inertia_plus_added_inertia);
  requireFinite("wave_damping", wave_damping);
  const double total = 2.0 * kappa * std::sqrt(c44 * inertia_plus_added_inertia);  // THEORY 5.1
  return std::max(0.0, total - wave_damping);
}

double equivalentLinearDamping(double linear, double quadratic, double omega, double roll_amplitude) {
  // Equal dissipated energy per cycle for phi = phi_a sin(omega t) (THEORY 5.1; ITTC 3.2).
  return linear + kEightThirdPi * omega * roll_amplitude * quadratic;
}

RollAmplitudeSolution solveRollAmplitude(const std::function<double(double)>& damping_at_amplitude,
                                         const std::function<double(double)>& amplitude_for_damping,
                                         double relative_tolerance, int max_iterations) {
  RollAmplitudeSolution out;
  const std::function<double(double)> residual = [&](double amplitude) {  // r(a) = A(D(a)) - a, decreasing in a
    const double r = amplitude_for_damping(damping_at_amplitude(amplitude)) - amplitude;
    if (std::isnan(r)) throw std::invalid_argument("solveRollAmplitude: NaN from the callbacks");
    return r;
  };
  RootBracket b{0.0, residual(0.0), 0.0, 0.0};  // r(0) >= 0; +inf when there is no damping at all
  out.iterations = 1;
  if (b.r_lo > 0.0) {
    expandBracket(b, residual, max_iterations, out.iterations);
    refineRoot(b, residual, relative_tolerance, max_iterations, out.iterations);
  } else {
    b.hi = 0.0;
  }
  out.converged = b.hi - b.lo <= relative_tolerance * std::max(b.hi, std::numeric_limits<double>::min());
  out.roll_amplitude = 0.5 * (b.lo + b.hi);
  out.damping = damping_at_amplitude(out.roll_amplitude);
  return out;
}

LewisForm lewisForm(double breadth, double draft, double area) {
  requirePositive("section breadth", breadth);
  requirePositive("section draft", draft);
  requirePositive("section area", area);
  LewisForm f;
  f.half_breadth_ratio = breadth / (2.0 * draft);
  const double h0 = f.half_breadth_ratio;
  // Simple (non-looping) Lewis contours need sigma in these bounds [J92].
  const double sigma_min = 3.0 * kPi / 32.0 * (h0 <= 1.0 ? 2.0 - h0 : 2.0 - 1.0 / h0);
  const double sigma_max = kPi / 32.0 * (10.0 + h0 + 1.0 / h0);
  f.area_coefficient = std::clamp(area / (breadth * draft), sigma_min, sigma_max);
  const double c = (h0 - 1.0) / (h0 + 1.0);
  const double s4 = 4.0 * f.area_coefficient / kPi;
  const double d1 = (3.0 + s4) + (1.0 - s4) * c * c;
  f.a3 = (3.0 - d1 + std::sqrt(std::max(0.0, 9.0 - 2.0 * d1))) / d1;
  f.a1 = (1.0 + f.a3) * c;
  f.scale = 0.5 * breadth / (1.0 + f.a1 + f.a3);
  return f;
}

double bilgeRadius(double breadth, double draft, double area) {
  const double sigma = area / (breadth * draft);
  if (!(sigma < 1.0)) return 0.0;
  const double h0 = breadth / (2.0 * draft);
  const double radius = 2.0 * draft * std::sqrt(h0 * (1.0 - sigma) / (4.0 - kPi));  // area deficit (4-pi)R^2/2
  return std::min({radius, draft, 0.5 * breadth});
}

double bilgeKeelRadiusEstimate(double breadth, double draft, double area, double roll_axis_below_waterline) {
  const double r = bilgeRadius(breadth, draft, area);
  const double inset = (1.0 - std::sqrt(0.5)) * r;  // from the corner to the 45-degree point
  return std::hypot(0.5 * breadth - inset, draft - roll_axis_below_waterline - inset);
}

double ikedaEddyCoefficient(double breadth, double draft, double area, double roll_axis_below_waterline) {
  requirePositive("section breadth", breadth);
  requirePositive("section draft", draft);
  requirePositive("section area", area);
  const auto c_r = eddyCoefficient(breadth, draft, area, roll_axis_below_waterline);
  if (!c_r)
    throw std::invalid_argument("ikedaEddyCoefficient: section outside the method (sigma > 1 or axis below keel)");
  return *c_r;
}

double ikedaVelocityRatio(double breadth, double draft, double area, double roll_axis_below_waterline) {
  const double og_ratio = roll_axis_below_waterline / draft;
  if (!(og_ratio < 1.0)) throw std::invalid_argument("ikedaVelocityRatio: roll axis below the keel");
  return velocityRatio(lewisForm(breadth, draft, area), draft, og_ratio);
}

BilgeKeelPressureIntegrals bilgeKeelPressureIntegrals(double h0, double m1, double m2, double s0) {
  // [H81 eqs. 2.31-2.33; ITTC 2.2.5.1], lengths in units of d. m4^3/(3(H0 - 0.215 m1)) in B is the
  // bottom term of the same linear pressure model that gives m5 and m6 (derivation in docs).
  const double m3 = 1.0 - m1 - m2;             // depth of the bilge-circle centre below G
  const double m4 = h0 - m1;                   // half breadth of the flat bottom
  const double bottom_path = h0 - 0.215 * m1;  // centreline to keel along the hull (pi/4 arc: 0.785 m1)
  const double side_path = 1.0 - 0.215 * m1;   // waterline to keel along the hull
  const double m5 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 * h0 + 0.0106) * m1) / (bottom_path * side_path);
  const double m6 = (0.414 * h0 + 0.0651 * m1 * m1 - (0.382 + 0.0106 * h0) * m1) / (bottom_path * side_path);
  double m7 = 0.0, m8 = 0.0;
  if (s0 > kQuarterPi * m1) {
    m7 = s0 - kQuarterPi * m1;
    m8 = m7 + 0.414 * m1;
  } else if (m1 > 0.0) {
    m8 = 1.414 * m1 * (1.0 - std::cos(s0 / m1));
  }
  BilgeKeelPressureIntegrals out;
  out.negative = (m3 + m4) * m8 - m7 * m7;
  out.positive = m4 * m4 * m4 / (3.0 * bottom_path) + (1.0 - m1) * (1.0 - m1) * (2.0 * m3 - m2) / (6.0 * side_path) +
                 m1 * (m3 * m5 + m4 * m6);
  return out;
}

double bilgeKeelNormalDampingPerLength(double width, double radius, double area_coefficient, double omega,
                                       double roll_amplitude, double density) {
  // (8/(3pi)) rho r^3 omega phi_a b f^2 C_D with C_D = 22.5 b / (pi r phi_a f) + 2.4 [IKHT; H81 eq.
  // 2.26], expanded so that phi_a = 0 is regular; f^2 because the drag goes with (f r phi')^2.
  const double f = bilgeVelocityFactor(area_coefficient);
  return kEightThirdPi * density * omega *
         (22.5 / kPi * radius * radius * width * width * f +
          2.4 * std::pow(radius, 3) * roll_amplitude * width * f * f);
}

double bilgeKeelHullPressureDampingPerLength(double breadth, double draft, double area, double width, double radius,
                                             double og, double omega, double roll_amplitude, double density) {
  const double d = draft;
  const double f = bilgeVelocityFactor(area / (breadth * draft));
  const double negative_length = 0.3 * kPi * f * radius * roll_amplitude + 1.95 * width;  // S0 [H81 eq. 2.32]
  const BilgeKeelPressureIntegrals integrals = bilgeKeelPressureIntegrals(
      breadth / (2.0 * d), bilgeRadius(breadth, d, area) / d, og / d, negative_length / d);
  // Cp+ = 1.2, Cp- = -22.5 b/(pi r phi_a f) - 1.2; phi_a (-A Cp- + B Cp+) expanded for phi_a = 0.
  const double bracket = integrals.negative * (22.5 * width / (kPi * radius * f) + 1.2 * roll_amplitude) +
                         1.2 * integrals.positive * roll_amplitude;
  return kFourThirdPi * density * radius * radius * d * d * omega * f * f * bracket;
}

double eddySpeedFactor(double omega, double length, double speed) {
  if (!(speed > 0.0)) return 1.0;
  const double k = 0.04 * omega * length / speed;  // 0.04 K, K = omega L / U [IHT]
  return k * k / (1.0 + k * k);
}

}  // namespace drift_seakeeping::core
