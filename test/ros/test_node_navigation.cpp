// rostest of the navigation inputs (node_navigation.test): nav_msgs/Odometry with a water current
// on drift_seakeeping_node, geometry_msgs/TwistStamped with the heading from tf on
// twist_ship/drift_seakeeping_node; frames from static_transform_publisher.
//
// Expected values are written out here from the definitions (U = sqrt(u^2 + v^2),
// beta = atan2(v, u), mu = wrap(mean_direction - heading), rigid-body velocity transfer), not
// taken from the node's code; 1e-9 allows for the float64 round-off of the frame compositions
// (~1e-15) and nothing else.
//
// The odometry tests run in order and each moves an input past its threshold
// (node.yaml: 0.2 deg drift, 1 deg heading, 0.1 m/s speed), so each expects a new prediction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <std_msgs/Float64.h>
#include <tf2/LinearMath/Quaternion.h>

#include <drift_seakeeping/MotionAmplitudes.h>

#include "drift_seakeeping/conventions.hpp"
#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::MotionAmplitudes;
using drift_seakeeping::core::kPi;
using drift_seakeeping::core::wrapAngle;

constexpr double kTolerance = 1e-9;
const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kMeanDirection = kPi;  // config/node.yaml sea_state.mean_direction

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, yaw);
  geometry_msgs::Quaternion out;
  out.x = q.x();
  out.y = q.y();
  out.z = q.z();
  out.w = q.w();
  return out;
}

nav_msgs::Odometry odometry(const std::string& frame, const std::string& child, double yaw, double u, double v,
                            double r = 0.0) {
  nav_msgs::Odometry msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = frame;
  msg.child_frame_id = child;
  msg.pose.pose.orientation = yawQuaternion(yaw);
  msg.twist.twist.linear.x = u;
  msg.twist.twist.linear.y = v;
  msg.twist.twist.angular.z = r;
  return msg;
}

// A complete prediction for speed U and drift angle beta (and heading, when given).
bool predictionFor(Inbox<MotionAmplitudes>& inbox, double speed, double drift_angle, MotionAmplitudes* out,
                   size_t from) {
  return inbox.waitFor(
      [=](const MotionAmplitudes& m) {
        return m.has_significant && std::abs(m.speed - speed) < kTolerance &&
               std::abs(m.drift_angle - drift_angle) < kTolerance;
      },
      10.0, out, from);
}

void expectHeading(const MotionAmplitudes& m, double heading) {
  EXPECT_NEAR(wrapAngle(m.heading - heading), 0.0, kTolerance);
  EXPECT_NEAR(wrapAngle(m.wave_heading - wrapAngle(kMeanDirection - heading)), 0.0, kTolerance);
}

class OdometryInput : public ::testing::Test {
 protected:
  OdometryInput()
      : inbox_(nh_, "motion_amplitudes"),
        odometry_(nh_.advertise<nav_msgs::Odometry>("odometry", 10)),
        current_(nh_.advertise<geometry_msgs::Vector3Stamped>("current", 10)) {
    EXPECT_TRUE(waitForSubscriber(odometry_, 10.0));
    EXPECT_TRUE(waitForSubscriber(current_, 10.0));
  }

  ros::NodeHandle nh_;
  Inbox<MotionAmplitudes> inbox_;
  ros::Publisher odometry_, current_;
};

// Shared across the ordered tests: the current sent in CurrentIsSubtracted (ENU, towards).
constexpr double kCurrentEast = 0.5, kCurrentNorth = -0.3;

// Over-ground body velocity (u, v) at heading psi minus the current in body axes:
// c_body = (ce cos psi + cn sin psi, -ce sin psi + cn cos psi) (level ship).
void throughWater(double psi, double u, double v, double* uw, double* vw) {
  *uw = u - (kCurrentEast * std::cos(psi) + kCurrentNorth * std::sin(psi));
  *vw = v - (-kCurrentEast * std::sin(psi) + kCurrentNorth * std::cos(psi));
}

