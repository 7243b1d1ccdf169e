// Section geometry: every rejection names the problem; valid contours are oriented and resampled
// so that the panelled shape keeps the input's area and corners.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drift_seakeeping/section_geometry.hpp"
#include "drift_seakeeping/section_solver.hpp"

using namespace drift_seakeeping::core;
using Eigen::Vector2d;

namespace {

// Expects validatedContour to throw a GeometryError whose message contains `words`.
void expectRejected(const SectionContour& contour, const std::string& words) {
  try {
    validatedContour(contour);
    FAIL() << "accepted a contour that should fail with '" << words << "'";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << "message was: " << e.what();
  }
}

SectionContour box() { return SectionContour::singlePiece({{-1, 0}, {-1, -1}, {1, -1}, {1, 0}}); }

}  // namespace

TEST(SectionGeometry, RejectsBadContoursWithAClearMessage) {
  expectRejected(SectionContour::singlePiece({{-1, 0}, {1, 0}}), "at least 3");
  expectRejected(SectionContour::singlePiece({{-1, 0}, {0, std::nan("")}, {1, 0}}), "not a finite number");
  expectRejected(SectionContour::singlePiece({{-1, 0}, {0, 0.5}, {1, 0}}), "above the waterline");
  expectRejected(SectionContour::singlePiece({{-1, -0.2}, {0, -1}, {1, 0}}), "must start on the waterline");
  expectRejected(SectionContour::singlePiece({{-1, 0}, {0, -1}, {1, -0.1}}), "must end on the waterline");
  expectRejected(SectionContour::singlePiece({{-1, 0}, {-0.5, -1}, {0, 0}, {0.5, -1}, {1, 0}}), "touches the waterline");
  expectRejected(SectionContour::singlePiece({{0, 0}, {-1, -1}, {1, -1}, {0, 0}}), "coincide");
  // a figure-of-eight: the polyline crosses itself
  expectRejected(SectionContour::singlePiece({{-1, 0}, {1, -1}, {-1, -1}, {1, 0}}), "intersects itself");
  // closed piece reaching the waterline
  SectionContour bulb;
  bulb.pieces.push_back({{{-1, -1}, {1, -1}, {0, 0}}, true});
  expectRejected(bulb, "fully submerged");
  // two surface-piercing pieces overlapping at the waterline
  SectionContour two = box();
  two.pieces.push_back({{{0.5, 0}, {0.5, -2}, {3, -2}, {3, 0}}, false});
  expectRejected(two, "intersects itself");
  expectRejected(SectionContour(), "no points");
  // a section far below the solver's resolution (fuzz_section_geometry: 1e-137 m passed every
  // relative check and made the boundary-integral system singular); 1 mm is accepted
  expectRejected(SectionContour::singlePiece({{-1e-9, 0}, {0, -1e-9}, {1e-9, 0}}), "smaller than the 1e-06 m");
  EXPECT_NO_THROW(validatedContour(SectionContour::singlePiece({{-1e-3, 0}, {0, -1e-3}, {1e-3, 0}})));
}

TEST(SectionGeometry, OrientsFromStarboardToPortAndCountsArea) {
  // given from port to starboard: reversed so the body lies on the left
  const SectionContour c = validatedContour(SectionContour::singlePiece({{1, 0}, {1, -1}, {-1, -1}, {-1, 0}}));
  EXPECT_DOUBLE_EQ(c.pieces[0].points.front().x(), -1.0);
  EXPECT_DOUBLE_EQ(c.area(), 2.0);
  EXPECT_DOUBLE_EQ(c.waterlineBreadth(), 2.0);
  // a clockwise submerged loop is turned counter-clockwise
  SectionContour loop;
  loop.pieces.push_back({{{-1, -1}, {-1, -2}, {1, -2}, {1, -1}}, true});
  loop.pieces[0].points = {{-1, -1}, {1, -1}, {1, -2}, {-1, -2}};  // clockwise
  const SectionContour v = validatedContour(loop);
  double twice = 0.0;
  const auto& p = v.pieces[0].points;
  for (size_t i = 0; i < p.size(); ++i) twice += p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x();
  EXPECT_GT(twice, 0.0);
}

