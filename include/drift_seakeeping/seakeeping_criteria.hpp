// Seakeeping criteria: limits on point responses and motions in a sea state, each reported as
// value, limit and ratio value/limit (> 1 = exceeded). docs/reference/OPERABILITY.md section 3.
//
// Quantities (the `quantity` key of a `criteria` entry):
//   rms_vertical_acceleration   RMS of acceleration_z at `point` [m/s^2]
//   rms_lateral_acceleration    RMS of acceleration_y at `point` [m/s^2] (kinematic); with
//                               `include_gravity: true` of specific_force_y = a_y + g roll, what a
//                               ship-fixed accelerometer senses
//   rms_roll, rms_pitch         RMS of the motion at G [rad]
//   slamming_probability        probability per relative-motion cycle at `point` that the keel
//                               emerges (relative motion > local draft) AND re-enters with a
//                               relative velocity above `threshold_velocity` (Ochi 1964):
//                               P = exp(-T^2 / (2 m0_r) - v_th^2 / (2 m0_v)), m0_v = m2_r,
//                               T = localDraft(x of the point) [m]; v_th default 0.093 sqrt(g Lpp).
//   deck_wetness_probability    probability per cycle that the relative motion exceeds the local
//                               freeboard F = z_point - draft (point on the deck edge):
//                               P = exp(-F^2 / (2 m0_r)) (Rayleigh exceedance of the amplitude).
// Motion-sickness incidence (ISO 2631 / O'Hanlon & McCauley) is not implemented.
//
// Default set (no `criteria` key, or `criteria: nordforsk_1987`): the NORDFORSK (1987) general
// operability limiting criteria for merchant ships, as tabulated by Faltinsen (1990), "Sea Loads on
// Ships and Offshore Structures", Cambridge University Press, Table 8.1 (reproduced from
// NORDFORSK 1987, "Assessment of Ship Performance in a Seaway", Nordic Co-operative Project; the
// values are the textbook table's as recalled, not checked against a copy of either):
//   RMS vertical acceleration at the FP   0.275 g (Lpp <= 100 m) ... 0.05 g (Lpp >= 330 m)
//   RMS vertical acceleration at bridge   0.15 g
//   RMS lateral acceleration at bridge    0.12 g
//   RMS roll                              6.0 deg
//   probability of slamming               0.03 (Lpp <= 100 m) ... 0.01 (Lpp >= 300 m)
//   probability of deck wetness           0.05
// Between the two lengths the limits are interpolated linearly in Lpp (our reading of the
// table's two end values). The points used are `bow` (FP, on deck), `bridge` and `forefoot`
// (keel, 0.1 Lpp aft of the FP: the slamming station).
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/point_motions.hpp"

namespace drift_seakeeping::core {

enum class CriterionQuantity {
  kRmsVerticalAcceleration,
  kRmsLateralAcceleration,
  kRmsRoll,
  kRmsPitch,
  kSlammingProbability,
  kDeckWetnessProbability,
};

/// "rms_vertical_acceleration", ... (file comment).
std::string criterionQuantityName(CriterionQuantity quantity);
/// Whether the quantity is evaluated at a point (false: a motion at G).
bool criterionNeedsPoint(CriterionQuantity quantity);

/// One limit, in SI units (accelerations m/s^2, angles rad, probabilities per cycle).
struct Criterion {
  std::string name;               ///< label in outputs (default "<quantity>@<point>")
  CriterionQuantity quantity = CriterionQuantity::kRmsRoll;
  std::string point;              ///< point name (empty for roll/pitch)
  size_t point_index = 0;         ///< index into the point list (set by the parser)
  double limit = 0.0;             ///< > 0, SI
  double threshold_velocity = 0.0;///< slamming only: v_th [m/s] > 0
  double local_draft = 0.0;       ///< slamming only: [m] from the hull at the point's x
  double freeboard = 0.0;         ///< deck wetness only: z_point - draft [m]
  bool include_gravity = false;   ///< lateral acceleration only: use a_y + g roll
};

/// Parses the `criteria` entry (null/absent or "nordforsk_1987": the default set; else a list of
/// {quantity, point?, limit, unit?, threshold_velocity?, include_gravity?, name?}). Units: accelerations "m/s^2"
/// (default) or "g"; angles "deg" (default) or "rad"; probabilities "-" only. Throws ConfigError
/// naming the field (unknown point, missing point, limit not finite or <= 0, unknown quantity).
std::vector<Criterion> parseCriteria(const ConfigNode* node, const std::string& path,
                                     const std::vector<ResponsePoint>& points, const HullDescription& description);

/// The NORDFORSK (1987) merchant-ship set for this hull (file comment); needs the points bow,
/// bridge and forefoot (ConfigError "<path>: the default NORDFORSK criteria need point ...").
std::vector<Criterion> nordforskCriteria(const std::vector<ResponsePoint>& points, const HullDescription& description,
                                         const std::string& path = "criteria");

/// Ochi's slamming probability per cycle from the relative-motion moments m0 [m^2], m2 [m^2/s^2],
/// the local draft T [m] and threshold velocity v_th [m/s]. 0 when m0 = 0.
double slammingProbability(double m0, double m2, double local_draft, double threshold_velocity);
/// Deck-wetness probability per cycle, exp(-F^2 / (2 m0)); 0 when m0 = 0.
double deckWetnessProbability(double m0, double freeboard);

struct CriterionResult {
  std::string name;
  std::string point;   ///< empty for motions at G
  double value = 0.0;  ///< SI, like the limit
  double limit = 0.0;
  double ratio = 0.0;  ///< value / limit
};

/// Evaluates each criterion on a sea response (pointSeaResponse with the same point list).
std::vector<CriterionResult> evaluateCriteria(const std::vector<Criterion>& criteria, const PointSeaResponse& response);

}  // namespace drift_seakeeping::core
