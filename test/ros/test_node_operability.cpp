// rostest of the operability part of drift_seakeeping_node (S-175 from the shipped launch file):
//  * ~compute_operability equals the core's operabilityPolar on the same hull (1e-9: same code,
//    same lattice, only the model's cache history differs) and is mirror symmetric at beta = 0;
//  * bad requests give success = false naming the field, and the node keeps serving;
//  * point_motions is latched with the file's points and criteria; operability follows;
//  * a heading change publishes point_motions first and re-publishes the polar with the new present
//    cell without recomputing it;
//  * a severe head sea makes the present cell inoperable and /diagnostics "operability" WARN.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <drift_seakeeping/ComputeOperability.h>
#include <drift_seakeeping/OperabilityMap.h>
#include <drift_seakeeping/PointMotions.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "inbox.hpp"

namespace drift_seakeeping_test {
namespace {

namespace ds = drift_seakeeping;
namespace core = drift_seakeeping::core;
const std::string kNode = "/drift_seakeeping_node";
const std::string kHull = std::string(DS_CONFIG_DIR) + "/s175.yaml";

ds::SeaState seaState(double hs, double tp, double direction) {
  ds::SeaState s;
  s.significant_wave_height = hs;
  s.peak_period = tp;
  s.mean_direction = direction;
  s.spectrum = "jonswap";
  s.jonswap_gamma = 3.3;
  return s;
}

ds::ComputeOperability::Request smallRequest() {
  ds::ComputeOperability::Request r;
  r.sea_state = seaState(3.0, 10.0, 0.0);
  r.drift_angle = 0.0;
  r.method = "asm";
  for (int h = 0; h < 12; ++h) r.headings.push_back(h * 30.0 * core::kPi / 180.0);
  r.speeds = {0.0, 6.0};
  return r;
}

class NodeOperability : public ::testing::Test {
 protected:
  void SetUp() override {
    heading_ = nh_.advertise<std_msgs::Float64>("heading", 10);
    sea_state_ = nh_.advertise<ds::SeaState>("sea_state", 10);
    for (const ros::Publisher* p : {&heading_, &sea_state_}) ASSERT_TRUE(waitForSubscriber(*p, 10.0));
    service_ = nh_.serviceClient<ds::ComputeOperability>(kNode + "/compute_operability");
    ASSERT_TRUE(service_.waitForExistence(ros::Duration(60.0)));
  }
  ros::NodeHandle nh_;
  ros::Publisher heading_, sea_state_;
  ros::ServiceClient service_;
};

TEST_F(NodeOperability, ServiceEqualsTheCoreAndIsMirrorSymmetric) {
  ds::ComputeOperability srv;
  srv.request = smallRequest();
  ASSERT_TRUE(service_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const ds::OperabilityMap& p = srv.response.polar;
  ASSERT_EQ(p.headings.size(), 12u);
  ASSERT_EQ(p.speeds.size(), 2u);
  const size_t nc = p.criterion_names.size();
  ASSERT_EQ(nc, 6u);
  ASSERT_EQ(p.ratios.size(), 12u * 2u * nc);
  // The core on its own model of the same file, with the file's model options as the node's.
  core::SeakeepingModel model(core::loadHullDescription(kHull), core::loadModelOptions(kHull));
  const core::SeakeepingSetup setup = core::parseSeakeepingSetup(core::loadYamlFile(kHull), model.description());
  core::OperabilityRequest request;
  request.sea.significant_wave_height = 3.0;
  request.sea.peak_period = 10.0;
  request.grid.headings = srv.request.headings;
  request.grid.speeds = srv.request.speeds;
  const core::OperabilityPolar core = core::operabilityPolar(model, setup.points, setup.criteria, request);
  for (size_t i = 0; i < p.ratios.size(); ++i)
    EXPECT_NEAR(p.ratios[i], core.ratios[i], 1e-9 * std::abs(core.ratios[i]) + 1e-15) << i;
  for (size_t h = 1; h < 12; ++h)
    for (size_t s = 0; s < 2; ++s)
      for (size_t c = 0; c < nc; ++c) {
        const double a = p.ratios[(h * 2 + s) * nc + c], b = p.ratios[((12 - h) * 2 + s) * nc + c];
        EXPECT_NEAR(a, b, 1e-6 * std::max(a, b) + 1e-12) << p.criterion_names[c];  // as test_operability
      }
}

TEST_F(NodeOperability, ServiceMarksTheUncertainCellsLikeTheCore) {
  // mark_uncertain: the cells whose verdict flips inside the drift effect's uncertainty band, as the
  // core marks them on its own model of the same file (the service's model uses exact cuts, like
  // this one). Hs 5 m, Tp 12 s, 15 kn, 10 deg, every 30 deg: cells close to a limit flip (mu = 60
  // and 120 deg with the default quadrature); without the flag the field stays empty.
  ds::ComputeOperability srv;
  srv.request.sea_state = seaState(5.0, 12.0, 0.0);
  srv.request.drift_angle = 10.0 * core::kPi / 180.0;
  srv.request.method = "asm";
  for (int h = 0; h < 12; ++h) srv.request.headings.push_back(h * 30.0 * core::kPi / 180.0);
  srv.request.speeds = {7.7};
  srv.request.mark_uncertain = true;
  ASSERT_TRUE(service_.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  const ds::OperabilityMap& p = srv.response.polar;
  ASSERT_EQ(p.uncertain.size(), 12u);
  core::SeakeepingModel model(core::loadHullDescription(kHull), core::loadModelOptions(kHull));
  const core::SeakeepingSetup setup = core::parseSeakeepingSetup(core::loadYamlFile(kHull), model.description());
  core::OperabilityRequest request;
  request.sea.significant_wave_height = 5.0;
  request.sea.peak_period = 12.0;
  request.drift_angle = srv.request.drift_angle;
  request.grid.headings = srv.request.headings;
  request.grid.speeds = srv.request.speeds;
  request.mark_uncertain = true;
  const core::OperabilityPolar reference = core::operabilityPolar(model, setup.points, setup.criteria, request);
  int uncertain = 0;
  for (size_t cell = 0; cell < 12; ++cell) {
    EXPECT_EQ(static_cast<bool>(p.uncertain[cell]), static_cast<bool>(reference.uncertain[cell])) << cell;
    uncertain += p.uncertain[cell] ? 1 : 0;
  }
  EXPECT_GE(uncertain, 1);
  srv.request.mark_uncertain = false;
  ASSERT_TRUE(service_.call(srv));
  EXPECT_TRUE(srv.response.polar.uncertain.empty());
}

TEST_F(NodeOperability, BadRequestsNameTheFieldAndTheNodeKeepsServing) {
  ds::ComputeOperability srv;
  srv.request = smallRequest();
  srv.request.speeds = {0.0, std::numeric_limits<double>::quiet_NaN()};
  ASSERT_TRUE(service_.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("grid.speeds"), std::string::npos) << srv.response.message;
  srv.request = smallRequest();
  srv.request.sea_state.significant_wave_height = -1.0;
  ASSERT_TRUE(service_.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("significant_wave_height"), std::string::npos) << srv.response.message;
  srv.request = smallRequest();
  srv.request.drift_angle = 2.0;
  ASSERT_TRUE(service_.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("drift_angle"), std::string::npos) << srv.response.message;
  srv.request = smallRequest();
  srv.request.method = "foo";
  ASSERT_TRUE(service_.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("method"), std::string::npos) << srv.response.message;
  srv.request = smallRequest();
  srv.request.headings = {3.14159};
  srv.request.speeds = {5.0};
  ASSERT_TRUE(service_.call(srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;  // still serving
}

TEST_F(NodeOperability, TopicsHeadingChangeAndAlarm) {
  Inbox<ds::PointMotions> points(nh_, "point_motions");
  Inbox<ds::OperabilityMap> polar(nh_, "operability");
  Inbox<diagnostic_msgs::DiagnosticArray> diagnostics(nh_, "/diagnostics");
  ds::PointMotions first;
  ASSERT_TRUE(points.waitFor([](const ds::PointMotions&) { return true; }, 30.0, &first));
  ASSERT_EQ(first.point_names.size(), 4u);
  EXPECT_EQ(first.point_names[0], "bridge");
  ASSERT_EQ(first.criteria.size(), 6u);
  for (double v : first.rms_acceleration_z) EXPECT_TRUE(std::isfinite(v) && v > 0.0);
  ds::OperabilityMap map;
  ASSERT_TRUE(polar.waitFor([](const ds::OperabilityMap&) { return true; }, 300.0, &map));
  EXPECT_EQ(map.headings.size(), 36u);
  EXPECT_EQ(map.speeds.size(), 6u);
  ASSERT_GE(map.present_heading_index, 0);
  // Heading change of 90 deg: the point motions come first, then the same polar with a new cell.
  const size_t points_mark = points.count(), polar_mark = polar.count();
  std_msgs::Float64 heading;
  heading.data = core::kPi / 2.0;
  heading_.publish(heading);
  ds::PointMotions turned;
  ASSERT_TRUE(points.waitFor([](const ds::PointMotions& m) { return m.heading == core::kPi / 2.0; }, 10.0, &turned,
                             points_mark));
  ds::OperabilityMap moved;
  ASSERT_TRUE(polar.waitFor([&](const ds::OperabilityMap& m) { return m.present_heading_index != map.present_heading_index; },
                            10.0, &moved, polar_mark));
  EXPECT_EQ(moved.ratios, map.ratios);  // re-published, not recomputed
  EXPECT_LE(turned.header.stamp.toSec(), moved.header.stamp.toSec());
  // A severe head sea: the present cell (head seas at the node's speed) exceeds the criteria.
  ds::SeaState severe = seaState(9.0, 11.0, core::kPi / 2.0 + core::kPi);  // towards the ship's -x: head seas
  sea_state_.publish(severe);
  ds::OperabilityMap stormy;
  ASSERT_TRUE(polar.waitFor([](const ds::OperabilityMap& m) { return m.sea_state.significant_wave_height == 9.0; },
                            300.0, &stormy, polar_mark));
  EXPECT_FALSE(stormy.present_operable);
  auto warns = [](const diagnostic_msgs::DiagnosticArray& a) {
    for (const auto& s : a.status)
      if (s.name == "drift_seakeeping_node: operability" && s.level == diagnostic_msgs::DiagnosticStatus::WARN &&
          s.message.find("outside the operable set") != std::string::npos)
        return true;
    return false;
  };
  EXPECT_TRUE(diagnostics.waitFor(warns, 10.0));
}

TEST_F(NodeOperability, PolarKeepsComingUnderSustainedDriftChanges) {
  // drift changes every 0.3 s, as long as the test runs: each used to cancel the running polar, so
  // no polar for a new drift angle came while the changes went on. At its own rate (~polar_period
  // 10 s) the polar in progress finishes and the next one takes the latest drift angle. A polar
  // takes about 4 s of CPU (docs/validation/PERFORMANCE.md, "Operability polar"); the wait allows for a
  // machine loaded 10 times over, as the shared test machine can be.
  Inbox<ds::OperabilityMap> polar(nh_, "operability");
  ros::Publisher drift = nh_.advertise<std_msgs::Float64>("drift_angle", 10);
  ASSERT_TRUE(waitForSubscriber(drift, 10.0));
  std::atomic<bool> done{false};
  std::thread changes([&] {
    for (int k = 1; !done.load() && k < 400; ++k) {
      std_msgs::Float64 beta;
      beta.data = 0.01 * (k % 7 + 1);  // 0.01 ... 0.07 rad, each more than the threshold from the last
      drift.publish(beta);
      ros::WallDuration(0.3).sleep();
    }
  });
  const bool came = polar.waitFor(
      [](const ds::OperabilityMap& m) { return m.drift_angle >= 0.01 - 1e-12 && m.drift_angle <= 0.07 + 1e-12; }, 90.0,
      nullptr, polar.count());
  done = true;
  changes.join();
  EXPECT_TRUE(came) << "no polar for the changing drift angle within 90 s of sustained changes";
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_operability"); }
