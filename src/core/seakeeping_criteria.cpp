// Seakeeping criteria (see seakeeping_criteria.hpp).
#include "drift_seakeeping/seakeeping_criteria.hpp"

#include <algorithm>
#include <cmath>

namespace drift_seakeeping::core {

namespace {

struct QuantityInfo {
  CriterionQuantity quantity;
  const char* name;
};
const QuantityInfo kQuantities[] = {
    {CriterionQuantity::kRmsVerticalAcceleration, "rms_vertical_acceleration"},
    {CriterionQuantity::kRmsLateralAcceleration, "rms_lateral_acceleration"},
    {CriterionQuantity::kRmsRoll, "rms_roll"},
    {CriterionQuantity::kRmsPitch, "rms_pitch"},
    {CriterionQuantity::kSlammingProbability, "slamming_probability"},
    {CriterionQuantity::kDeckWetnessProbability, "deck_wetness_probability"},
};

CriterionQuantity parseQuantity(const std::string& text, const std::string& path) {
  std::string allowed;
  for (const QuantityInfo& q : kQuantities) {
    if (text == q.name) return q.quantity;
    allowed += std::string(allowed.empty() ? "" : ", ") + q.name;
  }
  throw ConfigError(path + ": unknown quantity '" + text + "' (allowed: " + allowed + ")");
}

bool isAcceleration(CriterionQuantity q) {
  return q == CriterionQuantity::kRmsVerticalAcceleration || q == CriterionQuantity::kRmsLateralAcceleration;
}
bool isAngle(CriterionQuantity q) { return q == CriterionQuantity::kRmsRoll || q == CriterionQuantity::kRmsPitch; }

// Factor from the given unit to SI for this quantity.
double unitFactor(CriterionQuantity q, const std::string& unit, double gravity, const std::string& path) {
  if (isAcceleration(q)) {
    if (unit.empty() || unit == "m/s^2") return 1.0;
    if (unit == "g") return gravity;
    throw ConfigError(path + ": unit '" + unit + "' is not an acceleration (allowed: m/s^2, g)");
  }
  if (isAngle(q)) {
    if (unit.empty() || unit == "deg") return kPi / 180.0;
    if (unit == "rad") return 1.0;
    throw ConfigError(path + ": unit '" + unit + "' is not an angle (allowed: deg, rad)");
  }
  if (unit.empty() || unit == "-") return 1.0;
  throw ConfigError(path + ": unit '" + unit + "' is not allowed for a probability (allowed: -)");
}

// Ochi's (1964) threshold re-entry velocity for slamming, 0.093 sqrt(g L) [m/s].
double ochiThresholdVelocity(const HullDescription& d) {
  return 0.093 * std::sqrt(d.water.gravity * d.hull.length_between_perpendiculars);
}

// Fills the point-dependent geometry of a criterion (index, local draft, freeboard).
void attachPoint(Criterion& c, const std::vector<ResponsePoint>& points, const HullDescription& d,
                 const std::string& path) {
  if (!criterionNeedsPoint(c.quantity)) return;
  c.point_index = findPoint(points, c.point, path);
  const ResponsePoint& p = points[c.point_index];
  c.local_draft = localDraft(d.hull, p.x);
  c.freeboard = p.z - d.hull.draft;
  if (c.quantity == CriterionQuantity::kSlammingProbability && !(c.local_draft > 0.0))
    throw ConfigError(path + ": point '" + p.name + "' at x = " + numberText(p.x) +
                      " m has no local draft (outside the hull or keel above the waterline)");
  if (c.quantity == CriterionQuantity::kDeckWetnessProbability && !(c.freeboard > 0.0))
    throw ConfigError(path + ": point '" + p.name + "' at z = " + numberText(p.z) +
                      " m is not above the draft " + numberText(d.hull.draft) + " m (no freeboard)");
}

Criterion parseCriterion(const ConfigNode& node, const std::string& path, const std::vector<ResponsePoint>& points,
                         const HullDescription& d) {
  requireMap(node, path);
  node.requireOnlyKeys({"name", "quantity", "point", "limit", "unit", "threshold_velocity", "include_gravity"}, path);
  Criterion c;
  c.quantity = parseQuantity(node.at("quantity", path).asString(childPath(path, "quantity")), childPath(path, "quantity"));
  const ConfigNode* point = node.find("point");
  if (criterionNeedsPoint(c.quantity)) {
    if (!point || point->isNull()) throw ConfigError(childPath(path, "point") + ": missing (" +
                                                     criterionQuantityName(c.quantity) + " is evaluated at a point)");
    c.point = point->asString(childPath(path, "point"));
  } else if (point && !point->isNull()) {
    throw ConfigError(childPath(path, "point") + ": " + criterionQuantityName(c.quantity) + " is a motion at G, not at a point");
  }
  const ConfigNode* unit = node.find("unit");
  const std::string unit_text = unit && !unit->isNull() ? unit->asString(childPath(path, "unit")) : "";
  const double limit = numberAt(node, "limit", path);
  requirePositive(limit, childPath(path, "limit"), "");
  c.limit = limit * unitFactor(c.quantity, unit_text, d.water.gravity, childPath(path, "unit"));
  if (c.quantity == CriterionQuantity::kSlammingProbability || c.quantity == CriterionQuantity::kDeckWetnessProbability)
    if (c.limit >= 1.0) throw ConfigError(childPath(path, "limit") + ": a probability must be < 1, got " + numberText(limit));
  c.threshold_velocity = numberOr(node, "threshold_velocity", path, ochiThresholdVelocity(d));
  if (node.has("threshold_velocity") && c.quantity != CriterionQuantity::kSlammingProbability)
    throw ConfigError(childPath(path, "threshold_velocity") + ": only for slamming_probability");
  requirePositive(c.threshold_velocity, childPath(path, "threshold_velocity"), " m/s");
  if (const ConfigNode* gravity = node.find("include_gravity"); gravity && !gravity->isNull()) {
    if (c.quantity != CriterionQuantity::kRmsLateralAcceleration)
      throw ConfigError(childPath(path, "include_gravity") + ": only for rms_lateral_acceleration");
    c.include_gravity = gravity->asBool(childPath(path, "include_gravity"));
  }
  const ConfigNode* name = node.find("name");
  c.name = name && !name->isNull() ? name->asString(childPath(path, "name"))
                                   : criterionQuantityName(c.quantity) + (c.point.empty() ? "" : "@" + c.point);
  attachPoint(c, points, d, childPath(path, "point"));
  return c;
}

// Linear in Lpp between the values at two lengths, constant outside (NORDFORSK 1987 end values).
double lengthInterpolated(double length, double short_length, double short_value, double long_length,
                          double long_value) {
  const double t = std::clamp((length - short_length) / (long_length - short_length), 0.0, 1.0);
  return short_value + t * (long_value - short_value);
}

}  // namespace

std::string criterionQuantityName(CriterionQuantity quantity) {
  for (const QuantityInfo& q : kQuantities)
    if (q.quantity == quantity) return q.name;
  return "unknown";
}

bool criterionNeedsPoint(CriterionQuantity quantity) { return !isAngle(quantity); }

std::vector<Criterion> nordforskCriteria(const std::vector<ResponsePoint>& points, const HullDescription& d,
                                         const std::string& path) {
  const double g = d.water.gravity;
  const double length = d.hull.length_between_perpendiculars;
  auto make = [&](const std::string& name, CriterionQuantity q, const std::string& point, double limit) {
    Criterion c;
    c.name = name;
    c.quantity = q;
    c.point = point;
    c.limit = limit;
    c.threshold_velocity = ochiThresholdVelocity(d);
    if (criterionNeedsPoint(q)) {
      for (const ResponsePoint& p : points)
        if (p.name == point) {
          attachPoint(c, points, d, path + " (default NORDFORSK set, point '" + point + "')");
          return c;
        }
      throw ConfigError(path + ": the default NORDFORSK criteria need point '" + point +
                        "' in the points list (or give a criteria list)");
    }
    return c;
  };
  // Faltinsen (1990) Table 8.1, merchant ships (NORDFORSK 1987).
  return {
      make("vertical_acceleration_fp", CriterionQuantity::kRmsVerticalAcceleration, "bow",
           lengthInterpolated(length, 100.0, 0.275, 330.0, 0.05) * g),
      make("vertical_acceleration_bridge", CriterionQuantity::kRmsVerticalAcceleration, "bridge", 0.15 * g),
      make("lateral_acceleration_bridge", CriterionQuantity::kRmsLateralAcceleration, "bridge", 0.12 * g),
      make("roll", CriterionQuantity::kRmsRoll, "", 6.0 * kPi / 180.0),
      make("slamming", CriterionQuantity::kSlammingProbability, "forefoot",
           lengthInterpolated(length, 100.0, 0.03, 300.0, 0.01)),
      make("deck_wetness", CriterionQuantity::kDeckWetnessProbability, "bow", 0.05),
  };
}

std::vector<Criterion> parseCriteria(const ConfigNode* node, const std::string& path,
                                     const std::vector<ResponsePoint>& points, const HullDescription& d) {
  if (!node || node->isNull()) return nordforskCriteria(points, d, path);
  if (node->type() == ConfigNode::Type::kString) {
    const std::string set = node->asString(path);
    if (set == "nordforsk_1987") return nordforskCriteria(points, d, path);
    throw ConfigError(path + ": unknown criteria set '" + set + "' (allowed: nordforsk_1987, or a list)");
  }
  requireList(*node, path);
  if (node->size() == 0) throw ConfigError(path + ": the list is empty");
  std::vector<Criterion> out;
  for (size_t i = 0; i < node->size(); ++i) out.push_back(parseCriterion((*node)[i], indexPath(path, i), points, d));
  return out;
}

double slammingProbability(double m0, double m2, double local_draft, double threshold_velocity) {
  if (!(m0 > 0.0) || !(m2 > 0.0)) return 0.0;
  // Ochi (1964): relative motion and velocity are independent Gaussian processes at one instant,
  // their amplitudes Rayleigh distributed: P = exp(-T^2/(2 m0) - v_th^2/(2 m2)).
  return std::exp(-local_draft * local_draft / (2.0 * m0) - threshold_velocity * threshold_velocity / (2.0 * m2));
}

double deckWetnessProbability(double m0, double freeboard) {
  if (!(m0 > 0.0)) return 0.0;
  return std::exp(-freeboard * freeboard / (2.0 * m0));  // Rayleigh exceedance of F
}

std::vector<CriterionResult> evaluateCriteria(const std::vector<Criterion>& criteria, const PointSeaResponse& r) {
  std::vector<CriterionResult> out;
  for (const Criterion& c : criteria) {
    CriterionResult result{c.name, c.point, 0.0, c.limit, 0.0};
    const bool at_point = criterionNeedsPoint(c.quantity);
    if (at_point && c.point_index >= r.points.size())
      throw std::invalid_argument("criteria: '" + c.name + "' refers to point " + std::to_string(c.point_index) +
                                  " but the response has " + std::to_string(r.points.size()) + " points");
    const std::vector<ResponseStatisticsOne>* p = at_point ? &r.points[c.point_index] : nullptr;
    switch (c.quantity) {
      case CriterionQuantity::kRmsVerticalAcceleration: result.value = (*p)[kAccelerationZ].rms; break;
      case CriterionQuantity::kRmsLateralAcceleration:
        result.value = (*p)[c.include_gravity ? kSpecificForceY : kAccelerationY].rms;
        break;
      case CriterionQuantity::kRmsRoll: result.value = r.modes[kMotionRoll].rms; break;
      case CriterionQuantity::kRmsPitch: result.value = r.modes[kMotionPitch].rms; break;
      case CriterionQuantity::kSlammingProbability:
        result.value = slammingProbability((*p)[kRelativeMotion].m0, (*p)[kRelativeMotion].m2, c.local_draft,
                                           c.threshold_velocity);
        break;
      case CriterionQuantity::kDeckWetnessProbability:
        result.value = deckWetnessProbability((*p)[kRelativeMotion].m0, c.freeboard);
        break;
    }
    result.ratio = result.value / c.limit;
    out.push_back(result);
  }
  return out;
}

}  // namespace drift_seakeeping::core
