// The sea-state estimator (sea_state_estimator.hpp) on motions of the S-175 simulated from its own
// RAOs (sea_state_simulation.hpp):
//  * the mirror property at zero drift: a sea and its port/starboard mirror image (the record with
//    roll, sway and yaw negated, exactly what the mirrored sea produces, test_sea_state_forward_model)
//    give mirrored estimates: the same Hs, Tp, spread and ABIC and the mean direction negated, to
//    rounding (the grid, the prior and the data equations are mirror-symmetric);
//  * a head-quartering sea at speed with drift: Hs, Tp and the mean direction of one 1-hour record
//    within about twice the scatter the benchmark measures for such seas
//    (docs/theory/SEA_STATE_ESTIMATION.md), on the right side of the ship;
//  * summariseSpectrum against the closed forms of a sampled cos-2s JONSWAP sea (Hs, Tp, mean
//    direction; the circular spread sqrt(2 (1 - R)), R = s / (s + 1) for cos-2s);
//  * the stationarity statistic against its closed form (a half scaled by c gives c^2);
//  * the spectrum's tail above the observed band against its omega^-5 closed form, and the band's
//    upper end against the Doppler map;
//  * a long-crested head sea at rest, where roll, sway and yaw are silent: their silence keeps the
//    estimate on the bow;
//  * "no estimate" for a low sea, a non-stationary record and pure noise, and for an estimate
//    steeper than waves can be.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/wave_spectrum.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

const std::vector<MotionChannel> kChannels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw};
constexpr double kRate = 2.0;  // [Hz]: periods above 4 s, all the S-175 responds to

SeaSimulationOptions simulationOptions(std::uint64_t seed) {
  SeaSimulationOptions options;
  options.frequency_count = 150;
  options.direction_count = 24;
  options.seed = seed;
  return options;
}

Eigen::MatrixXd simulate(const SeaSpectrum& sea, double speed, double beta, double duration, std::uint64_t seed) {
  auto& model = drift_seakeeping_test::s175();
  const SeaSimulationOptions options = simulationOptions(seed);
  const RaoFunction raos = modelRaoFunction(model, StripMethod::kAlternativeStrip, speed, beta, kChannels);
  Eigen::MatrixXd x = simulateMotions(waveComponents({sea}, options), raos, kChannels.size(), speed, beta, 9.81, kRate,
                                      static_cast<int>(duration * kRate));
  addMeasurementNoise(x, 20.0, seed + 1);
  return x;
}

SeaStateEstimator estimatorFor(double speed, double beta) {
  auto& model = drift_seakeeping_test::s175();
  return SeaStateEstimator(modelRaoFunction(model, StripMethod::kAlternativeStrip, speed, beta, kChannels), kChannels,
                           speed, beta, 9.81);
}

TEST(SeaStateEstimator, MirroredSeaGivesMirroredEstimateAtZeroDrift) {
  SeaSpectrum sea{2.5, 10.0, 120.0 * kPi / 180.0};
  sea.spreading_exponent = 4.0;
  const Eigen::MatrixXd x = simulate(sea, 4.0, 0.0, 1200.0, 5);
  Eigen::MatrixXd mirrored = x;
  for (int c = 0; c < 5; ++c) mirrored.col(c) *= mirrorSign(kChannels[c]);
  SeaStateEstimator estimator = estimatorFor(4.0, 0.0);
  const SeaStateEstimate a = estimator.estimate(x, kRate);
  const SeaStateEstimate b = estimator.estimate(mirrored, kRate);
  ASSERT_TRUE(a.valid) << joinFlags(a.flags);
  ASSERT_TRUE(b.valid);
  EXPECT_GT(a.mean_direction, 0.0);  // waves towards port, and the mirror towards starboard
  EXPECT_NEAR(a.significant_wave_height, b.significant_wave_height, 1e-6 * a.significant_wave_height);
  EXPECT_NEAR(a.peak_period, b.peak_period, 1e-6 * a.peak_period);
  EXPECT_NEAR(a.mean_direction, -b.mean_direction, 1e-6);
  EXPECT_NEAR(a.directional_spread, b.directional_spread, 1e-6);
  EXPECT_NEAR(a.abic, b.abic, 1e-6 * std::abs(a.abic));
  const DirectionalGrid& g = a.grid;
  for (int d = 0; d < g.direction_count; ++d)
    for (int i = 0; i < g.frequencyCount(); ++i)
      EXPECT_NEAR(a.spectrum(g.index(i, d)), b.spectrum(g.index(i, g.mirrorDirection(d))),
                  1e-6 * a.spectrum.maxCoeff());
}

