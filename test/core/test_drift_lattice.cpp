// The ASM drift-angle lattice (drift_lattice.hpp) against exact cuts.
//
// Reference: the exact ASM (a second model without the lattice: new cuts and new section solves
// at the requested drift angle) at drift angles between the lattice nodes, never on them. The
// error of each mode is the largest complex-amplitude difference over the frequencies divided
// by the peak |RAO| of that mode in the exact result (the "0.3 % of each RAO peak").
// S-175, the resolved frequencies of 0.2-1.6 rad/s (40), headings 90, 150, 180 deg at U = 0 and
// 8 m/s and head seas at 0.5, 1 and 4 m/s (where the cuts of the hull mesh erred most), drift
// angles next to zero (where the exact ASM has its |beta| kink), mid-range and
// near the end of the range, on both sides. The 0.3 % holds in every case (kBound
// below; docs/theory/DRIFT_METHODS.md, "The drift-angle lattice").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <thread>

#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::s175Description;
using drift_seakeeping_test::s175Options;

namespace {

double degrees(double d) { return d * kPi / 180.0; }

std::vector<double> frequencyGrid() {
  std::vector<double> omegas;
  for (int i = 0; i < 40; ++i) omegas.push_back(0.2 + 1.4 * i / 39.0);
  return omegas;
}

SeakeepingModel& exactModel() {
  static std::unique_ptr<SeakeepingModel> model = std::make_unique<SeakeepingModel>(s175Description(), s175Options());
  return *model;
}

SeakeepingOptions latticeOptions(double step_deg) {
  SeakeepingOptions options = s175Options();
  options.drift_lattice.enabled = true;
  options.drift_lattice.step = degrees(step_deg);
  return options;
}

// max over frequencies |lattice - exact| / max over frequencies |exact|, per mode (sway..yaw). A
// mode whose exact response is round-off (with the consistent ASM the head-sea lateral modes at
// U = 0 are the strip method's, zero: 1e-13 rad/m) is measured against 1e-7 of the largest peak
// of all modes instead, far below any physical response.
Eigen::Matrix<double, 5, 1> relativeErrors(const MotionSet& exact, const MotionSet& lattice) {
  Eigen::Matrix<double, 5, 1> peak = Eigen::Matrix<double, 5, 1>::Zero(), error = peak;
  for (size_t i = 0; i < exact.frequencies.size(); ++i)
    for (int m = 0; m < 5; ++m) {
      peak(m) = std::max(peak(m), std::abs(exact.frequencies[i].amplitude(m)));
      error(m) = std::max(error(m), std::abs(lattice.frequencies[i].amplitude(m) - exact.frequencies[i].amplitude(m)));
    }
  return error.cwiseQuotient(peak.cwiseMax(1e-7 * peak.maxCoeff()));
}

struct Worst {
  double error = 0.0;
  std::string where;
};

// The bound, 0.3 % of each peak, for every mode, heading and speed. Measured with the 1
// deg step: largest 0.14 % (sway, U = 0, head seas, 0.3 deg), the head-sea lateral modes
// (drift-induced, about 1e-4 of the heave RAO at U = 0) 0.03-0.14 % at U <= 1 m/s and below 0.03 %
// at 4 and 8 m/s, everything else below 0.025 %. With the cuts of the hull mesh (before the
// smooth cuts, docs/theory/DRIFT_METHODS.md) the head-sea lateral modes were 2.5-2.8 % at U = 0, 11-22 %
// at 0.5 m/s, 1.8-2.2 % at 1 m/s and 0.28-0.31 % at 4 m/s.
constexpr double kBound = 3e-3;

// Every case of the grid; prints the errors and each case's largest per mode, returns the worst.
Worst compareWithExactCuts(SeakeepingModel& lattice, double step_deg, bool check = true) {
  const char* names[5] = {"sway", "heave", "roll", "pitch", "yaw"};
  struct Case {
    double speed, heading;
  };
  const std::vector<Case> cases = {{0.0, 180.0}, {0.0, 150.0}, {0.0, 90.0}, {8.0, 180.0}, {8.0, 150.0},
                                   {8.0, 90.0},  {0.5, 180.0}, {1.0, 180.0}, {4.0, 180.0}};
  Worst worst;
  std::vector<Eigen::Matrix<double, 5, 1>> largest(cases.size(), Eigen::Matrix<double, 5, 1>::Zero());
  for (size_t i = 0; i < cases.size(); ++i) {
    const double speed = cases[i].speed, heading = cases[i].heading;
    for (double beta : {0.3, -0.6, 0.8, 1.3, 3.4, -6.3, 9.8}) {
      ShipCondition c;
      c.speed = speed;
      c.drift_angle = degrees(beta);
      c.wave_heading = degrees(heading);
      // between nodes, as the reference must be
      const double x = beta / step_deg;
      EXPECT_GT(std::abs(x - std::round(x)), 0.05) << beta << " deg lies on a node";
      const std::vector<double> omegas = exactModel().resolvedFrequencies(StripMethod::kAlternativeStrip, c, frequencyGrid());
      const MotionSet exact = exactModel().motions(StripMethod::kAlternativeStrip, c, omegas);
      const MotionSet interpolated = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
      const Eigen::Matrix<double, 5, 1> e = relativeErrors(exact, interpolated);
      largest[i] = largest[i].cwiseMax(e);
      std::printf("step %.2f U %.1f mu %3.0f beta %5.1f:", step_deg, speed, heading, beta);
      for (int m = 0; m < 5; ++m) std::printf(" %s %.4f%%", names[m], 100.0 * e(m));
      std::printf("\n");
      for (int m = 0; m < 5 && check; ++m)
        EXPECT_LT(e(m), kBound) << names[m] << " U " << speed << " mu " << heading << " beta " << beta;
      for (int m = 0; m < 5; ++m)
        if (e(m) > worst.error) {
          worst.error = e(m);
          char buffer[160];
          std::snprintf(buffer, sizeof buffer, "%s at U %.1f, mu %.0f, beta %.1f deg", names[m], speed, heading, beta);
          worst.where = buffer;
        }
    }
  }
  std::printf("largest over the drift angles [%% of the peak], step %.2f deg:\n", step_deg);
  for (size_t i = 0; i < cases.size(); ++i) {
    std::printf("  U %.1f m/s, mu %3.0f:", cases[i].speed, cases[i].heading);
    for (int m = 0; m < 5; ++m) std::printf(" %s %.4f", names[m], 100.0 * largest[i](m));
    std::printf("\n");
  }
  return worst;
}

}  // namespace

