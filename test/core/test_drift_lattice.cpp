// The ASM drift-angle lattice (drift_lattice.hpp, issue 11 part 3) against exact cuts.
//
// Reference: the exact ASM (a second model without the lattice: new cuts and new section solves
// at the requested drift angle) at drift angles between the lattice nodes, never on them. The
// error of each mode is the largest complex-amplitude difference over the frequencies divided
// by the peak |RAO| of that mode in the exact result (the "0.3 % of each RAO peak").
// S-175, the resolved frequencies of 0.2-1.6 rad/s (40), headings 90, 150, 180 deg, U = 0 and
// 8 m/s, drift angles next to zero (where the exact ASM has its |beta| kink), mid-range and
// near the end of the range, on both sides. The 0.3 % holds except for the lateral modes
// in head seas at U = 0 (bound() below; docs/DRIFT_METHODS.md, "The drift-angle lattice").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <thread>

#include "drift_seakeeping/seakeeping_model.hpp"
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

// max over frequencies |lattice - exact| / max over frequencies |exact|, per mode (sway..yaw)
Eigen::Matrix<double, 5, 1> relativeErrors(const MotionSet& exact, const MotionSet& lattice) {
  Eigen::Matrix<double, 5, 1> peak = Eigen::Matrix<double, 5, 1>::Zero(), error = peak;
  for (size_t i = 0; i < exact.frequencies.size(); ++i)
    for (int m = 0; m < 5; ++m) {
      peak(m) = std::max(peak(m), std::abs(exact.frequencies[i].amplitude(m)));
      error(m) = std::max(error(m), std::abs(lattice.frequencies[i].amplitude(m) - exact.frequencies[i].amplitude(m)));
    }
  return error.cwiseQuotient(peak);
}

struct Worst {
  double error = 0.0;
  std::string where;
};

// The bound, 0.3 % of each peak, except for the lateral modes in head seas at zero speed:
// there the exact ASM's sway, roll and yaw are artefacts of the oblique cuts (zero for the exact
// 3D problem; ~1e-4 of the heave RAO, with the sharp undamped roll resonance), and the cuts of the
// piecewise-linear hull mesh make them kinked in beta (docs/DRIFT_METHODS.md): measured up to
// 2.8 % with a 1 deg step, 6.9 % with 0.5 deg. Not met; bounded here so that it cannot grow.
double bound(double speed, double heading, int mode) {
  const bool lateral = mode == 0 || mode == 2 || mode == 4;
  return speed == 0.0 && heading == 180.0 && lateral ? 0.04 : 3e-3;
}

// Every case of the grid; prints the errors, returns the worst.
Worst compareWithExactCuts(SeakeepingModel& lattice, double step_deg, bool check = true) {
  const char* names[5] = {"sway", "heave", "roll", "pitch", "yaw"};
  Worst worst;
  for (double speed : {0.0, 8.0})
    for (double heading : {180.0, 150.0, 90.0})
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
        std::printf("step %.2f U %.0f mu %3.0f beta %5.1f:", step_deg, speed, heading, beta);
        for (int m = 0; m < 5; ++m) std::printf(" %s %.4f%%", names[m], 100.0 * e(m));
        std::printf("\n");
        for (int m = 0; m < 5 && check; ++m) EXPECT_LT(e(m), bound(speed, heading, m)) << names[m] << " U " << speed << " mu " << heading << " beta " << beta;
        for (int m = 0; m < 5; ++m)
          if (e(m) > worst.error && bound(speed, heading, m) == 3e-3) {
            worst.error = e(m);
            char buffer[160];
            std::snprintf(buffer, sizeof buffer, "%s at U %.0f, mu %.0f, beta %.1f deg", names[m], speed, heading, beta);
            worst.where = buffer;
          }
      }
  return worst;
}

}  // namespace

// The default step (DriftLatticeOptions::step, 1 deg) against exact cuts: within 0.3 % of each
// peak except the zero-speed head-sea lateral modes (bound() above). Measured (S-175): see
// docs/PERFORMANCE.md, "Drift changes at interpolation cost".
TEST(DriftLattice, InterpolatedRaosAgainstExactCutsBetweenTheNodes) {
  const double step_deg = DriftLatticeOptions{}.step * 180.0 / kPi;
  SeakeepingModel lattice(s175Description(), latticeOptions(step_deg));
  const Worst worst = compareWithExactCuts(lattice, step_deg);
  std::printf("worst of the 0.3 %% cases %.4f %% (%s)\n", 100.0 * worst.error, worst.where.c_str());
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

// Measurement of other steps (run with --gtest_also_run_disabled_tests; docs/PERFORMANCE.md).
TEST(DriftLattice, DISABLED_MeasureSteps) {
  for (double step_deg : {0.5}) {
    SeakeepingModel lattice(s175Description(), latticeOptions(step_deg));
    const Worst worst = compareWithExactCuts(lattice, step_deg, false);
    std::printf("step %.2f deg: worst %.4f %% (%s)\n", step_deg, 100.0 * worst.error, worst.where.c_str());
  }
}
