// Conversions between the core's results and ROS messages, without a master.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

#include <tf2/LinearMath/Quaternion.h>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/ros/conversions.hpp"
#include "test_helpers.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

using namespace drift_seakeeping::core;

using cd = std::complex<double>;

MotionSet twoFrequencyResult() {
  MotionSet r;
  r.method = StripMethod::kAlternativeStrip;
  r.condition.speed = 4.0;
  r.condition.drift_angle = 0.1;
  r.condition.wave_heading = 2.8;
  FrequencyMotions a, b;
  a.omega = 0.5;
  a.encounter_frequency = 0.6;
  a.outside_validity = true;
  a.amplitude << cd(0.1, 0.0), cd(0.0, 1.0), cd(-0.02, 0.0), cd(0.003, -0.004), cd(0.0, -0.001);
  b.omega = 0.8;
  b.encounter_frequency = -0.1;
  b.near_zero_encounter = true;
  b.amplitude << cd(1.0, 1.0), cd(0.5, 0.0), cd(0.0, 0.0), cd(-1.0, 1e-3), cd(2.0, -2.0);
  r.frequencies = {a, b};
  return r;
}

TEST(Conversions, RowMajorMatrix) {
  Matrix6d m;
  for (int j = 0; j < 6; ++j)
    for (int k = 0; k < 6; ++k) m(j, k) = 10.0 * j + k;
  boost::array<double, 36> out;
  toRowMajor(m, out);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 1.0);    // (0, 1)
  EXPECT_EQ(out[6], 10.0);   // (1, 0)
  EXPECT_EQ(out[6 * 2 + 4], 24.0);
  EXPECT_EQ(out[35], 55.0);
}

TEST(Conversions, YawOfQuaternionIsEnuYaw) {
  for (double yaw : {0.0, 0.7, -2.5, 3.1}) {
    tf2::Quaternion q;
    q.setRPY(0.1, -0.2, yaw);
    geometry_msgs::Quaternion msg;
    msg.x = q.x();
    msg.y = q.y();
    msg.z = q.z();
    msg.w = q.w();
    EXPECT_NEAR(yawOf(msg), yaw, 1e-12);
  }
}

