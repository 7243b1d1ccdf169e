// The pieces of the node's on-line sea-state estimate without a master: the IMU window (time
// order, gaps, roll-over), the window's mean condition and stationarity measures, the resampling,
// the message of an estimate (ENU directions, never NaN), the conversion into the node's sea state
// and the parameters' defaults and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "drift_seakeeping/ros/imu_window.hpp"
#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/sea_state_estimate_message.hpp"
#include "drift_seakeeping/ros/sea_state_estimation_options.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

using namespace drift_seakeeping::core;
using drift_seakeeping_test::errorOf;

ImuSample sampleAt(double time, double value = 0.0, double heading = 0.0, double speed = 5.0) {
  ImuSample s;
  s.time = time;
  s.values.setConstant(value);
  s.heading = heading;
  s.speed = speed;
  return s;
}

TEST(ImuWindow, RefusesTimeGoingBackwardsAndRollsOver) {
  ImuWindow window(10.0, 1.0);
  EXPECT_EQ(window.add(sampleAt(0.0)), "");
  EXPECT_NE(window.add(sampleAt(0.0)), "");   // the same stamp
  EXPECT_NE(window.add(sampleAt(-1.0)), "");  // backwards
  for (int n = 1; n <= 200; ++n) EXPECT_EQ(window.add(sampleAt(0.1 * n)), "");
  EXPECT_TRUE(window.full());
  EXPECT_NEAR(window.span(), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(window.fill(), 1.0);
  EXPECT_NEAR(window.samples().front().time, 10.0, 1e-9);
}

TEST(ImuWindow, AGapRestartsTheWindow) {
  ImuWindow window(10.0, 1.0);
  for (int n = 0; n < 50; ++n) window.add(sampleAt(0.1 * n));
  EXPECT_NEAR(window.fill(), 0.49, 1e-9);
  EXPECT_FALSE(window.full());
  window.add(sampleAt(7.0));  // 2.1 s after the last sample
  EXPECT_EQ(window.gaps(), 1u);
  EXPECT_EQ(window.samples().size(), 1u);
}

TEST(WindowCondition, CircularMeanHeadingAndRanges) {
  std::vector<ImuSample> samples = {sampleAt(0.0, 0.0, kPi - 0.1, 4.0), sampleAt(0.1, 0.0, -kPi + 0.1, 6.0)};
  const WindowCondition c = windowCondition(samples);
  EXPECT_NEAR(std::abs(c.heading), kPi, 1e-12);  // across the wrap, not 0
  EXPECT_NEAR(c.heading_range, 0.2, 1e-12);
  EXPECT_NEAR(c.speed, 5.0, 1e-12);
  EXPECT_NEAR(c.speed_range, 2.0, 1e-12);
}

TEST(ResampleUniform, InterpolatesLinearlyOntoTheRate) {
  std::vector<ImuSample> samples = {sampleAt(0.0, 0.0), sampleAt(0.3, 3.0), sampleAt(1.0, 10.0)};  // uneven
  const Eigen::MatrixXd x = resampleUniform(samples, 10.0);
  ASSERT_EQ(x.rows(), 11);
  for (int n = 0; n < 11; ++n) EXPECT_NEAR(x(n, 2), 10.0 * 0.1 * n, 1e-9) << n;
}

// A 100-Hz sensor resampled to 10 Hz: a 10-Hz vibration does not alias onto the mean (point
// sampling at 10 Hz would see its crests only), a slow wave passes.
TEST(ResampleUniform, AveragesAFasterSensorOverEachBin) {
  std::vector<ImuSample> samples;
  for (int n = 0; n <= 1000; ++n) {
    const double t = 0.01 * n;
    samples.push_back(sampleAt(t, std::cos(2.0 * kPi * 10.0 * t) + std::sin(0.5 * t)));
  }
  const Eigen::MatrixXd x = resampleUniform(samples, 10.0);
  ASSERT_EQ(x.rows(), 101);
  for (int n = 1; n < 100; ++n) EXPECT_NEAR(x(n, 0), std::sin(0.5 * 0.1 * n), 1e-3) << n;
}

TEST(SpreadingExponent, InvertsTheCos2sSpread) {
  for (double s : {0.5, 2.0, 10.0, 75.0}) EXPECT_NEAR(spreadingExponentOfSpread(std::sqrt(2.0 / (s + 1.0))), s, 1e-9);
  EXPECT_EQ(spreadingExponentOfSpread(2.0), 0.0);  // wider than cos-2s with s = 0 (spread 81 deg)
  EXPECT_EQ(spreadingExponentOfSpread(0.0), kMaxSpreadingExponent);
}

// Independently of the closed form: the circular spread sqrt(2 (1 - R)) of the package's own
// spreading function (wave_spectrum.hpp), R = |integral D(theta) exp(i theta)| by the midpoint rule
// over one turn (4000 points: exact to ~1e-9 for these smooth periodic integrands), gives back s
// to 1e-6.
TEST(SpreadingExponent, InvertsTheSpreadOfTheSpreadingFunction) {
  for (double s : {0.5, 2.0, 10.0, 75.0}) {
    const int n = 4000;
    double resultant = 0.0;
    for (int k = 0; k < n; ++k) {
      const double theta = -kPi + 2.0 * kPi * (k + 0.5) / n;
      resultant += spreadingFunction(s, theta) * std::cos(theta) * 2.0 * kPi / n;
    }
    EXPECT_NEAR(spreadingExponentOfSpread(std::sqrt(2.0 * (1.0 - resultant))), s, 1e-6 * (1.0 + s)) << s;
  }
}

SeaStateEstimate validEstimate() {
  SeaStateEstimate e;
  e.valid = true;
  e.grid = makeDirectionalGrid(0.3, 1.2, 4, 8);
  e.spectrum = Eigen::VectorXd::Constant(e.grid.size(), 0.1);
  e.significant_wave_height = 2.0, e.peak_period = 9.0, e.mean_direction = kPi / 2, e.directional_spread = 0.4;
  e.partitions.resize(1);
  e.partitions[0].summary = {2.0, 9.0, kPi / 2, 0.4};
  e.partitions[0].energy_fraction = 1.0;
  e.flags = {"following_sea_ambiguity"};
  return e;
}

TEST(SpectrumMessage, DirectionsAreEnuTowardsAndTheLayoutIsDirectionMajor) {
  WindowCondition c;
  c.heading = kPi / 4;  // bow to the north-east
  const auto m = spectrumMessage(validEstimate(), c);
  EXPECT_FALSE(m.no_estimate);
  EXPECT_TRUE(m.following_sea_ambiguity);
  EXPECT_NEAR(m.mean_direction, 3 * kPi / 4, 1e-12);  // waves towards port: ENU 135 deg
  ASSERT_EQ(m.directions.size(), 8u);
  const DirectionalGrid grid = makeDirectionalGrid(0.3, 1.2, 4, 8);
  for (int d = 0; d < 8; ++d) EXPECT_NEAR(m.directions[d], wrapAngle(kPi / 4 + grid.direction(d)), 1e-12);
  EXPECT_EQ(m.density.size(), 32u);
  ASSERT_EQ(m.partition_mean_direction.size(), 1u);
  EXPECT_NEAR(m.partition_mean_direction[0], 3 * kPi / 4, 1e-12);
}

TEST(SpectrumMessage, ParametricPartitionsAreEnuTowardsAndChecked) {
  WindowCondition c;
  c.heading = kPi / 4;
  SeaStateEstimate e = validEstimate();
  const auto without = spectrumMessage(e, c);
  EXPECT_TRUE(without.parametric_hs.empty());  // no fit: empty arrays
  e.parametric.valid = true;
  SeaSpectrum swell{2.5, 14.0, kPi};  // from ahead: towards the stern
  swell.spreading_exponent = 10.0;
  e.parametric.partitions = {swell};
  const auto m = spectrumMessage(e, c);
  ASSERT_EQ(m.parametric_hs.size(), 1u);
  EXPECT_EQ(m.parametric_hs[0], 2.5);
  EXPECT_EQ(m.parametric_tp[0], 14.0);
  EXPECT_NEAR(m.parametric_mean_direction[0], wrapAngle(kPi / 4 + kPi), 1e-12);  // ENU -135 deg
  EXPECT_EQ(m.parametric_spreading_exponent[0], 10.0);
  e.parametric.partitions[0].peak_period = std::numeric_limits<double>::quiet_NaN();
  const auto bad = spectrumMessage(e, c);
  EXPECT_TRUE(bad.no_estimate);
  EXPECT_TRUE(bad.parametric_hs.empty());
  EXPECT_EQ(bad.flags.back(), "non_finite_estimate");
}

TEST(SpectrumMessage, NoEstimateAndNaNGiveZerosAndFlags) {
  SeaStateEstimate none;
  none.flags = {"low_response"};
  const auto a = spectrumMessage(none, WindowCondition());
  EXPECT_TRUE(a.no_estimate);
  EXPECT_TRUE(a.low_response);
  EXPECT_EQ(a.hs, 0.0);
  EXPECT_TRUE(a.density.empty());
  SeaStateEstimate nan = validEstimate();
  nan.spectrum(3) = std::numeric_limits<double>::quiet_NaN();
  const auto b = spectrumMessage(nan, WindowCondition());
  EXPECT_TRUE(b.no_estimate);
  EXPECT_TRUE(b.density.empty());
  EXPECT_EQ(b.flags.back(), "non_finite_estimate");
}

TEST(SeaStateOfEstimate, HsTpDirectionSpreadAndTheShapeOfTheParameter) {
  WindowCondition c;
  c.heading = 0.5;
  auto m = spectrumMessage(validEstimate(), c);
  ::drift_seakeeping::SeaState shape = defaultSeaState();
  shape.jonswap_gamma = 2.0;
  const auto sea = seaStateOfEstimate(m, shape);
  EXPECT_EQ(sea.significant_wave_height, 2.0);
  EXPECT_EQ(sea.peak_period, 9.0);
  EXPECT_NEAR(sea.mean_direction, 0.5 + kPi / 2, 1e-12);
  EXPECT_NEAR(sea.spreading_exponent, 2.0 / 0.16 - 1.0, 1e-9);
  EXPECT_EQ(sea.jonswap_gamma, 2.0);
  m.tp = 50.0;  // beyond the core's limit
  EXPECT_NE(errorOf<ConfigError>([&] { seaStateOfEstimate(m, shape); }).find("sea_state_estimate.peak_period"),
            std::string::npos);
}

ConfigNode parameters(const std::string& yaml) { return parseYamlString(yaml); }

TEST(SeaStateEstimationOptions, DefaultsValuesAndErrors) {
  const std::vector<ResponsePoint> points = {{"bridge", 26.25, 0.0, 27.4, true}};
  EXPECT_EQ(parseSeaStateSource(ConfigNode::map()), SeaStateSource::kParameter);
  EXPECT_EQ(parseSeaStateSource(parameters("sea_state_source: estimated")), SeaStateSource::kEstimated);
  EXPECT_EQ(errorOf<ConfigError>([] { parseSeaStateSource(parameters("sea_state_source: radar")); })
                .rfind("sea_state_source: must be 'parameter', 'topic' or 'estimated'", 0),
            0u);
  const SeaStateEstimationOptions defaults = parseSeaStateEstimation(ConfigNode::map(), points);
  EXPECT_EQ(defaults.window, 1200.0);
  EXPECT_EQ(defaults.period, 60.0);
  EXPECT_FALSE(estimationRuns(SeaStateSource::kParameter, defaults));
  EXPECT_TRUE(estimationRuns(SeaStateSource::kEstimated, defaults));
  const SeaStateEstimationOptions o = parseSeaStateEstimation(
      parameters("sea_state_estimation: {imu_point: bridge, window: 600.0, frequency_count: 14}"), points);
  EXPECT_EQ(o.imu_point, "bridge");
  EXPECT_EQ(o.window, 600.0);
  EXPECT_EQ(o.estimator.frequency_count, 14);
  EXPECT_FALSE(sameEstimationSettings(o, defaults));
  EXPECT_FALSE(defaults.estimator.parametric_fit);
  const SeaStateEstimationOptions fit =
      parseSeaStateEstimation(parameters("sea_state_estimation: {parametric_fit: true}"), points);
  EXPECT_TRUE(fit.estimator.parametric_fit);
  EXPECT_FALSE(sameEstimationSettings(fit, defaults));
  EXPECT_EQ(defaults.estimator.max_steepness_ratio, 1.5);
  const SeaStateEstimationOptions steep =
      parseSeaStateEstimation(parameters("sea_state_estimation: {max_steepness_ratio: 0}"), points);
  EXPECT_EQ(steep.estimator.max_steepness_ratio, 0.0);  // the rule off
  EXPECT_FALSE(sameEstimationSettings(steep, defaults));
  EXPECT_EQ(defaults.estimator.tail_exponent, 5.0);
  EXPECT_EQ(defaults.estimator.quiet_channel_floor, 0.01);
  const SeaStateEstimationOptions plain = parseSeaStateEstimation(
      parameters("sea_state_estimation: {tail_exponent: 0, quiet_channel_floor: 0}"), points);
  EXPECT_EQ(plain.estimator.tail_exponent, 0.0);  // the prior's tail
  EXPECT_EQ(plain.estimator.quiet_channel_floor, 0.0);  // quiet channels weighted by their own variance
  EXPECT_FALSE(sameEstimationSettings(plain, defaults));
  const std::pair<const char*, const char*> bad[] = {
      {"{imu_point: mast}", "sea_state_estimation.imu_point: no point 'mast'"},
      {"{window: 0}", "sea_state_estimation.window: must be > 0"},
      {"{window: 300.0}", "sea_state_estimation.window: must hold two Welch segments"},
      {"{period: .nan}", "sea_state_estimation.period:"},
      {"{max_heading_change: -1}", "sea_state_estimation.max_heading_change: must be >= 0"},
      {"{frequency_count: 2}", "sea_state_estimation.frequency_count: must be in [4, 200]"},
      {"{hyperparameters: []}", "sea_state_estimation.hyperparameters: must not be empty"},
      {"{parametric_fit: 3}", "sea_state_estimation.parametric_fit:"},
      {"{max_steepness_ratio: -1}", "sea_state_estimation.max_steepness_ratio: must be >= 0"},
      {"{tail_exponent: -5}", "sea_state_estimation.tail_exponent: must be >= 0"},
      {"{quiet_channel_floor: .nan}", "sea_state_estimation.quiet_channel_floor:"},
      {"{windows: 600}", "sea_state_estimation"},
  };
  for (const auto& c : bad) {
    const std::string message = errorOf<ConfigError>(
        [&] { parseSeaStateEstimation(parameters(std::string("sea_state_estimation: ") + c.first), points); });
    EXPECT_EQ(message.rfind(c.second, 0), 0u) << c.first << "\n  got: " << message;
  }
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
