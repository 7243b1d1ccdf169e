// Discretisation convergence of the ship model: the defaults (30 strips, 24 panels per section)
// against a 60-strip, 40-panel solution of the S-175 (config/s175.yaml), for the strip method and
// the ASM at 5 deg drift, at 8 m/s in bow-quartering (150 deg) and beam (90 deg) seas, 0.2-1.1
// rad/s (lambda/L 0.29-8.8; the 12-panel comparison model resolves encounter frequencies up to
// 2.18 rad/s only, request_limits.hpp). The reference is the same formulation, so the difference is the
// discretisation error of the defaults. Tolerances, of each mode's peak over the sweep: 1 % for
// sway, heave and pitch; 3 % for roll and yaw. Measured (docs/validation/PERFORMANCE.md): roll 2.3 % of its
// resonance peak in bow-quartering seas and yaw 2.0 % of its small beam-sea peak, both set by the
// 30 strips (40 strips: 0.8 % and 0.7 %; 30 strips with 40 panels: 1.3 % and 2.0 %): the
// lightly damped roll resonance magnifies the strip-count error of the roll inertia and damping
// near the ends. Everything else is within 0.7 %. The coarse 16-strip, 12-panel model must be at
// least twice as far off, so the comparison is able to fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

std::vector<double> sweep() {
  std::vector<double> omegas;
  for (double w = 0.2; w <= 1.1 + 1e-9; w += 0.05) omegas.push_back(w);
  return omegas;
}

SeakeepingOptions discretisation(int strips, int panels) {
  SeakeepingOptions options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  options.strip_count = strips;
  options.section.panels.panels = panels;
  return options;
}

MotionSet motions(const SeakeepingOptions& options, StripMethod method, double drift_deg, double heading_deg) {
  SeakeepingModel model(loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), options);
  ShipCondition condition;
  condition.speed = 8.0;
  condition.drift_angle = drift_deg * kPi / 180.0;
  condition.wave_heading = heading_deg * kPi / 180.0;
  return model.motions(method, condition, sweep());
}

// Largest |difference| of each mode over the sweep, divided by the reference's peak.
std::vector<double> errorsOfPeak(const MotionSet& reference, const MotionSet& trial) {
  std::vector<double> errors;
  for (int mode = 0; mode < 5; ++mode) {
    double peak = 0.0, difference = 0.0;
    for (size_t i = 0; i < reference.frequencies.size(); ++i) {
      peak = std::max(peak, std::abs(reference.frequencies[i].amplitude(mode)));
      difference = std::max(difference, std::abs(std::abs(reference.frequencies[i].amplitude(mode)) -
                                                 std::abs(trial.frequencies[i].amplitude(mode))));
    }
    errors.push_back(peak > 0.0 ? difference / peak : 0.0);
  }
  return errors;
}

void checkConvergence(StripMethod method, double drift_deg, double heading_deg) {
  const MotionSet reference = motions(discretisation(60, 40), method, drift_deg, heading_deg);
  const MotionSet defaults = motions(loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml"), method, drift_deg, heading_deg);
  const MotionSet coarse = motions(discretisation(16, 12), method, drift_deg, heading_deg);
  const std::vector<double> error = errorsOfPeak(reference, defaults);
  const std::vector<double> coarse_error = errorsOfPeak(reference, coarse);
  const char* names[] = {"sway", "heave", "roll", "pitch", "yaw"};
  const double tolerance[] = {0.01, 0.01, 0.03, 0.01, 0.03};  // sway, heave, roll, pitch, yaw
  for (int mode = 0; mode < 5; ++mode) {
    EXPECT_LT(error[mode], tolerance[mode]) << names[mode] << " " << methodName(method) << " mu " << heading_deg;
    std::printf("%-5s %-5s mu %3.0f: defaults %.4f, coarse %.4f of the peak\n", names[mode],
                methodName(method).c_str(), heading_deg, error[mode], coarse_error[mode]);
  }
  EXPECT_GT(*std::max_element(coarse_error.begin(), coarse_error.end()),
            2.0 * *std::max_element(error.begin(), error.end()))
      << "the coarse model must be measurably worse";
}

}  // namespace

TEST(StripConvergence, StripMethodBowQuartering) { checkConvergence(StripMethod::kStrip, 0.0, 150.0); }
TEST(StripConvergence, StripMethodBeamSeas) { checkConvergence(StripMethod::kStrip, 0.0, 90.0); }
TEST(StripConvergence, AlternativeStripMethodDrifting) { checkConvergence(StripMethod::kAlternativeStrip, 5.0, 150.0); }