// The default step (DriftLatticeOptions::step, 1 deg) against exact cuts: within 0.3 % of each
// peak for every mode and case (kBound above). Measured (S-175): see
// docs/validation/PERFORMANCE.md, "Drift changes at interpolation cost".
TEST(DriftLattice, InterpolatedRaosAgainstExactCutsBetweenTheNodes) {
  const double step_deg = DriftLatticeOptions{}.step * 180.0 / kPi;
  SeakeepingModel lattice(s175Description(), latticeOptions(step_deg));
  const Worst worst = compareWithExactCuts(lattice, step_deg);
  std::printf("worst %.4f %% (%s)\n", 100.0 * worst.error, worst.where.c_str());
}

// On a node the lattice is the exact cut (weight 1, same heading relative to the cuts).
TEST(DriftLattice, OnANodeTheLatticeIsTheExactCut) {
  SeakeepingModel lattice(s175Description(), latticeOptions(1.0));
  for (double beta : {0.0, 2.0, -4.0}) {
    ShipCondition c;
    c.speed = 8.0;
    c.drift_angle = degrees(beta);
    c.wave_heading = degrees(150.0);
    const std::vector<double> omegas = {0.4, 0.6, 0.9};
    const MotionSet exact = exactModel().motions(StripMethod::kAlternativeStrip, c, omegas);
    const MotionSet on_node = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
    for (size_t i = 0; i < omegas.size(); ++i)
      EXPECT_LT((on_node.frequencies[i].amplitude - exact.frequencies[i].amplitude).norm(),
                1e-9 * exact.frequencies[i].amplitude.norm())
          << beta << " deg, " << omegas[i] << " rad/s";
  }
}

