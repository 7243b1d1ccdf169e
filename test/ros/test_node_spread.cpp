// rostest of ~publish_spread (test/ros/node_spread.test): motion_amplitudes carries the drift
// effect's uncertainty band, *_amplitude_min and *_amplitude_max, equal to the core's motionSpread
// of the same condition (to round-off; the reference is the core's own model of the node's hull,
// with exact cuts or with the filled drift lattice, as the topic model may use either); without
// drift the band closes on the amplitudes; with drift it contains them and has a width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <drift_seakeeping/MotionAmplitudes.h>

#include "drift_seakeeping/motion_spread.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "inbox.hpp"
#include "node_reference.hpp"

namespace drift_seakeeping_test {
namespace {

using drift_seakeeping::MotionAmplitudes;
namespace core = drift_seakeeping::core;

const std::string kNode = "/drift_seakeeping_node";
const std::string kHull = std::string(DS_CONFIG_DIR) + "/s175.yaml";

// The core model of the node's hull with the hull file's options; `lattice`: the drift lattice
// enabled and filled, as the node's topic model has it.
std::unique_ptr<core::SeakeepingModel> referenceModel(bool lattice) {
  core::SeakeepingOptions options = nodeModelOptions(kNode, kHull);
  options.drift_lattice.enabled = lattice;
  auto model = std::make_unique<core::SeakeepingModel>(core::loadHullDescription(kHull), options);
  if (lattice) model->fillDriftLattice();
  return model;
}

struct Band {
  std::vector<double> amplitude, minimum, maximum;
};

Band bandOf(const MotionAmplitudes& m, int mode) {
  switch (mode) {
    case 0: return {m.sway_amplitude, m.sway_amplitude_min, m.sway_amplitude_max};
    case 1: return {m.heave_amplitude, m.heave_amplitude_min, m.heave_amplitude_max};
    case 2: return {m.roll_amplitude, m.roll_amplitude_min, m.roll_amplitude_max};
    case 3: return {m.pitch_amplitude, m.pitch_amplitude_min, m.pitch_amplitude_max};
    default: return {m.yaw_amplitude, m.yaw_amplitude_min, m.yaw_amplitude_max};
  }
}

// |got - want| <= 1e-9 (|want| + 1e-6 scale): round-off, with a floor for entries that are ~0.
bool close(double got, double want, double scale) { return std::abs(got - want) <= 1e-9 * (std::abs(want) + 1e-6 * scale); }

// Whether the message's band is the core's band of `model` for the message's condition.
bool bandEquals(const MotionAmplitudes& m, core::SeakeepingModel& model) {
  core::ShipCondition c;
  c.speed = m.speed;
  c.drift_angle = m.drift_angle;
  c.wave_heading = m.wave_heading;
  const core::MotionSet primary = model.motions(core::parseMethod(m.method), c, m.wave_frequencies);
  const core::MotionSpread band = core::motionSpread(model, primary);
  for (int mode = 0; mode < 5; ++mode) {
    const Band b = bandOf(m, mode);
    if (b.minimum.size() != band.omegas.size() || b.maximum.size() != band.omegas.size()) return false;
    const double scale = *std::max_element(b.maximum.begin(), b.maximum.end());
    for (size_t i = 0; i < band.omegas.size(); ++i)
      if (!close(b.minimum[i], band.minimum[i](mode), scale) || !close(b.maximum[i], band.maximum[i](mode), scale))
        return false;
  }
  return true;
}

TEST(NodeSpread, BandClosesWithoutDriftAndMatchesTheCoreWithIt) {
  ros::NodeHandle nh;
  ros::Publisher drift = nh.advertise<std_msgs::Float64>("drift_angle", 10);
  ASSERT_TRUE(waitForSubscriber(drift, 10.0));
  Inbox<MotionAmplitudes> inbox(nh, "motion_amplitudes");
  MotionAmplitudes start;
  ASSERT_TRUE(inbox.waitFor([](const MotionAmplitudes& m) { return m.has_significant; }, 60.0, &start));
  ASSERT_EQ(start.drift_angle, 0.0);
  for (int mode = 0; mode < 5; ++mode) {  // every variant is the strip method at zero drift
    const Band b = bandOf(start, mode);
    ASSERT_EQ(b.minimum.size(), b.amplitude.size());
    const double scale = *std::max_element(b.amplitude.begin(), b.amplitude.end());
    for (size_t i = 0; i < b.amplitude.size(); ++i) {
      EXPECT_TRUE(close(b.minimum[i], b.amplitude[i], scale)) << mode << " " << i;
      EXPECT_TRUE(close(b.maximum[i], b.amplitude[i], scale)) << mode << " " << i;
    }
  }
  std_msgs::Float64 beta;
  beta.data = 0.1745;  // 10 deg
  drift.publish(beta);
  MotionAmplitudes drifting;
  ASSERT_TRUE(inbox.waitFor(
      [&](const MotionAmplitudes& m) { return m.has_significant && m.drift_angle == beta.data; }, 30.0, &drifting));
  double widest = 0.0;
  for (int mode = 0; mode < 5; ++mode) {
    const Band b = bandOf(drifting, mode);
    for (size_t i = 0; i < b.amplitude.size(); ++i) {
      EXPECT_LE(b.minimum[i], b.amplitude[i] * (1.0 + 1e-12)) << mode << " " << i;
      EXPECT_GE(b.maximum[i], b.amplitude[i] * (1.0 - 1e-12)) << mode << " " << i;
      widest = std::max(widest, (b.maximum[i] - b.minimum[i]) / std::max(b.maximum[i], 1e-12));
    }
  }
  EXPECT_GT(widest, 0.1);  // the speed-squared roll terms alone move the roll near resonance
  const bool exact = bandEquals(drifting, *referenceModel(false));
  std::printf("the band at 10 deg is %s\n", exact ? "from exact cuts" : "checked against the drift lattice");
  EXPECT_TRUE(exact || bandEquals(drifting, *referenceModel(true)));
}

}  // namespace
}  // namespace drift_seakeeping_test

int main(int argc, char** argv) { return drift_seakeeping_test::runNodeTests(argc, argv, "test_node_spread"); }
