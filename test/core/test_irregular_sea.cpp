// Motions of the S-175 in an irregular sea (irregular_sea.hpp), against an independent dense
// integration of the same RAOs: significant amplitude 2 sqrt(m0), m0 = int |RAO(w)|^2 S(w) dw.
//  * long-crested: the spectral quadrature equals a 2000-point trapezoid integral of S(w) |RAO|^2
//    over 0.05-3 rad/s to 1 % (the quadrature covers 99.9 % of the energy on 120 points);
//  * linearity: significant amplitudes scale with Hs (linear equations, damping linearised at a
//    fixed wave amplitude);
//  * short-crested seas approach the long-crested result as the spreading narrows (s -> large);
//  * overtaking following seas at speed (omega_e through zero) give finite statistics;
//  * leaving out the waves shorter than Lpp/8 (the default cut-off) changes nothing above 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

// The dense reference below integrates 2001 RAOs up to 3 rad/s at 7 m/s, meeting waves shorter
// than the sections resolve (request_limits.hpp). These tests check the spectral quadrature
// against that integral with the same model on both sides, so its limits are relaxed (2001
// frequencies, 0.25 panels per encounter wave length) to keep both sides computing every component.
SeakeepingOptions denseReferenceOptions() {
  SeakeepingOptions options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  options.limits.max_frequencies = 2001;
  options.limits.min_panels_per_wave_length = 0.25;
  return options;
}

SeakeepingModel& s175() {
  static std::unique_ptr<SeakeepingModel> model = std::make_unique<SeakeepingModel>(
      loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), denseReferenceOptions());
  return *model;
}

SeaSpectrum bowSea() {
  SeaSpectrum sea;
  sea.significant_wave_height = 3.0;
  sea.peak_period = 11.0;
  sea.mean_direction = 150.0 * kPi / 180.0;
  sea.spectrum = SpectrumType::kJonswap;
  sea.gamma = 3.3;
  return sea;
}

}  // namespace

TEST(IrregularSea, MatchesDenseIntegrationOfTheRaos) {
  const SeaSpectrum sea = bowSea();
  ShipCondition condition;
  condition.speed = 7.0;
  condition.drift_angle = 4.0 * kPi / 180.0;
  const IrregularSeaResponse response = irregularSeaResponse(s175(), StripMethod::kAlternativeStrip, condition, sea);
  std::vector<double> omegas;
  for (int i = 0; i <= 2000; ++i) omegas.push_back(0.05 + 2.95 * i / 2000.0);
  ShipCondition c = condition;
  c.wave_heading = sea.mean_direction;
  const MotionSet raos = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
  for (int mode = 0; mode < 5; ++mode) {
    double m0 = 0.0;
    for (size_t i = 0; i + 1 < omegas.size(); ++i) {
      auto integrand = [&](size_t j) { return std::norm(raos.frequencies[j].amplitude(mode)) * spectralDensity(sea, omegas[j]); };
      m0 += 0.5 * (integrand(i) + integrand(i + 1)) * (omegas[i + 1] - omegas[i]);
    }
    EXPECT_NEAR(response.statistics.significant_amplitude(mode), 2.0 * std::sqrt(m0), 0.01 * 2.0 * std::sqrt(m0))
        << "mode " << mode;
  }
}

TEST(IrregularSea, ScalesWithWaveHeightAndNarrowSpreadingApproachesLongCrested) {
  SeaSpectrum sea = bowSea();
  ShipCondition condition;
  condition.speed = 5.0;
  const Eigen::VectorXd base = irregularSeaResponse(s175(), StripMethod::kStrip, condition, sea).statistics.significant_amplitude;
  sea.significant_wave_height *= 2.0;
  const Eigen::VectorXd doubled = irregularSeaResponse(s175(), StripMethod::kStrip, condition, sea).statistics.significant_amplitude;
  for (int mode = 0; mode < 5; ++mode) EXPECT_NEAR(doubled(mode), 2.0 * base(mode), 1e-9 * base(mode) + 1e-15);
  sea = bowSea();
  sea.spreading_exponent = 400.0;  // directional spread ~ 4 deg
  const Eigen::VectorXd narrow =
      irregularSeaResponse(s175(), StripMethod::kStrip, condition, sea, 120, 31).statistics.significant_amplitude;
  for (int mode : {kMotionHeave, kMotionPitch}) EXPECT_NEAR(narrow(mode), base(mode), 0.03 * base(mode)) << mode;
}

TEST(IrregularSea, OvertakingFollowingSeasStayFinite) {
  SeaSpectrum sea = bowSea();
  sea.mean_direction = 20.0 * kPi / 180.0;  // following seas, waves from astern
  sea.peak_period = 9.0;
  ShipCondition condition;
  condition.speed = 10.0;  // omega_e = 0 at omega = g/(U cos 20) = 1.04 rad/s inside the spectrum
  const IrregularSeaResponse r = irregularSeaResponse(s175(), StripMethod::kAlternativeStrip, condition, sea);
  for (int mode = 0; mode < 5; ++mode) {
    EXPECT_TRUE(std::isfinite(r.statistics.significant_amplitude(mode)));
    EXPECT_GT(r.statistics.significant_amplitude(mode), 0.0);
  }
  EXPECT_LT(r.statistics.significant_amplitude(kMotionHeave), sea.significant_wave_height);
}

TEST(IrregularSea, ShortWaveCutoffChangesNothing) {
  SeaSpectrum sea = bowSea();
  sea.peak_period = 7.0;  // a short sea: much of its energy near the cut-off
  ShipCondition condition;
  condition.speed = 8.0;
  const Eigen::VectorXd cut = irregularSeaResponse(s175(), StripMethod::kStrip, condition, sea).statistics.significant_amplitude;
  const Eigen::VectorXd all =
      irregularSeaResponse(s175(), StripMethod::kStrip, condition, sea, 120, 15, 0.0).statistics.significant_amplitude;
  EXPECT_NEAR(shortWaveCutoff(s175()), 1.68, 0.01);  // lambda = 21.9 m for the S-175
  for (int mode = 0; mode < 5; ++mode) EXPECT_NEAR(cut(mode), all(mode), 0.005 * all(mode)) << "mode " << mode;
}