TEST_F(OdometryInput, KnownVelocityAndYawGiveSpeedDriftAndWaveHeading) {
  const nav_msgs::Odometry msg = odometry("map", "base_link", 0.7, 6.0, 0.8);
  const size_t mark = inbox_.count();
  odometry_.publish(msg);
  MotionAmplitudes m;
  ASSERT_TRUE(predictionFor(inbox_, std::sqrt(36.0 + 0.64), std::atan2(0.8, 6.0), &m, mark));
  expectHeading(m, 0.7);
  EXPECT_EQ(m.velocity_source, "odometry");
  EXPECT_EQ(m.header.stamp, msg.header.stamp);
  EXPECT_EQ(m.velocity_stamp, msg.header.stamp);
  EXPECT_EQ(m.heading_stamp, msg.header.stamp);
  EXPECT_FALSE(m.current_applied);
  EXPECT_FALSE(m.low_speed);
  EXPECT_NEAR(m.speed_over_ground, std::sqrt(36.0 + 0.64), kTolerance);
}

TEST_F(OdometryInput, PoseInOdomFrameGoesThroughTf) {
  // map -> odom is a yaw of 0.3 rad: yaw 0.9 in odom is 1.2 in map
  const size_t mark = inbox_.count();
  odometry_.publish(odometry("odom", "base_link", 0.9, 7.0, -0.5));
  MotionAmplitudes m;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(7.0, -0.5), std::atan2(-0.5, 7.0), &m, mark));
  expectHeading(m, 1.2);
}

TEST_F(OdometryInput, TwistInChildFrameIsMovedToBaseFrame) {
  // child ins_link: 2 m forward, 1 m to port, turned +90 deg. Ship v_B = (5, 0.5) m/s, r = 0.1
  // rad/s: the INS origin moves with v_B + r z x (2, 1, 0) = (4.9, 0.7) in base axes, which is
  // (0.7, -4.9) in ins axes. Its orientation is the ship's turned by +90 deg.
  const size_t mark = inbox_.count();
  odometry_.publish(odometry("map", "ins_link", 1.5 + kPi / 2.0, 0.7, -4.9, 0.1));
  MotionAmplitudes m;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(5.0, 0.5), std::atan2(0.5, 5.0), &m, mark));
  expectHeading(m, 1.5);
}

