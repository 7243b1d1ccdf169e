// Navigation inputs without a master: frame kinematics, heading, current, low-speed guard and
// low-pass (navigation_input.hpp), and the message checks (navigation_messages.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <geometry_msgs/Twist.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ros/navigation_input.hpp"
#include "drift_seakeeping/ros/navigation_messages.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

using namespace drift_seakeeping::core;

const double kNan = std::numeric_limits<double>::quiet_NaN();

Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw) {
  tf2::Quaternion q;
  q.setRPY(roll, pitch, yaw);
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

NavigationSample sampleAt(double yaw, double u, double v, double stamp) {
  NavigationSample s;
  s.orientation = fromRpy(0.0, 0.0, yaw);
  s.velocity = Eigen::Vector3d(u, v, 0.0);
  s.stamp = stamp;
  s.source = "odometry";
  return s;
}

// Message of a refusal (the test fails when nothing is thrown).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return "";
}

TEST(NavigationFrames, YawEqualsTf2GetYaw) {
  // tf2::getYaw is the reference (its own ZYX Euler decomposition); round-off only.
  for (double roll : {0.0, 0.1, -0.25})
    for (double pitch : {0.0, 0.05, -0.1})
      for (double yaw : {-3.0, -1.2, 0.0, 0.7, 2.9}) {
        const Eigen::Quaterniond q = fromRpy(roll, pitch, yaw);
        tf2::Quaternion t(q.x(), q.y(), q.z(), q.w());
        EXPECT_NEAR(yawOfOrientation(q), tf2::getYaw(t), 1e-12) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(yawOfOrientation(q), yaw, 1e-12);
      }
}

TEST(NavigationFrames, TwistOfSensorFrameMovesToBodyOrigin) {
  // Sensor F mounted 2 m forward, 1 m to port, rotated +90 deg about z (its x points to port).
  // Ship: v_B = (5, 0.5, 0) m/s, r = 0.1 rad/s. By hand: the sensor origin moves with
  // v_B + omega x t = (5 - 0.1 * 1, 0.5 + 0.1 * 2, 0) = (4.9, 0.7, 0) in B's axes, i.e.
  // (0.7, -4.9, 0) in F's axes; omega is (0, 0, 0.1) in both.
  RigidTransform b_from_f;
  b_from_f.rotation = fromRpy(0.0, 0.0, kPi / 2.0);
  b_from_f.translation = Eigen::Vector3d(2.0, 1.0, 0.0);
  Twist in_f;
  in_f.linear = Eigen::Vector3d(0.7, -4.9, 0.0);
  in_f.angular = Eigen::Vector3d(0.0, 0.0, 0.1);
  const Twist in_b = twistOfFrame(in_f, b_from_f);
  EXPECT_NEAR(in_b.linear.x(), 5.0, 1e-12);
  EXPECT_NEAR(in_b.linear.y(), 0.5, 1e-12);
  EXPECT_NEAR(in_b.linear.z(), 0.0, 1e-12);
  EXPECT_NEAR(in_b.angular.z(), 0.1, 1e-12);
}

TEST(NavigationFrames, TwistOfFrameAgreesWithFiniteMotion) {
  // Independent check: move the body rigidly over dt with (v_B, omega) and difference the
  // sensor origin's world position; agreement O(dt) = 1e-6 relative.
  const Eigen::Vector3d v_b(3.0, -0.4, 0.2), omega_b(0.02, -0.03, 0.15);
  RigidTransform b_from_f;
  b_from_f.rotation = fromRpy(0.1, -0.2, 0.8);
  b_from_f.translation = Eigen::Vector3d(-12.0, 3.0, 4.0);
  const double dt = 1e-6;
  const Eigen::Vector3d t0 = b_from_f.translation;  // world = B at t = 0
  const Eigen::AngleAxisd turn(omega_b.norm() * dt, omega_b.normalized());
  const Eigen::Vector3d t1 = v_b * dt + turn * t0;
  const Eigen::Vector3d sensor_velocity_b = (t1 - t0) / dt;
  Twist in_f;
  in_f.linear = b_from_f.rotation.conjugate() * sensor_velocity_b;
  in_f.angular = b_from_f.rotation.conjugate() * omega_b;
  const Twist in_b = twistOfFrame(in_f, b_from_f);
  EXPECT_LT((in_b.linear - v_b).norm(), 1e-5);
  EXPECT_LT((in_b.angular - omega_b).norm(), 1e-12);
}

