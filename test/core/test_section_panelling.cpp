// The stages of the panel placer (section_panelling.hpp, namespace panelling): fixed points and
// run ends are kept exactly, positions increase, each stage keeps its panel count, the refinement
// shortens panels to its targets (bilge turning, straight sides, short waves) and no further than
// its cap, and the graded lengths grow by at most the growth rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_contour.hpp"
#include "drift_seakeeping/section_panelling.hpp"

using namespace drift_seakeeping::core;
using namespace drift_seakeeping::core::panelling;
using Eigen::Vector2d;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Half breadth 5 m, draft 4 m, bilge radius 0.5 m: straight sides and bottom given by their end
// points only, each bilge by 9 points on its quarter circle.
ContourPiece roundedBox() {
  const double b = 5.0, t = 4.0, r = 0.5;
  std::vector<Vector2d> pts{{-b, 0.0}};
  for (int i = 0; i <= 8; ++i) {  // starboard bilge, centre (-b + r, -t + r)
    const double a = kPi + 0.5 * kPi * i / 8;
    pts.emplace_back(-b + r + r * std::cos(a), -t + r + r * std::sin(a));
  }
  for (int i = 0; i <= 8; ++i) {  // port bilge, centre (b - r, -t + r)
    const double a = 1.5 * kPi + 0.5 * kPi * i / 8;
    pts.emplace_back(b - r + r * std::cos(a), -t + r + r * std::sin(a));
  }
  pts.emplace_back(b, 0.0);
  return validatedContour(SectionContour::singlePiece(pts)).pieces.front();
}

ContourPiece semicircle(int points) {
  std::vector<Vector2d> pts;
  for (int i = 0; i <= points; ++i) pts.emplace_back(-std::cos(kPi * i / points), -std::sin(kPi * i / points));
  return validatedContour(SectionContour::singlePiece(pts)).pieces.front();
}

int panelTotal(const RunPositions& runs) {
  int count = 0;
  for (const auto& run : runs) count += static_cast<int>(run.size()) - 1;
  return count;
}

// Every run starts and ends on its fixed points and increases strictly in between.
void expectRunsBetweenFixedPoints(const PiecePolyline& piece, const RunPositions& runs) {
  ASSERT_EQ(runs.size() + 1, piece.fixed.size());
  for (size_t r = 0; r < runs.size(); ++r) {
    ASSERT_GE(runs[r].size(), 2u);
    EXPECT_EQ(runs[r].front(), piece.arc[piece.fixed[r]]) << "run " << r;
    EXPECT_EQ(runs[r].back(), piece.arc[piece.fixed[r + 1]]) << "run " << r;
    for (size_t i = 1; i < runs[r].size(); ++i)
      EXPECT_LT(runs[r][i - 1], runs[r][i]) << "run " << r << ", vertex " << i;
  }
}

// Lengths [m] of the panels whose both ends lie in the arc-length interval [from, to].
std::vector<double> panelLengthsWithin(const RunPositions& runs, double from, double to) {
  std::vector<double> lengths;
  for (const auto& run : runs)
    for (size_t i = 1; i < run.size(); ++i)
      if (run[i - 1] >= from && run[i] <= to) lengths.push_back(run[i] - run[i - 1]);
  return lengths;
}

double longest(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

}  // namespace

TEST(SectionPanelling, EquidistributedPanelsShareTheIntegralEquallyBetweenTheGivenEnds) {
  // h = 0.5, 1 and 0.25 m on [0, 1], [1, 2], [2, 3]: int ds / h = 2 + 1 + 4 = 7 panels
  const std::vector<double> at{0.0, 1.0, 2.0, 3.0}, cum{0.0, 2.0, 3.0, 7.0};
  const std::vector<double> positions = equidistributed(at, cum, 7, 3.0);
  ASSERT_EQ(positions.size(), 8u);
  EXPECT_EQ(positions.front(), 0.0);
  EXPECT_EQ(positions.back(), 3.0);
  const std::vector<double> expected{0.0, 0.5, 1.0, 2.0, 2.25, 2.5, 2.75, 3.0};
  for (size_t i = 0; i < positions.size(); ++i) EXPECT_NEAR(positions[i], expected[i], 1e-14) << "vertex " << i;
}

