// Navigation inputs -> heading, U, beta (see navigation_input.hpp). No ROS headers here.
#include "drift_seakeeping/ros/navigation_input.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ship_condition.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

// Tolerance on |q| of message quaternions: float rounding of a unit quaternion stays within
// ~1e-7, hand-typed ones (rostopic pub with 4 decimals) within ~1e-4; anything further is not
// meant as a rotation.
constexpr double kQuaternionNormTolerance = 1e-3;

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// A stamp [s] to the millisecond ("1798130000.250"): the default 6 digits print every stamp of
// this decade as 1.79813e+09.
std::string stampText(double stamp) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << stamp;
  return out.str();
}

void requireNonNegativeSetting(double value, const char* name, const char* unit) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(name) + ": must be a finite number >= 0 " + unit + ", got " + text(value));
}

}  // namespace

Twist twistOfFrame(const Twist& twist_in_f, const RigidTransform& b_from_f) {
  Twist out;
  out.angular = b_from_f.rotation * twist_in_f.angular;
  out.linear = b_from_f.rotation * twist_in_f.linear - out.angular.cross(b_from_f.translation);
  return out;
}

void requireFinite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw std::invalid_argument(field + ": must be finite, got " + text(value));
}

Eigen::Quaterniond unitQuaternion(double x, double y, double z, double w, const std::string& field) {
  requireFinite(x, field + ".x");
  requireFinite(y, field + ".y");
  requireFinite(z, field + ".z");
  requireFinite(w, field + ".w");
  Eigen::Quaterniond q(w, x, y, z);
  const double norm = q.norm();
  if (norm == 0.0) throw std::invalid_argument(field + ": zero quaternion (no orientation)");
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance)
    throw std::invalid_argument(field + ": not a unit quaternion (norm " + text(norm) + ")");
  q.normalize();
  return q;
}

double yawOfOrientation(const Eigen::Quaterniond& q) {
  // ZYX Euler yaw of the rotation matrix: atan2(R(1,0), R(0,0)) written in quaternion components.
  return wrapAngle(std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z())));
}

NavigationFilter::NavigationFilter(const NavigationSettings& settings) : settings_(settings) {
  requireNonNegativeSetting(settings.low_speed_guard, "low_speed_guard", "m/s");
  requireNonNegativeSetting(settings.time_constant, "velocity_time_constant", "s");
  if (!(settings.max_speed > 0.0))
    throw std::invalid_argument("max_speed: must be > 0 m/s, got " + text(settings.max_speed));
}

double NavigationFilter::blendWeight(double dt) const {
  if (!started_ || settings_.time_constant == 0.0) return 1.0;
  return 1.0 - std::exp(-dt / settings_.time_constant);
}

NavigationEstimate NavigationFilter::update(const NavigationSample& sample, const WaterCurrent* current) {
  if (started_ && sample.stamp < last_stamp_)
    throw std::invalid_argument(sample.source + " header.stamp: " + stampText(sample.stamp) +
                                " s is older than the previous sample (" + stampText(last_stamp_) + " s)");
  NavigationEstimate out;
  out.heading = yawOfOrientation(sample.orientation);
  out.speed_over_ground = std::hypot(sample.velocity.x(), sample.velocity.y());
  Eigen::Vector3d through_water = sample.velocity;  // B's axes
  if (current) {
    // c in W -> B's axes: R_WB^T c (the current is horizontal in W; a heeled ship sees part of it
    // in its z axis, which is not used).
    through_water -= sample.orientation.conjugate() * Eigen::Vector3d(current->velocity.x(), current->velocity.y(), 0.0);
    out.current_applied = true;
  }
  const double u = through_water.x(), v = through_water.y();
  const double water_speed = std::hypot(u, v);  // conventions.hpp "Drift": U = sqrt(u^2 + v^2)
  const double raw_drift = std::atan2(v, u);    // beta = atan2(v, u), > 0 towards port
  if (water_speed > settings_.max_speed)
    throw std::invalid_argument(sample.source + " velocity through the water (u " + text(u) + ", v " + text(v) +
                                " m/s): speed " + text(water_speed) + " m/s is above the " +
                                text(settings_.max_speed) + " m/s of the hull's Froude limit");
  out.astern = u < 0.0 && water_speed < settings_.low_speed_guard;
  const double raw_speed = out.astern ? 0.0 : water_speed;  // slow astern: at rest
  const double weight = blendWeight(sample.stamp - last_stamp_);
  const double speed = speed_ + weight * (raw_speed - speed_);
  out.low_speed = out.astern || speed < settings_.low_speed_guard;
  if (!out.low_speed && !driftAngleInRange(raw_drift))
    throw std::invalid_argument(sample.source + " velocity through the water (u " + text(u) + ", v " + text(v) +
                                " m/s): |drift angle| " + text(std::abs(raw_drift)) +
                                " rad >= pi/2 (astern or purely sideways), outside the model");
  // state changes only from here on (a refused sample leaves the filter as it was)
  speed_ = speed;
  if (!out.low_speed) {
    drift_angle_ = has_drift_ ? drift_angle_ + weight * (raw_drift - drift_angle_) : raw_drift;
    has_drift_ = true;
  }
  started_ = true;
  last_stamp_ = sample.stamp;
  out.speed = speed_;
  out.drift_angle = drift_angle_;  // held below the guard; 0 before the first valid one
  return out;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
