// Ordinary and drift-angle (ASM) strip sections: plane cuts of the smooth hull surface, or of
// its mesh (strip_sections.hpp, docs/theory/SECTIONS.md sections 3 and 4).
#include "drift_seakeeping/strip_sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

#include "drift_seakeeping/ship_condition.hpp"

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

// Piece of the cut, from the edge where the cut enters to where it leaves (a mesh triangle, or
// the band between two girth rows or an end face of the smooth surface).
struct Segment {
  EdgeKey from_edge, to_edge;
  Vector2d from, to;
};

// The plane's crossing of an edge whose ends lie d_behind < 0 and d_front >= 0 from the plane at
// (s, z) = behind and front: interpolated from the end behind the plane, the front end exactly
// when it lies in the plane (so both faces of an edge, and its mirror image, give bitwise the
// same point).
Vector2d edgeCrossing(double d_behind, double d_front, const Vector2d& behind, const Vector2d& front) {
  if (d_front == 0.0) return front;
  const double t = d_behind / (d_behind - d_front);
  return {behind.x() + t * (front.x() - behind.x()), behind.y() + t * (front.y() - behind.y())};
}

// Chains cut segments into contour pieces and cleans them (shared by the mesh and the smooth
// cutters below).
class ContourAssembler {
 public:
  explicit ContourAssembler(const Hull& hull)
      : duplicate_tolerance_(kDuplicateTolerance * hull.lengthScale()),
        waterline_noise_(kWaterlineNoise * hull.lengthScale()),
        negligible_area_(kNegligibleAreaFraction * hull.maxSectionArea()) {}

  std::vector<Segment>& segments() { return segments_; }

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

 private:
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

  const double duplicate_tolerance_, waterline_noise_, negligible_area_;
  std::vector<Segment> segments_;
  std::vector<int> next_;
  std::vector<bool> has_previous_, visited_;
};

// Cuts mesh triangles with one plane xi' = plane (mesh hulls, and offset hulls at drift angles
// where a plane may meet a girth row more than once).
class MeshCutter {
 public:
  MeshCutter(const Hull& hull, const PlaneCoordinates& coordinates)
      : mesh_(hull.mesh()), coordinates_(coordinates), assembler_(hull) {}

  /// The section contour in the plane xi' = plane from the listed triangles (side and end faces).
  SectionContour cut(double plane, const std::vector<int>& triangles) {
    plane_ = plane;
    assembler_.segments().clear();
    for (int t : triangles) addSegment(mesh_.triangles[t]);
    return assembler_.chainSegments();
  }

 private:
  bool ahead(int v) const { return coordinates_.along[v] - plane_ >= 0.0; }

  // Crossing of the plane with edge (a, b), interpolated from its end behind the plane so that
  // both triangles of the edge, and the mirror-image edge, give bitwise the same point.
  Vector2d crossing(int a, int b) const {
    const int behind = ahead(a) ? b : a, front = ahead(a) ? a : b;
    return edgeCrossing(coordinates_.along[behind] - plane_, coordinates_.along[front] - plane_,
                        {coordinates_.lateral[behind], coordinates_.height[behind]},
                        {coordinates_.lateral[front], coordinates_.height[front]});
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
      assembler_.segments().push_back({edgeKey(a, b), edgeKey(c, a), crossing(a, b), crossing(c, a)});
    } else {
      assembler_.segments().push_back({edgeKey(c, a), edgeKey(a, b), crossing(c, a), crossing(a, b)});
    }
  }

  const HullMesh& mesh_;
  const PlaneCoordinates& coordinates_;
  ContourAssembler assembler_;
  double plane_ = 0.0;
};

