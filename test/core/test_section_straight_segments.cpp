// Straight segments stay straight: a heeled rectangle with small bilge radii,
// its sides given by two points or by many, gives the same panels and coefficients; the sparse
// input converges to the exact-polyline solution; the default discretisation meets 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <cstdio>
#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_geometry.hpp"
#include "drift_seakeeping/section_solver.hpp"

namespace ds = drift_seakeeping::core;
using Eigen::Vector2d;

namespace {

const ds::Water kWater{1025.0, 9.81};

// Rectangle B = 20 m with 1 m bilge radii, 10 m below and 5 m above the waterline upright, heeled
// by 10 deg (starboard side down) about the waterline centre and cut at z = 0. The sides and the
// bottom are sampled every `straight_step` metres (<= 0: only their end points), the quarter-circle
// bilges every `bilge_step` metres of arc. Points run from the starboard waterline under the body
// to the port waterline.
std::vector<Vector2d> heeledRectangle(double straight_step, double bilge_step, double heel_deg = 10.0) {
  const double half = 10.0, depth = 10.0, radius = 1.0, heel = heel_deg * ds::kPi / 180.0;
  const double c = std::cos(heel), s = std::sin(heel);
  auto heeled = [&](const Vector2d& p) { return Vector2d(p.x() * c - p.y() * s, p.x() * s + p.y() * c); };
  // the upright side y = -+half crosses the heeled waterline at z = -+half tan(heel)... solved below
  auto side_top = [&](double y) { return Vector2d(y, -y * s / c); };  // heeled z = y s + z c = 0
  std::vector<Vector2d> upright;
  auto line = [&](const Vector2d& a, const Vector2d& b, bool include_end) {
    const double length = (b - a).norm();
    const int n = straight_step > 0.0 ? std::max(1, static_cast<int>(std::ceil(length / straight_step))) : 1;
    for (int k = 0; k < n + (include_end ? 1 : 0); ++k) upright.push_back(a + (b - a) * (static_cast<double>(k) / n));
  };
  auto arc = [&](const Vector2d& centre, double from, double to) {
    const int n = std::max(2, static_cast<int>(std::ceil(radius * std::abs(to - from) / bilge_step)));
    for (int k = 0; k < n; ++k) {
      const double a = from + (to - from) * k / n;
      upright.push_back(centre + radius * Vector2d(std::cos(a), std::sin(a)));
    }
  };
  line(side_top(-half), {-half, -depth + radius}, false);
  arc({-half + radius, -depth + radius}, ds::kPi, 1.5 * ds::kPi);
  line({-half + radius, -depth}, {half - radius, -depth}, false);
  arc({half - radius, -depth + radius}, 1.5 * ds::kPi, 2.0 * ds::kPi);
  line({half, -depth + radius}, side_top(half), true);
  std::vector<Vector2d> points;
  for (const Vector2d& p : upright) points.push_back(heeled(p));
  points.front().y() = 0.0;
  points.back().y() = 0.0;
  return points;
}

ds::SectionContour contour(double straight_step, double bilge_step, double heel_deg = 10.0) {
  return ds::validatedContour(ds::SectionContour::singlePiece(heeledRectangle(straight_step, bilge_step, heel_deg)));
}

ds::SectionSolverOptions withPanels(int panels) {
  ds::SectionSolverOptions options;
  options.panels.panels = panels;
  return options;
}

const std::vector<double> kOmegas = {0.5, 1.0, 1.72};  // rad/s: lambda 250, 62 and 21 m

// The exact-polyline reference: the section given with a point every 5 cm along the sides and the
// bottom and every 2.5 cm along the bilges (the shape itself, to 3e-4 m of sagitta), solved with
// 192 and 384 panels of the plain base distribution (no adaptive refinement, so that the two
// distributions are similar and the error falls as h^2: the 192 -> 384 -> 768 steps of a44 at
// omega = 1.72 are 3070 and 798 kg m, ratio 3.8) and Richardson-extrapolated. It agrees with the
// extrapolation of 768 and 1536 panels to 0.004 % (a22-b44, a24, b24 at the three frequencies).
struct Reference {
  Eigen::Matrix3d added_mass, damping;
};
const std::vector<Reference>& references(double heel_deg = 10.0) {
  static std::map<double, std::vector<Reference>> cache;
  auto found = cache.find(heel_deg);
  if (found != cache.end()) return found->second;
  ds::SectionSolverOptions plain;
  plain.panels.max_turn_per_panel_deg = 0.0;
  plain.panels.straight_density = 1.0;
  ds::SectionSolverOptions fine_options = plain, medium_options = plain;
  fine_options.panels.panels = 384;
  medium_options.panels.panels = 192;
  const ds::SectionSolver fine(contour(0.05, 0.025, heel_deg), fine_options),
      medium(contour(0.05, 0.025, heel_deg), medium_options);
  std::vector<Reference> out;
  for (double omega : kOmegas) {
    const ds::SectionHydrodynamics f = fine.solve(omega, kWater), m = medium.solve(omega, kWater);
    out.push_back({f.added_mass + (f.added_mass - m.added_mass) / 3.0, f.damping + (f.damping - m.damping) / 3.0});
  }
  return cache.emplace(heel_deg, std::move(out)).first->second;
}

}  // namespace

