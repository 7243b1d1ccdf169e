// rostest of drift_seakeeping_node with ~heading_source tf: the heading is the yaw of base_frame
// in world_frame, broadcast here with tf2_ros::TransformBroadcaster.
#include <gtest/gtest.h>

#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_ros/transform_broadcaster.h>

#include <drift_seakeeping/MotionAmplitudes.h>

#include "drift_seakeeping/conventions.hpp"
#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::MotionAmplitudes;
using drift_seakeeping::core::wrapAngle;

// Broadcasts map -> base_link with a given yaw (and some roll/pitch) at 20 Hz.
class ShipPose {
 public:
  explicit ShipPose(ros::NodeHandle& nh) { timer_ = nh.createTimer(ros::Duration(0.05), &ShipPose::send, this); }
  void setYaw(double yaw) {
    std::lock_guard<std::mutex> lock(mutex_);
    yaw_ = yaw;
  }

 private:
  void send(const ros::TimerEvent&) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = ros::Time::now();
    t.header.frame_id = "map";
    t.child_frame_id = "base_link";
    tf2::Quaternion q;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      q.setRPY(0.05, -0.02, yaw_);
    }
    t.transform.rotation.x = q.x();
    t.transform.rotation.y = q.y();
    t.transform.rotation.z = q.z();
    t.transform.rotation.w = q.w();
    broadcaster_.sendTransform(t);
  }

  std::mutex mutex_;
  double yaw_ = 0.0;
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Timer timer_;
};

bool predictionForHeading(Inbox<MotionAmplitudes>& inbox, double yaw, MotionAmplitudes* out) {
  return inbox.waitFor(
      [yaw](const MotionAmplitudes& m) { return std::abs(m.heading - yaw) < 1e-9 && m.has_significant; }, 5.0, out);
}

TEST(HeadingFromTf, YawOfBaseFrameInWorldFrame) {
  ros::NodeHandle nh;
  ShipPose pose(nh);
  Inbox<MotionAmplitudes> inbox(nh, "motion_amplitudes");
  MotionAmplitudes msg;
  pose.setYaw(0.8);
  ASSERT_TRUE(predictionForHeading(inbox, 0.8, &msg));
  EXPECT_NEAR(msg.wave_heading, wrapAngle(msg.sea_state.mean_direction - 0.8), 1e-9);
  EXPECT_NE(msg.header.stamp, ros::Time(0));
  pose.setYaw(-1.2);
  ASSERT_TRUE(predictionForHeading(inbox, -1.2, &msg));
  EXPECT_NEAR(msg.wave_heading, wrapAngle(msg.sea_state.mean_direction + 1.2), 1e-9);
}

TEST(HeadingFromTf, HeadingTopicIsNotUsed) {
  ros::NodeHandle nh;
  ros::Publisher heading = nh.advertise<std_msgs::Float64>("heading", 1);
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(heading.getNumSubscribers(), 0u);
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_tf"); }