// Cuts the smooth hull surface of an offset hull (docs/theory/SECTIONS.md section 3). The surface is
// swept by the girth rows, curves (x, +-b_m(x), h_m(x)) from the aft to the fore end section, and
// is linear in the girth between consecutive rows at every x. Going round the section from the
// starboard waterline through the keel to the port waterline, the rows form the loop
// k = 0 .. 2M (k < M: starboard row M - k, k = M: the keel row 0, k > M: port row k - M). A row
// meets the plane xi' = plane where g(x) = (x - x_ref) cos b +- b_m(x) sin b = plane; when
// |tan b| max|b_m'| < 1 g increases strictly, so there is at most one such point, and there is
// one exactly when the row's aft end is behind the plane and its fore end is not (the rule of the
// mesh cut: a point in the plane counts as ahead). Otherwise the whole row lies ahead of the
// plane (the plane meets the aft end face there, if anything) or behind it (the fore end face).
// Between two rows the cut runs in the girth direction (k increasing, the body on its left) from
// the one row's point to the other's, or to the crossing of the end section's edge between them;
// on an end face (flat, x = x_end) it is the vertical line the plane draws there, between the
// crossings of that face's boundary (its girth edges and its waterline), paired bottom-up.
class SmoothCutter {
 public:
  SmoothCutter(const Hull& hull, double drift_angle, double reference_x)
      : hull_(hull),
        c_(std::cos(drift_angle)),
        s_(std::sin(drift_angle)),
        reference_x_(reference_x),
        rows_(hull.girthFractions().size()),
        loop_(2 * rows_ - 1),
        x_end_{hull.xAft(), hull.xFore()},
        assembler_(hull) {
    for (int e = 0; e < 2; ++e) {
      const size_t interval = hull.surfaceInterval(x_end_[e]);
      const double dx = x_end_[e] - reference_x_;
      for (size_t k = 0; k < loop_; ++k) {
        const size_t m = row(k);
        const double y = side(k) * hull.rowHalfBreadth(m, x_end_[e], interval);
        end_along_[e].push_back(dx * c_ + y * s_);
        end_point_[e].emplace_back(y * c_ - dx * s_, height(m, x_end_[e], interval));
      }
    }
  }

  /// The section contour in the plane xi' = plane; false when it is not well formed (never seen:
  /// the caller then cuts the mesh).
  bool cut(double plane, SectionContour& contour) {
    plane_ = plane;
    std::vector<Segment>& segments = assembler_.segments();
    segments.clear();
    state_.resize(loop_);
    point_.resize(loop_);
    for (size_t k = 0; k < loop_; ++k) {
      if (end_along_[0][k] - plane >= 0.0) {
        state_[k] = kAheadOfPlane;
      } else if (end_along_[1][k] - plane < 0.0) {
        state_[k] = kBehindPlane;
      } else {
        state_[k] = kCrossed;
        point_[k] = rowCrossing(k);
      }
    }
    for (size_t k = 0; k + 1 < loop_; ++k) {
      const State a = state_[k], b = state_[k + 1];
      if (a == kCrossed && b == kCrossed) {
        segments.push_back({key(kRowPoint, k), key(kRowPoint, k + 1), point_[k], point_[k + 1]});
      } else if (a == kCrossed) {
        const int e = b == kAheadOfPlane ? 0 : 1;
        segments.push_back({key(kRowPoint, k), key(kEdge + e, k), point_[k], endCrossing(e, k, k + 1)});
      } else if (b == kCrossed) {
        const int e = a == kAheadOfPlane ? 0 : 1;
        segments.push_back({key(kEdge + e, k), key(kRowPoint, k + 1), endCrossing(e, k, k + 1), point_[k + 1]});
      } else if (a != b) {  // across the band from one end face to the other
        const int from = a == kAheadOfPlane ? 0 : 1;
        segments.push_back({key(kEdge + from, k), key(kEdge + 1 - from, k), endCrossing(from, k, k + 1),
                            endCrossing(1 - from, k, k + 1)});
      }
    }
    for (int e = 0; e < 2; ++e)
      if (!addEndFace(e)) return false;
    contour = assembler_.chainSegments();
    return true;
  }

 private:
  enum State : char { kCrossed, kAheadOfPlane, kBehindPlane };
  enum KeyKind : std::uint64_t { kRowPoint = 1, kEdge = 2, kLid = 4 };  // kEdge + end, kLid + end

  static EdgeKey key(std::uint64_t kind, size_t k) { return (kind << 32) | static_cast<std::uint64_t>(k); }
  size_t row(size_t k) const { return k + 1 < rows_ ? rows_ - 1 - k : k - (rows_ - 1); }
  double side(size_t k) const { return k + 1 < rows_ ? -1.0 : 1.0; }
  // z of row m at x: 0 on the waterline row exactly, as in the mesh
  double height(size_t m, double x, size_t interval) const {
    return m + 1 == rows_ ? 0.0 : hull_.rowHeight(m, x, interval) - hull_.draft();
  }

