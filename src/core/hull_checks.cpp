// Checks of a hull description against its hull and hydrostatics (see hull_checks.hpp).
#include "drift_seakeeping/hull_checks.hpp"

#include <algorithm>
#include <cmath>

namespace drift_seakeeping::core {
namespace {

// Relative tolerances of the consistency warnings (mass and LCG against the hull).
constexpr double kMassWarningFraction = 0.01;  // |m - rho V| / (rho V)
constexpr double kLcgWarningFraction = 0.01;   // |LCG - LCB| / Lpp
// Gross implausibility (implausibleHullFindings): the given mass 20 % from rho V; a static trim
// that lifts or sinks an end by more than half the draft; GM_T below 0 or above the breadth.
constexpr double kImplausibleMassFraction = 0.2;
constexpr double kImplausibleEndDraftFraction = 0.5;
// Bilge-keel attachment points farther than this fraction of the breadth from the hull surface
// give a warning.
constexpr double kBilgeKeelDistanceFraction = 0.02;

std::string stationText(double x) { return "station x = " + numberText(x) + " m"; }

// Distance [m] from the point (y, z) (half-breadth, height above base) to a half-section polyline.
double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  double best = 1e300;
  for (size_t k = 0; k + 1 < line.size(); ++k) {
    const Eigen::Vector2d e = line[k + 1] - line[k];
    const double len2 = e.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - line[k]).dot(e) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (line[k] + t * e - p).norm());
  }
  return best;
}

}  // namespace

std::vector<std::string> hullConsistencyWarnings(const HullDescription& description, const Hull& hull,
                                                 const Hydrostatics& hs) {
  const MassProperties& mass = description.mass;
  const Water& water = description.water;
  std::vector<std::string> warnings;
  for (int i : hull.drySections())
    warnings.push_back(indexPath("hull.sections", i) + " (" + stationText(hull.geometry().sections[i].x) +
                       ") lies wholly above the draft and is not part of the wetted hull");
  const double rho_v = hs.displacement_mass;
  if (mass.displacement_given && std::abs(mass.displacement_mass - rho_v) > kMassWarningFraction * rho_v)
    warnings.push_back("mass.displacement: " + numberText(mass.displacement_mass) +
                       " kg differs from rho V = " + numberText(rho_v) + " kg (rho " + numberText(water.density) +
                       " kg/m3, V " + numberText(hs.volume) + " m3) by " +
                       numberText(100.0 * (mass.displacement_mass - rho_v) / rho_v) +
                       " %; the equations of motion use the given mass, the restoring uses rho V");
  const double lpp = hull.lengthBetweenPerpendiculars();
  if (std::abs(mass.lcg - hs.lcb) > kLcgWarningFraction * lpp)
    warnings.push_back("mass.lcg: " + numberText(mass.lcg) + " m differs from the computed LCB " + numberText(hs.lcb) +
                       " m by more than 1 % of Lpp; the ship would not float at even keel");
  if (hs.gm_transverse <= 0.0)
    warnings.push_back("mass.kg: the transverse metacentric height GM_T = " + numberText(hs.gm_transverse) +
                       " m is not positive (KM_T = " + numberText(hs.km_transverse) +
                       " m): the hull is unstable in roll");
  const auto& keels = description.hull.bilge_keels.stations;
  for (size_t i = 0; i < keels.size(); ++i) {
    const double distance = distanceToPolyline({keels[i].y, keels[i].z}, hull.halfSection(keels[i].x));
    if (distance > kBilgeKeelDistanceFraction * hs.max_waterline_breadth)
      warnings.push_back(indexPath("hull.bilge_keels.stations", i) + ": the attachment point (y = " +
                         numberText(keels[i].y) + ", z = " + numberText(keels[i].z) + " m) is " + numberText(distance) +
                         " m from the hull surface at x = " + numberText(keels[i].x) + " m");
  }
  return warnings;
}