// The heeled sides are exact straight lines: the polyline's first point, the bilge start and the
// panel vertices between them lie on one line, whether the side was given by 2 points or by one
// every 5 cm (or every 1.3 m); the panels, and so the coefficients, agree to round-off. The
// adaptive refinement counts the turning per input point on a grid of its own, so it sees the
// same bilges in all three and adds the same panels. One reading of the input differs: next to
// the two-point bottom the bilge's end chord (2.5 cm, 0.7 deg off the bottom's line) passes the
// collinearity test, whose tolerance scales with the 18 m chord to the bottom's far end, and
// counts as straight; next to a sampled bottom it belongs to the bilge's cubic. The cubic's end
// slope differs accordingly, and a refined vertex on the following chord moves by 4.7e-7 m (the
// chord's sagitta is 8e-5 m; the base vertices happen to miss these chords). Hence 1e-6 m between
// the two-point input and the others, 1e-9 m between the 5 cm and the 1.3 m ones.
TEST(StraightSegments, PanelsDoNotDependOnThePointDensityAlongStraightSides) {
  const ds::SectionContour sparse = contour(0.0, 0.025);
  const ds::SectionPanels reference = ds::makePanels(sparse, {});
  const ds::SectionPanels every_5cm = ds::makePanels(contour(0.05, 0.025), {});
  EXPECT_GT(reference.panelCount(), ds::PanelOptions().panels);  // refined (89 panels)
  for (double step : {0.05, 1.3}) {
    const ds::SectionPanels dense = ds::makePanels(contour(step, 0.025), {});
    ASSERT_EQ(dense.vertices.size(), reference.vertices.size()) << "step " << step;
    for (size_t i = 0; i < dense.vertices.size(); ++i) {
      EXPECT_LT((dense.vertices[i] - reference.vertices[i]).norm(), 1e-6) << "step " << step << " vertex " << i;
      EXPECT_LT((dense.vertices[i] - every_5cm.vertices[i]).norm(), 1e-9) << "step " << step << " vertex " << i;
    }
  }
  // every panel vertex on the starboard side lies on the side's line (distance below 1e-12 m)
  const Vector2d w = sparse.pieces[0].points[0], a = sparse.pieces[0].points[1];
  const Vector2d direction = (a - w).normalized();
  int on_side = 0;
  for (const Vector2d& v : reference.vertices) {
    const double along = (v - w).dot(direction);
    const Vector2d foot = w + along * direction;
    // vertices of the starboard side (the bottom and the port side lie metres away)
    if (along < 0.0 || along > (a - w).norm() || (v - foot).norm() > 0.5) continue;
    EXPECT_LT((v - foot).norm(), 1e-12) << "vertex " << v.transpose();
    ++on_side;
  }
  EXPECT_GE(on_side, 5);
  const ds::SectionSolver s_sparse(sparse), s_dense(contour(0.05, 0.025));
  const ds::SectionHydrodynamics h_sparse = s_sparse.solve(1.0, kWater), h_dense = s_dense.solve(1.0, kWater);
  for (int j = 0; j < 3; ++j)
    for (int l = 0; l < 3; ++l)
      EXPECT_NEAR(std::abs(h_sparse.added_mass(l, j) - h_dense.added_mass(l, j)), 0.0,
                  1e-8 * std::abs(h_dense.added_mass(j, j)) + 1e-8 * std::abs(h_dense.added_mass(l, l)));
}

