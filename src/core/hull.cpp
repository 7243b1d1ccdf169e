// Hull surface interpolation and its watertight mirror-symmetric mesh (see hull.hpp).
#include "drift_seakeeping/hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/section_contour.hpp"

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr int kStationRefinement = 4;                          // mesh stations per interval between input sections
constexpr int kGirthIntervals = 40;                            // the girth fractions are at most 1/40 apart
constexpr double kGirthMergeFraction = 0.4 / kGirthIntervals;  // section points closer than this merge

// Cumulative chord length along a polyline, normalised to [0, 1] (the girth fraction u).
std::vector<double> girthFractionsOf(const std::vector<Vector2d>& points) {
  std::vector<double> arc(points.size(), 0.0);
  for (size_t k = 1; k < points.size(); ++k) arc[k] = arc[k - 1] + (points[k] - points[k - 1]).norm();
  const double total = arc.back();
  for (double& a : arc) a /= total;
  arc.back() = 1.0;
  return arc;
}

// One input half-section as a function of the girth fraction u: the polygon through the given
// points (the offsets are taken as a polygon, as in VERES and the data's trapezoid integration).
// The girth fraction can be re-mapped piecewise linearly so that the section's corners fall on
// common fractions shared by all sections (matchCorners): the chord-length fraction u between
// corners becomes the common fraction v.
class GirthCurve {
 public:
  explicit GirthCurve(std::vector<Vector2d> points)
      : points_(std::move(points)), u_(girthFractionsOf(points_)), knot_u_{0.0, 1.0}, knot_v_{0.0, 1.0} {}

  /// Girth fractions of the interior points.
  std::vector<double> vertexFractions() const {
    std::vector<double> v;
    for (size_t k = 1; k + 1 < u_.size(); ++k) v.push_back(interpolateLinear(knot_u_, knot_v_, u_[k]));
    return v;
  }

  Vector2d at(double v) const {
    if (v <= 0.0) return points_.front();
    if (v >= 1.0) return points_.back();
    const double u = interpolateLinear(knot_v_, knot_u_, v);
    const size_t k = std::min(u_.size() - 2, static_cast<size_t>(std::upper_bound(u_.begin(), u_.end(), u) - u_.begin()) - 1);
    const double t = (u - u_[k]) / (u_[k + 1] - u_[k]);
    return points_[k] + t * (points_[k + 1] - points_[k]);
  }

  /// Interior points where the polygon turns by more than kCornerAngleDeg (chines, a box bilge),
  /// as their chord-length girth fractions.
  std::vector<double> cornerFractions() const {
    std::vector<double> corners;
    const double corner_cos = std::cos(kCornerAngleDeg * kPi / 180.0);
    for (size_t k = 1; k + 1 < points_.size(); ++k) {
      const Vector2d before = (points_[k] - points_[k - 1]).normalized(), after = (points_[k + 1] - points_[k]).normalized();
      if (before.dot(after) < corner_cos) corners.push_back(u_[k]);
    }
    return corners;
  }

  /// Maps the section's corners (cornerFractions()) onto the common fractions `common`.
  void mapCorners(const std::vector<double>& common) {
    const std::vector<double> own = cornerFractions();
    knot_u_ = {0.0};
    knot_v_ = {0.0};
    for (size_t k = 0; k < own.size(); ++k) {
      knot_u_.push_back(own[k]);
      knot_v_.push_back(common[k]);
    }
    knot_u_.push_back(1.0);
    knot_v_.push_back(1.0);
  }

  /// Turning angle [deg] above which a polygon point is a corner (as for the section panels).
  static constexpr double kCornerAngleDeg = 25.0;

 private:
  std::vector<Vector2d> points_;
  std::vector<double> u_;
  std::vector<double> knot_u_, knot_v_;  // piecewise-linear map u <-> v through the corners
};

// Hard chines and knuckles between stations: when every wet section has the same number of
// corners, the k-th corner of every section is put at the same girth fraction (the mean of the
// sections' own fractions), so one girth row runs along each chine and the surface between
// stations keeps it sharp. (With chord-length fractions a chine at u = 0.30 at one station and
// 0.35 at the next is joined to a point on the other's bottom: the chine is chamfered.) Sections
// with differing corner counts (most smooth hulls given by sparse offsets) keep chord length.
void matchCorners(std::vector<GirthCurve>& sections) {
  const size_t count = sections.front().cornerFractions().size();
  if (count == 0) return;
  for (const GirthCurve& section : sections)
    if (section.cornerFractions().size() != count) return;
  std::vector<double> common(count, 0.0);
  for (const GirthCurve& section : sections) {
    const std::vector<double> own = section.cornerFractions();
    for (size_t k = 0; k < count; ++k) common[k] += own[k] / static_cast<double>(sections.size());
  }
  for (GirthCurve& section : sections) section.mapCorners(common);
}

