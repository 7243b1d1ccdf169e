// Change detection and coalescing of the node's inputs (InputTracker), without a master.
#include <gtest/gtest.h>

#include "drift_seakeeping/ros/input_tracker.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

using namespace drift_seakeeping::core;

InputState initial() {
  InputState s;
  s.drift_angle = 0.0;
  s.heading = 0.0;
  s.speed = 5.0;
  s.stamp = ros::Time(1.0);
  s.trigger = "start-up";
  return s;
}

const InputThresholds kThresholds{0.01, 0.02, 0.1};  // rad, rad, m/s

TEST(InputTracker, InitialInputsArePending) {
  InputTracker tracker(initial(), kThresholds);
  ASSERT_TRUE(tracker.hasPending());
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.trigger, "start-up");
  EXPECT_EQ(s.speed, 5.0);
  EXPECT_FALSE(tracker.hasPending());
}

TEST(InputTracker, SmallChangesAccumulateAgainstTheLastComputation) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  tracker.setDriftAngle(0.006, ros::Time(2.0));
  EXPECT_FALSE(tracker.hasPending());
  EXPECT_EQ(tracker.latest().drift_angle, 0.006);
  tracker.setDriftAngle(0.012, ros::Time(3.0));  // 0.012 from the reference 0, > 0.01
  ASSERT_TRUE(tracker.hasPending());
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.drift_angle, 0.012);
  EXPECT_EQ(s.stamp, ros::Time(3.0));
  EXPECT_EQ(s.trigger, "drift_angle");
  tracker.setDriftAngle(0.015, ros::Time(4.0));  // 0.003 from the new reference
  EXPECT_FALSE(tracker.hasPending());
}

TEST(InputTracker, HeadingsAreComparedOnTheCircle) {
  InputState start = initial();
  start.heading = 3.13;
  InputTracker tracker(start, kThresholds);
  tracker.takePending();
  tracker.setHeading(-3.14, ros::Time(2.0));  // 0.0132 rad across +-pi
  EXPECT_FALSE(tracker.hasPending());
  tracker.setHeading(-3.12, ros::Time(3.0));  // 0.0332 rad
  EXPECT_TRUE(tracker.hasPending());
  EXPECT_EQ(tracker.takePending().trigger, "heading");
}

TEST(InputTracker, SpeedThresholdAndSeaStateAlwaysTriggers) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  tracker.setSpeed(5.05, ros::Time(2.0));
  EXPECT_FALSE(tracker.hasPending());
  tracker.setSpeed(5.2, ros::Time(3.0));
  EXPECT_TRUE(tracker.hasPending());
  tracker.takePending();
  ::drift_seakeeping::SeaState sea = defaultSeaState();  // identical to the initial sea state
  tracker.setSeaState(sea, ros::Time(4.0));
  ASSERT_TRUE(tracker.hasPending());
  EXPECT_EQ(tracker.takePending().trigger, "sea_state");
}

TEST(InputTracker, PendingInputsAreCoalescedToTheLatestValues) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  for (int i = 1; i <= 1000; ++i) tracker.setDriftAngle(0.05 * ((i % 2) ? 1 : -1) + 1e-5 * i, ros::Time(1.0 + i));
  tracker.setHeading(0.001, ros::Time(2000.0));  // below threshold, but refreshes the pending inputs
  ASSERT_TRUE(tracker.hasPending());
  const InputState s = tracker.takePending();
  EXPECT_DOUBLE_EQ(s.drift_angle, -0.05 + 1e-2);
  EXPECT_EQ(s.heading, 0.001);
  EXPECT_EQ(s.stamp, ros::Time(2000.0));
  EXPECT_FALSE(tracker.hasPending());
}

TEST(InputTracker, InputsBelowTheirThresholdKeepThePendingTrigger) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  tracker.setDriftAngle(0.05, ros::Time(2.0));  // triggers
  tracker.setSpeed(5.01, ros::Time(3.0));       // below threshold: refreshes, does not trigger
  ASSERT_TRUE(tracker.hasPending());
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.trigger, "drift_angle");
  EXPECT_EQ(s.speed, 5.01);
  EXPECT_EQ(s.stamp, ros::Time(3.0));
}

TEST(InputTracker, SeaStateStampIsKeptForLaterComputations) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  tracker.setSeaState(defaultSeaState(), ros::Time(4.0));
  EXPECT_EQ(tracker.takePending().sea_state_stamp, ros::Time(4.0));
  tracker.setDriftAngle(0.05, ros::Time(6.0));
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.stamp, ros::Time(6.0));
  EXPECT_EQ(s.sea_state_stamp, ros::Time(4.0));
}

// One navigation sample (Odometry / TwistStamped) sets heading, speed and drift angle together.
TEST(InputTracker, NavigationSampleIsOneSnapshot) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  NavigationInfo info;
  info.velocity_source = "odometry";
  info.velocity_stamp = info.heading_stamp = ros::Time(2.0);
  tracker.setNavigation(0.005, 0.01, 5.05, info, ros::Time(2.0));  // each below its threshold
  EXPECT_FALSE(tracker.hasPending());
  EXPECT_EQ(tracker.latest().navigation.velocity_stamp, ros::Time(2.0));
  tracker.setNavigation(0.005, 0.03, 5.05, info, ros::Time(3.0));  // heading 0.03 > 0.02
  ASSERT_TRUE(tracker.hasPending());
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.trigger, "odometry");
  EXPECT_EQ(s.stamp, ros::Time(3.0));
  EXPECT_EQ(s.drift_angle, 0.005);
  EXPECT_EQ(s.heading, 0.03);
  EXPECT_EQ(s.speed, 5.05);
  EXPECT_EQ(s.navigation.velocity_source, "odometry");
}

TEST(InputTracker, LowSpeedOrCurrentFlagChangeTriggers) {
  InputTracker tracker(initial(), kThresholds);
  tracker.takePending();
  NavigationInfo info;
  info.velocity_source = "twist";
  info.low_speed = true;  // same values, flag changed
  tracker.setNavigation(0.0, 0.0, 5.0, info, ros::Time(2.0));
  ASSERT_TRUE(tracker.hasPending());
  EXPECT_TRUE(tracker.takePending().navigation.low_speed);
  info.current_applied = true;
  tracker.setNavigation(0.0, 0.0, 5.0, info, ros::Time(3.0));
  EXPECT_TRUE(tracker.hasPending());
}

TEST(InputTracker, TopicInputsCarryTheirStamps) {
  InputTracker tracker(initial(), kThresholds);
  tracker.setHeading(0.5, ros::Time(4.0));
  tracker.setSpeed(6.0, ros::Time(5.0));
  const InputState s = tracker.takePending();
  EXPECT_EQ(s.navigation.velocity_source, "topics");
  EXPECT_EQ(s.navigation.heading_stamp, ros::Time(4.0));
  EXPECT_EQ(s.navigation.velocity_stamp, ros::Time(5.0));
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