TEST(SeaStateEstimator, HeadQuarteringSeaAtSpeedWithDrift) {
  SeaSpectrum sea{2.0, 9.0, -150.0 * kPi / 180.0};  // towards starboard, from the port bow
  sea.spreading_exponent = 4.0;
  const Eigen::MatrixXd x = simulate(sea, 8.0, 5.0 * kPi / 180.0, 3600.0, 2);
  SeaStateEstimator estimator = estimatorFor(8.0, 5.0 * kPi / 180.0);
  const SeaStateEstimate e = estimator.estimate(x, kRate);
  ASSERT_TRUE(e.valid) << joinFlags(e.flags);
  // bench sea_state, spread beam-to-head seas at 8 m/s: 90 % of 20-minute windows within 14 % (Hs)
  // and 6 % (Tp), direction RMS 5-10 deg; this 1-hour record has 1/sqrt(3) of their sampling
  // scatter. The bounds are about twice those, so that they catch a broken estimator, not a seed.
  EXPECT_NEAR(e.significant_wave_height / 2.0, 1.0, 0.25);
  EXPECT_NEAR(e.peak_period / 9.0, 1.0, 0.15);
  EXPECT_NEAR(wrapAngle(e.mean_direction - sea.mean_direction) * 180.0 / kPi, 0.0, 25.0);
  EXPECT_LT(e.mean_direction, 0.0);  // starboard
  EXPECT_GT(e.used_bins, 10);
}

// The observed band's upper end per direction: the highest grid node whose encounter frequency
// |omega - a omega^2|, a = U cos(theta - beta) / g, lies within half a bin of the used bins. Grid
// 0.25-1.6 rad/s, 20 nodes (step 1.35/19); used bins 0.3-0.98 rad/s, 0.0245 apart.
TEST(SeaStateEstimator, ObservedBandAndItsOmegaMinusFiveTail) {
  const DirectionalGrid grid = makeDirectionalGrid(0.25, 1.6, 20, 24);
  std::vector<double> used;
  for (double w = 0.3; w <= 0.981; w += 0.0245) used.push_back(w);
  const double top = used.back() + 0.5 * 0.0245;
  auto highestNodeBelow = [&](double omega) {
    int c = -1;
    for (int i = 0; i < grid.frequencyCount(); ++i)
      if (grid.frequencies[i] <= omega) c = i;
    return c;
  };
  // at rest omega_e = omega in every direction
  for (int c : observedFrequencyCutoffs(grid, used, 0.0245, 0.0, 0.0, 9.81)) EXPECT_EQ(c, highestNodeBelow(top));
  // head seas at 8 m/s: omega + a omega^2 = top, a = 8 / g
  const double a = 8.0 / 9.81;
  const std::vector<int> at_speed = observedFrequencyCutoffs(grid, used, 0.0245, 8.0, 0.0, 9.81);
  EXPECT_EQ(at_speed[12], highestNodeBelow((-1.0 + std::sqrt(1.0 + 4.0 * a * top)) / (2.0 * a)));  // theta = pi
  EXPECT_LT(at_speed[12], at_speed[6]);  // beam seas (theta = pi/2): no Doppler shift
  EXPECT_EQ(at_speed[6], highestNodeBelow(top));
  // following seas: the Doppler fold brings the top node back into the band (|1.6 - a 1.6^2| =
  // 0.49 rad/s), nothing is left unobserved
  EXPECT_EQ(at_speed[0], grid.frequencyCount() - 1);
  // a band above the grid observes no node
  for (int c : observedFrequencyCutoffs(grid, {1.9, 2.0}, 0.0245, 0.0, 0.0, 9.81)) EXPECT_EQ(c, -1);

  // the tail: E_c (omega_c / omega)^5, E_c at most the omega^-5 continuation of the node below
  Eigen::VectorXd e = Eigen::VectorXd::Constant(grid.size(), 1.0);
  std::vector<int> cutoffs(grid.direction_count, 10);
  cutoffs[3] = -1;   // unobserved direction: unchanged
  cutoffs[4] = 19;   // observed to the top: unchanged
  completeSpectralTail(grid, cutoffs, 5.0, e);
  const double w9 = grid.frequencies[9], w10 = grid.frequencies[10];
  const double held = std::pow(w9 / w10, 5.0);  // < 1: the flat spectrum's node 10 is held to it
  for (int i = 0; i < grid.frequencyCount(); ++i) {
    const double expected = i < 10 ? 1.0 : held * std::pow(w10 / grid.frequencies[i], 5.0);
    EXPECT_NEAR(e(grid.index(i, 0)), expected, 1e-12) << i;
    EXPECT_EQ(e(grid.index(i, 3)), 1.0);
    EXPECT_EQ(e(grid.index(i, 4)), 1.0);
  }
  // a node already below the continuation keeps its value
  Eigen::VectorXd f = Eigen::VectorXd::Constant(grid.size(), 1.0);
  f(grid.index(10, 0)) = 0.25;
  completeSpectralTail(grid, cutoffs, 5.0, f);
  EXPECT_DOUBLE_EQ(f(grid.index(12, 0)), 0.25 * std::pow(w10 / grid.frequencies[12], 5.0));
}

