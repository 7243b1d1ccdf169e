// Ordinary and drift-angle (ASM) strip sections: plane cuts of the hull mesh (strip_sections.hpp).
#include "drift_seakeeping/strip_sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector2d;

// Pieces smaller than this fraction of the hull's largest section area are dropped.
constexpr double kNegligibleAreaFraction = 1e-4;
// Points closer than this fraction of the hull's length scale are merged, and interior points of
// a piece closer than kWaterlineNoise to the waterline are removed (round-off near a waterline
// vertex); both stay far above round-off and far below any physical detail.
constexpr double kDuplicateTolerance = 1e-9;
constexpr double kWaterlineNoise = 1e-8;

// Plane coordinates of every mesh vertex: xi' along the track and s across it, from x_ref.
struct PlaneCoordinates {
  std::vector<double> along, lateral, height;

  PlaneCoordinates(const HullMesh& mesh, double drift_angle, double reference_x) {
    const double c = std::cos(drift_angle), s = std::sin(drift_angle);
    along.reserve(mesh.vertices.size());
    lateral.reserve(mesh.vertices.size());
    height.reserve(mesh.vertices.size());
    for (const Eigen::Vector3d& v : mesh.vertices) {
      const double dx = v.x() - reference_x;
      along.push_back(dx * c + v.y() * s);
      lateral.push_back(v.y() * c - dx * s);
      height.push_back(v.z());
    }
  }
};

using EdgeKey = std::uint64_t;

EdgeKey edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// Piece of the cut inside one triangle, from the edge where the cut enters to where it leaves.
struct Segment {
  EdgeKey from_edge, to_edge;
  Vector2d from, to;
};

// Cuts mesh triangles with one plane xi' = plane and chains the segments into contour pieces.
class PlaneCutter {
 public:
  PlaneCutter(const Hull& hull, const PlaneCoordinates& coordinates)
      : mesh_(hull.mesh()),
        coordinates_(coordinates),
        duplicate_tolerance_(kDuplicateTolerance * hull.lengthScale()),
        waterline_noise_(kWaterlineNoise * hull.lengthScale()),
        negligible_area_(kNegligibleAreaFraction * hull.maxSectionArea()) {}

  /// The section contour in the plane xi' = plane from the listed triangles (side and end faces).
  SectionContour cut(double plane, const std::vector<int>& triangles) {
    plane_ = plane;
    segments_.clear();
    for (int t : triangles) addSegment(mesh_.triangles[t]);
    return chainSegments();
  }

 private:
  bool ahead(int v) const { return coordinates_.along[v] - plane_ >= 0.0; }

  // Crossing of the plane with edge (a, b), interpolated from its end behind the plane so that
  // both triangles of the edge, and the mirror-image edge, give bitwise the same point.
  Vector2d crossing(int a, int b) const {
    const int behind = ahead(a) ? b : a, front = ahead(a) ? a : b;
    const double d_behind = coordinates_.along[behind] - plane_, d_front = coordinates_.along[front] - plane_;
    if (d_front == 0.0) return {coordinates_.lateral[front], coordinates_.height[front]};  // the plane meets a vertex
    const double t = d_behind / (d_behind - d_front);
    return {coordinates_.lateral[behind] + t * (coordinates_.lateral[front] - coordinates_.lateral[behind]),
            coordinates_.height[behind] + t * (coordinates_.height[front] - coordinates_.height[behind])};
  }

  // With the triangle's vertices counter-clockwise seen from outside and the lone vertex a (the
  // one on its own side of the plane) followed by b and c, the segment that keeps the body on
  // its left in (s, z) runs from edge ab to edge ca when a is ahead of the plane, else back.
  void addSegment(const std::array<int, 3>& v) {
    const bool p0 = ahead(v[0]), p1 = ahead(v[1]), p2 = ahead(v[2]);
    if (p0 == p1 && p1 == p2) return;
    const int lone = p0 == p1 ? 2 : (p0 == p2 ? 1 : 0);
    const int a = v[lone], b = v[(lone + 1) % 3], c = v[(lone + 2) % 3];
    if (ahead(a)) {
      segments_.push_back({edgeKey(a, b), edgeKey(c, a), crossing(a, b), crossing(c, a)});
    } else {
      segments_.push_back({edgeKey(c, a), edgeKey(a, b), crossing(c, a), crossing(a, b)});
    }
  }