TEST(NavigationFilter, SpeedAndDriftAngleOfKnownVelocity) {
  NavigationFilter filter({0.5, 0.0});
  const NavigationEstimate e = filter.update(sampleAt(0.7, 6.0, 0.8, 10.0), nullptr);
  EXPECT_NEAR(e.speed, std::sqrt(36.0 + 0.64), 1e-12);
  EXPECT_NEAR(e.drift_angle, std::atan(0.8 / 6.0), 1e-12);  // > 0: moving towards port
  EXPECT_NEAR(e.heading, 0.7, 1e-12);
  EXPECT_FALSE(e.current_applied);
  EXPECT_FALSE(e.low_speed);
}

TEST(NavigationFilter, CurrentIsSubtractedInBodyAxes) {
  // Ship heading 0.7 rad ENU over ground (6, 0.8) in body axes; water flows east 0.5, north -0.3.
  // Current in body axes by hand: (ce cos psi + cn sin psi, -ce sin psi + cn cos psi).
  NavigationFilter filter({0.5, 0.0});
  WaterCurrent current;
  current.velocity = Eigen::Vector3d(0.5, -0.3, 0.0);
  const double psi = 0.7;
  const double cu = 0.5 * std::cos(psi) - 0.3 * std::sin(psi), cv = -0.5 * std::sin(psi) - 0.3 * std::cos(psi);
  const NavigationEstimate e = filter.update(sampleAt(psi, 6.0, 0.8, 1.0), &current);
  EXPECT_TRUE(e.current_applied);
  EXPECT_NEAR(e.speed, std::hypot(6.0 - cu, 0.8 - cv), 1e-12);
  EXPECT_NEAR(e.drift_angle, std::atan2(0.8 - cv, 6.0 - cu), 1e-12);
  EXPECT_NEAR(e.speed_over_ground, std::hypot(6.0, 0.8), 1e-12);
}

TEST(NavigationFilter, BelowTheGuardTheLastValidDriftAngleIsHeld) {
  NavigationFilter filter({0.5, 0.0});
  EXPECT_EQ(filter.update(sampleAt(0.0, 0.1, 0.1, 0.0), nullptr).drift_angle, 0.0);  // none valid yet: 0
  const double valid = filter.update(sampleAt(0.0, 4.0, 0.4, 1.0), nullptr).drift_angle;
  const NavigationEstimate slow = filter.update(sampleAt(0.0, 0.05, -0.2, 2.0), nullptr);  // U 0.21 m/s
  EXPECT_TRUE(slow.low_speed);
  EXPECT_EQ(slow.drift_angle, valid);
  EXPECT_NEAR(slow.speed, std::hypot(0.05, -0.2), 1e-12);
  // moving astern below the guard is not an error (drift held), above it it is
  EXPECT_EQ(filter.update(sampleAt(0.0, -0.3, 0.0, 3.0), nullptr).drift_angle, valid);
  const std::string astern = refusal([&] { filter.update(sampleAt(0.0, -3.0, 0.0, 4.0), nullptr); });
  EXPECT_NE(astern.find("astern"), std::string::npos) << astern;
}