TEST(SectionPanelling, GradedLengthsMeetTheTargetsAndGrowAtMostByTheGrowthRate) {
  // one run of 10 base panels of 1 m; a 0.05 m target on [4.5, 5.5]
  RunPositions base(1);
  for (int i = 0; i <= 10; ++i) base[0].push_back(i);
  const SampleGrid grid = sampleGrid(base, 10.0, 10);
  ASSERT_EQ(grid.size(), 160u);  // 16 intervals per base panel, the base vertices among them
  EXPECT_EQ(grid.edges.front(), 0.0);
  EXPECT_EQ(grid.edges.back(), 10.0);
  std::vector<double> target(grid.size(), kInfinity);
  for (size_t j = 0; j < grid.size(); ++j)
    if (std::abs(grid.mid[j] - 5.0) < 0.5) target[j] = 0.05;
  const double growth = 0.2;
  for (bool closed : {false, true}) {
    const std::vector<double> h = gradedPanelLengths(grid, target, 1.0, growth, closed);
    for (size_t j = 0; j < grid.size(); ++j) {
      EXPECT_LE(h[j], target[j]);
      EXPECT_LE(h[j], grid.base_length[j]);
      EXPECT_GT(h[j], 0.0);
      if (j > 0) {
        EXPECT_LE(std::abs(h[j] - h[j - 1]), growth * (grid.mid[j] - grid.mid[j - 1]) * (1 + 1e-12));
      }
    }
    // 3 m from the refined stretch the panels have grown back to about 0.05 + 0.2 x 3 = 0.65 m
    const size_t at_8_m = 8 * 16 + 8;
    EXPECT_NEAR(h[at_8_m], 0.05 + growth * (grid.mid[at_8_m] - 5.5), 0.01);
    // base panels, the integral of ds / h: 10 unrefined, far more refined
    EXPECT_NEAR(panelCount(grid, grid.base_length), 10.0, 1e-12);
    EXPECT_GT(panelCount(grid, h), 30.0);
  }
  // a scale relaxes the targets
  const std::vector<double> relaxed = gradedPanelLengths(grid, target, 4.0, growth, false);
  for (size_t j = 0; j < grid.size(); ++j) {
    if (std::isfinite(target[j])) {
      EXPECT_NEAR(relaxed[j], 0.2, 1e-12);
    }
  }
}

TEST(SectionPanelling, BasePositionsKeepTheFixedPointsAndThePanelCount) {
  const ContourPiece box = roundedBox();
  const PanelOptions options;
  const PiecePolyline piece = polylineOf(box, 24, options);
  ASSERT_EQ(piece.points.size(), box.points.size());
  EXPECT_EQ(piece.fixed.front(), 0u);
  EXPECT_EQ(piece.fixed.back(), piece.points.size() - 1);
  EXPECT_NEAR(piece.length(), 2 * 3.5 + 9.0 + 2 * (8 * 2 * 0.5 * std::sin(kPi / 32)), 1e-12);
  // the two long sides and the bottom are straight, given by two points each
  EXPECT_TRUE(piece.straight.front());
  EXPECT_TRUE(piece.straight.back());
  EXPECT_TRUE(piece.straight[9]);
  const RunPositions base = basePositions(piece, 24, options);
  expectRunsBetweenFixedPoints(piece, base);
  EXPECT_EQ(panelTotal(base), 24);
  // the vertices: the waterline ends exactly, every one on or below the waterline
  const std::vector<Vector2d> vertices = verticesAt(piece, base, options);
  ASSERT_EQ(vertices.size(), 25u);
  EXPECT_EQ(vertices.front(), box.points.front());
  EXPECT_EQ(vertices.back(), box.points.back());
  for (const auto& v : vertices) EXPECT_LE(v.y(), 0.0);
}