// Straight intervals of a surface row: interval i when its data are collinear with those of a
// neighbouring interval (the middle point within kCollinearTolerance of the chord length from
// the chord in the (x, value) plane; both in metres).
constexpr double kCollinearTolerance = 1e-6;

std::vector<bool> straightIntervals(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<bool> straight(n - 1, false);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double t = (x[i] - x[i - 1]) / (x[i + 1] - x[i - 1]);
    const double chord_value = y[i - 1] + t * (y[i + 1] - y[i - 1]);
    const double chord = std::hypot(x[i + 1] - x[i - 1], y[i + 1] - y[i - 1]);
    if (std::abs(y[i] - chord_value) <= kCollinearTolerance * chord) straight[i - 1] = straight[i] = true;
  }
  return straight;
}

// Girth parametrisation shared by all sections: anchor fractions (0, the input points of all
// sections, merged where closer than kGirthMergeFraction, and 1) and the number of uniform steps
// between consecutive anchors, so that no step exceeds 1 / kGirthIntervals.
struct GirthGrid {
  std::vector<double> anchors;
  std::vector<int> steps;

  /// The girth fractions of one section: the anchors moved onto the section's own points where
  /// one lies within the merge distance (so that each input polygon is reproduced at its station),
  /// then filled uniformly.
  std::vector<double> fractionsFor(const GirthCurve& section) const {
    const std::vector<double> own = section.vertexFractions();
    std::vector<double> snapped = anchors;
    for (size_t j = 1; j + 1 < anchors.size(); ++j) {
      const auto it = std::lower_bound(own.begin(), own.end(), anchors[j]);
      double best = anchors[j], distance = kGirthMergeFraction;
      for (auto candidate = it == own.begin() ? it : it - 1; candidate != own.end() && candidate <= it; ++candidate)
        if (std::abs(*candidate - anchors[j]) <= distance) {
          distance = std::abs(*candidate - anchors[j]);
          best = *candidate;
        }
      if (best > snapped[j - 1] && best < anchors[j + 1]) snapped[j] = best;
    }
    return filled(snapped);
  }

  /// The nominal fractions (the anchors themselves, filled).
  std::vector<double> nominal() const { return filled(anchors); }

  /// `steps` equal intervals between consecutive points of `ends` (one per anchor), then 1.
  std::vector<double> filled(const std::vector<double>& ends) const {
    std::vector<double> fractions;
    for (size_t j = 0; j + 1 < ends.size(); ++j)
      for (int k = 0; k < steps[j]; ++k) fractions.push_back(ends[j] + (ends[j + 1] - ends[j]) * k / steps[j]);
    fractions.push_back(1.0);
    return fractions;
  }
};

GirthGrid commonGirthGrid(const std::vector<GirthCurve>& sections) {
  std::vector<double> vertices;
  for (const auto& section : sections) {
    const std::vector<double> u = section.vertexFractions();
    vertices.insert(vertices.end(), u.begin(), u.end());
  }
  std::sort(vertices.begin(), vertices.end());
  GirthGrid grid;
  grid.anchors = {0.0};
  for (double u : vertices)
    if (u - grid.anchors.back() > kGirthMergeFraction && 1.0 - u > kGirthMergeFraction) grid.anchors.push_back(u);
  grid.anchors.push_back(1.0);
  for (size_t a = 0; a + 1 < grid.anchors.size(); ++a) {
    const double gap = grid.anchors[a + 1] - grid.anchors[a];
    grid.steps.push_back(std::max(1, static_cast<int>(std::ceil(gap * kGirthIntervals - 1e-9))));
  }
  return grid;
}