TEST(NavigationFilter, LowPassIsFirstOrderWithTheTimeConstant) {
  // tau y' + y = x with x stepping from x0 to x1: y(tau) = x1 + (x0 - x1) e^-1 (exact for x held).
  const double tau = 2.0;
  NavigationFilter filter({0.5, tau});
  filter.update(sampleAt(0.0, 4.0, 0.0, 0.0), nullptr);
  const double u1 = 6.0, v1 = 6.0 * std::tan(0.1);
  const NavigationEstimate e = filter.update(sampleAt(0.0, u1, v1, tau), nullptr);
  const double decay = std::exp(-1.0);
  EXPECT_NEAR(e.speed, std::hypot(u1, v1) + (4.0 - std::hypot(u1, v1)) * decay, 1e-12);
  EXPECT_NEAR(e.drift_angle, 0.1 * (1.0 - decay), 1e-12);
  // a half-step later the remaining error decays by exp(-0.5) more
  const NavigationEstimate later = filter.update(sampleAt(0.0, u1, v1, tau + 1.0), nullptr);
  EXPECT_NEAR(later.drift_angle, 0.1 * (1.0 - decay * std::exp(-0.5)), 1e-12);
}

TEST(NavigationFilter, OlderSampleIsRefusedAndStateKept) {
  NavigationFilter filter({0.5, 0.0});
  filter.update(sampleAt(0.0, 5.0, 0.5, 10.0), nullptr);
  const std::string why = refusal([&] { filter.update(sampleAt(0.0, 5.0, -0.5, 9.0), nullptr); });
  EXPECT_NE(why.find("header.stamp"), std::string::npos) << why;
  // the refused sample did not move the filter's clock: 9.5 s is still older than 10 s
  refusal([&] { filter.update(sampleAt(0.0, 5.0, -0.5, 9.5), nullptr); });
  EXPECT_NEAR(filter.update(sampleAt(0.0, 5.0, 0.5, 10.5), nullptr).drift_angle, std::atan(0.1), 1e-12);
}

TEST(NavigationFilter, RefusesBadSettings) {
  EXPECT_NE(refusal([] { NavigationFilter({-1.0, 0.0}); }).find("low_speed_guard"), std::string::npos);
  EXPECT_NE(refusal([] { NavigationFilter({0.5, kNan}); }).find("velocity_time_constant"), std::string::npos);
}

TEST(NavigationMessages, BadFieldsAreNamed) {
  geometry_msgs::Twist twist;
  twist.linear.y = kNan;
  EXPECT_NE(refusal([&] { twistOf(twist, "odometry twist.twist"); }).find("odometry twist.twist.linear.y"),
            std::string::npos);
  geometry_msgs::Quaternion zero;
  zero.w = 0.0;
  EXPECT_NE(refusal([&] { rotationOf(zero, "odometry pose.pose.orientation"); }).find("odometry pose.pose.orientation: zero quaternion"),
            std::string::npos);
  geometry_msgs::Quaternion long_q;
  long_q.w = 1.5;
  EXPECT_NE(refusal([&] { rotationOf(long_q, "q"); }).find("not a unit quaternion"), std::string::npos);
  geometry_msgs::Quaternion rounded;
  rounded.w = 1.0 + 1e-5;  // float rounding: accepted and normalised
  EXPECT_NEAR(rotationOf(rounded, "q").norm(), 1.0, 1e-15);
  EXPECT_NE(refusal([] { requireFrameId("", "odometry child_frame_id"); }).find("odometry child_frame_id"),
            std::string::npos);
}