  // Follows the segments edge to edge. Chains that start at an edge no segment leaves through
  // are open (they start and end on waterline edges, the lid being left out); the rest are loops.
  SectionContour chainSegments() {
    std::sort(segments_.begin(), segments_.end(),
              [](const Segment& a, const Segment& b) { return a.from_edge < b.from_edge; });
    const size_t n = segments_.size();
    next_.assign(n, -1);
    has_previous_.assign(n, false);
    visited_.assign(n, false);
    for (size_t i = 0; i < n; ++i) {
      const auto it = std::lower_bound(segments_.begin(), segments_.end(), segments_[i].to_edge,
                                       [](const Segment& s, EdgeKey key) { return s.from_edge < key; });
      if (it != segments_.end() && it->from_edge == segments_[i].to_edge) {
        next_[i] = static_cast<int>(it - segments_.begin());
        has_previous_[next_[i]] = true;
      }
    }
    SectionContour contour;
    for (size_t i = 0; i < n; ++i)
      if (!has_previous_[i]) addPiece(contour, walk(static_cast<int>(i)), false);
    for (size_t i = 0; i < n; ++i)
      if (!visited_[i]) addPiece(contour, walk(static_cast<int>(i)), true);
    std::sort(contour.pieces.begin(), contour.pieces.end(), [](const ContourPiece& a, const ContourPiece& b) {
      if (a.closed != b.closed) return !a.closed;
      return minLateral(a) < minLateral(b);
    });
    return contour;
  }

  std::vector<Vector2d> walk(int start) {
    std::vector<Vector2d> points = {segments_[start].from};
    for (int i = start; i >= 0 && !visited_[i]; i = next_[i]) {
      visited_[i] = true;
      points.push_back(segments_[i].to);
    }
    return points;
  }

  static double minLateral(const ContourPiece& piece) {
    double lo = 1e300;
    for (const Vector2d& p : piece.points) lo = std::min(lo, p.x());
    return lo;
  }

  // Mirror-invariant choice among nearly coincident points: the lowest, then the one nearest to
  // s = 0 (the same physical point is chosen whichever way the piece is traversed).
  static bool preferred(const Vector2d& a, const Vector2d& b) {
    if (a.y() != b.y()) return a.y() < b.y();
    if (std::abs(a.x()) != std::abs(b.x())) return std::abs(a.x()) < std::abs(b.x());
    return a.x() < b.x();
  }

  // Merges runs of points closer than the duplicate tolerance into one point (the waterline end of
  // an open piece, else the preferred one). A closed loop is first rotated to start after a gap.
  std::vector<Vector2d> mergeNearPoints(std::vector<Vector2d> points, bool closed) const {
    auto near = [&](const Vector2d& a, const Vector2d& b) { return (a - b).norm() <= duplicate_tolerance_; };
    if (closed) {
      size_t start = 0;
      while (start < points.size() && near(points[start], points[(start + points.size() - 1) % points.size()])) ++start;
      if (start == points.size()) return {};
      std::rotate(points.begin(), points.begin() + static_cast<long>(start), points.end());
    }
    std::vector<Vector2d> merged;
    for (size_t k = 0; k < points.size();) {
      size_t last = k;
      while (last + 1 < points.size() && near(points[last], points[last + 1])) ++last;
      Vector2d chosen = points[k];
      for (size_t j = k + 1; j <= last; ++j)
        if (preferred(points[j], chosen)) chosen = points[j];
      if (!closed && k == 0) chosen = points.front();
      if (!closed && last + 1 == points.size()) chosen = points.back();
      merged.push_back(chosen);
      k = last + 1;
    }
    return merged;
  }

  // Removes round-off next to the waterline and merges nearly coincident points, then keeps the
  // piece unless it is degenerate or of negligible area.
  void addPiece(SectionContour& contour, const std::vector<Vector2d>& raw, bool closed) const {
    std::vector<Vector2d> points;
    if (closed && raw.size() > 1 && raw.front() == raw.back()) points.assign(raw.begin(), raw.end() - 1);
    std::vector<Vector2d> kept;
    const std::vector<Vector2d>& source = points.empty() ? raw : points;
    for (size_t k = 0; k < source.size(); ++k) {
      const bool end_point = !closed && (k == 0 || k + 1 == source.size());
      if (end_point || source[k].y() <= -waterline_noise_) kept.push_back(source[k]);
    }
    ContourPiece piece;
    piece.closed = closed;
    piece.points = mergeNearPoints(std::move(kept), closed);
    if (piece.points.size() < 3) return;
    SectionContour single;
    single.pieces.push_back(piece);
    if (single.area() < negligible_area_) return;
    contour.pieces.push_back(std::move(piece));
  }