TEST_F(OdometryInput, CurrentIsSubtracted) {
  geometry_msgs::Vector3Stamped current;
  current.header.stamp = ros::Time::now();
  current.header.frame_id = "map";
  current.vector.x = kCurrentEast;
  current.vector.y = kCurrentNorth;
  current_.publish(current);
  const double psi = 0.7, u = 6.0, v = 0.8;
  double uw = 0.0, vw = 0.0;
  throughWater(psi, u, v, &uw, &vw);
  const size_t mark = inbox_.count();
  MotionAmplitudes m;
  bool found = false;
  // the current is applied from the first odometry after it arrived (separate connections)
  for (int i = 0; i < 20 && !found; ++i) {
    odometry_.publish(odometry("map", "base_link", psi, u, v));
    found = inbox_.waitFor([](const MotionAmplitudes& a) { return a.has_significant && a.current_applied; }, 0.5, &m,
                           mark);
  }
  ASSERT_TRUE(found);
  EXPECT_NEAR(m.speed, std::hypot(uw, vw), kTolerance);
  EXPECT_NEAR(m.drift_angle, std::atan2(vw, uw), kTolerance);
  expectHeading(m, psi);
  EXPECT_NEAR(m.speed_over_ground, std::hypot(u, v), kTolerance);
  EXPECT_EQ(m.current_stamp, current.header.stamp);
  EXPECT_NEAR(m.current_east, kCurrentEast, kTolerance);
  EXPECT_NEAR(m.current_north, kCurrentNorth, kTolerance);

  // the same current given in odom (map -> odom yaw 0.3): components rotated by -0.3, applied
  // after the rotation back into map
  geometry_msgs::Vector3Stamped in_odom;
  in_odom.header.stamp = ros::Time::now();
  in_odom.header.frame_id = "odom";
  in_odom.vector.x = kCurrentEast * std::cos(0.3) + kCurrentNorth * std::sin(0.3);
  in_odom.vector.y = -kCurrentEast * std::sin(0.3) + kCurrentNorth * std::cos(0.3);
  current_.publish(in_odom);
  // surge alternates between 6.5 and 6.8 m/s, so that every sample is due for a prediction
  // whether or not the new current has arrived yet; the one used is read back from
  // speed_over_ground
  const size_t odom_mark = inbox_.count();
  found = false;
  for (int i = 0; i < 20 && !found; ++i) {
    odometry_.publish(odometry("map", "base_link", psi, i % 2 == 0 ? 6.5 : 6.8, v));
    found = inbox_.waitFor(
        [&](const MotionAmplitudes& a) { return a.has_significant && a.current_stamp == in_odom.header.stamp; }, 0.5,
        &m, odom_mark);
  }
  ASSERT_TRUE(found);
  const double u_used = std::abs(m.speed_over_ground - std::hypot(6.5, v)) < kTolerance ? 6.5 : 6.8;
  EXPECT_NEAR(m.speed_over_ground, std::hypot(u_used, v), kTolerance);
  throughWater(psi, u_used, v, &uw, &vw);
  EXPECT_NEAR(m.current_east, kCurrentEast, kTolerance);
  EXPECT_NEAR(m.current_north, kCurrentNorth, kTolerance);
  EXPECT_NEAR(m.speed, std::hypot(uw, vw), kTolerance);
  EXPECT_NEAR(m.drift_angle, std::atan2(vw, uw), kTolerance);

  // /diagnostics says so
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  EXPECT_TRUE(diagnostics.waitFor(
      [](const diagnostic_msgs::DiagnosticArray& a) {
        for (const auto& s : a.status) {
          if (s.name != "drift_seakeeping_node: navigation") continue;
          for (const auto& kv : s.values)
            if (kv.key == "current applied" && kv.value == "yes") return true;
        }
        return false;
      },
      5.0));
}

TEST_F(OdometryInput, BelowTheLowSpeedGuardTheDriftAngleIsHeld) {
  const double psi = 0.7;
  double uw = 0.0, vw = 0.0;
  throughWater(psi, 4.0, -0.2, &uw, &vw);  // a valid drift angle first
  size_t mark = inbox_.count();
  odometry_.publish(odometry("map", "base_link", psi, 4.0, -0.2));
  MotionAmplitudes valid;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(uw, vw), std::atan2(vw, uw), &valid, mark));
  // over ground (0.2, -0.3) m/s: through the water (0.011, 0.252) m/s, U 0.25 < guard 0.5 m/s,
  // where atan2 would give 87 deg
  throughWater(psi, 0.2, -0.3, &uw, &vw);
  ASSERT_LT(std::hypot(uw, vw), 0.5);
  mark = inbox_.count();
  odometry_.publish(odometry("map", "base_link", psi, 0.2, -0.3));
  MotionAmplitudes slow;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(uw, vw), valid.drift_angle, &slow, mark));
  EXPECT_TRUE(slow.low_speed);
  EXPECT_EQ(slow.drift_angle, valid.drift_angle);
  EXPECT_FALSE(valid.low_speed);
}

bool navigationStatus(const diagnostic_msgs::DiagnosticArray& a, uint8_t level, const std::string& text) {
  for (const auto& s : a.status)
    if (s.name == "drift_seakeeping_node: navigation" && s.level == level &&
        s.message.find(text) != std::string::npos)
      return true;
  return false;
}