TEST(Conversions, MotionsResponseHasAmplitudeAndPhase) {
  ::drift_seakeeping::ComputeMotions::Response res;
  toMessage(twoFrequencyResult(), res);
  EXPECT_EQ(res.method, "asm");
  EXPECT_EQ(res.wave_frequencies, (std::vector<double>{0.5, 0.8}));
  EXPECT_EQ(res.encounter_frequencies, (std::vector<double>{0.6, -0.1}));
  ASSERT_EQ(res.near_zero_encounter.size(), 2u);
  EXPECT_FALSE(res.near_zero_encounter[0]);
  EXPECT_TRUE(res.near_zero_encounter[1]);
  ASSERT_EQ(res.outside_validity.size(), 2u);  // carried per frequency, independently of the above
  EXPECT_TRUE(res.outside_validity[0]);
  EXPECT_FALSE(res.outside_validity[1]);
  EXPECT_DOUBLE_EQ(res.sway_amplitude[0], 0.1);
  EXPECT_DOUBLE_EQ(res.sway_phase[0], 0.0);
  EXPECT_DOUBLE_EQ(res.heave_amplitude[0], 1.0);
  EXPECT_DOUBLE_EQ(res.heave_phase[0], 0.5 * kPi);  // leads by 90 deg
  EXPECT_DOUBLE_EQ(res.roll_phase[0], kPi);
  EXPECT_DOUBLE_EQ(res.pitch_amplitude[0], 0.005);
  EXPECT_DOUBLE_EQ(res.yaw_phase[0], -0.5 * kPi);
  EXPECT_DOUBLE_EQ(res.sway_amplitude[1], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(res.yaw_amplitude[1], std::sqrt(8.0));
  EXPECT_EQ(firstNonFinite(res), "");
}

// Surge (formulation.surge: slender_body) travels in its own arrays, empty for a 5-DOF result.
TEST(Conversions, SurgeArraysOnlyWithTheSurgeMode) {
  ::drift_seakeeping::ComputeMotions::Response res;
  toMessage(twoFrequencyResult(), res);
  EXPECT_TRUE(res.surge_amplitude.empty());
  EXPECT_TRUE(res.surge_phase.empty());
  MotionSet r = twoFrequencyResult();
  r.surge_mode = true;
  r.frequencies[0].surge = cd(0.0, 0.9);
  r.frequencies[1].surge = cd(-0.3, 0.0);
  toMessage(r, res);
  ASSERT_EQ(res.surge_amplitude.size(), 2u);
  EXPECT_DOUBLE_EQ(res.surge_amplitude[0], 0.9);
  EXPECT_DOUBLE_EQ(res.surge_phase[0], 0.5 * kPi);
  EXPECT_DOUBLE_EQ(res.surge_phase[1], kPi);
  InputState inputs;
  auto msg = toMotionAmplitudes(r, inputs, nullptr, "ship");
  EXPECT_EQ(msg.surge_amplitude, res.surge_amplitude);
  r.frequencies[1].surge = cd(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(firstNonFinite(toMotionAmplitudes(r, inputs, nullptr, "ship")), "surge_amplitude[1]");
}

TEST(Conversions, TopicMessageCarriesTheResultsConditionAndSignificantAmplitudes) {
  InputState inputs;
  inputs.drift_angle = 0.25;  // differs from the result's condition (speed 4, drift 0.1, mu 2.8):
  inputs.speed = 6.0;         // the message says what the RAOs were computed for
  inputs.heading = 0.3;
  inputs.stamp = ros::Time(12.5);
  inputs.sea_state.significant_wave_height = 2.0;
  auto early = toMotionAmplitudes(twoFrequencyResult(), inputs, nullptr, "ship");
  EXPECT_FALSE(early.has_significant);
  EXPECT_EQ(early.significant_heave, 0.0);
  Eigen::VectorXd significant(5);
  significant << 0.1, 0.2, 0.3, 0.4, 0.5;
  auto msg = toMotionAmplitudes(twoFrequencyResult(), inputs, &significant, "ship");
  EXPECT_EQ(msg.header.stamp, ros::Time(12.5));
  EXPECT_EQ(msg.header.frame_id, "ship");
  EXPECT_EQ(msg.method, "asm");
  EXPECT_EQ(msg.drift_angle, 0.1);
  EXPECT_EQ(msg.heading, 0.3);
  EXPECT_EQ(msg.speed, 4.0);
  EXPECT_EQ(msg.wave_heading, 2.8);
  EXPECT_EQ(msg.sea_state.significant_wave_height, 2.0);
  EXPECT_TRUE(msg.has_significant);
  EXPECT_EQ(msg.significant_sway, 0.1);
  EXPECT_EQ(msg.significant_yaw, 0.5);
  EXPECT_DOUBLE_EQ(msg.heave_amplitude[1], 0.5);
  EXPECT_EQ(firstNonFinite(msg), "");
}

TEST(Conversions, EmbeddedSeaStateKeepsItsOwnStamp) {
  InputState inputs;
  inputs.stamp = ros::Time(20.0);           // a later drift-angle message triggered the prediction
  inputs.sea_state_stamp = ros::Time(8.0);  // time of the sea-state estimate
  const auto msg = toMotionAmplitudes(twoFrequencyResult(), inputs, nullptr, "ship");
  EXPECT_EQ(msg.header.stamp, ros::Time(20.0));
  EXPECT_EQ(msg.sea_state.header.stamp, ros::Time(8.0));
}

TEST(Conversions, NavigationFieldsCarryTheStampsOfTheInputsUsed) {
  InputState inputs;
  inputs.stamp = ros::Time(30.0);
  inputs.navigation.velocity_source = "odometry";
  inputs.navigation.velocity_stamp = ros::Time(30.0);
  inputs.navigation.heading_stamp = ros::Time(29.5);
  inputs.navigation.current_applied = true;
  inputs.navigation.current_stamp = ros::Time(3.0);
  inputs.navigation.current_east = 0.4;
  inputs.navigation.current_north = -0.2;
  inputs.navigation.speed_over_ground = 6.5;
  inputs.navigation.low_speed = true;
  const auto msg = toMotionAmplitudes(twoFrequencyResult(), inputs, nullptr, "ship");
  EXPECT_EQ(msg.velocity_source, "odometry");
  EXPECT_EQ(msg.velocity_stamp, ros::Time(30.0));
  EXPECT_EQ(msg.heading_stamp, ros::Time(29.5));
  EXPECT_TRUE(msg.current_applied);
  EXPECT_EQ(msg.current_stamp, ros::Time(3.0));
  EXPECT_EQ(msg.current_east, 0.4);
  EXPECT_EQ(msg.current_north, -0.2);
  EXPECT_EQ(msg.speed_over_ground, 6.5);
  EXPECT_TRUE(msg.low_speed);
  InputState topics;  // the Float64 inputs
  EXPECT_EQ(toMotionAmplitudes(twoFrequencyResult(), topics, nullptr, "ship").velocity_source, "topics");
}

TEST(Conversions, FirstNonFiniteNamesTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  MotionSet r = twoFrequencyResult();
  r.frequencies[1].amplitude(1) = cd(nan, 0.0);
  InputState inputs;
  auto msg = toMotionAmplitudes(r, inputs, nullptr, "ship");
  EXPECT_EQ(firstNonFinite(msg), "heave_amplitude[1]");
  msg = toMotionAmplitudes(twoFrequencyResult(), inputs, nullptr, "ship");
  msg.significant_roll = std::numeric_limits<double>::infinity();
  EXPECT_EQ(firstNonFinite(msg), "significant_roll");

  CoefficientSet c;
  c.frequencies.resize(2);
  c.frequencies[1].damping(1, 1) = nan;
  ::drift_seakeeping::ComputeCoefficients::Response res;
  toMessage(c, res);
  EXPECT_EQ(firstNonFinite(res), "coefficients[1].damping[7]");
}

TEST(Conversions, CoefficientsResponseIsRowMajorWithComplexForce) {
  CoefficientSet c;
  c.method = StripMethod::kStrip;
  c.restoring(2, 4) = -3.0;
  c.mass(3, 3) = 7.0;
  HydrodynamicsAtFrequency f;
  f.omega = 0.7;
  f.encounter_frequency = 0.9;
  f.added_mass(1, 5) = 11.0;
  f.damping(5, 1) = 13.0;
  f.exciting_force(2) = cd(1.5, -2.5);
  f.outside_validity = true;
  f.validity_reason = "drift_correction_low_encounter";
  c.frequencies = {f};
  ::drift_seakeeping::ComputeCoefficients::Response res;
  toMessage(c, res);
  EXPECT_EQ(res.method, "strip");
  EXPECT_EQ(res.restoring[6 * 2 + 4], -3.0);
  EXPECT_EQ(res.mass[6 * 3 + 3], 7.0);
  ASSERT_EQ(res.coefficients.size(), 1u);
  EXPECT_EQ(res.coefficients[0].wave_frequency, 0.7);
  EXPECT_EQ(res.coefficients[0].encounter_frequency, 0.9);
  EXPECT_EQ(res.coefficients[0].added_mass[6 * 1 + 5], 11.0);
  EXPECT_EQ(res.coefficients[0].damping[6 * 5 + 1], 13.0);
  EXPECT_EQ(res.coefficients[0].exciting_force_real[2], 1.5);
  EXPECT_EQ(res.coefficients[0].exciting_force_imag[2], -2.5);
  EXPECT_TRUE(res.coefficients[0].outside_validity);
  EXPECT_EQ(res.coefficients[0].validity_reason, "drift_correction_low_encounter");
  EXPECT_EQ(firstNonFinite(res), "");
}

TEST(Conversions, SeaStateMessageDefaultsAndValidation) {
  ::drift_seakeeping::SeaState msg;
  msg.significant_wave_height = 4.0;
  msg.peak_period = 9.0;
  msg.mean_direction = 4.0;  // wrapped
  const ::drift_seakeeping::SeaState sea = validatedSeaState(msg);
  EXPECT_EQ(sea.spectrum, "jonswap");
  EXPECT_EQ(sea.jonswap_gamma, 3.3);
  EXPECT_NEAR(sea.mean_direction, 4.0 - 2.0 * kPi, 1e-12);
  EXPECT_EQ(stamped(sea, ros::Time(3.0)).significant_wave_height, 4.0);
  EXPECT_EQ(stamped(sea, ros::Time(3.0)).header.stamp, ros::Time(3.0));
  const SeaSpectrum spectrum = toSeaSpectrum(sea, 2.5);  // seen from the ship: mu, not the ENU direction
  EXPECT_EQ(spectrum.mean_direction, 2.5);
  EXPECT_EQ(spectrum.significant_wave_height, 4.0);
  EXPECT_EQ(spectrum.peak_period, 9.0);
  EXPECT_EQ(spectrum.spectrum, SpectrumType::kJonswap);
  EXPECT_EQ(spectrum.gamma, 3.3);
  msg.significant_wave_height = -1.0;
  const std::string message = drift_seakeeping_test::errorOf<ConfigError>([&] { validatedSeaState(msg); });
  EXPECT_EQ(message.rfind("sea_state.significant_wave_height: must be a finite number in (0, 30] m", 0), 0u) << message;
  // the core's limits: Hs 31 m and a direction of 1e300 rad used to pass and break every prediction
  msg.significant_wave_height = 31.0;
  EXPECT_EQ(drift_seakeeping_test::errorOf<ConfigError>([&] { validatedSeaState(msg); }),
            "sea_state.significant_wave_height: must be a finite number in (0, 30] m, got 31");
  msg.significant_wave_height = 4.0;
  msg.mean_direction = 1e300;
  EXPECT_EQ(drift_seakeeping_test::errorOf<ConfigError>([&] { validatedSeaState(msg); }),
            "sea_state.mean_direction: must be a finite angle of at most 10000 rad in magnitude, got 1e+300");
  msg.mean_direction = 4.0;
  msg.significant_wave_height = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validatedSeaState(msg), ConfigError);
  msg.significant_wave_height = 4.0;
  msg.peak_period = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validatedSeaState(msg), ConfigError);
  msg.peak_period = 9.0;
  msg.spectrum = "pm";
  EXPECT_THROW(validatedSeaState(msg), ConfigError);
}