// Largest value over [0, 1] of the cubic Hermite polynomial with end values y0, y1 and end
// slopes d0, d1 per unit x over an interval of length h (at an end or where its derivative
// vanishes).
double hermiteMaximum(double y0, double y1, double d0, double d1, double h) {
  // p(t) = y0 + h d0 t + (3 (y1 - y0) - h (2 d0 + d1)) t^2 + (2 (y0 - y1) + h (d0 + d1)) t^3
  const double b = h * d0, c = 3.0 * (y1 - y0) - h * (2.0 * d0 + d1), d = 2.0 * (y0 - y1) + h * (d0 + d1);
  auto p = [&](double t) { return ((d * t + c) * t + b) * t + y0; };
  double largest = std::max(y0, y1);
  // p'(t) = b + 2 c t + 3 d t^2
  const double qa = 3.0 * d, qb = 2.0 * c, qc = b;
  if (qa == 0.0) {
    if (qb != 0.0) {
      const double t = -qc / qb;
      if (t > 0.0 && t < 1.0) largest = std::max(largest, p(t));
    }
    return largest;
  }
  const double discriminant = qb * qb - 4.0 * qa * qc;
  if (discriminant < 0.0) return largest;
  const double root = std::sqrt(discriminant);
  for (double t : {(-qb + root) / (2.0 * qa), (-qb - root) / (2.0 * qa)})
    if (t > 0.0 && t < 1.0) largest = std::max(largest, p(t));
  return largest;
}

// Area of a half-section closed along the centre plane.
double halfSectionArea(const std::vector<Vector2d>& half) {
  std::vector<Vector2d> loop = {Vector2d(0.0, half.front().y())};
  loop.insert(loop.end(), half.begin(), half.end());
  loop.emplace_back(0.0, half.back().y());
  return std::abs(polygonSignedArea(loop));
}

// Collects vertices and triangles. Dropped: triangles with a repeated vertex, and triangles lying
// in the centre plane (where a section has zero breadth, e.g. a stem): each would come with an
// identical mirror image of opposite orientation, a zero-thickness double wall.
class MeshBuilder {
 public:
  int vertex(double x, double y, double z) {
    mesh_.vertices.emplace_back(x, y, z);
    return static_cast<int>(mesh_.vertices.size()) - 1;
  }
  void triangle(int a, int b, int c, HullFaceKind kind) {
    if (a == b || b == c || c == a) return;
    const auto& v = mesh_.vertices;
    if (v[a].y() == 0.0 && v[b].y() == 0.0 && v[c].y() == 0.0) return;
    mesh_.triangles.push_back({a, b, c});
    mesh_.kinds.push_back(kind);
  }
  HullMesh take() { return std::move(mesh_); }

 private:
  HullMesh mesh_;
};

// Vertex indices of one station: starboard and port copies of every girth point (one shared
// vertex where the half-breadth is 0) and the waterline centre point.
struct StationVertices {
  std::vector<int> starboard, port;
  int lid_centre = -1;
};

StationVertices addStationVertices(MeshBuilder& builder, double x, const std::vector<Vector2d>& half, double draft) {
  StationVertices v;
  for (size_t m = 0; m < half.size(); ++m) {
    const double y = half[m].x();
    const double z = m + 1 == half.size() ? 0.0 : half[m].y() - draft;
    if (y == 0.0) {
      const int shared = builder.vertex(x, 0.0, z);
      v.starboard.push_back(shared);
      v.port.push_back(shared);
    } else {
      v.starboard.push_back(builder.vertex(x, -y, z));
      v.port.push_back(builder.vertex(x, y, z));
    }
  }
  v.lid_centre = half.back().x() == 0.0 ? v.starboard.back() : builder.vertex(x, 0.0, 0.0);
  return v;
}

// Both sides between two consecutive stations (outward normals: starboard towards -y).
void addSideStrip(MeshBuilder& builder, const StationVertices& aft, const StationVertices& fore) {
  for (size_t m = 0; m + 1 < aft.starboard.size(); ++m) {
    const int a = aft.starboard[m], b = fore.starboard[m], c = fore.starboard[m + 1], d = aft.starboard[m + 1];
    builder.triangle(a, b, c, HullFaceKind::kSide);
    builder.triangle(a, c, d, HullFaceKind::kSide);
    const int pa = aft.port[m], pb = fore.port[m], pc = fore.port[m + 1], pd = aft.port[m + 1];
    builder.triangle(pa, pc, pb, HullFaceKind::kSide);
    builder.triangle(pa, pd, pc, HullFaceKind::kSide);
  }
}

