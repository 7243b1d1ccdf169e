// Panels of hull-mesh cuts (docs/theory/SECTION_SOLVER.md, "Hull cuts"): a sliver segment does not make
// a corner, and PanelOptions::follow_polyline puts every vertex on the input polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_geometry.hpp"

using namespace drift_seakeeping::core;
using Eigen::Vector2d;

namespace {

// Half circle of radius 5 m below the waterline, starboard to port, `count` segments.
std::vector<Vector2d> halfCircle(int count) {
  std::vector<Vector2d> points;
  for (int i = 0; i <= count; ++i) {
    const double t = kPi * i / count;
    points.emplace_back(-5.0 * std::cos(t), -5.0 * std::sin(t));
  }
  return points;
}

double distanceToPolygon(const Vector2d& p, const std::vector<Vector2d>& polygon) {
  double best = 1e300;
  for (size_t i = 0; i + 1 < polygon.size(); ++i) {
    const Vector2d a = polygon[i], d = polygon[i + 1] - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

}  // namespace

// A cut plane that passes 1 um from a mesh vertex leaves a 1 um segment whose direction is set by
// one triangle's tilt: here it turns by 80 deg against its neighbours. The turning over the window
// (1e-3 of the girth, 16 mm) is 1.8 deg, so no corner appears. Following the polygon (hull cuts),
// the panels then move by the sliver's size; with the default cubic by the cubic's local response
// to the sliver's slope (measured 7e-5 m). A corner would pin a vertex there and re-cluster the
// panels towards it: without the window the vertices move by 1.4 m here.
TEST(SectionHullCuts, SliverSegmentDoesNotMakeACorner) {
  const std::vector<Vector2d> clean = halfCircle(60);
  std::vector<Vector2d> with_sliver = clean;
  const Vector2d at = clean[17], tangent = (clean[18] - clean[16]).normalized();
  const Vector2d normal(-tangent.y(), tangent.x());
  with_sliver.insert(with_sliver.begin() + 18, at + 1e-6 * (0.17 * tangent + normal));
  for (bool follow : {true, false}) {
    PanelOptions options;
    options.follow_polyline = follow;
    const SectionPanels a = makePanels(validatedContour(SectionContour::singlePiece(clean)), options);
    const SectionPanels b = makePanels(validatedContour(SectionContour::singlePiece(with_sliver)), options);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    double moved = 0.0;
    for (size_t i = 0; i < a.vertices.size(); ++i) moved = std::max(moved, (a.vertices[i] - b.vertices[i]).norm());
    EXPECT_LT(moved, follow ? 1e-5 : 1e-3) << "follow_polyline " << follow;
  }
}

// With follow_polyline the vertices lie on a C1 cubic through the input points (Hermite in arc
// length, tangents from the chords over two segments): on a coarse polygon of a half circle (12
// segments, sagitta 5 m (1 - cos(pi/24)) ~ 4 cm) they are within 5 mm of the circle itself
// (measured 0.7 mm), and panel ends at the input points' arc lengths are the input points.
TEST(SectionHullCuts, FollowPolylineVerticesLieOnACurveThroughThePoints) {
  const std::vector<Vector2d> coarse = halfCircle(12);
  PanelOptions options;
  options.panels = 40;
  options.follow_polyline = true;
  const SectionPanels on = makePanels(validatedContour(SectionContour::singlePiece(coarse)), options);
  double off_circle = 0.0, off_polygon = 0.0;
  for (const Vector2d& v : on.vertices) {
    off_circle = std::max(off_circle, std::abs(v.norm() - 5.0));
    off_polygon = std::max(off_polygon, distanceToPolygon(v, coarse));
  }
  std::printf("follow_polyline on a 12-segment half circle: %.2e m from the circle, %.2e m from the polygon\n", off_circle,
              off_polygon);
  EXPECT_LT(off_circle, 5e-3);
  EXPECT_GT(off_polygon, 1e-2);  // it does not follow the polygon's straight segments
  for (const Vector2d& v : on.vertices) EXPECT_LE(v.y(), 0.0);
  // 12 panels, uniform (no clustering) on a uniform polygon: every vertex is an input point
  options.panels = 12;
  options.waterline_clustering = 0.0;
  const SectionPanels same = makePanels(validatedContour(SectionContour::singlePiece(coarse)), options);
  ASSERT_EQ(same.vertices.size(), coarse.size());
  for (size_t i = 0; i < coarse.size(); ++i) EXPECT_LT((same.vertices[i] - coarse[i]).norm(), 1e-12) << i;
}

// The vertices move smoothly when the input points slide along the section (as the points of a
// plane cut slide along the hull's girth rows when the drift angle changes): points on a half
// circle at angles pi g(k/n), g(u) = u + tau u (1 - u), tau in [0, 0.2]. Along the polygon itself
// a vertex's path turns by a segment's turning angle (15 deg here) whenever it passes an input
// point: second differences of about 0.26 times the first differences, at any step. On the C1
// cubic a path is smooth between such passages and its second differences fall with the step
// (a passage changes only its curvature). Measured ratio second / first difference: 1.3e-2 at
// a step of 1e-3 and 1.3e-3 at 1e-4.
TEST(SectionHullCuts, FollowPolylineVerticesMoveSmoothlyWithThePoints) {
  PanelOptions options;
  options.panels = 24;
  options.follow_polyline = true;
  const int n = 12;
  auto vertices = [&](double tau) {
    std::vector<Vector2d> points;
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n, t = kPi * (u + tau * u * (1.0 - u));
      points.emplace_back(-5.0 * std::cos(t), -5.0 * std::sin(t));
    }
    return makePanels(validatedContour(SectionContour::singlePiece(points)), options).vertices;
  };
  double ratio[2] = {0.0, 0.0};
  const double steps[2] = {1e-3, 1e-4};
  for (int s = 0; s < 2; ++s) {
    std::vector<std::vector<Vector2d>> path;
    const int count = static_cast<int>(std::lround(0.2 / steps[s]));
    for (int j = 0; j <= count; ++j) path.push_back(vertices(j * steps[s]));
    double first = 0.0, second = 0.0;
    for (size_t j = 1; j + 1 < path.size(); ++j)
      for (size_t i = 0; i < path[j].size(); ++i) {
        first = std::max(first, (path[j + 1][i] - path[j][i]).norm());
        second = std::max(second, (path[j + 1][i] - 2.0 * path[j][i] + path[j - 1][i]).norm());
      }
    ratio[s] = second / first;
    std::printf("step %.0e: largest first difference %.3e m, second %.3e m (ratio %.2e)\n", steps[s], first, second,
                ratio[s]);
    EXPECT_GT(first, 0.03 * steps[s]);  // the vertices do move (about 0.067 m per unit tau)
  }
  EXPECT_LT(ratio[0], 0.05);             // far from a kink's 0.26
  EXPECT_LT(ratio[1], 0.2 * ratio[0]);  // and falling with the step
}
