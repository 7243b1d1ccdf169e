// Ordinary and drift-angle (ASM) strip sections: integral invariants, validity of every contour,
// mirror symmetry, exact box cuts, end cuts, submerged bulb pieces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace ds = drift_seakeeping::core;

namespace {

const std::string kConfigDir = DS_CONFIG_DIR;

double degrees(double deg) { return deg * ds::kPi / 180.0; }

struct LoadedHull {
  ds::HullDescription description;
  ds::Hull hull;
  ds::Hydrostatics hydrostatics;

  explicit LoadedHull(const std::string& file)
      : description(ds::loadHullDescription(kConfigDir + "/" + file)),
        hull(description.hull),
        hydrostatics(ds::computeHydrostatics(hull, description.mass, description.water)) {}
};

const LoadedHull& s175() {
  static const LoadedHull hull("s175.yaml");
  return hull;
}

const std::vector<std::string> kHullFiles = {"s175.yaml", "wigley_i.yaml", "wigley_iii.yaml", "box_barge.yaml"};
const std::vector<double> kDriftDegrees = {0.0, 5.0, -5.0, 10.0, -10.0};

// The mirror image (s -> -s) of a piece, in the orientation validatedContour gives it.
ds::ContourPiece mirrored(const ds::ContourPiece& piece) {
  ds::ContourPiece m = piece;
  for (auto& p : m.points) p.x() = -p.x();
  std::reverse(m.points.begin(), m.points.end());
  return m;
}

// True when the two pieces are bitwise equal (closed loops may start at another point).
bool samePiece(const ds::ContourPiece& a, const ds::ContourPiece& b) {
  if (a.closed != b.closed || a.points.size() != b.points.size()) return false;
  const size_t n = a.points.size();
  for (size_t shift = 0; shift < (a.closed ? n : 1); ++shift) {
    bool equal = true;
    for (size_t k = 0; k < n && equal; ++k) equal = a.points[k] == b.points[(k + shift) % n];
    if (equal) return true;
  }
  return false;
}

// Exact chord of the line xi' = position (from x_ref) through the rectangle 0 <= x <= L, |y| <= B/2.
double boxChord(double L, double B, double beta, double x_ref, double position) {
  // points x = x_ref + position cos b - s sin b, y = position sin b + s cos b
  const double c = std::cos(beta), s = std::sin(beta);
  double lo = -1e300, hi = 1e300;
  auto clip = [&](double value_at_0, double slope, double min, double max) {  // min <= v0 + slope s <= max
    if (slope == 0.0) {
      if (value_at_0 < min || value_at_0 > max) lo = 1e300;
      return;
    }
    double a = (min - value_at_0) / slope, b = (max - value_at_0) / slope;
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  };
  clip(x_ref + position * c, -s, 0.0, L);
  clip(position * s, c, -0.5 * B, 0.5 * B);
  return std::max(0.0, hi - lo);
}

}  // namespace

// Sum of section areas x spacing = displaced volume and sum of waterline breadths x spacing =
// waterplane area (FORMULATION.md §3.5), to 0.5 % at 30 strips, for every hull and drift angle. The
// midpoint rule on each interval between the along-track breakpoints (hull ends and end-face
// extremes) converges as O(spacing^2) wherever the sectional-area curve is smooth; the mesh volume
// and waterplane area are the references (the same surface). The square-ended box barge, whose
// end ramps the breakpoints resolve, is checked more tightly below.
TEST(StripSections, IntegralsEqualVolumeAndWaterplaneArea) {
  for (const std::string& file : kHullFiles) {
    const LoadedHull h(file);
    const int strips = ds::kDefaultStripCount;
    for (double drift_deg : kDriftDegrees) {
      const ds::StripSet set = ds::buildStrips(h.hull, degrees(drift_deg), strips, h.description.mass.lcg);
      const double volume_error = set.integratedVolume() / h.hydrostatics.volume - 1.0;
      const double area_error = set.integratedWaterplaneArea() / h.hydrostatics.waterplane_area - 1.0;
      std::printf("%-16s beta %+5.1f deg: volume %+.4f %%, waterplane area %+.4f %%\n", file.c_str(), drift_deg,
                  100 * volume_error, 100 * area_error);
      EXPECT_LT(std::abs(volume_error), 5e-3) << file << " beta " << drift_deg;
      EXPECT_LT(std::abs(area_error), 5e-3) << file << " beta " << drift_deg;
    }
  }
}