// Long straight sides and small bilge radii against the exact polyline (references() above): the
// sparse input (sides and bottom by their two end points) must converge to it at the same rate:
// within 0.6 % at 96 panels, 0.2 % at 192 and 0.05 % at 384, for a22, a33, a44, b22, b33, b44 at
// omega = 0.5, 1.0, 1.72 rad/s. Before straight segments were kept straight, the sparse input
// converged to a bent shape instead: a22 0.8 %, a24 3.3 % and a44 2.0 % low at 384 panels
// (omega = 1.72). The base distribution is checked here (refinement off); the default one below.
TEST(StraightSegments, SparseSidesConvergeToTheExactPolyline) {
  const std::vector<std::pair<int, double>> steps = {{96, 6e-3}, {192, 2e-3}, {384, 5e-4}};
  for (size_t w = 0; w < kOmegas.size(); ++w) {
    const double omega = kOmegas[w];
    const Eigen::Matrix3d& a_ref = references()[w].added_mass;
    const Eigen::Matrix3d& b_ref = references()[w].damping;
    for (const auto& [panels, tolerance] : steps) {
      ds::SectionSolverOptions options = withPanels(panels);
      options.panels.max_turn_per_panel_deg = 0.0;
      options.panels.straight_density = 1.0;
      const ds::SectionSolver sparse(contour(0.0, 0.025), options);
      const ds::SectionHydrodynamics h = sparse.solve(omega, kWater);
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(h.added_mass(j, j), a_ref(j, j), tolerance * std::abs(a_ref(j, j)))
            << "a" << j + 2 << j + 2 << " omega " << omega << " panels " << panels;
        EXPECT_NEAR(h.damping(j, j), b_ref(j, j), tolerance * std::abs(b_ref(j, j)))
            << "b" << j + 2 << j + 2 << " omega " << omega << " panels " << panels;
      }
    }
  }
}

