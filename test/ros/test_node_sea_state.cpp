// rostest of the on-line sea-state estimate (test/ros/node_sea_state.test: S-175, ~sea_state_source
// estimated, an IMU at the point "bridge", a 600-s window re-estimated every 0.5 s on a coarse grid).
// The test simulates what the IMU senses with the core's simulator (the CLI's simulate-motions
// --imu) on its own model of the node's hull and publishes it faster than real time, stamped in
// the past, record after record:
//  * a long-crested JONSWAP sea (Hs 2 m, Tp 11 s, mu 150 deg at the node's 5 m/s) gives a
//    DirectionalSpectrum on sea_state_estimate whose Hs, Tp and mean direction match the sea
//    (tolerances at EstimatesTheSimulatedSea), and motion_amplitudes switches to that sea state;
//  * a record of zeros gives "no estimate" (never a NaN) and the node keeps the previous sea state;
//  * a heading change inside the window gives non_stationary, and /diagnostics reports the state.
// node_sea_state_tf.test runs the first case again with the IMU's pose from tf2 instead of a named
// point (test parameter ~imu_yaw: the sensor's axes turned about z from the body's, so the test
// publishes the body vectors turned back) and checks that a frame without a transform is dropped;
// node_sea_state_topic.test checks ~sea_state_source topic (no estimate running).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Trigger.h>

#include <drift_seakeeping/DirectionalSpectrum.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/point_motions.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "inbox.hpp"
#include "node_reference.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::DirectionalSpectrum;
using drift_seakeeping::MotionAmplitudes;
namespace core = drift_seakeeping::core;

const std::string kNode = "/drift_seakeeping_node";
const std::string kHull = std::string(DS_CONFIG_DIR) + "/s175.yaml";
constexpr double kRate = 10.0;      // [Hz] of the simulated IMU
double kRecord = 600.0;             // [s] one record = the node's window (its parameter)
constexpr double kSpeed = 5.0;      // [m/s] the node's ~speed
const double kDegree = core::kPi / 180.0;

// The simulated sea: towards mu = 150 deg, i.e. ENU 150 deg with the node's initial heading 0.
const core::SeaSpectrum kSea{2.0, 11.0, 150.0 * core::kPi / 180.0};

// The S-175 of the node (strip_count, threads of its parameters) with exact cuts, as its services
// model computes the estimator's RAOs.
std::unique_ptr<core::SeakeepingModel> referenceModel() {
  core::SeakeepingOptions options = nodeModelOptions(kNode, kHull);
  options.drift_lattice.enabled = false;
  return std::make_unique<core::SeakeepingModel>(core::loadHullDescription(kHull), options);
}

// What the IMU at "bridge" senses in kSea at kSpeed, beta 0 (samples x 6: ax ay az wx wy wz).
Eigen::MatrixXd simulatedImu() {
  auto model = referenceModel();
  const core::ConfigNode root = core::loadYamlFile(kHull);
  const std::vector<core::ResponsePoint> points = core::parseResponsePoints(*root.find("points"), "points");
  const Eigen::Vector3d offset =
      core::offsetFromCentreOfGravity(points[core::findPoint(points, "bridge", "test")], model->description().mass);
  const core::RaoFunction raos = core::modelRaoFunction(*model, core::StripMethod::kAlternativeStrip, kSpeed, 0.0,
                                                        core::imuChannels(), offset);
  core::SeaSimulationOptions options;
  options.seed = 3;
  options.rayleigh_amplitudes = false;  // the spectrum's energy in each bin: see the tolerances
  return core::simulateMotions(core::waveComponents({kSea}, options), raos, 6, kSpeed, 0.0,
                               model->description().water.gravity, kRate, static_cast<int>(kRecord * kRate));
}

double angleBetween(double a, double b) { return std::abs(core::wrapAngle(a - b)); }

bool finite(const DirectionalSpectrum& m) {
  for (double v : {m.hs, m.tp, m.mean_direction, m.spread, m.abic, m.window_duration, m.cpu_time})
    if (!std::isfinite(v)) return false;
  for (const std::vector<double>* a : {&m.frequencies, &m.directions, &m.density, &m.partition_hs})
    for (double v : *a)
      if (!std::isfinite(v)) return false;
  return true;
}