// The waterplane between two stations, split along the centre line (outward normal +z).
void addLidStrip(MeshBuilder& builder, const StationVertices& aft, const StationVertices& fore) {
  const int s0 = aft.starboard.back(), s1 = fore.starboard.back();
  const int p0 = aft.port.back(), p1 = fore.port.back();
  builder.triangle(s0, s1, fore.lid_centre, HullFaceKind::kLid);
  builder.triangle(s0, fore.lid_centre, aft.lid_centre, HullFaceKind::kLid);
  builder.triangle(p0, fore.lid_centre, p1, HullFaceKind::kLid);
  builder.triangle(p0, aft.lid_centre, fore.lid_centre, HullFaceKind::kLid);
}

// One horizontal level of an end face: the girth points [first, last] at one height and the
// centre-plane vertex there.
struct FaceLevel {
  size_t first, last;
  int centre;
};

std::vector<FaceLevel> faceLevels(MeshBuilder& builder, double x, const std::vector<Vector2d>& half, double draft,
                                  const StationVertices& v) {
  std::vector<FaceLevel> levels;
  for (size_t m = 0; m < half.size(); ++m) {
    if (!levels.empty() && half[m].y() == half[levels.back().first].y()) {
      levels.back().last = m;  // a horizontal run of the section
      continue;
    }
    int centre = -1;
    if (m + 1 == half.size()) {
      centre = v.lid_centre;
    } else if (half[m].x() == 0.0) {
      centre = v.starboard[m];
    } else {
      centre = builder.vertex(x, 0.0, half[m].y() - draft);
    }
    levels.push_back({m, m, centre});
  }
  return levels;
}

// Flat face closing the hull at an end station (aft: outward -x, fore: +x). Each band between two
// consecutive heights is bounded by two horizontal chains running outwards from the centre plane
// (the lower one ends with the outward steps of its level, the upper one starts with the inward
// steps of its level) and by one edge of the section; the two chains are zipped together in order
// of half-breadth, which triangulates the band without T-junctions. The port half is the mirror
// image, so the face is mirror-symmetric.
void addEndFace(MeshBuilder& builder, double x, const std::vector<Vector2d>& half, double draft,
                const StationVertices& v, bool fore) {
  const bool has_area = std::any_of(half.begin(), half.end(), [](const Vector2d& p) { return p.x() > 0.0; });
  if (!has_area) return;
  const std::vector<FaceLevel> levels = faceLevels(builder, x, half, draft, v);
  // chain of girth indices from the centre outwards along one level (-1 stands for the centre)
  auto chain = [&](const FaceLevel& level, bool as_lower) {
    std::vector<long> c = {-1};
    const bool outward = half[level.last].x() >= half[level.first].x();
    if (as_lower == outward) {  // the run bounds this band: all its points, in outward order
      for (size_t m = 0; m <= level.last - level.first; ++m)
        c.push_back(static_cast<long>(outward ? level.first + m : level.last - m));
    } else {  // only the point next to the band
      c.push_back(static_cast<long>(as_lower ? level.last : level.first));
    }
    return c;
  };
  auto breadth = [&](long m) { return m < 0 ? 0.0 : half[m].x(); };
  for (size_t k = 0; k + 1 < levels.size(); ++k) {
    const std::vector<long> lower = chain(levels[k], true), upper = chain(levels[k + 1], false);
    for (bool port : {false, true}) {
      auto id = [&](long m, const FaceLevel& level) {
        return m < 0 ? level.centre : (port ? v.port[m] : v.starboard[m]);
      };
      auto emit = [&](int a, int b, int c) {
        if (fore != port) std::swap(b, c);  // aft starboard orientation is the reference
        builder.triangle(a, b, c, HullFaceKind::kEnd);
      };
      size_t i = 0, j = 0;
      while (i + 1 < lower.size() || j + 1 < upper.size()) {
        const bool advance_lower =
            j + 1 == upper.size() || (i + 1 < lower.size() && breadth(lower[i + 1]) <= breadth(upper[j + 1]));
        if (advance_lower) {
          emit(id(lower[i + 1], levels[k]), id(upper[j], levels[k + 1]), id(lower[i], levels[k]));
          ++i;
        } else {
          emit(id(lower[i], levels[k]), id(upper[j + 1], levels[k + 1]), id(upper[j], levels[k + 1]));
          ++j;
        }
      }
    }
  }
}

}  // namespace

SurfaceRow::SurfaceRow(std::vector<double> x, std::vector<double> y)
    : cubic_(x, y), x_(std::move(x)), y_(std::move(y)), straight_(straightIntervals(x_, y_)) {}

size_t SurfaceRow::interval(double x) const {
  if (x <= x_.front()) return 0;
  if (x >= x_.back()) return x_.size() - 2;
  return static_cast<size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
}

