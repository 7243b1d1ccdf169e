// The inputs of drift_seakeeping_node (seakeeping_node.hpp): the topic subscriptions, the tf
// heading timer and the navigation inputs (~navigation_input odometry / twist, ~use_current).
// Each callback validates at the door, stores the value in the NodeState's InputTracker and wakes
// the worker; it never computes. A rejected input is logged and counted for diagnostics.
#pragma once

#include <memory>
#include <string>

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/navigation_input.hpp"
#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class NodeInputs {
 public:
  /// Subscribes on `nh` (drift_angle, heading or the tf timer, speed, sea_state; or odometry /
  /// twist, current, sea_state) as `options` (the start-up options) say. `state`, `model` and
  /// `options` outlive this object; its destruction unsubscribes and waits for running callbacks.
  NodeInputs(ros::NodeHandle& nh, NodeState& state, SharedModel& model, const NodeOptions& options);
  NodeInputs(const NodeInputs&) = delete;
  NodeInputs& operator=(const NodeInputs&) = delete;

  /// The "navigation" diagnostic task (navigation inputs only).
  void diagnoseNavigation(diagnostic_updater::DiagnosticStatusWrapper& status);

 private:
  void subscribe(ros::NodeHandle& nh);
  void subscribeSeaState(ros::NodeHandle& nh, const ros::TransportHints& hints);
  void onDriftAngle(const std_msgs::Float64::ConstPtr& msg);
  void onHeading(const std_msgs::Float64::ConstPtr& msg);
  void onSpeed(const std_msgs::Float64::ConstPtr& msg);
  void onSeaState(const ::drift_seakeeping::SeaState::ConstPtr& msg);
  void onTfTimer(const ros::TimerEvent& event);
  void rejectInput(const std::string& reason);
  /// Throws std::invalid_argument naming `field` unless 0 <= speed [m/s] <= the Froude limit of
  /// the model's hull (core::checkSpeed, the limit every request meets).
  void checkSpeedOfHull(double speed, const std::string& field);

  // navigation inputs: validate, convert with tf2 and NavigationFilter, store in the tracker
  void subscribeNavigation(ros::NodeHandle& nh, const ros::TransportHints& hints);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onTwist(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg);
  /// Pose of `source` in `target` at `stamp` (0: latest; identity when equal), waiting up to
  /// kNavigationTfTimeout; *transform_stamp gets the transform's stamp. Throws
  /// std::invalid_argument naming `field` when tf2 has no such transform.
  RigidTransform lookupRigid(const std::string& target, const std::string& source, const ros::Time& stamp,
                             const std::string& field, ros::Time* transform_stamp = nullptr);
  /// Filter, tracker and notification of one validated sample (throws std::invalid_argument).
  void takeNavigationSample(const NavigationSample& sample, const ros::Time& stamp, const ros::Time& heading_stamp);

  NodeState& state_;
  SharedModel& model_;        // the topic model: the speed limit of its hull
  const NodeOptions& options_;  // as started: topics, frames, navigation settings
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;  // heading_source tf, navigation inputs
  // navigation inputs; guarded by state_.mutex
  NavigationFilter navigation_filter_;
  bool has_current_ = false;
  WaterCurrent current_;          // latest current (world frame), valid when has_current_
  ros::Time current_received_;    // its header.stamp (receipt time when 0)
  NavigationInfo navigation_;     // of the latest accepted sample
  NavigationEstimate estimate_;   // of the latest accepted sample
  bool has_navigation_ = false;   // a sample has been accepted
  // last: destroyed first, so no callback runs on the members above once they go
  ros::Subscriber drift_angle_subscriber_, heading_subscriber_, speed_subscriber_, sea_state_subscriber_;
  ros::Subscriber odometry_subscriber_, twist_subscriber_, current_subscriber_;
  ros::Timer tf_timer_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