// A long-crested head sea at rest moves the symmetric ship in heave and pitch only. Weighted by
// their own (zero) variance, roll, sway and yaw would give no equations, and the estimate could put
// the sea 5-30 deg off the bow, where heave and pitch change little; with the quiet-channel floor
// their silence rules those directions out, and the sea is placed on the bow with the spread of
// one direction bin's smoothing. Hs: the ship does not feel waves above about 1 rad/s in head
// seas (lambda < 62 m), where this Tp 7.7 s sea holds a quarter of its energy, and the omega^-5
// tail restores some of it. The bound on Hs, 30 % of the realised sea, is the benchmark's worst
// head-sea window (20 minutes, -15 %) twice over: it catches a tail that explodes or a spectrum
// that collapses, not a seed.
TEST(SeaStateEstimator, HeadSeaAtRestIsOnTheBow) {
  SeaSpectrum sea{4.24, 7.7, kPi};
  auto& model = drift_seakeeping_test::s175();
  for (std::uint64_t seed : {1, 2, 3}) {
    const Eigen::MatrixXd x = simulate(sea, 0.0, 0.0, 3600.0, seed);
    double m0 = 0.0;  // the realised sea: its components' energy (their Rayleigh amplitudes scatter it)
    for (const WaveComponent& c : waveComponents({sea}, simulationOptions(seed))) m0 += 0.5 * c.amplitude * c.amplitude;
    const double realised = 4.0 * std::sqrt(m0);
    SeaStateEstimator estimator = estimatorFor(0.0, 0.0);
    const SeaStateEstimate e = estimator.estimate(x, kRate);
    ASSERT_TRUE(e.valid) << joinFlags(e.flags);
    SeaStateEstimatorOptions without_floor;
    without_floor.quiet_channel_floor = 0.0;
    SeaStateEstimator plain(modelRaoFunction(model, StripMethod::kAlternativeStrip, 0.0, 0.0, kChannels), kChannels,
                            0.0, 0.0, 9.81, without_floor);
    const SeaStateEstimate p = plain.estimate(x, kRate);
    ASSERT_TRUE(p.valid) << joinFlags(p.flags);
    std::printf("seed %d: realised Hs %.3f m; estimate Hs %.3f m, direction %.1f deg, spread %.1f deg; without the "
                "floor %.3f m, %.1f deg, spread %.1f deg\n",
                static_cast<int>(seed), realised, e.significant_wave_height, e.mean_direction * 180.0 / kPi,
                e.directional_spread * 180.0 / kPi, p.significant_wave_height, p.mean_direction * 180.0 / kPi,
                p.directional_spread * 180.0 / kPi);
    EXPECT_LT(std::abs(wrapAngle(e.mean_direction - kPi)) * 180.0 / kPi, 0.5);
    EXPECT_LT(e.directional_spread * 180.0 / kPi, 1.0);
    EXPECT_GT(p.directional_spread * 180.0 / kPi, 5.0);  // the floor is what does it
    EXPECT_NEAR(e.significant_wave_height / realised, 1.0, 0.3);
  }
}