  const HullMesh& mesh_;
  const PlaneCoordinates& coordinates_;
  const double duplicate_tolerance_, waterline_noise_, negligible_area_;
  double plane_ = 0.0;
  std::vector<Segment> segments_;
  std::vector<int> next_;
  std::vector<bool> has_previous_, visited_;
};

// Triangles that can be cut (the lid is not part of any section contour).
std::vector<int> cuttableTriangles(const HullMesh& mesh) {
  std::vector<int> list;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.kinds[t] != HullFaceKind::kLid) list.push_back(static_cast<int>(t));
  return list;
}

// For each plane (positions sorted increasing), the triangles whose xi' range may contain it
// (one pass over the triangles; each triangle usually spans no more than one plane).
std::vector<std::vector<int>> trianglesPerPlane(const HullMesh& mesh, const std::vector<double>& along,
                                                const std::vector<double>& positions, double slack) {
  std::vector<std::vector<int>> buckets(positions.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.kinds[t] == HullFaceKind::kLid) continue;
    const auto& v = mesh.triangles[t];
    const double d_min = std::min({along[v[0]], along[v[1]], along[v[2]]});
    const double d_max = std::max({along[v[0]], along[v[1]], along[v[2]]});
    // planes with d_min < plane <= d_max, widened by `slack` against round-off (the cut itself
    // classifies the vertices exactly, so an extra triangle only costs time)
    const auto first = std::lower_bound(positions.begin(), positions.end(), d_min - slack);
    const auto last = std::upper_bound(first, positions.end(), d_max + slack);
    for (auto it = first; it != last; ++it) buckets[static_cast<size_t>(it - positions.begin())].push_back(static_cast<int>(t));
  }
  return buckets;
}

// Along-track breakpoints of the sectional-area curve: the hull's xi' extremes and the xi'
// extremes of each end face (transom, bow or bulb face). Between a face's extremes a plane at
// beta != 0 crosses the face and the sectional area ramps up over about B_face |sin beta|; at the
// extremes its slope jumps, and a midpoint strip straddling the ramp takes its midpoint value for
// the whole strip (an error up to face area x ramp width / 2). A face gets its breakpoints only
// where that error bound exceeds kSignificantRamp of A_max L' (A_max the largest section area, L'
// the xi' range: an upper bound of the volume), so small faces (the S-175's transom and bulb face)
// and beta -> 0 keep the uniform strips. Breakpoints closer than kBreakpointMerge of the nominal
// spacing to a neighbour are merged.
constexpr double kSignificantRamp = 1e-4;
constexpr double kBreakpointMerge = 1e-3;

struct EndFace {
  double lo = 1e300, hi = -1e300;  // xi' extent [m]
  double area = 0.0;               // [m^2]
  void add(double value) {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
};

std::vector<double> alongTrackBreakpoints(const Hull& hull, const std::vector<double>& along, double lo, double hi,
                                          int strip_count) {
  const HullMesh& mesh = hull.mesh();
  const double x_mid = 0.5 * (hull.xAft() + hull.xFore());  // each end face lies in its end station's plane
  EndFace aft, fore;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.kinds[t] != HullFaceKind::kEnd) continue;
    const auto& v = mesh.triangles[t];
    EndFace& face = mesh.vertices[v[0]].x() < x_mid ? aft : fore;
    for (int k : v) face.add(along[k]);
    const Eigen::Vector3d &a = mesh.vertices[v[0]], &b = mesh.vertices[v[1]], &c = mesh.vertices[v[2]];
    face.area += 0.5 * std::abs((b.y() - a.y()) * (c.z() - a.z()) - (b.z() - a.z()) * (c.y() - a.y()));
  }
  std::vector<double> candidates;
  const double significant = kSignificantRamp * hull.maxSectionArea() * (hi - lo);
  for (const EndFace& face : {aft, fore})
    if (face.lo <= face.hi && 0.5 * face.area * (face.hi - face.lo) > significant)
      candidates.insert(candidates.end(), {face.lo, face.hi});
  std::sort(candidates.begin(), candidates.end());
  const double merge = kBreakpointMerge * (hi - lo) / strip_count;
  std::vector<double> points = {lo};
  for (double c : candidates)
    if (c > points.back() + merge && c < hi - merge) points.push_back(c);
  points.push_back(hi);
  return points;
}