std::vector<std::string> implausibleHullFindings(const HullDescription& description, const Hydrostatics& hs) {
  const MassProperties& mass = description.mass;
  const double draft = description.hull.draft;
  const double lpp = description.hull.length_between_perpendiculars;
  std::vector<std::string> findings;
  const double rho_v = hs.displacement_mass;
  if (mass.displacement_given && std::abs(mass.displacement_mass - rho_v) > kImplausibleMassFraction * rho_v)
    findings.push_back("mass.displacement: " + numberText(mass.displacement_mass) + " kg is " +
                       numberText(100.0 * (mass.displacement_mass - rho_v) / rho_v) + " % from rho V = " +
                       numberText(rho_v) + " kg of the hull at its draft (V " + numberText(hs.volume) +
                       " m3): more than " + numberText(100.0 * kImplausibleMassFraction) +
                       " %, the hull would not float at its draft");
  // static trim angle (LCG - LCB) / GM_L lifts one end and sinks the other by Lpp/2 times it
  const double end_draft_change = hs.gm_longitudinal > 0.0 ? 0.5 * lpp * std::abs(mass.lcg - hs.lcb) / hs.gm_longitudinal
                                                           : 0.0;
  if (end_draft_change > kImplausibleEndDraftFraction * draft)
    findings.push_back("mass.lcg: " + numberText(mass.lcg) + " m is " + numberText(mass.lcg - hs.lcb) +
                       " m from the LCB " + numberText(hs.lcb) + " m: the static trim (GM_L " +
                       numberText(hs.gm_longitudinal) + " m) would move the ends by " + numberText(end_draft_change) +
                       " m, more than half the draft " + numberText(draft) + " m");
  if (hs.gm_transverse < 0.0)
    findings.push_back("mass.kg: " + numberText(mass.kg) + " m gives GM_T = " + numberText(hs.gm_transverse) +
                       " m (KM_T = " + numberText(hs.km_transverse) +
                       " m): the hull capsizes, it has no upright equilibrium to linearise about");
  if (hs.gm_transverse > hs.max_waterline_breadth)
    findings.push_back("mass.kg: " + numberText(mass.kg) + " m gives GM_T = " + numberText(hs.gm_transverse) +
                       " m, more than the waterline breadth " + numberText(hs.max_waterline_breadth) +
                       " m (KM_T = " + numberText(hs.km_transverse) + " m)");
  return findings;
}

void validateFloating(const Hydrostatics& hs) {
  if (!(hs.volume > 0.0))
    throw ConfigError("hull: the displaced volume is " + numberText(hs.volume) +
                      " m^3 (every half-breadth below the draft is 0?): the hull does not float");
  if (!(hs.waterplane_area > 0.0))
    throw ConfigError("hull: the waterplane area at the draft is " + numberText(hs.waterplane_area) +
                      " m^2: a hull without waterplane has no heave or roll restoring");
  // |GM_T| below 1e-3 B: roll restoring within rounding of zero (no natural roll frequency)
  if (!(std::abs(hs.gm_transverse) >= 1e-3 * hs.max_waterline_breadth))
    throw ConfigError("mass.kg: the transverse metacentric height GM_T = " + numberText(hs.gm_transverse) +
                      " m is zero (KM_T = " + numberText(hs.km_transverse) + " m): the hull has no roll restoring");
}

HullDescription completeHullDescription(HullGeometry hull, MassProperties mass, Water water) {
  validateHullGeometry(hull);
  validateWater(water);
  validateMassProperties(mass, hull);
  const Hull model(hull);
  const Hydrostatics hydrostatics = computeHydrostatics(model, mass, water);
  validateFloating(hydrostatics);
  if (!mass.displacement_given) mass.displacement_mass = hydrostatics.displacement_mass;
  HullDescription description;
  description.hull = std::move(hull);
  description.mass = mass;
  description.water = water;
  return description;
}

HullDescription parseHullDescription(const ConfigNode& root) {
  HullDescription parts = parseHullDescriptionParts(root);
  return completeHullDescription(std::move(parts.hull), parts.mass, parts.water);
}

}  // namespace drift_seakeeping::core
