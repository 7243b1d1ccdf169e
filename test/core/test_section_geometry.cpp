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

// Faces the panels cannot tell apart (docs/validation/RELIABILITY.md, fuzz findings of 22 Dec): a contour
// that folds back on itself (faces meeting at under 0.57 deg), faces of one piece or of two
// pieces closer than 1e-5 of the section's size, and a plate thinner than 1e-7 of its girth
// squared are refused with a message that names the place.
TEST(SectionGeometry, FacesThePanelsCannotTellApartAreRefusedByName) {
  // a keel spike of no thickness: out to (0, -1.5) and back along the same line
  expectRejected(SectionContour::singlePiece({{-1, 0}, {-1, -1}, {0, -1}, {0, -1.5}, {0, -1}, {1, -1}, {1, 0}}),
                 "contour folds back on itself at point 3 (y=0, z=-1.5): the faces either side of it meet at 0 deg");
  // a keel fin whose faces meet at 0.3 deg (energy identity off by 0.8 % with 60 panels, 7 % at 0.1 deg)
  const double half = 0.5 * std::tan(0.5 * 0.3 * kPi / 180.0);
  expectRejected(SectionContour::singlePiece({{-1, 0}, {-1, -1}, {-half, -1}, {0, -1.5}, {half, -1}, {1, -1}, {1, 0}}),
                 "folds back on itself at point 3");
  // fuzz crash bd5ed08: a spike at y = 0 whose two faces meet at 1e-6 deg (points 3 and 5 are 1.6e-8 m apart)
  expectRejected(SectionContour::singlePiece({{1.61292777e-58, 0.0},
                                              {-0.923879533, -0.382675803},
                                              {-0.707106781, -0.707106781},
                                              {-0.382683293, -0.923879533},
                                              {-6.12323398e-17, -0.70703125},
                                              {-0.382683277, -0.923879533},
                                              {-6.12323398e-17, -1.0},
                                              {0.210940439, -5.83928577e-06},
                                              {1.0, -1.19668815e-16}}),
                 "folds back on itself at point 4");
  // fuzz crash cd152ca: a closed sliver 1.8e-6 m long whose faces meet at 1.0e-4 rad (cond(D) ~ 1e16)
  SectionContour sliver;
  sliver.pieces.push_back({{{2.55551962e-310, -1.83237717e-06},
                            {-1.83255065e-06, -1.79139874e-06},
                            {-4.73733053e-10, -1.83255065e-06},
                            {-1.58250067e-83, -1.83627594e-06}},
                           true});
  expectRejected(sliver, "the closed contour folds back on itself at point");
  // a slot 2e-7 m wide cut 0.5 m up into the keel of a 2 m box (clearance 2e-5 m)
  expectRejected(SectionContour::singlePiece(
                     {{-1, 0}, {-1, -1}, {-1e-7, -1}, {-1e-7, -0.5}, {1e-7, -0.5}, {1e-7, -1}, {1, -1}, {1, 0}}),
                 "section contour nearly touches itself: segment 1 of contour (y=-1, z=-1)-(y=-1e-07, z=-1) comes "
                 "within 2e-07 m of segment 4");
  // twin hulls 1e-7 m apart
  SectionContour twins = SectionContour::singlePiece({{-1, 0}, {-1, -1}, {-5e-8, -1}, {-5e-8, 0}});
  twins.pieces.push_back({{{5e-8, 0}, {5e-8, -1}, {1, -1}, {1, 0}}, false});
  expectRejected(twins, "nearly touches itself: segment 1 of contour piece 0");
  // a closed plate 1e-7 m thick and 1 m long: its long faces are joined by 1e-7 m ends, so they
  // are one face, and it is the fullness rule (area / girth^2 = 2.5e-8 < 1e-7) that refuses it
  SectionContour plate = box();
  plate.pieces.push_back({{{-0.5, -2}, {0.5, -2}, {0.5, -2 + 1e-7}, {-0.5, -2 + 1e-7}}, true});
  expectRejected(plate, "closed contour piece 1 encloses (almost) no area");
}

