// The launch file keeps what a user node_config sets and lets explicit arguments override it
// (node_launch_config.test): checked on the parameter server and on what the nodes publish.
#include <gtest/gtest.h>

#include <string>

#include <ros/ros.h>

#include <drift_seakeeping/MotionAmplitudes.h>

#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::MotionAmplitudes;

std::string param(const std::string& name) {
  std::string value;
  ros::param::get(name, value);
  return value;
}

TEST(LaunchConfig, UserNodeConfigIsHonoured) {
  EXPECT_EQ(param("/a/drift_seakeeping_node/heading_source"), "tf");
  EXPECT_EQ(param("/a/drift_seakeeping_node/world_frame"), "odom");
  EXPECT_EQ(param("/a/drift_seakeeping_node/base_frame"), "hull_link");
  EXPECT_EQ(param("/a/drift_seakeeping_node/frame_id"), "g_frame");
  EXPECT_EQ(param("/a/drift_seakeeping_node/method"), "strip");
  ros::NodeHandle nh;
  Inbox<MotionAmplitudes> a(nh, "/a/motion_amplitudes");  // latched start-up prediction
  MotionAmplitudes msg;
  ASSERT_TRUE(a.waitFor([](const MotionAmplitudes&) { return true; }, 60.0, &msg));
  EXPECT_EQ(msg.header.frame_id, "g_frame");
  EXPECT_EQ(msg.method, "strip");
}

TEST(LaunchConfig, ExplicitArgumentsOverrideTheUserNodeConfig) {
  EXPECT_EQ(param("/b/drift_seakeeping_node/heading_source"), "tf");  // not given: from the file
  EXPECT_EQ(param("/b/drift_seakeeping_node/frame_id"), "explicit_frame");
  EXPECT_EQ(param("/b/drift_seakeeping_node/method"), "asm");
  ros::NodeHandle nh;
  Inbox<MotionAmplitudes> b(nh, "/b/motion_amplitudes");
  MotionAmplitudes msg;
  ASSERT_TRUE(b.waitFor([](const MotionAmplitudes&) { return true; }, 60.0, &msg));
  EXPECT_EQ(msg.header.frame_id, "explicit_frame");
  EXPECT_EQ(msg.method, "asm");
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_node_launch_config");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