// Beyond the lattice's range the model takes exact cuts; while a background fill runs, a stencil
// with a missing node takes exact cuts too; the fill builds 2K + 1 nodes.
TEST(DriftLattice, ExactCutsBeyondTheRangeAndTheFillBuildsEveryNode) {
  SeakeepingOptions options = latticeOptions(1.0);
  options.drift_lattice.range = degrees(3.0);
  SeakeepingModel lattice(s175Description(), options);
  ASSERT_NE(lattice.driftLattice(), nullptr);
  EXPECT_EQ(lattice.driftLattice()->nodesPerSide(), 3);
  EXPECT_FALSE(lattice.driftLattice()->covers(degrees(3.5)));
  ShipCondition c;
  c.speed = 8.0;
  c.drift_angle = degrees(3.5);
  c.wave_heading = degrees(150.0);
  const std::vector<double> omegas = {0.5, 0.8};
  const MotionSet outside = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
  const MotionSet exact = exactModel().motions(StripMethod::kAlternativeStrip, c, omegas);
  for (size_t i = 0; i < omegas.size(); ++i)
    EXPECT_EQ(outside.frequencies[i].amplitude, exact.frequencies[i].amplitude);
  EXPECT_EQ(lattice.driftLattice()->builtNodes(), 0u);
  const std::clock_t start = std::clock();
  lattice.fillDriftLattice();
  std::printf("fill of 7 nodes: %.2f s CPU, %.1f MB\n", double(std::clock() - start) / CLOCKS_PER_SEC,
              lattice.driftLattice()->cachedBytes() / 1e6);
  EXPECT_EQ(lattice.driftLattice()->builtNodes(), 7u);
  EXPECT_GT(lattice.driftLattice()->cachedBytes(), 0u);
  EXPECT_FALSE(lattice.driftLattice()->filling());
}

// The background fill beside requests (the node's topic thread): every answer, whether from exact
// cuts (stencil not built yet) or from the lattice, is within the bound of the exact one.
TEST(DriftLattice, RequestsDuringTheBackgroundFillAreExactOrInterpolated) {
  SeakeepingModel lattice(s175Description(), latticeOptions(1.0));
  std::thread fill([&lattice] { lattice.fillDriftLattice(); });
  const std::vector<double> omegas = {0.4, 0.55, 0.7, 0.9};
  ShipCondition c;
  c.speed = 8.0;
  c.wave_heading = degrees(150.0);
  for (double beta : {3.4, -2.2, 0.7, 6.1, -8.8, 3.4}) {
    c.drift_angle = degrees(beta);
    const MotionSet exact = exactModel().motions(StripMethod::kAlternativeStrip, c, omegas);
    const MotionSet during = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
    EXPECT_LT(relativeErrors(exact, during).maxCoeff(), 3e-3) << beta << " deg";
  }
  fill.join();
  EXPECT_EQ(lattice.driftLattice()->builtNodes(), 21u);
  EXPECT_FALSE(lattice.driftLattice()->filling());
}