// Strips per interval between breakpoints: in proportion to the interval's length, at least one
// each, the remainder to the longest interval. Empty when there are more intervals than strips.
std::vector<int> stripsPerInterval(const std::vector<double>& breakpoints, int strip_count) {
  const size_t intervals = breakpoints.size() - 1;
  if (static_cast<int>(intervals) > strip_count) return {};
  const double total = breakpoints.back() - breakpoints.front();
  std::vector<int> count(intervals);
  size_t longest = 0;
  int assigned = 0;
  for (size_t j = 0; j < intervals; ++j) {
    const double length = breakpoints[j + 1] - breakpoints[j];
    count[j] = std::max(1, static_cast<int>(std::lround(strip_count * length / total)));
    assigned += count[j];
    if (length > breakpoints[longest + 1] - breakpoints[longest]) longest = j;
  }
  count[longest] += strip_count - assigned;
  if (count[longest] < 1) return {};
  return count;
}

void checkArguments(double drift_angle, double reference_x) {
  if (!std::isfinite(drift_angle) || std::abs(drift_angle) >= 0.5 * kPi)
    throw std::invalid_argument("strip sections: the drift angle must satisfy |beta| < pi/2, got " +
                                std::to_string(drift_angle) + " rad");
  if (!std::isfinite(reference_x)) throw std::invalid_argument("strip sections: the reference x must be finite");
}

StripSection makeStrip(double position, double spacing, double drift_angle, SectionContour contour) {
  StripSection strip;
  strip.position = position;
  strip.spacing = spacing;
  strip.centerline_offset = -position * std::tan(drift_angle);
  strip.area = contour.area();
  strip.waterline_breadth = contour.waterlineBreadth();
  strip.contour = std::move(contour);
  return strip;
}

}  // namespace

double StripSet::integratedVolume() const {
  double sum = 0.0;
  for (const auto& strip : strips) sum += strip.area * strip.spacing;
  return sum;
}

double StripSet::integratedWaterplaneArea() const {
  double sum = 0.0;
  for (const auto& strip : strips) sum += strip.waterline_breadth * strip.spacing;
  return sum;
}

StripSet buildStrips(const Hull& hull, double drift_angle, int strip_count, double reference_x) {
  checkArguments(drift_angle, reference_x);
  if (strip_count < 1)
    throw std::invalid_argument("strip sections: the strip count must be >= 1, got " + std::to_string(strip_count));
  const PlaneCoordinates coordinates(hull.mesh(), drift_angle, reference_x);
  const auto range = std::minmax_element(coordinates.along.begin(), coordinates.along.end());
  const double lo = *range.first, hi = *range.second;
  std::vector<double> breakpoints = alongTrackBreakpoints(hull, coordinates.along, lo, hi, strip_count);
  std::vector<int> counts = stripsPerInterval(breakpoints, strip_count);
  if (counts.empty()) {  // fewer strips than intervals: uniform strips over the whole range
    breakpoints = {lo, hi};
    counts = {strip_count};
  }
  // midpoint rule on each interval: planes at the centres of equal sub-intervals
  std::vector<double> positions, spacings;
  for (size_t j = 0; j < counts.size(); ++j) {
    const double spacing = (breakpoints[j + 1] - breakpoints[j]) / counts[j];
    for (int k = 0; k < counts[j]; ++k) {
      positions.push_back(breakpoints[j] + (k + 0.5) * spacing);
      spacings.push_back(spacing);
    }
  }
  const double slack = 1e-6 * *std::min_element(spacings.begin(), spacings.end());
  const std::vector<std::vector<int>> buckets = trianglesPerPlane(hull.mesh(), coordinates.along, positions, slack);
  PlaneCutter cutter(hull, coordinates);
  StripSet set;
  set.drift_angle = drift_angle;
  set.reference_x = reference_x;
  set.strips.reserve(strip_count);
  for (size_t k = 0; k < positions.size(); ++k)
    set.strips.push_back(makeStrip(positions[k], spacings[k], drift_angle, cutter.cut(positions[k], buckets[k])));
  return set;
}

StripSection cutHull(const Hull& hull, double drift_angle, double reference_x, double position) {
  checkArguments(drift_angle, reference_x);
  if (!std::isfinite(position)) throw std::invalid_argument("strip sections: the cut position must be finite");
  const PlaneCoordinates coordinates(hull.mesh(), drift_angle, reference_x);
  PlaneCutter cutter(hull, coordinates);
  return makeStrip(position, 0.0, drift_angle, cutter.cut(position, cuttableTriangles(hull.mesh())));
}

}  // namespace drift_seakeeping::core