TEST(SectionPanelling, RefinementShortensBilgePanelsToTheTurningLimitAndSidesToTheStraightDensity) {
  const ContourPiece box = roundedBox();
  PanelOptions options;
  ASSERT_TRUE(wantsRefinement(options));
  const PiecePolyline piece = polylineOf(box, 24, options);
  const RunPositions base = basePositions(piece, 24, options);
  const RunPositions refined = refinedPositions(piece, 24, options, base);
  expectRunsBetweenFixedPoints(piece, refined);
  for (size_t r = 0; r < refined.size(); ++r) EXPECT_GE(refined[r].size(), base[r].size());
  EXPECT_GT(panelTotal(refined), panelTotal(base));
  EXPECT_LE(panelTotal(refined), 3.25 * 24);
  // a panel on the bilge turns by its length / radius: the base panel over the bilge turns by
  // its full 90 deg; refined, the shortest panels are mid-bilge and turn by about
  // max_turn_per_panel_deg (10 deg), those at the bilge's ends, whose turning window reaches onto
  // the straight side, by at most 1.6 times that
  const double radius = 0.5, theta = options.max_turn_per_panel_deg * kPi / 180.0;
  const double bilge_start = piece.arc[1], bilge_end = piece.arc[9];
  const std::vector<double> on_bilge = panelLengthsWithin(refined, bilge_start, bilge_end);
  ASSERT_GE(on_bilge.size(), 6u);
  EXPECT_LE(longest(on_bilge) / radius, 1.6 * theta);
  const std::vector<double> all = panelLengthsWithin(refined, 0.0, piece.length());
  const double shortest = *std::min_element(all.begin(), all.end());
  EXPECT_NEAR(shortest, *std::min_element(on_bilge.begin(), on_bilge.end()), 1e-9);  // (or the mirror one)
  EXPECT_LE(shortest / radius, 1.15 * theta);
  // neighbouring panels differ by about panel_growth (20 %) at most
  for (const auto& run : refined)
    for (size_t i = 2; i < run.size(); ++i) {
      const double ratio = (run[i] - run[i - 1]) / (run[i - 1] - run[i - 2]);
      EXPECT_LE(std::max(ratio, 1.0 / ratio), 1.25) << "vertex " << i;
    }
  // the middle of the bottom: the base panel over straight_density
  const double bottom_mid = piece.arc[9] + 4.5;
  const std::vector<double> base_mid = panelLengthsWithin(base, bottom_mid - 1.0, bottom_mid + 1.0);
  const std::vector<double> refined_mid = panelLengthsWithin(refined, bottom_mid - 1.0, bottom_mid + 1.0);
  ASSERT_FALSE(base_mid.empty());
  ASSERT_FALSE(refined_mid.empty());
  EXPECT_LE(longest(refined_mid), 1.05 * longest(base_mid) / options.straight_density);
  // no refined panel is longer than the longest base panel
  EXPECT_LE(longest(panelLengthsWithin(refined, 0.0, piece.length())),
            longest(panelLengthsWithin(base, 0.0, piece.length())) * (1 + 1e-12));
}

TEST(SectionPanelling, ShortWavesShortenThePanelsNearTheWaterline) {
  // K = 20 1/m on the 1 m semicircle (K R = 20): near the surface the panels are limited to
  // wave_resolution / K = 2.5 mm times exp(K |z| / 2)
  const ContourPiece circle = semicircle(64);
  PanelOptions options;
  options.shortest_wave_number = 20.0;
  const PiecePolyline piece = polylineOf(circle, 48, options);
  const RunPositions base = basePositions(piece, 48, options);
  const RunPositions refined = refinedPositions(piece, 48, options, base);
  expectRunsBetweenFixedPoints(piece, refined);
  const std::vector<Vector2d> vertices = verticesAt(piece, refined, options);
  for (size_t i = 1; i < vertices.size(); ++i) {
    const double depth = -0.5 * (vertices[i].y() + vertices[i - 1].y());
    const double limit = options.wave_resolution / options.shortest_wave_number *
                         std::exp(0.5 * options.shortest_wave_number * depth);
    const double length = (vertices[i] - vertices[i - 1]).norm();
    if (limit < 0.5 * kPi / 48) {  // where it binds: below half the base panel
      EXPECT_LE(length, 1.2 * limit) << "panel " << i << " at depth " << depth;
    }
  }
  EXPECT_LE(panelTotal(refined), 3.25 * 48);
}

TEST(SectionPanelling, UnrefinedPiecesKeepTheirBasePositions) {
  // a semicircle at 48 panels turns by 3.75 deg per panel: nothing to refine
  const ContourPiece circle = semicircle(24);
  const PanelOptions options;
  const PiecePolyline piece = polylineOf(circle, 48, options);
  const RunPositions base = basePositions(piece, 48, options);
  EXPECT_EQ(refinedPositions(piece, 48, options, base), base);
  // hull cuts (follow_polyline) are not refined at all
  PanelOptions cut;
  cut.follow_polyline = true;
  EXPECT_FALSE(wantsRefinement(cut));
}

TEST(SectionPanelling, AZigzagAsksForNoMoreThanAboutThreeTimesTheBaseCount) {
  std::vector<Vector2d> pts{{-2.0, 0.0}};
  for (int i = 0; i <= 40; ++i) pts.emplace_back(-2.0 + 0.1 * i, -1.0 - 0.05 * (i % 2));
  pts.emplace_back(2.0, 0.0);
  const ContourPiece zigzag = validatedContour(SectionContour::singlePiece(pts)).pieces.front();
  PanelOptions options;
  options.corner_angle_deg = 89.0;  // the zigzag's turns (about 53 deg) are curvature, not corners
  options.max_turn_per_panel_deg = 0.1;
  const PiecePolyline piece = polylineOf(zigzag, 24, options);
  const int panels = std::max(24, static_cast<int>(piece.fixed.size()) - 1);
  const RunPositions base = basePositions(piece, panels, options);
  const RunPositions refined = refinedPositions(piece, panels, options, base);
  expectRunsBetweenFixedPoints(piece, refined);
  EXPECT_GT(panelTotal(refined), 2 * panels);
  EXPECT_LE(panelTotal(refined), 3.25 * panels);
}
