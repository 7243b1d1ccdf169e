// The hull surface between offsets: a planar side and a hard chine are
// reproduced exactly between the stations, not bulged by the interpolation along x nor chamfered
// by the girth parametrisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace ds = drift_seakeeping::core;
using Eigen::Vector2d;

namespace {

// Hard-chine hull, draft 5 m: a straight bottom from the keel (0, 0) to the chine (b(x), 1) and a
// vertical side above it. The chine half-breadth b grows linearly from 6 m at the transom x = 0
// to 10 m at x = 40 (a planar, tapered side) and stays 10 m to the bow face at x = 100 (a knuckle
// in plan view at x = 40). Stations unevenly spaced.
double chineHalfBreadth(double x) { return x < 40.0 ? 6.0 + 0.1 * x : 10.0; }

ds::HullGeometry hardChineGeometry(double chine_height = 1.0) {
  ds::HullGeometry hull;
  hull.name = "hard chine test hull";
  hull.length_between_perpendiculars = 100.0;
  hull.draft = 5.0;
  for (double x : {0.0, 10.0, 20.0, 40.0, 70.0, 100.0}) {
    const double b = chineHalfBreadth(x);
    hull.sections.push_back({x, {0.0, b, b}, {0.0, chine_height, 8.0}});
  }
  return hull;
}

// Distance of p from the exact half-section (keel - chine - waterline polygon) at x.
double distanceFromExactSection(double x, const Vector2d& p) {
  const double b = chineHalfBreadth(x);
  auto segment_distance = [&](const Vector2d& a, const Vector2d& c) {
    const Vector2d e = c - a;
    const double t = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (a + t * e - p).norm();
  };
  return std::min(segment_distance({0.0, 0.0}, {b, 1.0}), segment_distance({b, 1.0}, {b, 5.0}));
}

}  // namespace

// Every point of the interpolated half-section lies on the exact section, and the chine is one
// of its points, at every x (between stations too). Before, the PCHIP along x bent the tapered
// side between x = 20 and 40 (slope forced to 0 at the knuckle: up to 0.3 m outwards) and the
// chord-length girth fractions (chine at u = 0.60 at the transom, 0.72 amidships) joined the
// chine of one station to a bottom point of the next: a chamfer.
TEST(HullSurface, PlanarSideAndHardChineAreExactBetweenStations) {
  const ds::Hull hull(hardChineGeometry());
  for (double x = 0.0; x <= 100.0; x += 0.7) {
    const std::vector<Vector2d> half = hull.halfSection(x);
    ASSERT_FALSE(half.empty()) << "x " << x;
    double worst = 0.0, chine = 1e300;
    for (const Vector2d& p : half) {
      worst = std::max(worst, distanceFromExactSection(x, p));
      chine = std::min(chine, (p - Vector2d(chineHalfBreadth(x), 1.0)).norm());
    }
    EXPECT_LT(worst, 1e-9) << "x " << x;
    EXPECT_LT(chine, 1e-9) << "x " << x << ": the chine is not a point of the section";
    EXPECT_NEAR(hull.waterlineHalfBreadth(x), chineHalfBreadth(x), 1e-9) << "x " << x;
  }
}

// The mesh encloses exactly the hull's volume when the surface is made of planes: with a flat
// bottom (chine height 0, the bilge a hard 90 deg corner at girth fraction b/(b + 5), 0.55 to
// 0.67) the sections have area 10 b(x), V = 10 (int_0^40 (6 + 0.1 x) dx + 60 x 10) = 9200 m^3 and
// the waterplane 2 (320 + 600) = 1840 m^2. (With deadrise the bottom y = z b(x) is twisted, and
// its flat mesh triangles differ from it by 1e-5 of the volume.) The strips at beta = 0, 5 and
// -10 deg integrate it to 0.1 % (midpoint rule; the transom and bow faces resolved, item 4).
TEST(HullSurface, TaperedBoxVolumeIsExact) {
  const ds::Hull hull(hardChineGeometry(0.0));
  EXPECT_NEAR(hull.mesh().volumeMoments().volume, 9200.0, 1e-9 * 9200.0);
  for (double drift_deg : {0.0, 5.0, -10.0}) {
    const ds::StripSet set = ds::buildStrips(hull, drift_deg * ds::kPi / 180.0, ds::kDefaultStripCount, 50.0);
    EXPECT_NEAR(set.integratedVolume(), 9200.0, 1e-3 * 9200.0) << "beta " << drift_deg;
    EXPECT_NEAR(set.integratedWaterplaneArea(), 1840.0, 1e-3 * 1840.0) << "beta " << drift_deg;
  }
}

// The girth rows the smooth plane cuts intersect (strip_sections.hpp, docs/theory/SECTIONS.md section
// 3) are the half-sections: bitwise halfSection(x)[m] at every x (the height clamp included), on
// the shipped hulls and the hard-chine hull; their slope is the x-derivative of the half-breadth
// (against central differences of 1e-4 m, whose truncation error is below 1e-7 for these cubics)
// and never exceeds maxRowSlope().
TEST(HullSurface, GirthRowsAreTheHalfSections) {
  std::vector<ds::HullGeometry> hulls = {hardChineGeometry()};
  for (const char* file : {"s175.yaml", "wigley_iii.yaml", "box_barge.yaml"})
    hulls.push_back(ds::loadHullDescription(std::string(DS_CONFIG_DIR) + "/" + file).hull);
  for (const ds::HullGeometry& geometry : hulls) {
    const ds::Hull hull(geometry);
    ASSERT_TRUE(hull.hasSmoothSurface());
    std::vector<double> xs = hull.meshStations();
    const double length = hull.xFore() - hull.xAft();
    for (int i = 0; i <= 997; ++i) xs.push_back(hull.xAft() + length * i / 997.0);
    double largest_slope = 0.0;
    for (double x : xs) {
      const std::vector<Vector2d> half = hull.halfSection(x);
      const size_t interval = hull.surfaceInterval(x);
      for (size_t m = 0; m < half.size(); ++m) {
        double slope = 0.0;
        EXPECT_EQ(hull.rowHalfBreadth(m, x, interval, &slope), half[m].x()) << geometry.name << " x " << x << " row " << m;
        EXPECT_EQ(hull.rowHeight(m, x, interval), half[m].y()) << geometry.name << " x " << x << " row " << m;
        largest_slope = std::max(largest_slope, std::abs(slope));
        const double d = 1e-4;
        if (x - d < hull.xAft() || x + d > hull.xFore() || hull.surfaceInterval(x - d) != interval ||
            hull.surfaceInterval(x + d) != interval)
          continue;
        const double central = (hull.rowHalfBreadth(m, x + d, interval) - hull.rowHalfBreadth(m, x - d, interval)) / (2 * d);
        EXPECT_NEAR(slope, central, 1e-6 * (1.0 + std::abs(slope))) << geometry.name << " x " << x << " row " << m;
      }
    }
    std::printf("%s: %zu girth rows, largest row slope %.4f (sampled %.4f)\n", geometry.name.c_str(),
                hull.girthFractions().size(), hull.maxRowSlope(), largest_slope);
    EXPECT_LE(largest_slope, hull.maxRowSlope() * (1.0 + 1e-12));
    EXPECT_GE(largest_slope, 0.9 * hull.maxRowSlope());  // a bound, but not a loose one
  }
}