TEST(SectionGeometry, PanelsKeepCornersAreaAndClusterAtTheWaterline) {
  const SectionPanels panels = makePanels(validatedContour(box()), PanelOptions());
  EXPECT_EQ(panels.panelCount(), PanelOptions().panels);
  // the polygon of a box is represented exactly when its corners are kept as vertices
  EXPECT_NEAR(panels.area, 2.0, 1e-12);
  int corners_found = 0;
  for (const auto& v : panels.vertices)
    if ((v - Vector2d(-1, -1)).norm() < 1e-12 || (v - Vector2d(1, -1)).norm() < 1e-12) ++corners_found;
  EXPECT_EQ(corners_found, 2);
  // the waterline panels are shorter than the mid-bottom ones (clustering)
  EXPECT_LT(panels.lengths.front(), 0.6 * panels.lengths[panels.panelCount() / 2]);
  // normals point out of the body: down on the bottom, outwards on the sides
  EXPECT_NEAR(panels.normals[panels.panelCount() / 2].y(), -1.0, 1e-12);
  EXPECT_NEAR(panels.normals.front().x(), -1.0, 1e-12);
  EXPECT_EQ(panels.lid_points.size(), 5u);
  for (const auto& lid : panels.lid_points) {
    EXPECT_EQ(lid.y(), 0.0);
    EXPECT_GT(lid.x(), -1.0);
    EXPECT_LT(lid.x(), 1.0);
  }
}

TEST(SectionGeometry, SmoothContoursAreResampledAlongTheCurve) {
  // a semicircle given by only 12 points: the monotone-cubic resampling puts the panel vertices
  // within 3e-3 R of the true circle (the chord polygon is off by up to 1 - cos(7.5 deg) = 8.6e-3;
  // the cubic's error is largest next to the extremum of z at the keel, where it is flattened)
  std::vector<Vector2d> pts;
  for (int i = 0; i <= 12; ++i) pts.emplace_back(-std::cos(kPi * i / 12), -std::sin(kPi * i / 12));
  const SectionPanels panels = makePanels(validatedContour(SectionContour::singlePiece(pts)), PanelOptions());
  for (const auto& v : panels.vertices) EXPECT_NEAR(v.norm(), 1.0, 3e-3);
}

TEST(SectionGeometry, SolverHandlesSeveralPieces) {
  // a surface-piercing box and a submerged closed "bulb" below it: both are panelled; the energy
  // identity and Haskind = direct diffraction hold for the two-body section; the heave-sway
  // coupling of the symmetric arrangement is at the level of the asymmetry of the ring's panels
  // (15 uniform panels starting at its rightmost point are not mirror-symmetric): < 1e-3
  SectionContour c = box();
  std::vector<Vector2d> ring;
  for (int i = 0; i < 24; ++i) ring.emplace_back(0.4 * std::cos(2 * kPi * i / 24), -2.0 + 0.4 * std::sin(2 * kPi * i / 24));
  c.pieces.push_back({ring, true});
  const SectionSolver solver(c);
  EXPECT_EQ(solver.panels().lid_points.size(), 5u);  // lid only on the surface-piercing piece
  Water water;
  water.density = 1.0;
  water.gravity = 1.0;
  const SectionHydrodynamics h = solver.solve(1.0, water);
  EXPECT_LT(std::abs(h.added_mass(0, 1)), 1e-3 * std::abs(h.added_mass(1, 1)));
  EXPECT_LT((h.damping - h.damping_from_kochin).cwiseAbs().maxCoeff(), 5e-3 * h.damping.cwiseAbs().maxCoeff());
  for (int direction : {+1, -1}) {
    const Vector3cd direct = solver.solveDiffraction(1.0, water, direction).exciting_force;
    const Vector3cd& haskind = direction > 0 ? h.exciting_force_towards_plus_y : h.exciting_force_towards_minus_y;
    EXPECT_LT((direct - haskind).cwiseAbs().maxCoeff(), 5e-3 * haskind.cwiseAbs().maxCoeff());
  }
}