// The DEFAULT discretisation (what `section` uses without --panels) meets
// 0.5 % on this section, as it does on the semicircle. The old default (48 panels, two of them
// on each 1 m bilge at 44 deg each) left a44 2.0 % low at omega = 1.72 and b44 1.0 % at 0.5; the
// adaptive refinement (max_turn_per_panel_deg, straight_density, panel_growth; SECTION_SOLVER.md)
// puts 89 panels on it with the worst diagonal error 0.29 % (b44 at omega = 0.5). Tolerance: the
// issue's 0.5 %, against a reference good to 0.004 %. The off-diagonal a24, b24 are held to 0.5 %
// of sqrt(a22 a44) (measured: 0.2 %), where their own value passes through small numbers.
// And the cost stays bounded: fewer than 2 x 48 panels.
TEST(StraightSegments, DefaultDiscretisationMeetsHalfAPercent) {
  const ds::SectionSolver solver(contour(0.0, 0.025));
  const int panels = solver.panels().panelCount();
  EXPECT_GT(panels, ds::PanelOptions().panels);
  EXPECT_LT(panels, 2 * ds::PanelOptions().panels);
  const char* names[3] = {"22", "33", "44"};
  for (size_t w = 0; w < kOmegas.size(); ++w) {
    const double omega = kOmegas[w];
    const Eigen::Matrix3d& a_ref = references()[w].added_mass;
    const Eigen::Matrix3d& b_ref = references()[w].damping;
    const ds::SectionHydrodynamics h = solver.solve(omega, kWater);
    std::printf("default (%d panels), omega %.2f:", panels, omega);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(h.added_mass(j, j), a_ref(j, j), 5e-3 * std::abs(a_ref(j, j))) << "a" << names[j] << " omega " << omega;
      EXPECT_NEAR(h.damping(j, j), b_ref(j, j), 5e-3 * std::abs(b_ref(j, j))) << "b" << names[j] << " omega " << omega;
      std::printf(" a%s %+.2f %% b%s %+.2f %%", names[j], 100 * (h.added_mass(j, j) / a_ref(j, j) - 1), names[j],
                  100 * (h.damping(j, j) / b_ref(j, j) - 1));
    }
    const double a_scale = std::sqrt(std::abs(a_ref(0, 0) * a_ref(2, 2)));
    const double b_scale = std::sqrt(std::abs(b_ref(0, 0) * b_ref(2, 2)));
    EXPECT_NEAR(h.added_mass(0, 2), a_ref(0, 2), 5e-3 * a_scale) << "a24 omega " << omega;
    EXPECT_NEAR(h.damping(0, 2), b_ref(0, 2), 5e-3 * b_scale) << "b24 omega " << omega;
    std::printf(" a24 %+.2f %% b24 %+.2f %%\n", 100 * (h.added_mass(0, 2) / a_ref(0, 2) - 1),
                100 * (h.damping(0, 2) / b_ref(0, 2) - 1));
  }
}

// The upright variant (heel 0) of the same section. With the library's default panels (89) b33 at
// omega = 1.72 is 0.62 % low: there b33 is 1/300 of its value at omega = 0.5 (the flat bottom,
// 10 m down, barely radiates a 21 m wave), and the error sits in the waterline region, where the
// wave part of the potential varies over 1/K = 3.3 m. The `section` command names the request's
// shortest wave (PanelOptions::shortest_wave_number), which refines there (docs/theory/SECTION_SOLVER.md):
// then every diagonal is within the 0.5 % at the three frequencies (measured: 0.42 %),
// against the same kind of reference as above (good to 0.004 %); the heeled section too.
TEST(StraightSegments, ShortestWaveRefinementMeetsHalfAPercentUprightAndHeeled) {
  for (double heel : {0.0, 10.0}) {
    ds::SectionSolverOptions options;
    options.panels.shortest_wave_number = 1.72 * 1.72 / kWater.gravity;
    const ds::SectionSolver plain(contour(0.0, 0.025, heel)), solver(contour(0.0, 0.025, heel), options);
    const char* names[3] = {"22", "33", "44"};
    for (size_t w = 0; w < kOmegas.size(); ++w) {
      const double omega = kOmegas[w];
      const Reference& ref = references(heel)[w];
      const ds::SectionHydrodynamics h = solver.solve(omega, kWater), p = plain.solve(omega, kWater);
      std::printf("heel %2.0f deg, omega %.2f: default %d panels / with the shortest wave %d panels:", heel, omega,
                  plain.panels().panelCount(), solver.panels().panelCount());
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(h.added_mass(j, j), ref.added_mass(j, j), 5e-3 * std::abs(ref.added_mass(j, j)))
            << "a" << names[j] << " omega " << omega << " heel " << heel;
        EXPECT_NEAR(h.damping(j, j), ref.damping(j, j), 5e-3 * std::abs(ref.damping(j, j)))
            << "b" << names[j] << " omega " << omega << " heel " << heel;
        std::printf(" a%s %+.2f/%+.2f %% b%s %+.2f/%+.2f %%", names[j],
                    100 * (p.added_mass(j, j) / ref.added_mass(j, j) - 1),
                    100 * (h.added_mass(j, j) / ref.added_mass(j, j) - 1), names[j],
                    100 * (p.damping(j, j) / ref.damping(j, j) - 1), 100 * (h.damping(j, j) / ref.damping(j, j) - 1));
      }
      std::printf("\n");
    }
  }
}