TEST(SeaStateEstimator, SummaryOfASampledSeaMatchesItsClosedForms) {
  const DirectionalGrid grid = makeDirectionalGrid(0.2, 2.5, 231, 72);
  SeaSpectrum sea{3.0, 10.0, 2.0};
  sea.spreading_exponent = 6.0;
  SeaStateEstimate s;
  summariseSpectrum(grid, sampleDirectionalSpectrum({sea}, grid), s);
  // the grid's range holds 99.6 % of m0 (PM tails outside [0.2, 2.5] at Tp = 10 s), Hs 0.2 % low
  EXPECT_NEAR(s.significant_wave_height / 3.0, 1.0, 0.004);
  // the parabola through the three nodes at the peak (0.01 rad/s apart): the JONSWAP peak is
  // asymmetric (sigma 0.07 below, 0.09 above), which moves the vertex by a fraction of the node
  // spacing: 0.3 % is half a spacing at omega_p = 0.63 rad/s
  EXPECT_NEAR(s.peak_period / 10.0, 1.0, 3e-3);
  // the first circular moment of the smooth periodic D by equal bins over the whole circle is exact
  // to spectral accuracy (trapezoid rule), wherever the mean lies between the nodes
  EXPECT_NEAR(s.mean_direction, 2.0, 1e-9);
  // cos-2s: the mean resultant length is s / (s + 1); 5 deg bins smear it by cos(2.5 deg) at most
  EXPECT_NEAR(s.directional_spread, std::sqrt(2.0 * (1.0 - 6.0 / 7.0)), 0.01);
}

// The stationarity statistic is the whitened power ratio of the window's halves: a record whose
// second half is its first half scaled by c gives c^2 (the Welch densities of the halves are then
// exactly c^2 apart at every bin), to round-off; beyond sqrt(3) it withdraws the estimate.
// A stationary simulated window gives a ratio near 1 (the benchmark's stationary head-to-beam
// windows: 0.68-1.60); the bound is the threshold's half-way point in ln, 3^(1/4).
TEST(SeaStateEstimator, StationarityRatioOfTheHalves) {
  SeaStateEstimator estimator = estimatorFor(6.0, 0.0);
  SeaSpectrum sea{2.0, 9.0, kPi * 0.8};
  sea.spreading_exponent = 4.0;
  const Eigen::MatrixXd x = simulate(sea, 6.0, 0.0, 1200.0, 11);
  const Eigen::Index half = x.rows() / 2;
  for (double c : {1.2, 1.8}) {
    Eigen::MatrixXd y(2 * half, x.cols());
    y << x.topRows(half), c * x.topRows(half);
    const SeaStateEstimate e = estimator.estimate(y, kRate);
    EXPECT_NEAR(e.stationarity_ratio, c * c, 1e-9 * c * c);
    EXPECT_EQ(joinFlags(e.flags).find("non_stationary") != std::string::npos, c * c > std::sqrt(3.0)) << c;
    EXPECT_EQ(e.valid, c * c < std::sqrt(3.0)) << joinFlags(e.flags);
  }
  const SeaStateEstimate stationary = estimator.estimate(x, kRate);
  std::printf("stationary window: stationarity ratio %.3f\n", stationary.stationarity_ratio);
  EXPECT_TRUE(stationary.valid) << joinFlags(stationary.flags);
  EXPECT_LT(std::abs(std::log(stationary.stationarity_ratio)), 0.25 * std::log(3.0));
}

TEST(SeaStateEstimator, NoEstimateForLowSeasNonStationaryRecordsAndNoise) {
  SeaStateEstimator estimator = estimatorFor(6.0, 0.0);
  {
    SeaSpectrum low{0.3, 7.0, kPi * 0.8};
    low.spreading_exponent = 4.0;
    const SeaStateEstimate e = estimator.estimate(simulate(low, 6.0, 0.0, 1200.0, 3), kRate);
    EXPECT_FALSE(e.valid);
    EXPECT_TRUE(std::isnan(e.significant_wave_height));
    EXPECT_NE(joinFlags(e.flags).find("low_response"), std::string::npos) << joinFlags(e.flags);
  }
  {
    SeaSpectrum sea{1.0, 9.0, kPi * 0.8};
    sea.spreading_exponent = 4.0;
    Eigen::MatrixXd x = simulate(sea, 6.0, 0.0, 1200.0, 4);
    x.bottomRows(x.rows() / 2) *= 3.0;  // the sea builds up from Hs 1 to 3 m in mid-window
    const SeaStateEstimate e = estimator.estimate(x, kRate);
    EXPECT_FALSE(e.valid);
    EXPECT_NE(joinFlags(e.flags).find("non_stationary"), std::string::npos) << joinFlags(e.flags);
  }
  {
    std::mt19937_64 rng(8);
    std::normal_distribution<double> normal(0.0, 0.1);
    Eigen::MatrixXd x(2400, 5);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
    const SeaStateEstimate e = estimator.estimate(x, kRate);
    EXPECT_FALSE(e.valid) << e.significant_wave_height;  // independent channels: few coherent bins
    EXPECT_NE(joinFlags(e.flags).find("few_bins"), std::string::npos) << joinFlags(e.flags);
  }
}

