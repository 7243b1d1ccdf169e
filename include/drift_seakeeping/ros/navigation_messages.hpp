// Message side of the navigation inputs: geometry_msgs fields -> the plain types of
// navigation_input.hpp, each checked with errors that name the field ("odometry
// twist.twist.linear.y: must be finite, got nan"). Pure functions, testable without a master.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/Twist.h>
#include <geometry_msgs/Vector3.h>
#include <ros/duration.h>
#include <ros/time.h>

#include "drift_seakeeping/ros/navigation_input.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// How long a navigation callback waits for tf2 to have the transform at the message's stamp [s].
const ros::Duration kNavigationTfTimeout(0.1);

/// The message stamp, or the receipt time (ros::Time::now()) when it is zero.
ros::Time stampOrReceipt(const ros::Time& stamp);

/// How far ahead of the receiving clock a navigation message may be stamped [s] (clock offsets
/// between computers on one ship stay well below it with NTP or PTP).
const ros::Duration kMaxStampLead(1.0);

/// `stamp` unless it is more than kMaxStampLead after `now`: a message from the future would make
/// every later sample "older than the previous one" until the clock caught up with it. Throws
/// std::invalid_argument naming `field` with both times.
ros::Time notInTheFuture(const ros::Time& stamp, const ros::Time& now, const std::string& field);

/// Throws std::invalid_argument naming `field` for an empty frame id.
void requireFrameId(const std::string& frame_id, const std::string& field);

/// Checked conversions (std::invalid_argument naming `field`.x ...).
Eigen::Vector3d vectorOf(const geometry_msgs::Vector3& v, const std::string& field);
Eigen::Quaterniond rotationOf(const geometry_msgs::Quaternion& q, const std::string& field);
Twist twistOf(const geometry_msgs::Twist& twist, const std::string& field);  ///< field.linear.x ...
RigidTransform rigidTransformOf(const geometry_msgs::Transform& transform, const std::string& field);

/// A number of seconds for messages ("5.02").
std::string secondsText(double seconds);

/// Ages [s] (now - stamp) of the navigation inputs of the last accepted sample.
struct InputAges {
  double velocity = 0.0;
  double heading = 0.0;
  bool separate_heading = false;  ///< the heading has its own stamp (twist: tf)
};

/// The `navigation` diagnostic's verdict on the ages: an age below -kMaxStampLead (stamped in the
/// future: the clock jumped back) goes to `errors`, an age above max_age [s] to `warnings`.
void judgeInputAges(const InputAges& ages, double max_age, const std::string& source,
                    std::vector<std::string>& errors, std::vector<std::string>& warnings);

}  // namespace ros_interface
}  // namespace drift_seakeeping