class NodeSeaState : public ::testing::Test {
 protected:
  static void SetUpTestCase() {
    std::string source;
    bool enabled = false;
    ros::param::get(kNode + "/sea_state_source", source);
    ros::param::get(kNode + "/sea_state_estimation/enabled", enabled);
    estimating_ = source == "estimated" || enabled;
    if (!estimating_) return;  // no imu subscription
    ros::param::get(kNode + "/sea_state_estimation/window", kRecord);
    ros::param::get("~imu_yaw", imu_yaw_);
    imu_record_ = simulatedImu();
    start_ = ros::Time::now().toSec() - 3.0 * kRecord - 10.0;  // three records, all in the past
  }

  void SetUp() override {
    imu_ = nh_.advertise<sensor_msgs::Imu>("imu", 10000);
    heading_ = nh_.advertise<std_msgs::Float64>("heading", 10);
    if (estimating_) {
      ASSERT_TRUE(waitForSubscriber(imu_, 10.0));
    }
    ASSERT_TRUE(waitForSubscriber(heading_, 10.0));
  }

  // A body-axes vector in the IMU's axes (turned by imu_yaw_ about z).
  static geometry_msgs::Vector3 inImuAxes(double x, double y, double z) {
    geometry_msgs::Vector3 v;
    v.x = std::cos(imu_yaw_) * x + std::sin(imu_yaw_) * y;
    v.y = -std::sin(imu_yaw_) * x + std::cos(imu_yaw_) * y;
    v.z = z;
    return v;
  }

  // Publishes record `k` (stamps start_ + k kRecord + n / kRate) of `values` (samples x 6); calls
  // `halfway` at its middle. Returns the stamp of its last sample.
  double publishRecord(int k, const Eigen::MatrixXd& values, const std::function<void()>& halfway = {}) {
    const double gravity = 9.81;
    double stamp = 0.0;
    for (Eigen::Index n = 0; n < values.rows(); ++n) {
      sensor_msgs::Imu msg;
      stamp = start_ + k * kRecord + n / kRate;
      msg.header.stamp = ros::Time(stamp);
      msg.header.frame_id = "imu_link";  // looked up only without ~sea_state_estimation/imu_point
      msg.orientation_covariance[0] = -1.0;
      msg.linear_acceleration = inImuAxes(values(n, 0), values(n, 1), values(n, 2) + gravity);  // REP 145: +g at rest
      msg.angular_velocity = inImuAxes(values(n, 3), values(n, 4), values(n, 5));
      imu_.publish(msg);
      if (n % 200 == 199) ros::WallDuration(0.03).sleep();  // within the node's queue of 1000
      if (halfway && n == values.rows() / 2) {
        ros::WallDuration(0.3).sleep();
        halfway();
        ros::WallDuration(0.3).sleep();
      }
    }
    return stamp;
  }

  // The estimate of the window that ends with the sample stamped `end`.
  bool waitForWindow(Inbox<DirectionalSpectrum>& inbox, double end, DirectionalSpectrum* found) {
    return inbox.waitFor([end](const DirectionalSpectrum& m) { return std::abs(m.header.stamp.toSec() - end) < 1e-3; },
                         60.0, found);
  }

  static Eigen::MatrixXd imu_record_;
  static double start_;
  static double imu_yaw_;  // [rad]
  static bool estimating_;  // the node runs the on-line estimate
  ros::NodeHandle nh_;
  ros::Publisher imu_, heading_;
};
Eigen::MatrixXd NodeSeaState::imu_record_;
double NodeSeaState::start_ = 0.0;
double NodeSeaState::imu_yaw_ = 0.0;
bool NodeSeaState::estimating_ = false;

