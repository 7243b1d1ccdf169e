// Change detection and coalescing of the node's inputs (see input_tracker.hpp).
#include "drift_seakeeping/ros/input_tracker.hpp"

#include <cmath>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;

InputTracker::InputTracker(const InputState& initial, const InputThresholds& thresholds)
    : thresholds_(thresholds), latest_(initial), reference_(initial) {}

void InputTracker::setDriftAngle(double drift_angle, const ros::Time& stamp) {
  latest_.drift_angle = drift_angle;
  update(std::abs(drift_angle - reference_.drift_angle) > thresholds_.drift_angle, stamp, "drift_angle");
}

void InputTracker::setHeading(double heading, const ros::Time& stamp) {
  latest_.heading = heading;
  latest_.navigation.heading_stamp = stamp;
  update(std::abs(wrapAngle(heading - reference_.heading)) > thresholds_.heading, stamp, "heading");
}

void InputTracker::setSpeed(double speed, const ros::Time& stamp) {
  latest_.speed = speed;
  latest_.navigation.velocity_stamp = stamp;
  update(std::abs(speed - reference_.speed) > thresholds_.speed, stamp, "speed");
}

void InputTracker::setSeaState(const ::drift_seakeeping::SeaState& sea_state, const ros::Time& stamp) {
  latest_.sea_state = sea_state;
  latest_.sea_state_stamp = stamp;
  update(true, stamp, "sea_state");
}

void InputTracker::setNavigation(double drift_angle, double heading, double speed, const NavigationInfo& info,
                                 const ros::Time& stamp) {
  const bool exceeded = std::abs(drift_angle - reference_.drift_angle) > thresholds_.drift_angle ||
                        std::abs(wrapAngle(heading - reference_.heading)) > thresholds_.heading ||
                        std::abs(speed - reference_.speed) > thresholds_.speed ||
                        info.current_applied != reference_.navigation.current_applied ||
                        info.low_speed != reference_.navigation.low_speed;
  latest_.drift_angle = drift_angle;
  latest_.heading = heading;
  latest_.speed = speed;
  latest_.navigation = info;
  update(exceeded, stamp, info.velocity_source.c_str());
}

// An input past its threshold triggers (and names) a computation; while one is pending, any
// input refreshes it with the latest values and stamp but keeps the trigger.
void InputTracker::update(bool exceeded, const ros::Time& stamp, const char* trigger) {
  if (!exceeded && !pending_) return;
  latest_.stamp = stamp;
  if (exceeded) latest_.trigger = trigger;
  reference_ = latest_;
  pending_ = true;
}

InputState InputTracker::takePending() {
  pending_ = false;
  return reference_;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