double SurfaceRow::operator()(double x) const {
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  return evaluate(interval(x), x);
}

double SurfaceRow::evaluate(size_t i, double x, double* slope) const {
  if (straight_[i]) {
    if (slope) *slope = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    if (x <= x_.front()) return y_.front();
    if (x >= x_.back()) return y_.back();
    const double t = (x - x_[i]) / (x_[i + 1] - x_[i]);
    return y_[i] + t * (y_[i + 1] - y_[i]);
  }
  const double value = cubic_.evaluate(i, std::clamp(x, x_[i], x_[i + 1]), slope);
  if (x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  return value;
}

void SurfaceRow::hermite(size_t i, double& y0, double& y1, double& d0, double& d1) const {
  y0 = y_[i];
  y1 = y_[i + 1];
  if (straight_[i]) {
    d0 = d1 = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
  } else {
    d0 = cubic_.knotSlope(i);
    d1 = cubic_.knotSlope(i + 1);
  }
}

double SurfaceRow::maxAbsSlope(size_t i) const {
  return straight_[i] ? std::abs((y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i])) : cubic_.maxAbsDerivative(i);
}

VolumeMoments HullMesh::volumeMoments() const {
  VolumeMoments moments;
  if (vertices.empty()) return moments;
  const Vector3d origin = vertices.front();
  Vector3d first_moment = Vector3d::Zero();
  for (const auto& t : triangles) {
    const Vector3d a = vertices[t[0]] - origin, b = vertices[t[1]] - origin, c = vertices[t[2]] - origin;
    const double tetra = a.dot(b.cross(c)) / 6.0;
    moments.volume += tetra;
    first_moment += tetra * (a + b + c) / 4.0;
  }
  moments.centroid = origin + first_moment / moments.volume;
  return moments;
}

Hull::Hull(const HullGeometry& geometry) : geometry_(geometry) {
  validateHullGeometry(geometry_);
  std::vector<double> wet_x;
  std::vector<GirthCurve> wet_sections;
  for (size_t i = 0; i < geometry_.sections.size(); ++i) {
    const std::vector<Vector2d> half = wettedHalfSection(geometry_.sections[i], geometry_.draft);
    if (half.empty()) {
      dry_sections_.push_back(static_cast<int>(i));
      continue;
    }
    wet_x.push_back(geometry_.sections[i].x);
    wet_sections.emplace_back(half);
  }
  matchCorners(wet_sections);
  const GirthGrid grid = commonGirthGrid(wet_sections);
  girth_ = grid.nominal();
  std::vector<std::vector<double>> fractions;
  for (const auto& section : wet_sections) fractions.push_back(grid.fractionsFor(section));
  // one monotone cubic along x per girth point, for the half-breadth and the height
  for (size_t m = 0; m < girth_.size(); ++m) {
    std::vector<double> breadth, height;
    for (size_t i = 0; i < wet_sections.size(); ++i) {
      const Vector2d p = wet_sections[i].at(fractions[i][m]);
      breadth.push_back(p.x());
      height.push_back(p.y());
    }
    row_breadth_.emplace_back(wet_x, std::move(breadth));
    row_height_.emplace_back(wet_x, std::move(height));
  }
  // halfSection() keeps the heights non-decreasing along the girth: a row's height is the largest
  // of its own cubic and those of the rows below it. Which lower rows can reach a row's cubic on
  // an interval is found once here (exactly, on the cubics, with a margin of 1e-9 m for the
  // round-off of evaluating them), so that rowHeight() evaluates only those and is still bitwise
  // halfSection()'s height.
  const size_t intervals = wet_x.size() - 1;
  competitor_begin_.assign(girth_.size(), std::vector<int>(intervals + 1, 0));
  for (size_t m = 0; m < girth_.size(); ++m) {
    for (size_t i = 0; i < intervals; ++i) {
      competitor_begin_[m][i] = static_cast<int>(competitors_.size());
      if (m == 0 || m + 1 == girth_.size()) continue;  // the keel row has none; the waterline row is the draft
      double y0, y1, d0, d1;
      row_height_[m].hermite(i, y0, y1, d0, d1);
      for (size_t k = 0; k < m; ++k) {
        double a0, a1, c0, c1;
        row_height_[k].hermite(i, a0, a1, c0, c1);
        if (std::max(a0, a1) < std::min(y0, y1) - 1e-9) continue;  // each cubic stays within its data
        if (hermiteMaximum(a0 - y0, a1 - y1, c0 - d0, c1 - d1, wet_x[i + 1] - wet_x[i]) > -1e-9)
          competitors_.push_back(static_cast<int>(k));
      }
    }
    competitor_begin_[m][intervals] = static_cast<int>(competitors_.size());
  }
  for (size_t m = 1; m < girth_.size(); ++m)
    for (size_t i = 0; i + 1 < wet_x.size(); ++i) max_row_slope_ = std::max(max_row_slope_, row_breadth_[m].maxAbsSlope(i));
  for (size_t i = 0; i + 1 < wet_x.size(); ++i)
    for (int r = 0; r < kStationRefinement; ++r)
      stations_.push_back(wet_x[i] + (wet_x[i + 1] - wet_x[i]) * r / kStationRefinement);
  stations_.push_back(wet_x.back());
  const std::vector<std::vector<Vector2d>> halves = stationHalfSections();
  buildMesh(halves);
  double max_half_breadth = 0.0, min_height = geometry_.draft;
  for (const auto& half : halves) {
    max_section_area_ = std::max(max_section_area_, 2.0 * halfSectionArea(half));
    for (const Vector2d& p : half) {
      max_half_breadth = std::max(max_half_breadth, p.x());
      min_height = std::min(min_height, p.y());
    }
  }
  length_scale_ = std::max({xFore() - xAft(), 2.0 * max_half_breadth, geometry_.draft - min_height});
  if (geometry_.mesh) mesh_ = *geometry_.mesh;  // a mesh hull (mesh_hull.hpp): its sections are cuts of it
}

