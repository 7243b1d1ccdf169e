// Panels of hull-mesh cuts (docs/SECTION_SOLVER.md, "Hull cuts"): a sliver segment does not make
// a corner, and PanelOptions::follow_polyline puts every vertex on the input polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// With follow_polyline every vertex lies on the input polygon (to round-off); the monotone cubic
// of the default rounds a coarse polygon outwards by its sagitta, here 5 m (1 - cos(pi/24)) ~ 4 cm.
TEST(SectionHullCuts, FollowPolylineKeepsVerticesOnThePolygon) {
  const std::vector<Vector2d> coarse = halfCircle(12);
  PanelOptions options;
  options.panels = 40;
  options.follow_polyline = true;
  const SectionPanels on = makePanels(validatedContour(SectionContour::singlePiece(coarse)), options);
  double off = 0.0;
  for (const Vector2d& v : on.vertices) off = std::max(off, distanceToPolygon(v, coarse));
  EXPECT_LT(off, 1e-12);
  options.follow_polyline = false;
  const SectionPanels curved = makePanels(validatedContour(SectionContour::singlePiece(coarse)), options);
  double curved_off = 0.0;
  for (const Vector2d& v : curved.vertices) curved_off = std::max(curved_off, distanceToPolygon(v, coarse));
  EXPECT_GT(curved_off, 1e-3);  // the default does round the polygon (so the first check can fail)
}