  // The row's point in the plane: g(x) = plane by Newton's method safeguarded by bisection on
  // [x_aft, x_fore], where g(x_aft) < plane <= g(x_fore). Every step depends only on the row, the
  // side's sin(b) (w) and the plane, so mirror-image rows at +-beta give bitwise the same x.
  Vector2d rowCrossing(size_t k) const {
    const size_t m = row(k);
    const double sign = side(k), w = sign * s_;
    double lo = x_end_[0], hi = x_end_[1];
    // start with a Newton step from where the plane crosses the centre plane (g = w b there)
    const double centre = std::clamp(reference_x_ + plane_ / c_, lo, hi);
    double centre_slope = 0.0;
    const double centre_breadth = hull_.rowHalfBreadth(m, centre, hull_.surfaceInterval(centre), &centre_slope);
    const double g_centre = (centre - reference_x_) * c_ + w * centre_breadth - plane_;
    double x = std::clamp(centre - g_centre / (c_ + w * centre_slope), lo, hi);
    // a step below this leaves an error of order (step)^2 |b''| tan(beta), far below round-off of x
    const double tolerance = 1e-9 * hull_.lengthScale();
    for (int iteration = 0; iteration < 100; ++iteration) {
      double slope = 0.0;
      const double g = (x - reference_x_) * c_ + w * hull_.rowHalfBreadth(m, x, hull_.surfaceInterval(x), &slope) - plane_;
      if (g == 0.0) break;
      (g < 0.0 ? lo : hi) = x;
      double next = x - g / (c_ + w * slope);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool converged = std::abs(next - x) <= tolerance;
      x = next;
      if (converged || hi - lo <= 0.0) break;
    }
    const size_t interval = hull_.surfaceInterval(x);
    const double dx = x - reference_x_, y = sign * hull_.rowHalfBreadth(m, x, interval);
    return {y * c_ - dx * s_, height(m, x, interval)};
  }

  // Crossing of the plane with the end section's edge between loop rows a and b at end e, from
  // the end behind the plane (as the mesh cut interpolates its edges).
  Vector2d endCrossing(int e, size_t a, size_t b) const {
    const bool a_ahead = end_along_[e][a] - plane_ >= 0.0;
    const size_t behind = a_ahead ? b : a, front = a_ahead ? a : b;
    return edgeCrossing(end_along_[e][behind] - plane_, end_along_[e][front] - plane_, end_point_[e][behind],
                        end_point_[e][front]);
  }

  // The end face's part of the cut: the plane meets the face x = x_end in a vertical line; its
  // crossings with the face's boundary (girth edges and the waterline edge), sorted by height,
  // bound the pieces of the line inside the face in pairs. Up the aft face for sin(b) > 0 and
  // down the fore face (the body on the left), the other way for sin(b) < 0.
  bool addEndFace(int e) {
    crossings_.clear();
    const std::vector<double>& along = end_along_[e];
    for (size_t k = 0; k + 1 < loop_; ++k)
      if ((along[k] - plane_ >= 0.0) != (along[k + 1] - plane_ >= 0.0))
        crossings_.push_back({key(kEdge + e, k), endCrossing(e, k, k + 1)});
    if ((along.front() - plane_ >= 0.0) != (along.back() - plane_ >= 0.0)) {
      Vector2d lid = endCrossing(e, loop_ - 1, 0);
      lid.y() = 0.0;
      crossings_.push_back({key(kLid + e, 0), lid});
    }
    if (crossings_.empty()) return true;
    if (crossings_.size() % 2 != 0) return false;
    std::sort(crossings_.begin(), crossings_.end(),
              [](const FaceCrossing& a, const FaceCrossing& b) { return a.point.y() < b.point.y(); });
    const bool upwards = (e == 0) == (s_ > 0.0);
    for (size_t i = 0; i + 1 < crossings_.size(); i += 2) {
      const FaceCrossing &lower = crossings_[i], &upper = crossings_[i + 1];
      if (upwards) {
        assembler_.segments().push_back({lower.key, upper.key, lower.point, upper.point});
      } else {
        assembler_.segments().push_back({upper.key, lower.key, upper.point, lower.point});
      }
    }
    return true;
  }