// Every contour of every strip is accepted by validatedContour and comes back unchanged (so the
// cut's own orientation and cleaning are already those the solver expects), also with many thin
// strips that hit the ends, the bulb and the transom.
TEST(StripSections, EveryContourIsValidAsProduced) {
  for (const std::string& file : kHullFiles) {
    const LoadedHull h(file);
    for (double drift_deg : {0.0, 2.0, -5.0, 10.0, -10.0, 20.0})
      for (int strips : {1, 7, 30, 211}) {
        const ds::StripSet set = ds::buildStrips(h.hull, degrees(drift_deg), strips, h.description.mass.lcg);
        ASSERT_EQ(set.strips.size(), static_cast<size_t>(strips));
        for (size_t i = 0; i < set.strips.size(); ++i) {
          const ds::StripSection& strip = set.strips[i];
          if (strip.empty()) {
            EXPECT_EQ(strip.area, 0.0);
            continue;
          }
          ds::SectionContour validated;
          try {
            validated = ds::validatedContour(strip.contour);
          } catch (const ds::GeometryError& e) {
            ADD_FAILURE() << file << " beta " << drift_deg << " strip " << i << "/" << strips << ": " << e.what();
            continue;
          }
          ASSERT_EQ(validated.pieces.size(), strip.contour.pieces.size());
          for (size_t p = 0; p < validated.pieces.size(); ++p)
            EXPECT_TRUE(samePiece(validated.pieces[p], strip.contour.pieces[p]))
                << file << " beta " << drift_deg << " strip " << i << " piece " << p << " changed by validation";
          EXPECT_DOUBLE_EQ(strip.area, strip.contour.area());
          EXPECT_GT(strip.area, 0.0);
        }
      }
  }
}

// +beta and -beta give exact mirror-image sections (the mesh is bitwise mirror-symmetric and the
// cut interpolates every edge from the same end); beta = 0 sections are symmetric about s = 0.
TEST(StripSections, OppositeDriftAnglesGiveMirrorImages) {
  for (const std::string& file : kHullFiles) {
    const LoadedHull h(file);
    for (double drift_deg : {0.0, 3.0, 5.0, 10.0}) {
      const double xr = h.description.mass.lcg;
      const ds::StripSet plus = ds::buildStrips(h.hull, degrees(drift_deg), 40, xr);
      const ds::StripSet minus = ds::buildStrips(h.hull, -degrees(drift_deg), 40, xr);
      for (size_t i = 0; i < plus.strips.size(); ++i) {
        const ds::StripSection &a = plus.strips[i], &b = minus.strips[i];
        EXPECT_EQ(a.position, b.position);
        EXPECT_EQ(a.spacing, b.spacing);
        EXPECT_EQ(a.centerline_offset, -b.centerline_offset);
        ASSERT_EQ(a.contour.pieces.size(), b.contour.pieces.size()) << file << " strip " << i;
        for (const auto& piece : a.contour.pieces) {
          const ds::ContourPiece image = mirrored(piece);
          const bool found = std::any_of(b.contour.pieces.begin(), b.contour.pieces.end(),
                                         [&](const ds::ContourPiece& other) { return samePiece(image, other); });
          EXPECT_TRUE(found) << file << " beta " << drift_deg << " strip " << i << ": no mirror image";
        }
        EXPECT_NEAR(a.area, b.area, 1e-12 * h.hull.maxSectionArea());
        EXPECT_NEAR(a.waterline_breadth, b.waterline_breadth, 1e-12 * h.hull.lengthScale());
      }
    }
  }
}

