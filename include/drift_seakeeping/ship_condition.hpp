// The operating condition of a request (speed, drift angle, wave heading), the id of the method
// it is computed with, and the one rule on the drift angle every entry point applies: the ship
// moves ahead through the water, |beta| < pi/2 (conventions.hpp, "Drift"). The CLI, the node's
// navigation input, the strip cuts and the model's requests all check it with the functions below.
#pragma once

#include <string>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

/// A number as the limits' messages print it (6 significant digits, "0.523599", "1e+06").
std::string limitText(double value);

/// The method of a request: the ids of the built-in methods; names and implementations:
/// drift_method.hpp. A method added to the registry (registerDriftMethod) has an id of its own,
/// kFirstAddedMethodId or above.
enum class StripMethod : int { kStrip, kAlternativeStrip, kDriftCorrection };
constexpr int kFirstAddedMethodId = 100;

/// Operating condition.
struct ShipCondition {
  double speed = 0.0;         ///< U [m/s] through the water along the track, >= 0
  double drift_angle = 0.0;   ///< beta [rad] = atan2(v, u), > 0 moving towards port, |beta| < pi/2
  double wave_heading = kPi;  ///< mu [rad], from body +x to the wave travel direction, CCW
};

/// Largest magnitude of an angle [rad] taken before it is wrapped (headings, wave directions):
/// 10 000 rad are 1592 turns, more than any unwrapped yaw a navigation stack accumulates, and
/// wrapping keeps ~1e-12 rad of precision there; 1e17 rad wraps to an arbitrary angle.
constexpr double kMaxAngleMagnitude = 1e4;

/// The drift-angle rule: beta is finite and |beta| < pi/2, i.e. the ship moves ahead through the
/// water (u = U cos(beta) > 0). Astern and purely sideways motion are outside every method.
bool driftAngleInRange(double drift_angle);

/// speed U [m/s] through the water: finite and >= 0. Throws std::invalid_argument naming "speed".
void checkSpeedThroughWater(double speed);
/// Throws std::invalid_argument "<field> must be a finite angle with |beta| < pi/2 rad, got <beta>"
/// unless driftAngleInRange(drift_angle).
void checkDriftAngleRange(double drift_angle, const std::string& field = "drift_angle");
/// An angle [rad] before wrapping: finite and |angle| <= kMaxAngleMagnitude. Throws
/// std::invalid_argument naming `field`.
void checkAngle(double angle, const std::string& field);
/// A condition on its own, without the hull: speed finite and >= 0 ("speed"), the drift-angle rule
/// ("drift_angle"), the wave heading an angle (checkAngle, "wave_heading"). Throws
/// std::invalid_argument whose message starts with the field. The hull's limits (Froude number,
/// the methods' drift limits) are request_limits.hpp's.
void checkShipCondition(const ShipCondition& condition);

}  // namespace drift_seakeeping::core