// Tolerances. The test checks the node's part (units, axes, frames, window, ENU directions), not the
// estimator's statistics (the benchmark's, docs/validation/SEA_STATE_BENCHMARK.md), so the record
// has the deterministic amplitudes of the spectrum (SeaSimulationOptions::rayleigh_amplitudes
// false) and only the random phases and frequencies remain. With the node's short window (600 s,
// 8 Welch segments of 128 s) and coarse grid (14 x 16), the core's estimator on such records of
// this sea (seeds 1-6) gives Hs within -10 ... +11 %, Tp within 2 % and mu within 6 deg
// (Rayleigh amplitudes: Hs -19 ... +17 %). Hence Hs +-15 %, Tp +-10 % and the mean direction within
// 15 deg (two thirds of the grid's 22.5-deg direction step). The record is fixed by its seed, so
// the test is deterministic.
TEST_F(NodeSeaState, EstimatesTheSimulatedSea) {
  Inbox<DirectionalSpectrum> estimates(nh_, "sea_state_estimate");
  Inbox<MotionAmplitudes> motions(nh_, "motion_amplitudes");
  MotionAmplitudes before;
  ASSERT_TRUE(motions.waitFor([](const MotionAmplitudes& m) { return m.has_significant; }, 60.0, &before));
  const double end = publishRecord(0, imu_record_);
  DirectionalSpectrum e;
  ASSERT_TRUE(waitForWindow(estimates, end, &e));
  ASSERT_FALSE(e.no_estimate) << "flags: " << (e.flags.empty() ? "" : e.flags[0]);
  EXPECT_TRUE(finite(e));
  EXPECT_NEAR(e.hs, kSea.significant_wave_height, 0.15 * kSea.significant_wave_height);
  EXPECT_NEAR(e.tp, kSea.peak_period, 0.10 * kSea.peak_period);
  EXPECT_LT(angleBetween(e.mean_direction, kSea.mean_direction), 15.0 * kDegree) << e.mean_direction;
  EXPECT_NEAR(e.window_duration, kRecord - 1.0 / kRate, 1e-3);
  ASSERT_EQ(e.density.size(), e.frequencies.size() * e.directions.size());
  ASSERT_FALSE(e.partition_hs.empty());
  EXPECT_GT(e.cpu_time, 0.0);
  RecordProperty("estimate_cpu_time_s", std::to_string(e.cpu_time));  // in the test's XML result
  // ~sea_state_source estimated: the predictions use the estimate (Hs, Tp, ENU direction, s(spread))
  MotionAmplitudes after;
  ASSERT_TRUE(motions.waitFor(
      [&e](const MotionAmplitudes& m) { return m.has_significant && m.sea_state.significant_wave_height == e.hs; },
      30.0, &after));
  EXPECT_EQ(after.sea_state.peak_period, e.tp);
  EXPECT_NEAR(after.sea_state.mean_direction, e.mean_direction, 1e-12);
  EXPECT_NEAR(after.sea_state.spreading_exponent, std::max(0.0, 2.0 / (e.spread * e.spread) - 1.0), 1e-9);
  EXPECT_NEAR(after.wave_heading, e.mean_direction, 1e-12);  // heading 0: mu = the ENU direction
  // the estimate's oblique sea rolls the ship; ~sea_state's head sea (mu 180 deg) does not
  EXPECT_LT(before.significant_roll, 1e-6);
  EXPECT_GT(after.significant_roll, 1e-3) << "heave " << before.significant_heave << " -> " << after.significant_heave;
}

TEST_F(NodeSeaState, ZerosAndBadSamplesGiveNoEstimate) {
  Inbox<DirectionalSpectrum> estimates(nh_, "sea_state_estimate");
  Inbox<MotionAmplitudes> motions(nh_, "motion_amplitudes");
  sensor_msgs::Imu bad;  // NaN and a stamp before the window: dropped with a warning
  bad.header.stamp = ros::Time(start_ + 0.05);
  bad.linear_acceleration.x = std::numeric_limits<double>::quiet_NaN();
  imu_.publish(bad);
  const double end = publishRecord(1, Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(kRecord * kRate), 6));
  DirectionalSpectrum e;
  ASSERT_TRUE(waitForWindow(estimates, end, &e));
  EXPECT_TRUE(e.no_estimate);
  EXPECT_FALSE(e.flags.empty());
  EXPECT_TRUE(finite(e));
  EXPECT_EQ(e.hs, 0.0);
  EXPECT_TRUE(e.density.empty());
  // the windows that mix the waves and the zeros may still give estimates: the node keeps the
  // last valid one, whichever it is (the zeros' "no estimate" does not replace it)
  double kept = -1.0;
  for (const DirectionalSpectrum& m : estimates.all())
    if (!m.no_estimate && m.header.stamp.toSec() < end - 1e-3) kept = m.hs;
  ros::WallDuration(1.0).sleep();
  ASSERT_FALSE(motions.all().empty());
  const double used = motions.all().back().sea_state.significant_wave_height;
  ASSERT_GT(kept, 0.0);  // at least the latched estimate of the previous test
  EXPECT_EQ(used, kept);
}