  struct FaceCrossing {
    EdgeKey key;
    Vector2d point;
  };

  const Hull& hull_;
  const double c_, s_, reference_x_;
  const size_t rows_, loop_;
  const double x_end_[2];
  std::vector<double> end_along_[2];   // xi' of every loop row at the aft and fore end sections
  std::vector<Vector2d> end_point_[2];  // (s, z) of every loop row there
  ContourAssembler assembler_;
  double plane_ = 0.0;
  std::vector<State> state_;
  std::vector<Vector2d> point_;
  std::vector<FaceCrossing> crossings_;
};

// True when the smooth surface can be cut at this drift angle: an offset hull whose girth rows
// each meet every plane at most once (|tan b| max|b_m'| < 1).
bool cutsSmoothSurface(const Hull& hull, double drift_angle) {
  return hull.hasSmoothSurface() && std::abs(std::tan(drift_angle)) * hull.maxRowSlope() < 1.0;
}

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
  if (!driftAngleInRange(drift_angle))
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
  StripSet set;
  set.drift_angle = drift_angle;
  set.reference_x = reference_x;
  set.strips.reserve(strip_count);
  // each strip's plane, then its two neighbour cuts (the hull's slope along the axis)
  const size_t strips = positions.size();
  for (size_t k = 0; k < strips; ++k) positions.push_back(positions[k] + kSlopeStepFraction * spacings[k]);
  for (size_t k = 0; k < strips; ++k) positions.push_back(positions[k] - kSlopeStepFraction * spacings[k]);
  std::vector<SectionContour> contours(positions.size());
  std::vector<size_t> mesh_planes;  // planes the smooth cutter leaves to the mesh
  if (cutsSmoothSurface(hull, drift_angle)) {
    SmoothCutter smooth(hull, drift_angle, reference_x);
    for (size_t k = 0; k < positions.size(); ++k)
      if (!smooth.cut(positions[k], contours[k])) mesh_planes.push_back(k);
  } else {
    for (size_t k = 0; k < positions.size(); ++k) mesh_planes.push_back(k);
  }
  if (!mesh_planes.empty()) {
    const double slack = 1e-6 * kSlopeStepFraction * *std::min_element(spacings.begin(), spacings.end());
    std::vector<size_t> order(positions.size());  // trianglesPerPlane wants ascending planes
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return positions[a] < positions[b]; });
    std::vector<double> ascending(positions.size());
    for (size_t r = 0; r < order.size(); ++r) ascending[r] = positions[order[r]];
    const std::vector<std::vector<int>> sorted_buckets = trianglesPerPlane(hull.mesh(), coordinates.along, ascending, slack);
    std::vector<const std::vector<int>*> buckets(positions.size());
    for (size_t r = 0; r < order.size(); ++r) buckets[order[r]] = &sorted_buckets[r];
    MeshCutter cutter(hull, coordinates);
    for (size_t k : mesh_planes) contours[k] = cutter.cut(positions[k], *buckets[k]);
  }
  for (size_t k = 0; k < strips; ++k) {
    set.strips.push_back(makeStrip(positions[k], spacings[k], drift_angle, std::move(contours[k])));
    StripSection& strip = set.strips.back();
    strip.slope_step = kSlopeStepFraction * spacings[k];
    strip.contour_ahead = std::move(contours[strips + k]);
    strip.contour_behind = std::move(contours[2 * strips + k]);
  }
  return set;
}

StripSection cutHull(const Hull& hull, double drift_angle, double reference_x, double position) {
  checkArguments(drift_angle, reference_x);
  if (!std::isfinite(position)) throw std::invalid_argument("strip sections: the cut position must be finite");
  SectionContour contour;
  if (cutsSmoothSurface(hull, drift_angle) && SmoothCutter(hull, drift_angle, reference_x).cut(position, contour))
    return makeStrip(position, 0.0, drift_angle, std::move(contour));
  const PlaneCoordinates coordinates(hull.mesh(), drift_angle, reference_x);
  MeshCutter cutter(hull, coordinates);
  return makeStrip(position, 0.0, drift_angle, cutter.cut(position, cuttableTriangles(hull.mesh())));
}

}  // namespace drift_seakeeping::core
