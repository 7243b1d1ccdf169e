// Viscous roll damping in the equations of motion (see viscous_roll_damping.hpp).
#include "drift_seakeeping/viscous_roll_damping.hpp"

#include <algorithm>
#include <cmath>

#include "drift_seakeeping/interpolation.hpp"

namespace drift_seakeeping::core {
namespace {

// Bilge-keel width and root distance from the roll axis at a strip, interpolated linearly along
// the attachment stations; zero outside them. A strip whose mid-point lies within the stations
// gets the keel over its full spacing, so the keel length is rounded to whole strips (known
// limitation, docs/theory/ROLL_DAMPING.md section 6).
void bilgeKeelAt(const BilgeKeels& keels, double x_from_ap, double draft, double roll_axis_height,
                 RollDampingSection& section) {
  if (keels.stations.size() < 1 || keels.width <= 0.0) return;
  std::vector<double> xs, ys, zs;
  for (const auto& s : keels.stations) {
    xs.push_back(s.x);
    ys.push_back(s.y);
    zs.push_back(s.z - draft);  // height above the waterline
  }
  if (x_from_ap < xs.front() || x_from_ap > xs.back()) return;
  const double y = xs.size() > 1 ? interpolateLinear(xs, ys, x_from_ap) : ys.front();
  const double z = xs.size() > 1 ? interpolateLinear(xs, zs, x_from_ap) : zs.front();
  section.bilge_keel_width = keels.width;
  section.bilge_keel_radius = std::hypot(y, z - roll_axis_height);
}

}  // namespace

std::string rollDampingModelName(RollDampingModel model) {
  switch (model) {
    case RollDampingModel::kIkeda:
      return "ikeda";
    case RollDampingModel::kFractionOfCritical:
      return "fraction_of_critical";
    case RollDampingModel::kNone:
      return "none";
  }
  return "unknown";
}

void validateRollDampingOptions(const RollDampingOptions& options, const std::string& path) {
  if (!(options.fraction_of_critical >= 0.0 && options.fraction_of_critical < 1.0))
    throw ConfigError(childPath(path, "fraction_of_critical") + ": must be in [0, 1), got " +
                      numberText(options.fraction_of_critical));
  requirePositive(options.linearization_wave_amplitude, childPath(path, "linearization_wave_amplitude"), " m");
  if (!(options.roll_amplitude >= 0.0 && options.roll_amplitude < 0.5 * kPi))
    throw ConfigError(childPath(path, "roll_amplitude") + ": must be in [0, pi/2) rad, got " +
                      numberText(options.roll_amplitude));
}

ViscousRollDamping::ViscousRollDamping(const HullDescription& description, const RollDampingOptions& options,
                                       const Hydrostatics& hydrostatics, const StripSet& strips)
    : options_(options) {
  validateRollDampingOptions(options_, "roll_damping");
  c44_ = hydrostatics.restoring(kRoll, kRoll);
  i44_ = hydrostatics.mass_matrix(kRoll, kRoll);
  const double draft = description.hull.draft;
  const double roll_axis_height = description.mass.kg - draft;
  base_.length = description.hull.length_between_perpendiculars;
  base_.breadth = hydrostatics.max_waterline_breadth;
  base_.draft = draft;
  base_.block_coefficient = hydrostatics.block_coefficient;
  base_.midship_coefficient = hydrostatics.midship_coefficient;
  base_.roll_axis_below_waterline = -roll_axis_height;
  base_.water = description.water;
  for (const StripSection& strip : strips.strips) {
    if (strip.contour.pieces.empty() || strip.area <= 0.0) continue;
    RollDampingSection s;
    s.x = strip.position;
    s.spacing = strip.spacing;
    s.waterline_breadth = strip.waterline_breadth;
    s.draft = strip.contour.draft();
    s.area = strip.area;
    bilgeKeelAt(description.hull.bilge_keels, strip.position + strips.reference_x, draft, roll_axis_height, s);
    base_.sections.push_back(s);
  }
  base_ = withEddyCoefficients(base_);  // C_R once: the sections and the roll axis are fixed
}

IkedaInput ViscousRollDamping::ikedaInput(double speed) const {
  IkedaInput input = base_;
  input.speed = speed;
  return input;
}

double ViscousRollDamping::naturalRollFrequency(const RollDampingRequest& request) const {
  // omega^2 = C44 / (I44 + A44(omega)), fixed point from the dry estimate
  double omega = std::sqrt(c44_ / i44_);
  for (int i = 0; i < 50; ++i) {
    const double a44 = request.radiation_at(omega).added_mass(kRoll, kRoll);
    const double next = std::sqrt(c44_ / (i44_ + std::max(0.0, a44)));
    if (std::abs(next - omega) < 1e-10 * omega) return next;
    omega = 0.5 * (omega + next);
  }
  return omega;
}

double ViscousRollDamping::linearDamping(const RollDampingRequest& request) const {
  if (options_.model != RollDampingModel::kFractionOfCritical || c44_ <= 0.0) return 0.0;
  const double omega = naturalRollFrequency(request);
  const ShipCoefficients at_resonance = request.radiation_at(omega);
  return fractionOfCriticalRollDamping(options_.fraction_of_critical, c44_,
                                       i44_ + at_resonance.added_mass(kRoll, kRoll),
                                       at_resonance.damping(kRoll, kRoll));
}

RollDampedMotions ViscousRollDamping::solveWithEquivalentRollDamping(const MotionEquations& equations,
                                                                     double linear_damping, double speed) const {
  RollDampedMotions out;
  if (options_.model != RollDampingModel::kIkeda) {
    out.damping = linear_damping;
    out.motions = solveMotions(equations, out.damping);
    return out;
  }
  const IkedaInput input = ikedaInput(speed);  // C_R cached: one evaluation is about 1 us
  const double omega = std::abs(equations.encounter_frequency);
  const std::function<double(double)> damping_at = [&input, omega](double roll_amplitude) {
    return ikedaRollDamping(input, omega, roll_amplitude).total();
  };
  if (options_.roll_amplitude > 0.0) {
    out.damping = damping_at(options_.roll_amplitude);
    out.motions = solveMotions(equations, out.damping);
    return out;
  }
  const double wave_amplitude = options_.linearization_wave_amplitude;
  const RollAmplitudeSolution solution = solveRollAmplitude(damping_at, [&](double damping) {
    return std::abs(solveMotions(equations, damping)(kMotionRoll)) * wave_amplitude;
  });
  // without convergence its damping is still the best estimate found: used, and reported
  out.damping = solution.damping;
  out.converged = solution.converged;
  out.motions = solveMotions(equations, out.damping);
  return out;
}

}  // namespace drift_seakeeping::core
