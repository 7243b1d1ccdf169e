// Change detection and coalescing of the node's inputs (drift angle, heading, speed, sea state).
//
// The tracker keeps the latest value of every input and the inputs of the last triggered
// computation (the reference). An input triggers a computation when it differs from the reference
// by more than its threshold (headings compared on the circle); a new sea state always triggers.
// While a triggered computation has not been taken by the worker, every further input refreshes
// it (values and stamp; the trigger changes only when an input exceeds its threshold), so a flood
// of messages is coalesced into one computation of the latest values.
// Not thread-safe: the node guards it with its mutex. ROS-free apart from ros::Time stamps and the
// SeaState message it stores.
#pragma once

#include <string>

#include <ros/time.h>

#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// The node's sea state until ~sea_state or a sea_state message says otherwise: Hs 3 m, Tp 10 s,
/// waves travelling towards ENU yaw pi (west), JONSWAP gamma 3.3, long-crested.
inline ::drift_seakeeping::SeaState defaultSeaState() {
  ::drift_seakeeping::SeaState sea;
  sea.significant_wave_height = 3.0;
  sea.peak_period = 10.0;
  sea.mean_direction = core::kPi;
  sea.spectrum = "jonswap";
  sea.jonswap_gamma = 3.3;
  sea.spreading_exponent = 0.0;
  return sea;
}

/// Where the velocity and heading of a prediction came from, with the stamps of the inputs used
/// (the MotionAmplitudes fields velocity_source ... low_speed).
struct NavigationInfo {
  std::string velocity_source = "topics";  ///< "topics" (Float64 inputs), "odometry" or "twist"
  ros::Time velocity_stamp;  ///< of the velocity (Odometry/TwistStamped stamp, speed receipt time; 0 = ~speed)
  ros::Time heading_stamp;   ///< of the heading (Odometry stamp, tf stamp, heading receipt; 0 = ~initial_heading)
  ros::Time current_stamp;   ///< of the current subtracted (0: none)
  bool current_applied = false;
  double current_east = 0.0, current_north = 0.0;  ///< [m/s] ENU current subtracted (towards)
  double speed_over_ground = 0.0;  ///< [m/s] before the current (navigation inputs only)
  bool low_speed = false;          ///< U below ~low_speed_guard: drift angle held
};

/// The world-frame inputs a prediction is computed for.
struct InputState {
  double drift_angle = 0.0;  ///< beta [rad], > 0 moving towards port
  double heading = 0.0;      ///< ship ENU yaw [rad], CCW from east
  double speed = 0.0;        ///< U [m/s] along the track
  /// validated, defaults applied (conversions.hpp validatedSeaState); header unused
  ::drift_seakeeping::SeaState sea_state = defaultSeaState();  ///< mean_direction ENU [rad], towards
  ros::Time sea_state_stamp;  ///< time of the sea-state estimate (SeaState header.stamp or receipt time)
  /// Stamp of the input that triggered the computation, or of a later one that refreshed it
  /// while it was pending.
  ros::Time stamp;
  std::string trigger;  ///< the input that last exceeded its threshold ("start-up", "drift_angle", ...)
  NavigationInfo navigation;  ///< source and stamps of heading, speed and drift angle
};

struct InputThresholds {
  double drift_angle = 0.0;  ///< [rad]
  double heading = 0.0;      ///< [rad]
  double speed = 0.0;        ///< [m/s]
};

class InputTracker {
 public:
  /// `initial` is pending at once, so the first computation runs at start-up.
  InputTracker(const InputState& initial, const InputThresholds& thresholds);

  void setDriftAngle(double drift_angle, const ros::Time& stamp);
  void setHeading(double heading, const ros::Time& stamp);
  void setSpeed(double speed, const ros::Time& stamp);
  void setSeaState(const ::drift_seakeeping::SeaState& sea_state, const ros::Time& stamp);
  /// Heading, speed and drift angle of one navigation sample (one instant): triggers, named
  /// info.velocity_source, when any passes its threshold or current_applied / low_speed changes.
  void setNavigation(double drift_angle, double heading, double speed, const NavigationInfo& info,
                     const ros::Time& stamp);

  bool hasPending() const { return pending_; }
  /// The inputs to compute now (the latest values); clears the pending flag.
  InputState takePending();
  const InputState& latest() const { return latest_; }
  /// New thresholds for the next inputs (~reload, dynamic_reconfigure).
  void setThresholds(const InputThresholds& thresholds) { thresholds_ = thresholds; }
  /// Makes the latest inputs pending with `trigger` (a setting changed: compute them again).
  void requestComputation(const ros::Time& stamp, const char* trigger) { update(true, stamp, trigger); }

 private:
  void update(bool exceeded, const ros::Time& stamp, const char* trigger);

  InputThresholds thresholds_;
  InputState latest_;
  InputState reference_;
  bool pending_ = true;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