// What the limits leave in is solved properly: a keel fin whose faces meet at 1 deg (1.7 times
// the angle limit) and a slot 2e-4 m wide (10 times the clearance) satisfy the energy identity
// (damping = radiated energy) and Haskind = direct diffraction to 0.5 % with 60 panels (the
// plain box: 0.2 %; the fin measured 0.2 %), and the slot, which holds no moving fluid, changes
// the box's heave added mass and damping by under 1 %.
TEST(SectionGeometry, SharpButResolvableFeaturesSolveConsistently) {
  Water water;
  water.density = 1.0;
  water.gravity = 1.0;
  const double omega = 1.0;  // omega^2 B / 2g = 1 for the 2 m box: a mid-range frequency
  auto consistency = [&](const SectionContour& c, const char* what) {
    SectionSolverOptions options;
    options.panels.panels = 60;
    const SectionSolver solver(validatedContour(c), options);
    const SectionHydrodynamics h = solver.solve(omega, water);
    EXPECT_LT((h.damping - h.damping_from_kochin).cwiseAbs().maxCoeff(), 5e-3 * h.damping.cwiseAbs().maxCoeff())
        << what;
    for (int direction : {+1, -1}) {
      const Vector3cd direct = solver.solveDiffraction(omega, water, direction).exciting_force;
      const Vector3cd& haskind = direction > 0 ? h.exciting_force_towards_plus_y : h.exciting_force_towards_minus_y;
      EXPECT_LT((direct - haskind).cwiseAbs().maxCoeff(), 5e-3 * haskind.cwiseAbs().maxCoeff()) << what;
    }
    return h;
  };
  const double half = 0.5 * std::tan(0.5 * 1.0 * kPi / 180.0);  // half-width at the fin's root
  consistency(SectionContour::singlePiece({{-1, 0}, {-1, -1}, {-half, -1}, {0, -1.5}, {half, -1}, {1, -1}, {1, 0}}),
              "1 deg fin");
  const SectionHydrodynamics plain = consistency(box(), "box");
  const SectionHydrodynamics slotted = consistency(
      SectionContour::singlePiece({{-1, 0}, {-1, -1}, {-1e-4, -1}, {-1e-4, -0.5}, {1e-4, -0.5}, {1e-4, -1}, {1, -1}, {1, 0}}),
      "2e-4 m slot");
  EXPECT_NEAR(slotted.added_mass(1, 1), plain.added_mass(1, 1), 1e-2 * plain.added_mass(1, 1));
  EXPECT_NEAR(slotted.damping(1, 1), plain.damping(1, 1), 1e-2 * plain.damping(1, 1));
}

// What the geometric rules let through can still be too thin for its panels: fuzz crash 7acbd6a,
// a 466 m wide open piece whose faces meet at 0.94 deg (above the angle limit) and are panelled
// about 14 m long, so that over most of the wedge the gap between the faces is a fraction of a
// panel, gives cond(D) ~ 8e6 at omega = 1 rad/s. The solver refuses it by name (GeometryError,
// not a crash or a silent loss of accuracy): its normal equations' rcond is 8.5e-15, under 1e-13.
TEST(SectionGeometry, SectionsTooThinForTheirPanelsAreRefusedByTheSolver) {
  SectionContour wedge;
  wedge.pieces.push_back({{{-2.0, 8.0947715414629834e-320},
                           {2.0009918212890625, -1.037841796875},
                           {-2.625, -1.1249999999999998},
                           {464.0, 3.1620201333839779e-322}},
                          false});
  wedge.pieces.push_back({{{0.0, -124.0}, {-64.000183120370025, -4.0000038146972647}, {-1.0, -4.0}}, true});
  SectionSolverOptions options;
  options.panels.panels = 40;
  const SectionSolver solver(validatedContour(wedge), options);
  try {
    solver.solve(1.0, Water());
    FAIL() << "the wedge was solved";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("faces that its panels cannot tell apart"), std::string::npos) << e.what();
  }
}