// No sea is steeper than the breaking limit (limitingSignificantSteepness): an estimate 1.5 times
// steeper has put the energy at the wrong frequency and is withdrawn (implausible_steepness). The
// records of an impossible sea (linear theory simulates it all the same: Hs 8 m at Tp 5 s, 3.1 times
// the limit, from abeam at 6 m/s) are estimated that steep, and withdrawn; with the rule off the
// same estimate is valid and beyond the rule's bound, so the withdrawal is the rule's. A sea at the
// limit (Hs 2.6 m at Tp 5 s) keeps its estimate: the benchmark's 90th-percentile errors (14 % in Hs,
// 7 % in Tp) make it at most 1.3 times the limit.
TEST(SeaStateEstimator, NoEstimateSteeperThanTheBreakingLimit) {
  SeaSpectrum impossible{8.0, 5.0, 0.55 * kPi};
  impossible.spreading_exponent = 4.0;
  EXPECT_GT(significantSteepness(8.0, 5.0, 9.81) / limitingSignificantSteepness(5.0), 3.0);
  const Eigen::MatrixXd x = simulate(impossible, 6.0, 0.0, 1200.0, 21);
  SeaStateEstimator estimator = estimatorFor(6.0, 0.0);
  const SeaStateEstimate e = estimator.estimate(x, kRate);
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(std::isnan(e.significant_wave_height));
  EXPECT_NE(joinFlags(e.flags).find("implausible_steepness"), std::string::npos) << joinFlags(e.flags);
  SeaStateEstimatorOptions off;
  off.max_steepness_ratio = 0.0;
  auto& model = drift_seakeeping_test::s175();
  SeaStateEstimator without_rule(modelRaoFunction(model, StripMethod::kAlternativeStrip, 6.0, 0.0, kChannels),
                                 kChannels, 6.0, 0.0, 9.81, off);
  const SeaStateEstimate unchecked = without_rule.estimate(x, kRate);
  ASSERT_TRUE(unchecked.valid) << joinFlags(unchecked.flags);
  std::printf("impossible sea (Hs 8 m, Tp 5 s) estimated as Hs %.2f m, Tp %.2f s: %.2f times the limit\n",
              unchecked.significant_wave_height, unchecked.peak_period,
              significantSteepness(unchecked.significant_wave_height, unchecked.peak_period, 9.81) /
                  limitingSignificantSteepness(unchecked.peak_period));
  EXPECT_GT(significantSteepness(unchecked.significant_wave_height, unchecked.peak_period, 9.81),
            1.5 * limitingSignificantSteepness(unchecked.peak_period))
      << unchecked.significant_wave_height << " m, " << unchecked.peak_period << " s";
  SeaSpectrum limit{2.6, 5.0, 0.55 * kPi};
  limit.spreading_exponent = 4.0;
  const SeaStateEstimate at_limit = estimator.estimate(simulate(limit, 6.0, 0.0, 1200.0, 22), kRate);
  EXPECT_TRUE(at_limit.valid) << joinFlags(at_limit.flags);
  if (at_limit.valid)
    std::printf("sea at the limit (Hs 2.6 m, Tp 5 s) estimated as Hs %.2f m, Tp %.2f s: %.2f times the limit\n",
                at_limit.significant_wave_height, at_limit.peak_period,
                significantSteepness(at_limit.significant_wave_height, at_limit.peak_period, 9.81) /
                    limitingSignificantSteepness(at_limit.peak_period));
  EXPECT_NEAR(at_limit.significant_wave_height / 2.6, 1.0, 0.25);
}

}  // namespace
