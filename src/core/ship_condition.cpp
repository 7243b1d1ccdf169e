// The ship condition's checks (see ship_condition.hpp).
#include "drift_seakeeping/ship_condition.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace drift_seakeeping::core {
std::string limitText(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

void checkSpeedThroughWater(double speed) {
  if (!std::isfinite(speed) || speed < 0.0)
    throw std::invalid_argument("speed must be a finite number >= 0 m/s, got " + std::to_string(speed));
}

bool driftAngleInRange(double drift_angle) { return std::isfinite(drift_angle) && std::abs(drift_angle) < 0.5 * kPi; }

void checkDriftAngleRange(double drift_angle, const std::string& field) {
  if (!driftAngleInRange(drift_angle))
    throw std::invalid_argument(field + " must be a finite angle with |beta| < pi/2 rad, got " +
                                std::to_string(drift_angle));
}

void checkAngle(double angle, const std::string& field) {
  if (!std::isfinite(angle) || std::abs(angle) > kMaxAngleMagnitude)
    throw std::invalid_argument(field + ": must be a finite angle of at most " + limitText(kMaxAngleMagnitude) +
                                " rad in magnitude, got " + limitText(angle));
}

void checkShipCondition(const ShipCondition& condition) {
  checkSpeedThroughWater(condition.speed);
  checkDriftAngleRange(condition.drift_angle);
  checkAngle(condition.wave_heading, "wave_heading");
}

}  // namespace drift_seakeeping::core