TEST_F(OdometryInput, StaleInputsRaiseTheDiagnostic) {
  using diagnostic_msgs::DiagnosticStatus;
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  double uw = 0.0, vw = 0.0;
  throughWater(0.2, 5.0, 0.3, &uw, &vw);
  const size_t mark = inbox_.count();
  odometry_.publish(odometry("map", "base_link", 0.2, 5.0, 0.3));
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(uw, vw), std::atan2(vw, uw), nullptr, mark));
  // fresh (max_input_age 1 s, diagnostics every 0.2 s) ...
  const size_t fresh_mark = diagnostics.count();
  ASSERT_TRUE(diagnostics.waitFor(
      [](const diagnostic_msgs::DiagnosticArray& a) { return navigationStatus(a, DiagnosticStatus::OK, "fresh"); }, 1.0,
      nullptr, fresh_mark));
  // ... then no more odometry: WARN naming the age limit
  diagnostic_msgs::DiagnosticArray warned;
  ASSERT_TRUE(diagnostics.waitFor(
      [](const diagnostic_msgs::DiagnosticArray& a) {
        return navigationStatus(a, DiagnosticStatus::WARN, "stale input: the odometry velocity is");
      },
      5.0, &warned));
  for (const auto& s : warned.status) {
    if (s.name == "drift_seakeeping_node: navigation") {
      EXPECT_NE(s.message.find("max_input_age 1.00 s"), std::string::npos) << s.message;
    }
  }
}

TEST_F(OdometryInput, BadMessagesAreRefusedWithAWarningNamingTheField) {
  Inbox<rosgraph_msgs::Log> rosout(nh_, "/rosout");
  struct Case {
    nav_msgs::Odometry msg;
    std::string field;
  };
  std::vector<Case> cases;
  // every one would trigger a prediction if accepted (speed 9 m/s is far from the last one)
  cases.push_back({odometry("map", "base_link", 0.1, 9.0, kNan), "odometry twist.twist.linear.y"});
  cases.push_back({odometry("map", "base_link", 0.1, 9.0, 0.1), "odometry pose.pose.orientation: zero quaternion"});
  cases.back().msg.pose.pose.orientation = geometry_msgs::Quaternion();
  cases.back().msg.pose.pose.orientation.w = 0.0;
  cases.push_back({odometry("map", "nowhere_link", 0.1, 9.0, 0.1), "odometry child_frame_id 'nowhere_link'"});
  cases.push_back({odometry("nowhere", "base_link", 0.1, 9.0, 0.1), "odometry header.frame_id 'nowhere'"});
  for (const Case& c : cases) {
    ros::WallDuration(1.1).sleep();  // the node's WARN is throttled to one a second
    const size_t mark = inbox_.count(), log_mark = rosout.count();
    Case sent = c;
    sent.msg.header.stamp = ros::Time::now();
    odometry_.publish(sent.msg);
    const std::string field = c.field;
    EXPECT_TRUE(rosout.waitFor(
        [&](const rosgraph_msgs::Log& log) {
          return log.level == rosgraph_msgs::Log::WARN && log.msg.find(field) != std::string::npos;
        },
        3.0, nullptr, log_mark))
        << field;
    ros::WallDuration(0.5).sleep();
    EXPECT_EQ(inbox_.count(), mark) << "published after a bad message (" << field << ")";
  }
}

TEST_F(OdometryInput, MessageFromTheFutureIsRefusedAndDoesNotBlockLaterOnes) {
  // stamped now + 100 s, it used to be taken and make every later message "older than the
  // previous sample" for 100 s
  Inbox<rosgraph_msgs::Log> rosout(nh_, "/rosout");
  ros::WallDuration(1.1).sleep();  // the node's WARN is throttled to one a second
  size_t mark = inbox_.count();
  const size_t log_mark = rosout.count();
  nav_msgs::Odometry future = odometry("map", "base_link", 0.4, 7.0, 0.2);
  future.header.stamp = ros::Time::now() + ros::Duration(100.0);
  odometry_.publish(future);
  EXPECT_TRUE(rosout.waitFor(
      [](const rosgraph_msgs::Log& log) {
        return log.level == rosgraph_msgs::Log::WARN && log.msg.find("odometry header.stamp") != std::string::npos &&
               log.msg.find("s in the future") != std::string::npos;
      },
      3.0, nullptr, log_mark));
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(inbox_.count(), mark) << "published after a message from the future";
  double uw = 0.0, vw = 0.0;
  throughWater(0.45, 6.5, 0.25, &uw, &vw);
  mark = inbox_.count();
  odometry_.publish(odometry("map", "base_link", 0.45, 6.5, 0.25));  // stamped now: taken
  EXPECT_TRUE(predictionFor(inbox_, std::hypot(uw, vw), std::atan2(vw, uw), nullptr, mark));
}