// beta = 0 gives the ordinary transverse strips: planes x = x_ref + position at the centres of
// equal intervals over the wetted length, crossing the centre plane at s = 0, and each section
// the interpolated hull section at that station (Hull::halfSection, the smooth surface, mirrored:
// one point per girth row and side).
TEST(StripSections, ZeroDriftGivesOrdinaryStrips) {
  const LoadedHull& h = s175();
  const double xr = h.description.mass.lcg, draft = h.hull.draft();
  const ds::StripSet set = ds::buildStrips(h.hull, 0.0, 25, xr);
  const double length = h.hull.xFore() - h.hull.xAft();
  EXPECT_DOUBLE_EQ(h.hull.xAft(), -1.6625);  // first and last section of s175_offsets.csv
  EXPECT_DOUBLE_EQ(h.hull.xFore(), 175.0);
  for (size_t i = 0; i < set.strips.size(); ++i) {
    const ds::StripSection& strip = set.strips[i];
    EXPECT_NEAR(strip.position, h.hull.xAft() + (i + 0.5) * length / 25 - xr, 1e-12 * length);
    EXPECT_NEAR(strip.spacing, length / 25, 1e-12 * length);
    EXPECT_EQ(strip.centerline_offset, 0.0);
    ASSERT_EQ(strip.contour.pieces.size(), 1u);
    const ds::ContourPiece& piece = strip.contour.pieces[0];
    EXPECT_TRUE(samePiece(mirrored(piece), piece)) << "strip " << i << " not symmetric";
    const double x = xr + strip.position;
    EXPECT_NEAR(strip.waterline_breadth, 2.0 * h.hull.waterlineHalfBreadth(x), 1e-12 * length) << i;
    // the half-section at x, starboard waterline -> keel -> port waterline (z = 0 on the waterline)
    const std::vector<Eigen::Vector2d> half = h.hull.halfSection(x);
    std::vector<Eigen::Vector2d> expected;
    for (size_t m = half.size(); m-- > 0;) expected.emplace_back(-half[m].x(), m + 1 == half.size() ? 0.0 : half[m].y() - draft);
    for (size_t m = 1; m < half.size(); ++m) expected.emplace_back(half[m].x(), m + 1 == half.size() ? 0.0 : half[m].y() - draft);
    ASSERT_EQ(piece.points.size(), expected.size()) << "strip " << i;
    for (size_t k = 0; k < expected.size(); ++k)
      EXPECT_LT((piece.points[k] - expected[k]).norm(), 1e-12 * length) << "strip " << i << " point " << k;
  }
  // cutHull at the same plane gives the same section
  const ds::StripSection single = ds::cutHull(h.hull, 0.0, xr, set.strips[7].position);
  ASSERT_EQ(single.contour.pieces.size(), 1u);
  EXPECT_TRUE(samePiece(single.contour.pieces[0], set.strips[7].contour.pieces[0]));
}

// At an input station the ordinary section is the input polygon, mirrored: its area equals the
// trapezoid area of the offsets clipped at the draft (independent computation from the data),
// within the girth merging of the hull model (0.1 %).
TEST(StripSections, OrdinarySectionAtAStationIsTheOffsetPolygon) {
  const LoadedHull& h = s175();
  for (size_t i = 3; i < h.description.hull.sections.size(); i += 4) {
    const ds::HullSection& section = h.description.hull.sections[i];
    double area = 0.0;  // 2 x Int y dz of the polygon, clipped at the draft
    for (size_t k = 0; k + 1 < section.z.size() && section.z[k] < 9.5; ++k) {
      double z1 = section.z[k + 1], y1 = section.y[k + 1];
      if (z1 > 9.5) {
        y1 = section.y[k] + (9.5 - section.z[k]) / (z1 - section.z[k]) * (y1 - section.y[k]);
        z1 = 9.5;
      }
      area += (section.y[k] + y1) * (z1 - section.z[k]);
    }
    const ds::StripSection cut = ds::cutHull(h.hull, 0.0, 0.0, section.x);
    EXPECT_NEAR(cut.area, area, 1e-3 * area) << "station x = " << section.x;
  }
}

// Box barge cut at an angle: every section is a rectangle of the exact chord length and the
// draft, including the end cuts that meet only the transom (or bow) face and one side.
TEST(StripSections, BoxBargeCutsAreExact) {
  const double L = 100, B = 20, T = 5;
  const LoadedHull h("box_barge.yaml");
  for (double drift_deg : {0.0, 5.0, -10.0, 30.0}) {
    const double beta = degrees(drift_deg), xr = 50.0;
    const ds::StripSet set = ds::buildStrips(h.hull, beta, 120, xr);
    // xi' spans the rectangle's corners: L cos b + B sin b
    double span = 0.0;
    for (const ds::StripSection& strip : set.strips) span += strip.spacing;
    EXPECT_NEAR(span, L * std::cos(beta) + B * std::abs(std::sin(beta)), 1e-9 * L);
    for (const ds::StripSection& strip : set.strips) {
      const double chord = boxChord(L, B, beta, xr, strip.position);
      EXPECT_NEAR(strip.waterline_breadth, chord, 1e-9 * L) << "beta " << drift_deg << " at " << strip.position;
      EXPECT_NEAR(strip.area, chord * T, 1e-9 * L * T) << "beta " << drift_deg << " at " << strip.position;
    }
    if (drift_deg != 0.0) {
      // the first plane (0.42 m from the corner at 5 deg, closer than (B/2) sin(beta) = 0.87 m)
      // meets the transom and one side only: it does not reach the centre plane
      const ds::StripSection& end = set.strips.front();
      ASSERT_EQ(end.contour.pieces.size(), 1u);
      const auto& points = end.contour.pieces[0].points;
      const bool one_side =
          beta > 0 ? points.back().x() < end.centerline_offset : points.front().x() > end.centerline_offset;
      EXPECT_TRUE(one_side) << "beta " << drift_deg;
    }
  }
  // midship section breadth B / cos(beta)
  const ds::StripSection mid = ds::cutHull(h.hull, degrees(10.0), 50.0, 0.0);
  EXPECT_NEAR(mid.waterline_breadth, B / std::cos(degrees(10.0)), 1e-9 * B);
}

