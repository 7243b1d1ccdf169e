// The RAOs of a record's channels (motion_raos.hpp), in particular an IMU's:
//  * channelRao against the rigid-body kinematics written out here: the displacement of the
//    sensor s = xi + eta x r, its acceleration -omega_e^2 s, the specific force with the gravity
//    of the tilted axes (f_x = a_x - g eta5, f_y = a_y + g eta4, f_z = a_z) and the angular rate
//    i |omega_e| eta, for both signs of omega_e (to rounding); heave and sway of a sensor at a
//    point are the point's z and y displacement (the motions at G, bit for bit, at G);
//  * the mirror property of every channel at zero drift (sensor on the centre plane): the RAO at
//    -mu is mirrorSign times the RAO at mu, through the S-175 model;
//  * the sea-state estimate from a simulated IMU record at the bridge (S-175, 8 m/s, 5 deg of
//    drift, head-quartering sea), within the bounds of the estimate from the motions at G in
//    test_sea_state_estimator.
#include <gtest/gtest.h>

#include <cmath>

#include "drift_seakeeping/motion_raos.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;
using Complex = std::complex<double>;

namespace {

FrequencyMotions someMotions(double encounter_frequency) {
  FrequencyMotions m;
  m.omega = 0.6;
  m.encounter_frequency = encounter_frequency;
  m.amplitude << Complex(0.3, -0.1), Complex(0.9, 0.2), Complex(0.02, 0.05), Complex(-0.01, 0.008),
      Complex(0.004, -0.003);  // sway, heave [m/m], roll, pitch, yaw [rad/m]
  return m;
}

}  // namespace

TEST(MotionRaos, ImuChannelsAreTheRigidBodyKinematicsAtTheSensor) {
  const Eigen::Vector3d r(-61.2, 3.5, 18.9);  // [m] from G: aft, to port, up
  const double g = 9.81;
  for (double we : {0.7, -0.45}) {
    const FrequencyMotions m = someMotions(we);
    const Complex sway = m.amplitude(kMotionSway), heave = m.amplitude(kMotionHeave);
    const Complex roll = m.amplitude(kMotionRoll), pitch = m.amplitude(kMotionPitch), yaw = m.amplitude(kMotionYaw);
    const Complex sx = pitch * r.z() - yaw * r.y();
    const Complex sy = sway + yaw * r.x() - roll * r.z();
    const Complex sz = heave + roll * r.y() - pitch * r.x();
    const double w2 = we * we;
    const Complex i_w(0.0, std::abs(we));
    const std::vector<std::pair<MotionChannel, Complex>> expected = {
        {kChannelSpecificForceX, -w2 * sx - g * pitch}, {kChannelSpecificForceY, -w2 * sy + g * roll},
        {kChannelSpecificForceZ, -w2 * sz},             {kChannelAngularRateX, i_w * roll},
        {kChannelAngularRateY, i_w * pitch},           {kChannelAngularRateZ, i_w * yaw},
        {kChannelHeave, sz},                            {kChannelSway, sy},
        {kChannelRoll, roll},                           {kChannelYaw, yaw}};
    for (const auto& [channel, value] : expected)
      EXPECT_LT(std::abs(channelRao(channel, m, r, 2.0, g) - value), 1e-12 * (1.0 + std::abs(value)))
          << motionChannelNames()[channel] << " omega_e " << we;
    // a sensor at G: heave and sway are the motions at G, bit for bit
    EXPECT_EQ(channelRao(kChannelHeave, m, Eigen::Vector3d::Zero(), 2.0, g), heave);
    EXPECT_EQ(channelRao(kChannelSway, m, Eigen::Vector3d::Zero(), 2.0, g), sway);
  }
}

TEST(MotionRaos, EveryChannelHasItsMirrorSignAtZeroDrift) {
  auto& model = drift_seakeeping_test::s175();
  std::vector<MotionChannel> all = motionChannelsAtG();
  all.insert(all.end(), imuChannels().begin(), imuChannels().end());
  const Eigen::Vector3d bridge(-61.2, 0.0, 18.9);  // on the centre plane
  const RaoFunction raos = modelRaoFunction(model, StripMethod::kStrip, 4.0, 0.0, all, bridge);
  const std::vector<double> omegas = {0.45, 0.6, 0.8};
  const double mu = 2.1;
  const Eigen::MatrixXcd port = raos(mu, omegas), starboard = raos(-mu, omegas);
  for (size_t c = 0; c < all.size(); ++c)
    for (size_t i = 0; i < omegas.size(); ++i) {
      const Complex a = port(c, i), b = starboard(c, i);
      // the ordinary strips are mirror-symmetric: the section solver's rounding only
      EXPECT_LT(std::abs(b - mirrorSign(all[c]) * a), 1e-9 * (port.col(i).cwiseAbs().maxCoeff()))
          << motionChannelNames()[all[c]] << " omega " << omegas[i];
    }
}

// Head-quartering sea at speed with drift (Hs 2 m, Tp 9 s, towards -150 deg, s = 4; 8 m/s, 5 deg),
// one hour at 2 Hz, SNR 20 per channel, an IMU at the bridge: the bounds of the estimate from the
// motions at G (test_sea_state_estimator, about twice the benchmark's scatter) hold for it too.
TEST(MotionRaos, SeaStateFromAnImuAtTheBridge) {
  auto& model = drift_seakeeping_test::s175();
  const double speed = 8.0, beta = 5.0 * kPi / 180.0, rate = 2.0;
  SeaSpectrum sea{2.0, 9.0, -150.0 * kPi / 180.0};
  sea.spreading_exponent = 4.0;
  const Eigen::Vector3d bridge(26.25 - model.description().mass.lcg, 0.0, 27.4 - model.description().mass.kg);
  const RaoFunction raos = modelRaoFunction(model, StripMethod::kAlternativeStrip, speed, beta, imuChannels(), bridge);
  SeaSimulationOptions options;
  options.frequency_count = 150;
  options.direction_count = 24;
  options.seed = 2;
  Eigen::MatrixXd x = simulateMotions(waveComponents({sea}, options), raos, imuChannels().size(), speed, beta, 9.81,
                                      rate, static_cast<int>(3600.0 * rate));
  addMeasurementNoise(x, 20.0, 3);
  SeaStateEstimator estimator(raos, imuChannels(), speed, beta, 9.81);
  const SeaStateEstimate e = estimator.estimate(x, rate);
  ASSERT_TRUE(e.valid) << joinFlags(e.flags);
  std::printf("IMU estimate: Hs %.3f m, Tp %.2f s, mean direction %.1f deg, spread %.1f deg\n",
              e.significant_wave_height, e.peak_period, e.mean_direction * 180.0 / kPi,
              e.directional_spread * 180.0 / kPi);
  EXPECT_NEAR(e.significant_wave_height / 2.0, 1.0, 0.25);
  EXPECT_NEAR(e.peak_period / 9.0, 1.0, 0.15);
  EXPECT_NEAR(wrapAngle(e.mean_direction - sea.mean_direction) * 180.0 / kPi, 0.0, 25.0);
  EXPECT_LT(e.mean_direction, 0.0);  // starboard
}