TEST_F(NodeSeaState, HeadingChangeIsNonStationary) {
  Inbox<DirectionalSpectrum> estimates(nh_, "sea_state_estimate");
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  std_msgs::Float64 heading;
  heading.data = 30.0 * kDegree;  // beyond ~sea_state_estimation/max_heading_change (10 deg)
  const double end = publishRecord(2, imu_record_, [&] { heading_.publish(heading); });
  DirectionalSpectrum e;
  ASSERT_TRUE(waitForWindow(estimates, end, &e));
  EXPECT_TRUE(e.no_estimate);
  EXPECT_TRUE(e.non_stationary);
  EXPECT_TRUE(finite(e));
  auto reports = [](const diagnostic_msgs::DiagnosticArray& a) {
    for (const diagnostic_msgs::DiagnosticStatus& s : a.status) {
      if (s.name != "drift_seakeeping_node: sea_state_estimation") continue;
      bool flags = false, dropped = false;
      for (const diagnostic_msgs::KeyValue& kv : s.values) {
        if (kv.key == "last flags") flags = kv.value.find("non_stationary") != std::string::npos;
        if (kv.key == "samples dropped") dropped = kv.value != "0";
      }
      return s.level == diagnostic_msgs::DiagnosticStatus::WARN && flags && dropped;
    }
    return false;
  };
  EXPECT_TRUE(diagnostics.waitFor(reports, 10.0));
}

// ~sea_state_source estimated: the node does not take sea states from the sea_state topic.
TEST_F(NodeSeaState, EstimatedSourceDoesNotSubscribeToSeaState) {
  ros::Publisher sea_state = nh_.advertise<drift_seakeeping::SeaState>("sea_state", 1);
  EXPECT_FALSE(waitForSubscriber(sea_state, 2.0));
}

// node_sea_state_topic.test, ~sea_state_source topic: a ~reload with another ~sea_state keeps the
// sea state, a sea_state message replaces it.
TEST_F(NodeSeaState, TopicSourceTakesTheMessagesOnly) {
  std::string source;
  ASSERT_TRUE(ros::param::get(kNode + "/sea_state_source", source));
  ASSERT_EQ(source, "topic") << "run by node_sea_state_topic.test only";
  Inbox<MotionAmplitudes> motions(nh_, "motion_amplitudes");
  ros::param::set(kNode + "/sea_state/significant_wave_height", 5.0);
  std_srvs::Trigger reload;
  ASSERT_TRUE(ros::service::call(kNode + "/reload", reload));
  ASSERT_TRUE(reload.response.success) << reload.response.message;
  ros::WallDuration(2.0).sleep();  // the reload's prediction (a new model: cold, well below 2 s)
  ASSERT_FALSE(motions.all().empty());
  for (const MotionAmplitudes& m : motions.all())
    EXPECT_EQ(m.sea_state.significant_wave_height, 3.0);  // ~sea_state of node.yaml, not the reloaded 5 m
  ros::Publisher sea_state = nh_.advertise<drift_seakeeping::SeaState>("sea_state", 1);
  ASSERT_TRUE(waitForSubscriber(sea_state, 10.0));
  drift_seakeeping::SeaState msg;
  msg.significant_wave_height = 2.0;
  msg.peak_period = 8.0;
  msg.mean_direction = core::kPi;
  sea_state.publish(msg);
  EXPECT_TRUE(motions.waitFor(
      [](const MotionAmplitudes& m) { return m.has_significant && m.sea_state.significant_wave_height == 2.0; }, 30.0));
}

// node_sea_state_tf.test: the IMU's pose from tf2; a frame without a transform is dropped.
TEST_F(NodeSeaState, FrameWithoutTransformIsDropped) {
  std::string point;
  ros::param::get(kNode + "/sea_state_estimation/imu_point", point);
  ASSERT_TRUE(point.empty()) << "run by node_sea_state_tf.test only (the IMU's pose from tf2)";
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  sensor_msgs::Imu msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = "nowhere";
  msg.linear_acceleration.z = 9.81;
  imu_.publish(msg);
  auto dropped = [](const diagnostic_msgs::DiagnosticArray& a) {
    for (const diagnostic_msgs::DiagnosticStatus& s : a.status)
      for (const diagnostic_msgs::KeyValue& kv : s.values)
        if (kv.key == "last dropped sample" && kv.value.find("'nowhere'") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(diagnostics.waitFor(dropped, 10.0));
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_sea_state"); }