TEST(Conversions, StripPointsInBodyAxesAboutG) {
  const double cog = 0.05;  // G above the waterline [m]
  const Eigen::Vector3d p0 = stripPointInBody(10.0, 0.0, Eigen::Vector2d(2.0, -3.0), cog);
  EXPECT_NEAR(p0.x(), 10.0, 1e-15);
  EXPECT_NEAR(p0.y(), 2.0, 1e-15);
  EXPECT_NEAR(p0.z(), -3.05, 1e-15);
  const double beta = 0.3;
  const Eigen::Vector3d on_track = stripPointInBody(10.0, beta, Eigen::Vector2d(0.0, 0.0), cog);
  EXPECT_NEAR(std::atan2(on_track.y(), on_track.x()), beta, 1e-14);  // along the track t
  const Eigen::Vector3d lateral = stripPointInBody(0.0, beta, Eigen::Vector2d(1.0, 0.0), cog);
  EXPECT_NEAR(lateral.x(), -std::sin(beta), 1e-15);  // along l = (-sin b, cos b)
  EXPECT_NEAR(lateral.y(), std::cos(beta), 1e-15);
}

TEST(Conversions, StripMarkersAreClosedLineStrips) {
  StripSet strips;
  strips.drift_angle = 0.0;
  StripSection s;
  s.position = 5.0;
  ContourPiece piece;
  piece.points = {Eigen::Vector2d(-1.0, 0.0), Eigen::Vector2d(0.0, -2.0), Eigen::Vector2d(1.0, 0.0)};
  s.contour.pieces = {piece};
  strips.strips = {s, StripSection()};  // the second strip is dry (no pieces)
  const auto markers = stripMarkers(strips, 1.0, "ship_g", ros::Time(2.0));
  ASSERT_EQ(markers.markers.size(), 2u);
  EXPECT_EQ(markers.markers[0].action, visualization_msgs::Marker::DELETEALL);
  const auto& m = markers.markers[1];
  EXPECT_EQ(m.header.frame_id, "ship_g");
  EXPECT_EQ(m.header.stamp, ros::Time(2.0));
  EXPECT_EQ(m.type, visualization_msgs::Marker::LINE_STRIP);
  ASSERT_EQ(m.points.size(), 4u);
  EXPECT_EQ(m.points[1].x, 5.0);
  EXPECT_EQ(m.points[1].y, 0.0);
  EXPECT_EQ(m.points[1].z, -3.0);
  EXPECT_EQ(m.points[3].y, m.points[0].y);
}

TEST(Conversions, ServiceRequestUsesTheDefaultMethodWhenEmpty) {
  ::drift_seakeeping::ComputeMotions::Request req;
  req.speed = 3.0;
  req.drift_angle = 0.1;
  req.wave_heading = 2.0;
  req.wave_frequencies = {0.5, 0.6};
  EXPECT_EQ(methodOf(req.method, StripMethod::kStrip), StripMethod::kStrip);
  const ShipCondition c = conditionOf(req);
  EXPECT_EQ(c.speed, 3.0);
  EXPECT_EQ(c.drift_angle, 0.1);
  EXPECT_EQ(c.wave_heading, 2.0);
  EXPECT_EQ(frequenciesOf(req), (std::vector<double>{0.5, 0.6}));
  req.method = "asm";
  EXPECT_EQ(methodOf(req.method, StripMethod::kStrip), StripMethod::kAlternativeStrip);
  req.method = "panel";
  EXPECT_THROW(methodOf(req.method, StripMethod::kStrip), std::invalid_argument);
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