// ---------------------------------------------------------------------------------------------
// twist_ship/drift_seakeeping_node: TwistStamped, heading from tf (map -> base_link yaw 1.1)

class TwistInput : public ::testing::Test {
 protected:
  TwistInput()
      : inbox_(nh_, "twist_ship/motion_amplitudes"),
        twist_(nh_.advertise<geometry_msgs::TwistStamped>("twist_ship/twist", 10)) {
    EXPECT_TRUE(waitForSubscriber(twist_, 10.0));
  }

  geometry_msgs::TwistStamped twist(const std::string& frame, double vx, double vy, double r) {
    geometry_msgs::TwistStamped msg;
    msg.header.stamp = ros::Time::now();
    msg.header.frame_id = frame;
    msg.twist.linear.x = vx;
    msg.twist.linear.y = vy;
    msg.twist.angular.z = r;
    return msg;
  }

  ros::NodeHandle nh_;
  Inbox<MotionAmplitudes> inbox_;
  ros::Publisher twist_;
};

TEST_F(TwistInput, TwistOfSensorFrameIsTransformed) {
  // dvl_link: 30 m aft, 5 m down, facing aft. Ship v_B = (5, 0.5), r = 0.05 rad/s: the DVL moves
  // with v_B + r z x (-30, 0, -5) = (5, -1.0) in base axes, (-5, 1.0) in its own (turned by pi).
  const geometry_msgs::TwistStamped msg = twist("dvl_link", -5.0, 1.0, 0.05);
  const size_t mark = inbox_.count();
  twist_.publish(msg);
  MotionAmplitudes m;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(5.0, 0.5), std::atan2(0.5, 5.0), &m, mark));
  expectHeading(m, 1.1);
  EXPECT_EQ(m.velocity_source, "twist");
  EXPECT_EQ(m.header.stamp, msg.header.stamp);
  EXPECT_EQ(m.velocity_stamp, msg.header.stamp);
  EXPECT_FALSE(m.heading_stamp.isZero());
  EXPECT_FALSE(m.current_applied);
}

TEST_F(TwistInput, TwistInWorldFrameIsRotatedIntoTheBody) {
  // v_B = (4, -0.3) at heading 1.1: in map axes R(1.1) v_B
  const double psi = 1.1;
  const size_t mark = inbox_.count();
  twist_.publish(twist("map", 4.0 * std::cos(psi) + 0.3 * std::sin(psi), 4.0 * std::sin(psi) - 0.3 * std::cos(psi),
                       0.0));
  MotionAmplitudes m;
  ASSERT_TRUE(predictionFor(inbox_, std::hypot(4.0, -0.3), std::atan2(-0.3, 4.0), &m, mark));
  expectHeading(m, psi);
}

TEST_F(TwistInput, Float64TopicsAreNotSubscribed) {
  ros::Publisher drift = nh_.advertise<std_msgs::Float64>("twist_ship/drift_angle", 1);
  ros::Publisher heading = nh_.advertise<std_msgs::Float64>("twist_ship/heading", 1);
  ros::WallDuration(0.5).sleep();
  EXPECT_EQ(drift.getNumSubscribers(), 0u);
  EXPECT_EQ(heading.getNumSubscribers(), 0u);
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) {
  return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_navigation", {"/twist_ship/drift_seakeeping_node"});
}
