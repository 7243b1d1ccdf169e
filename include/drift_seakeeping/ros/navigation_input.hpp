// Navigation inputs of drift_seakeeping_node (nav_msgs/Odometry, geometry_msgs/TwistStamped and a
// water current) turned into the model's heading psi, speed U and drift angle beta. Plain structs,
// Eigen and no ROS: the node looks the tf2 transforms up and passes them in as RigidTransform, so
// every formula here is tested without a master (test/ros/test_navigation_input.cpp).
//
// Frames and the velocity used (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack"):
//   world W = ~world_frame, ENU (REP 105); body B = ~base_frame, REP 103 (x forward, y port, z up).
//   The velocity is that of B's origin relative to the world (over ground), in B's axes, as the
//   twist of nav_msgs/Odometry in child_frame_id is defined. A current c (the water's velocity in
//   W, towards) is rotated into B's axes and subtracted, giving the velocity through the water
//   (u, v, w) in B's axes; the heave velocity w is not used. Then (conventions.hpp, "Drift")
//     U = sqrt(u^2 + v^2),  beta = atan2(v, u)  (> 0 moving towards port),
//   and psi is the ENU yaw of B's x axis (ZYX Euler yaw, as tf2::getYaw).
#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace drift_seakeeping {
namespace ros_interface {

/// Pose of a frame F in a frame T: p_T = rotation * p_F + translation (the tf2 transform
/// lookupTransform(T, F)). translation [m].
struct RigidTransform {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// A twist as ROS messages carry it: the velocity of a frame's origin [m/s] and its angular
/// velocity [rad/s], both in that frame's axes.
struct Twist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
};

/// The twist of frame B's origin in B's axes from the twist of a frame F rigidly attached to the
/// same body, `b_from_f` the pose of F in B (rigid-body kinematics, e.g. Fossen 2011 sec. 2.2):
///   omega_B = R omega_F,  v_B = R v_F + omega_B x (p_B - p_F) = R v_F - omega_B x t.
Twist twistOfFrame(const Twist& twist_in_f, const RigidTransform& b_from_f);

/// A unit quaternion from message components; throws std::invalid_argument naming `field` when a
/// component is not finite, the quaternion is zero, or its norm is not 1 within 1e-3 (a norm
/// within that tolerance is normalised: sources round to float).
Eigen::Quaterniond unitQuaternion(double x, double y, double z, double w, const std::string& field);

/// Throws std::invalid_argument "<field>: must be finite, got nan" unless value is finite.
void requireFinite(double value, const std::string& field);

/// ENU yaw [rad] in (-pi, pi] of the body x axis of an orientation (ZYX Euler yaw, REP 103:
/// atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)), the yaw of tf2::getYaw).
double yawOfOrientation(const Eigen::Quaterniond& orientation);

/// One navigation sample of the ship: its orientation and velocity over ground at one instant.
struct NavigationSample {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< B in W
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s] B's origin over ground, B's axes
  double stamp = 0.0;  ///< [s] time of the sample
  std::string source;  ///< message that gave it ("odometry", "twist"), for error messages
};

/// Water current: the velocity of the water over ground in W (ENU), where it flows towards.
struct WaterCurrent {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s] x east, y north (z ignored)
  double stamp = 0.0;  ///< [s]
};

struct NavigationSettings {
  /// [m/s] below this (filtered) U the drift angle is undefined; the last valid one is held
  /// (0 before any) and the estimate is flagged low_speed.
  double low_speed_guard = 0.3;
  /// [s] time constant of the first-order low-pass of U and beta; 0 = no filtering.
  double time_constant = 0.0;
  /// [m/s] largest speed through the water taken (the Froude limit of the hull, the limit every
  /// request meets); a faster sample is refused naming it. Infinite: no limit.
  double max_speed = std::numeric_limits<double>::infinity();
};

/// What a sample gives the model.
struct NavigationEstimate {
  double heading = 0.0;      ///< psi [rad] ENU yaw of B's x axis
  double speed = 0.0;        ///< U [m/s] through the water (filtered when time_constant > 0)
  double drift_angle = 0.0;  ///< beta [rad] (filtered; held below the guard)
  double speed_over_ground = 0.0;  ///< [m/s] sqrt(u_g^2 + v_g^2) before the current, unfiltered
  bool current_applied = false;    ///< a current was subtracted
  bool low_speed = false;          ///< U below the guard: drift_angle held
  /// Moving astern (u < 0 through the water) below the guard: taken as at rest, U = 0 (the model
  /// has no astern speeds; at rest ahead and astern coincide), low_speed set.
  bool astern = false;
};

/// Turns samples into estimates: current subtraction, U and beta, low-pass, low-speed guard.
/// Samples must come in time order.
class NavigationFilter {
 public:
  /// Throws std::invalid_argument when a setting is negative or not finite.
  explicit NavigationFilter(const NavigationSettings& settings);

  /// The estimate of `sample`, subtracting `current` when given. Throws std::invalid_argument,
  /// and keeps its state, when the sample is older than the previous one, when its speed through
  /// the water exceeds max_speed, or when the ship moves astern or purely sideways above the
  /// guard (|beta| >= pi/2 is outside the model). Below the guard, astern motion is taken as at
  /// rest (NavigationEstimate::astern), never as the same speed ahead.
  NavigationEstimate update(const NavigationSample& sample, const WaterCurrent* current);

  const NavigationSettings& settings() const { return settings_; }

 private:
  /// Weight of a new value in the low-pass after dt [s]: 1 - exp(-dt / tau) (exact discretisation
  /// of tau y' + y = x for x held over dt), 1 without filtering or for the first sample.
  double blendWeight(double dt) const;

  NavigationSettings settings_;
  bool started_ = false;      ///< a sample has been taken
  bool has_drift_ = false;    ///< a drift angle above the guard has been taken
  double last_stamp_ = 0.0;   ///< [s]
  double speed_ = 0.0;        ///< filtered U [m/s]
  double drift_angle_ = 0.0;  ///< filtered (or held) beta [rad]
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