std::vector<Vector2d> Hull::halfSection(double x) const {
  if (!(x >= xAft() && x <= xFore())) return {};
  std::vector<Vector2d> half(girth_.size());
  double previous_height = -1e300;
  for (size_t m = 0; m < girth_.size(); ++m) {
    // PCHIP keeps the breadth within its neighbours' range (>= 0); the heights are kept
    // non-decreasing along the girth so that interpolated sections cannot fold over
    const double breadth = m == 0 ? 0.0 : std::max(0.0, row_breadth_[m](x));
    double height = std::min(geometry_.draft, std::max(previous_height, row_height_[m](x)));
    if (m + 1 == girth_.size()) height = geometry_.draft;
    half[m] = Vector2d(breadth, height);
    previous_height = height;
  }
  return half;
}

double Hull::rowHalfBreadth(size_t m, double x, size_t interval, double* slope) const {
  if (m == 0) {
    if (slope) *slope = 0.0;
    return 0.0;
  }
  const double raw = row_breadth_[m].evaluate(interval, x, slope);
  if (raw < 0.0 && slope) *slope = 0.0;
  return std::max(0.0, raw);
}

double Hull::rowHeight(size_t m, double x, size_t interval) const {
  if (m + 1 == girth_.size()) return geometry_.draft;
  // as halfSection(): the largest height of this row and the rows below it that can reach it
  double height = row_height_[m].evaluate(interval, x);
  for (int c = competitor_begin_[m][interval]; c < competitor_begin_[m][interval + 1]; ++c)
    height = std::max(height, row_height_[competitors_[c]].evaluate(interval, x));
  return std::min(geometry_.draft, height);
}

double Hull::waterlineHalfBreadth(double x) const {
  if (!(x >= xAft() && x <= xFore())) return 0.0;
  return std::max(0.0, row_breadth_.back()(x));
}

std::vector<std::vector<Vector2d>> Hull::stationHalfSections() const {
  std::vector<std::vector<Vector2d>> halves;
  halves.reserve(stations_.size());
  for (double x : stations_) halves.push_back(halfSection(x));
  return halves;
}

void Hull::buildMesh(const std::vector<std::vector<Vector2d>>& halves) {
  MeshBuilder builder;
  std::vector<StationVertices> stations;
  for (size_t i = 0; i < stations_.size(); ++i)
    stations.push_back(addStationVertices(builder, stations_[i], halves[i], geometry_.draft));
  for (size_t i = 0; i + 1 < stations.size(); ++i) {
    addSideStrip(builder, stations[i], stations[i + 1]);
    addLidStrip(builder, stations[i], stations[i + 1]);
  }
  addEndFace(builder, stations_.front(), halves.front(), geometry_.draft, stations.front(), false);
  addEndFace(builder, stations_.back(), halves.back(), geometry_.draft, stations.back(), true);
  mesh_ = builder.take();
}

}  // namespace drift_seakeeping::core
