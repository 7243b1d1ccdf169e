// Continuity of the exact Alternative Strip Method in the drift angle. Every
// step from the drift angle to the motions is a smooth function of beta on each side of zero: the
// cut planes, the cuts of the smooth hull surface (one point per girth row, moving with the plane;
// docs/theory/SECTIONS.md section 3), the panels that follow them (PanelOptions::follow_polyline: a C1
// cubic through the points, hard corners only) and the section solutions. A discrete switch of
// the discretisation (a corner detected or not, a segment resampled straight or curved) showed as
// a jump of the complex RAOs: 3e-6 rad/m of head-sea yaw (0.8 % of its peak) between 3.25 and 3.5
// deg and 1-3 % of sway and yaw wherever a corner of one end strip switched; the cuts of the
// piecewise-linear hull mesh, and panels placed along the cut polygon itself, left kinks wherever
// a plane or a panel vertex passed a vertex (docs/validation/PERFORMANCE.md, docs/theory/DRIFT_METHODS.md).
//
// Independent reference: the smoothness of the physics itself. Over a step h a function of beta
// with bounded derivatives has third differences h^3 z''', a kink (a jump K of the slope) gives
// about h K and a jump J between two grid points third differences of J and 2J next to it. At
// zero drift the exact ASM has a genuine kink in |beta| (the aft end of the strips moves with
// |beta|, docs/theory/DRIFT_METHODS.md, "One-sided stencil"), so the differences are taken on each side
// of zero, as the drift lattice interpolates. Second differences are no test: near the roll
// resonance the drift-induced roll bends genuinely with beta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

SeakeepingModel& s175() {
  static std::unique_ptr<SeakeepingModel> model =
      std::make_unique<SeakeepingModel>(loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml"), loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml"));
  return *model;
}

double degrees(double d) { return d * kPi / 180.0; }

}  // namespace

TEST(AsmDriftContinuity, ExactRaosHaveSmallThirdDifferencesInTheDriftAngle) {
  const double step_deg = 0.125;
  std::vector<double> betas;
  for (double b = -1.0; b <= 10.0 + 1e-9; b += step_deg) betas.push_back(b);
  std::vector<double> omegas;
  for (double w = 0.3; w <= 1.2 + 1e-9; w += 0.05) omegas.push_back(w);
  const std::vector<double> headings = {180.0, 150.0, 120.0};
  // z[heading][beta][omega][mode]
  std::vector<std::vector<std::vector<Vector5cd>>> z(headings.size());
  for (double beta : betas) {
    for (size_t h = 0; h < headings.size(); ++h) {
      ShipCondition c;
      c.speed = 8.0;
      c.drift_angle = degrees(beta);
      c.wave_heading = degrees(headings[h]);
      const MotionSet m = s175().motions(StripMethod::kAlternativeStrip, c, omegas);
      std::vector<Vector5cd> row;
      for (const auto& f : m.frequencies) row.push_back(f.amplitude);
      z[h].push_back(row);
    }
  }
  // Measured (S-175, U = 8 m/s, omega 0.3-1.2 rad/s, beta -1..10 deg, h = 0.125 deg, stencils on
  // one side of zero): largest third difference / peak 1.0e-6 to 5.8e-6 for heave and pitch,
  // 7e-6 to 3.6e-5 for sway, 2.0e-5 to 5.2e-5 for yaw and 5.2e-5 to 7.4e-5 for roll, the largest
  // at omega = 0.3 rad/s near the roll resonance, and physical: at h = 0.25 deg the same
  // differences are 7.9 times larger (h^3; roll at mu = 150 deg 5.8e-4), where a kink's would be
  // 2 times larger. With the cuts of the hull mesh and the panels placed along the cut polygon
  // (before the smooth cuts) the same measure gave 1.5e-4 to 2.4e-4 for roll, 1.9e-4 for head-sea
  // sway and 2.5e-4 for head-sea yaw (8.6e-4 at h = 0.25 deg); before the panels followed the
  // polygon (`drift_seakeeping_cli motions --method asm --speed 8 --heading-deg 180 --drift-deg
  // 2:5:0.25 --omega 0.55`) 1.2e-2 for yaw and 1.7e-2 for sway at a jump between 3.25 and 3.5 deg.
  // The bound 1.5e-4 of the peak is twice the largest smooth value; it fails every jump larger
  // than 1.5e-4 of a peak and the kinks of the mesh cuts.
  const double bound = 1.5e-4;
  const char* names[5] = {"sway", "heave", "roll", "pitch", "yaw"};
  for (size_t h = 0; h < headings.size(); ++h) {
    for (int mode = 0; mode < 5; ++mode) {
      double peak = 0.0;
      for (const auto& row : z[h])
        for (const auto& a : row) peak = std::max(peak, std::abs(a(mode)));
      double worst = 0.0, worst_beta = 0.0;
      for (size_t b = 1; b + 2 < betas.size(); ++b) {
        if (betas[b - 1] < -1e-9 && betas[b + 2] > 1e-9) continue;  // across the kink at zero drift
        for (size_t w = 0; w < omegas.size(); ++w) {
          const auto& a = z[h];
          const double d3 = std::abs(a[b + 2][w](mode) - 3.0 * a[b + 1][w](mode) + 3.0 * a[b][w](mode) - a[b - 1][w](mode));
          if (d3 > worst) worst = d3, worst_beta = betas[b];
        }
      }
      std::printf("mu %.0f %s: peak %.3e, largest third difference %.2e of the peak at beta %.2f deg\n", headings[h],
                  names[mode], peak, worst / peak, worst_beta);
      EXPECT_LT(worst, bound * peak) << names[mode] << " at mu " << headings[h] << " deg, beta " << worst_beta;
    }
  }
}