TEST(NavigationFilter, SlowAsternIsAtRestNotAhead) {
  // u = -0.3 m/s below the 0.5 m/s guard used to give U = 0.3 m/s ahead with the held drift angle
  NavigationFilter filter({0.5, 0.0});
  const double valid = filter.update(sampleAt(0.0, 4.0, 0.4, 1.0), nullptr).drift_angle;
  const NavigationEstimate astern = filter.update(sampleAt(0.0, -0.3, 0.1, 2.0), nullptr);
  EXPECT_EQ(astern.speed, 0.0);
  EXPECT_TRUE(astern.astern);
  EXPECT_TRUE(astern.low_speed);
  EXPECT_EQ(astern.drift_angle, valid);
  EXPECT_NEAR(astern.speed_over_ground, std::hypot(0.3, 0.1), 1e-12);
  // slow ahead at the same magnitude keeps its speed
  const NavigationEstimate ahead = filter.update(sampleAt(0.0, 0.3, 0.1, 3.0), nullptr);
  EXPECT_NEAR(ahead.speed, std::hypot(0.3, 0.1), 1e-12);
  EXPECT_FALSE(ahead.astern);
}

TEST(NavigationFilter, SpeedAboveTheFroudeLimitIsRefusedAndStateKept) {
  NavigationSettings settings{0.5, 0.0, 41.4};
  NavigationFilter filter(settings);
  filter.update(sampleAt(0.0, 5.0, 0.5, 1.0), nullptr);
  const std::string why = refusal([&] { filter.update(sampleAt(0.0, 1e6, 0.0, 2.0), nullptr); });
  EXPECT_NE(why.find("speed 1e+06 m/s is above the 41.4 m/s of the hull's Froude limit"), std::string::npos) << why;
  EXPECT_NEAR(filter.update(sampleAt(0.0, 5.0, 0.5, 3.0), nullptr).speed, std::hypot(5.0, 0.5), 1e-12);
  EXPECT_NE(refusal([] { NavigationFilter({0.5, 0.0, kNan}); }).find("max_speed"), std::string::npos);
}

TEST(NavigationFilter, OutOfOrderStampsArePrintedToTheMillisecond) {
  // both stamps used to print as 1.79813e+09 s
  NavigationFilter filter({0.5, 0.0});
  filter.update(sampleAt(0.0, 5.0, 0.5, 1798130000.25), nullptr);
  const std::string why = refusal([&] { filter.update(sampleAt(0.0, 5.0, 0.5, 1798129999.5), nullptr); });
  EXPECT_NE(why.find("1798129999.500 s is older than the previous sample (1798130000.250 s)"), std::string::npos)
      << why;
}

TEST(NavigationMessages, NegativeAgesAreErrorsAndStaleAgesWarnings) {
  // the diagnostic used to say OK "inputs fresh" with a velocity age of -97 s
  std::vector<std::string> errors, warnings;
  judgeInputAges({-97.0, -97.0, false}, 1.0, "odometry", errors, warnings);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "input stamped in the future: velocity age -97.00 s, heading age -97.00 s (clock jumped back?)");
  EXPECT_TRUE(warnings.empty());
  errors.clear();
  judgeInputAges({0.5, -0.5, true}, 1.0, "twist", errors, warnings);  // within the 1 s lead: fresh
  EXPECT_TRUE(errors.empty() && warnings.empty());
  judgeInputAges({5.02, 3.0, true}, 1.0, "twist", errors, warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "stale input: the twist velocity is 5.02 s old (max_input_age 1.00 s)");
  EXPECT_EQ(warnings[1], "stale input: the heading is 3.00 s old (max_input_age 1.00 s)");
}

TEST(NavigationMessages, StampsFromTheFutureAreRefusedByName) {
  const ros::Time now(1798130000.0);
  EXPECT_EQ(notInTheFuture(now + ros::Duration(0.9), now, "odometry header.stamp"), now + ros::Duration(0.9));
  EXPECT_EQ(notInTheFuture(now - ros::Duration(100.0), now, "odometry header.stamp"), now - ros::Duration(100.0));
  const std::string why =
      refusal([&] { notInTheFuture(now + ros::Duration(100.0), now, "odometry header.stamp"); });
  EXPECT_EQ(why, "odometry header.stamp: 1798130100.000 s is 100.000 s in the future (receipt time "
                 "1798130000.000 s, at most 1.000 s ahead is accepted)");
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