TEST(StripSections, CenterlineOffsetAndPositions) {
  const LoadedHull& h = s175();
  const double beta = degrees(7.0), xr = h.description.mass.lcg;
  const ds::StripSet set = ds::buildStrips(h.hull, beta, 30, xr);
  EXPECT_EQ(set.drift_angle, beta);
  EXPECT_EQ(set.reference_x, xr);
  // strips cover [min, max] of xi' over the mesh vertices, equal widths
  double lo = 1e300, hi = -1e300;
  for (const auto& v : h.hull.mesh().vertices) {
    const double xi = (v.x() - xr) * std::cos(beta) + v.y() * std::sin(beta);
    lo = std::min(lo, xi);
    hi = std::max(hi, xi);
  }
  EXPECT_NEAR(set.strips.front().position - 0.5 * set.strips.front().spacing, lo, 1e-9);
  EXPECT_NEAR(set.strips.back().position + 0.5 * set.strips.back().spacing, hi, 1e-9);
  for (const auto& strip : set.strips) EXPECT_DOUBLE_EQ(strip.centerline_offset, -strip.position * std::tan(beta));
  // the section crossing the centre plane at midship straddles s = centerline_offset
  const ds::StripSection& mid = set.strips[15];
  ASSERT_FALSE(mid.empty());
  EXPECT_LT(mid.contour.pieces[0].points.front().x(), mid.centerline_offset);
  EXPECT_GT(mid.contour.pieces[0].points.back().x(), mid.centerline_offset);
}