// The node's operability polar runs beside its predictions on the same model. Its cells ask for
// more node results (cells x spectral frequencies per node) than a node memoises; were
// they remembered, the full memo would be cleared and the next prediction at an unchanged speed
// and heading would solve its node results again. The polar recalls but does not remember
// (NodeMemo::kRecallOnly), so the prediction's entries survive it; a caller that remembers as
// many entries clears them (the control). The prediction's result is the same either way.
TEST(DriftLattice, ThePolarLeavesThePredictionsNodeResultsInTheMemo) {
  SeakeepingOptions options = latticeOptions(1.0);
  options.drift_lattice.range = degrees(3.0);
  SeakeepingModel lattice(s175Description(), options);
  lattice.fillDriftLattice();
  ShipCondition c;
  c.drift_angle = degrees(1.4);
  c.wave_heading = degrees(150.0);
  const std::vector<double> omegas = {0.5, 0.8};
  const MotionSet before = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
  const DriftLattice& memo = *lattice.driftLattice();
  auto remembered = [&] {
    DriftLattice::NodeResult result;
    for (const DriftStencilNode& n : memo.weights(c.drift_angle))
      for (double omega : omegas)
        if (!memo.recall(n.index, c.speed, c.wave_heading, omega, result)) return false;
    return true;
  };
  ASSERT_TRUE(remembered());

  OperabilityRequest request;
  request.method = StripMethod::kAlternativeStrip;
  request.sea.significant_wave_height = 3.0;
  request.sea.peak_period = 10.0;
  request.sea.mean_direction = 0.0;
  request.drift_angle = c.drift_angle;
  for (int h = 0; h < 36; ++h) request.grid.headings.push_back(degrees(10.0 * h));
  request.grid.speeds = {0.0};
  request.sea_options.frequency_count = 120;
  const SpectralQuadrature q = spectralQuadrature(request.sea, request.sea_options.frequency_count, 1);
  const auto computed = std::count_if(q.frequencies.begin(), q.frequencies.end(),
                                      [&](double omega) { return omega <= shortWaveCutoff(lattice); });
  ASSERT_GT(request.grid.headings.size() * static_cast<size_t>(computed), DriftLattice::kMaxMemoPerNode);
  const SeakeepingSetup setup =
      parseSeakeepingSetup(loadYamlFile(std::string(DS_CONFIG_DIR) + "/s175.yaml"), lattice.description());
  operabilityPolar(lattice, setup.points, setup.criteria, request);
  EXPECT_TRUE(remembered()) << "the polar cleared the prediction's node results";
  const MotionSet after = lattice.motions(StripMethod::kAlternativeStrip, c, omegas);
  for (size_t i = 0; i < omegas.size(); ++i) EXPECT_EQ(after.frequencies[i].amplitude, before.frequencies[i].amplitude);

  // control: as many node results remembered clear the memo
  std::vector<double> many;
  for (int i = 0; i < 41; ++i) many.push_back(0.3 + 0.02 * i);
  for (double heading : request.grid.headings) {
    ShipCondition other = c;
    other.wave_heading = heading + degrees(5.0);
    lattice.motions(StripMethod::kAlternativeStrip, other, many);
  }
  EXPECT_FALSE(remembered());
}

TEST(DriftLattice, WeightsAreOneSidedAndSumToOne) {
  DriftLatticeOptions o;
  o.enabled = true;
  o.step = degrees(1.0);
  DriftLattice lattice(o, [](double) -> std::unique_ptr<SectionDatabase> { throw std::logic_error("not built"); });
  for (double beta : {0.3, -0.3, 1.7, -9.9, 10.0, 0.0}) {
    const std::vector<DriftStencilNode> nodes = lattice.weights(degrees(beta));
    double sum = 0.0, first_moment = 0.0;
    for (const DriftStencilNode& n : nodes) {
      sum += n.weight;
      first_moment += n.weight * n.drift_angle;
      EXPECT_TRUE(beta >= 0.0 ? n.index >= 0 : n.index <= 0) << beta;  // never across zero
      EXPECT_LE(std::abs(n.index), lattice.nodesPerSide());
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << beta;
    EXPECT_NEAR(first_moment, degrees(beta), 1e-12) << beta;  // exact for linear functions
  }
  EXPECT_EQ(lattice.weights(0.0).size(), 1u);
  EXPECT_THROW(DriftLattice(DriftLatticeOptions{true, 0.0, 1.0}, nullptr), std::invalid_argument);
}

// Measurement of other steps (run with --gtest_also_run_disabled_tests; docs/validation/PERFORMANCE.md).
TEST(DriftLattice, DISABLED_MeasureSteps) {
  for (double step_deg : {0.5}) {
    SeakeepingModel lattice(s175Description(), latticeOptions(step_deg));
    const Worst worst = compareWithExactCuts(lattice, step_deg, false);
    std::printf("step %.2f deg: worst %.4f %% (%s)\n", step_deg, 100.0 * worst.error, worst.where.c_str());
  }
}