// A drift-angle plane through the S-175 bulb ahead of the stem cuts it off from the waterline: a
// closed, fully submerged piece. (Bow face x = 175 m: half-breadth 1.34 m at z = 2 m, 0.105 m at
// the waterline; the plane crosses the face at y = 0.7 m and runs aft on the port side by only
// tan(10 deg) = 0.18 m per metre, while the waterline widens by about 0.18 m per metre of x.)
TEST(StripSections, BulbCutOffFromTheWaterlineIsAClosedPiece) {
  const LoadedHull& h = s175();
  const double beta = degrees(10.0), xr = h.description.mass.lcg;
  const double position = (175.0 - xr) * std::cos(beta) + 0.7 * std::sin(beta);
  const ds::StripSection cut = ds::cutHull(h.hull, beta, xr, position);
  ASSERT_EQ(cut.contour.pieces.size(), 1u);
  const ds::ContourPiece& bulb = cut.contour.pieces[0];
  EXPECT_TRUE(bulb.closed);
  EXPECT_EQ(cut.waterline_breadth, 0.0);
  EXPECT_GT(cut.area, 0.1);  // m2: a piece of the bulb, not a sliver
  for (const auto& p : bulb.points) EXPECT_LT(p.y(), 0.0);
  double twice = 0.0;  // counter-clockwise
  for (size_t k = 0; k < bulb.points.size(); ++k) {
    const auto& a = bulb.points[k];
    const auto& b = bulb.points[(k + 1) % bulb.points.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_GT(twice, 0.0);
  EXPECT_NO_THROW(ds::validatedContour(cut.contour));
  // its mirror at -beta
  const ds::StripSection image = ds::cutHull(h.hull, -beta, xr, position);
  ASSERT_EQ(image.contour.pieces.size(), 1u);
  EXPECT_TRUE(samePiece(mirrored(bulb), image.contour.pieces[0]));
}

// Planes beyond the hull, or grazing it, give empty strips (kept so that the integration stays
// uniform); bad arguments are rejected.
TEST(StripSections, EmptyAndNegligibleCutsAndBadArguments) {
  const LoadedHull& h = s175();
  const ds::StripSection outside = ds::cutHull(h.hull, degrees(5.0), 0.0, 200.0);
  EXPECT_TRUE(outside.empty());
  EXPECT_EQ(outside.area, 0.0);
  EXPECT_EQ(outside.waterline_breadth, 0.0);
  // a plane 1 micrometre inside the foremost point at 10 deg cuts a cap far below 1e-4 of the
  // largest section area
  const double beta = degrees(10.0);
  double front = -1e300;
  for (const auto& v : h.hull.mesh().vertices) front = std::max(front, v.x() * std::cos(beta) + v.y() * std::sin(beta));
  EXPECT_TRUE(ds::cutHull(h.hull, beta, 0.0, front - 1e-6).empty());
  // the Wigley hull ends in a zero-width stem: a section 10 micrometres from it is negligible
  const LoadedHull wigley("wigley_iii.yaml");
  EXPECT_TRUE(ds::cutHull(wigley.hull, 0.0, 0.0, 3.0 - 1e-5).empty());
  EXPECT_FALSE(ds::cutHull(wigley.hull, 0.0, 0.0, 3.0 - 1e-2).empty());
  EXPECT_THROW(ds::buildStrips(h.hull, 0.0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(ds::buildStrips(h.hull, 0.5 * ds::kPi, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(ds::buildStrips(h.hull, std::nan(""), 10, 0.0), std::invalid_argument);
}

namespace {

// A hull with a broad, deep transom (half-breadth 8 m, immersed 3 m of the 5 m draft), a
// parallel middle body with a 2 m bilge and a fine bow ending in a zero-width stem; shape
// between stations from the hull surface (PCHIP along x).
ds::HullGeometry transomGeometry() {
  ds::HullGeometry hull;
  hull.name = "transom test hull";
  hull.length_between_perpendiculars = 100.0;
  hull.draft = 5.0;
  hull.sections = {{0.0, {0.0, 7.0, 8.0, 8.0}, {2.0, 2.5, 4.0, 8.0}},
                   {20.0, {0.0, 8.0, 10.0, 10.0}, {0.0, 0.3, 2.0, 8.0}},
                   {50.0, {0.0, 8.0, 10.0, 10.0}, {0.0, 0.0, 2.0, 8.0}},
                   {80.0, {0.0, 4.0, 7.0, 8.0}, {0.0, 1.0, 4.0, 8.0}},
                   {100.0, {0.0, 0.0}, {0.0, 8.0}}};
  return hull;
}

// Volume and waterplane area of the smooth hull surface (the surface the strips cut): Simpson's
// rule of the section area 2 int b dz (Hull::halfSection) and of 2 b_wl(x) with 400 steps
// between consecutive mesh stations (each inside one interval between input sections, where the
// surface is a smooth cubic in x). Independent of the cuts and of the mesh.
std::pair<double, double> smoothVolumeAndWaterplane(const ds::Hull& hull) {
  auto area = [&](double x) {
    const std::vector<Eigen::Vector2d> half = hull.halfSection(x);
    double a = 0.0;
    for (size_t k = 0; k + 1 < half.size(); ++k) a += (half[k].x() + half[k + 1].x()) * (half[k + 1].y() - half[k].y());
    return a;  // 2 x the trapezoid integral of the half-breadth over the height
  };
  const std::vector<double>& stations = hull.meshStations();
  double volume = 0.0, waterplane = 0.0;
  const int steps = 400;  // even
  for (size_t k = 0; k + 1 < stations.size(); ++k) {
    const double h = (stations[k + 1] - stations[k]) / steps;
    for (int j = 0; j <= steps; ++j) {
      const double x = stations[k] + j * h, weight = (j == 0 || j == steps) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      volume += weight * h / 3.0 * area(x);
      waterplane += weight * h / 3.0 * 2.0 * hull.waterlineHalfBreadth(x);
    }
  }
  return {volume, waterplane};
}

}  // namespace

// Flat ends at a drift angle: the strip boundaries are put at the xi' extremes of
// each end face, where the sectional-area curve has a kink (it ramps up over B_end |sin beta|), so
// the midpoint rule is second-order on every interval. With 30 strips volume and waterplane area
// are then within 0.1 % for |beta| <= 10 deg: the box barge against its exact L B T and L B (its
// sectional area is linear on the ramps and constant between them, so the only error is
// round-off), the transom hull against the smooth surface's volume and waterplane area
// (smoothVolumeAndWaterplane above). Before, a 3.4 m strip straddling the 1.7 m ramp of the box at 5 deg
// took its midpoint value for the whole strip: +1.5 %.
TEST(StripSections, FlatEndsIntegrateExactlyAtDriftAngles) {
  const LoadedHull box("box_barge.yaml");
  const ds::Hull transom(transomGeometry());
  const auto [transom_volume, transom_area] = smoothVolumeAndWaterplane(transom);
  ASSERT_GT(transom_volume, 0.5 * 100 * 20 * 5);
  std::printf("transom hull: smooth surface volume %.3f m3, its mesh %+.4f %%; waterplane %.3f m2\n", transom_volume,
              100 * (transom.mesh().volumeMoments().volume / transom_volume - 1.0), transom_area);
  for (double drift_deg : {-10.0, -7.0, -5.0, -2.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 7.5, 10.0}) {
    const double beta = degrees(drift_deg);
    const ds::StripSet b = ds::buildStrips(box.hull, beta, ds::kDefaultStripCount, 50.0);
    ASSERT_EQ(b.strips.size(), static_cast<size_t>(ds::kDefaultStripCount));
    const double box_volume_error = b.integratedVolume() / (100.0 * 20.0 * 5.0) - 1.0;
    const double box_area_error = b.integratedWaterplaneArea() / (100.0 * 20.0) - 1.0;
    EXPECT_LT(std::abs(box_volume_error), 1e-3) << "box, beta " << drift_deg;
    EXPECT_LT(std::abs(box_area_error), 1e-3) << "box, beta " << drift_deg;
    const ds::StripSet t = ds::buildStrips(transom, beta, ds::kDefaultStripCount, 50.0);
    const double transom_volume_error = t.integratedVolume() / transom_volume - 1.0;
    const double transom_area_error = t.integratedWaterplaneArea() / transom_area - 1.0;
    EXPECT_LT(std::abs(transom_volume_error), 1e-3) << "transom hull, beta " << drift_deg;
    EXPECT_LT(std::abs(transom_area_error), 1e-3) << "transom hull, beta " << drift_deg;
    std::printf("beta %+5.1f deg: box volume %+.4f %% area %+.4f %%, transom hull volume %+.4f %% area %+.4f %%\n",
                drift_deg, 100 * box_volume_error, 100 * box_area_error, 100 * transom_volume_error,
                100 * transom_area_error);
    // the strips tile [min, max] of xi' without gaps, every weight positive
    double edge = t.strips.front().position - 0.5 * t.strips.front().spacing;
    for (const ds::StripSection& strip : t.strips) {
      EXPECT_GT(strip.spacing, 0.0);
      EXPECT_NEAR(strip.position - 0.5 * strip.spacing, edge, 1e-9 * 100);
      edge = strip.position + 0.5 * strip.spacing;
    }
  }
  // at beta = 0 the end ramps vanish and the strips are the uniform ones
  const ds::StripSet zero = ds::buildStrips(transom, 0.0, 30, 50.0);
  for (const ds::StripSection& strip : zero.strips) EXPECT_DOUBLE_EQ(strip.spacing, 100.0 / 30);
  // at 5 deg the box's first strip is exactly the transom ramp B sin(beta) (one strip: 1.74 m
  // against the nominal 3.4 m), its section cut through the transom's centre
  const ds::StripSet five = ds::buildStrips(box.hull, degrees(5.0), 30, 50.0);
  EXPECT_NEAR(five.strips.front().spacing, 20.0 * std::sin(degrees(5.0)), 1e-9);
  EXPECT_NEAR(five.strips.back().spacing, 20.0 * std::sin(degrees(5.0)), 1e-9);
  EXPECT_NEAR(five.strips.front().waterline_breadth, 10.0 / std::cos(degrees(5.0)), 1e-9);
  // the S-175's transom (0.5 m deep) and bulb face are too small to matter (their ramps change
  // the midpoint sums by < 1e-4): its strips stay uniform at any drift angle
  const ds::StripSet s175_set = ds::buildStrips(s175().hull, degrees(10.0), 30, s175().description.mass.lcg);
  for (const ds::StripSection& strip : s175_set.strips)
    EXPECT_DOUBLE_EQ(strip.spacing, s175_set.strips.front().spacing);
}
