// Resampling of a validated section contour into the solver's panels (see section_panelling.hpp).
#include "drift_seakeeping/section_panelling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/interpolation.hpp"

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Clustered arc-length map sigma(u) on [0, 1]: denser near both ends (the waterline).
double clusteredArcLength(double u, double clustering) {
  return (1.0 - clustering) * u + clustering * 0.5 * (1.0 - std::cos(kPi * u));
}

double inverseClusteredArcLength(double sigma, double clustering) {
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clusteredArcLength(mid, clustering) < sigma ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Straight input segments: segment i runs from point i to point i + 1.
//  * collinear points: when point i lies within kCollinearTolerance of the chord length from the
//    chord of its neighbours, both its segments are straight (a side given by many points);
//  * an isolated long segment: longer than kLongSegmentRatio times each of its neighbours in the
//    same run between fixed points (a side given by its two end points next to a densely sampled
//    bilge); a smooth curve sampled with any reasonable grading (cosine spacing: neighbouring
//    ratios up to 3) is not affected.
// A straight segment is reproduced as the straight line it is; a monotone cubic through it and
// the dense points next to it would bend it (its end slope is dominated by the short neighbour).
constexpr double kCollinearTolerance = 1e-4;
constexpr double kLongSegmentRatio = 4.0;

std::vector<bool> straightSegments(const std::vector<Vector2d>& pts, const std::vector<bool>& fixed_point) {
  const size_t segments = pts.size() - 1;
  std::vector<double> length(segments);
  for (size_t i = 0; i < segments; ++i) length[i] = (pts[i + 1] - pts[i]).norm();
  std::vector<bool> straight(segments, false);
  for (size_t i = 1; i < segments; ++i) {
    if (fixed_point[i]) continue;
    const Vector2d chord = pts[i + 1] - pts[i - 1];
    const double offset = std::abs(cross(chord, pts[i] - pts[i - 1]));  // distance x chord length
    const bool ordered = (pts[i] - pts[i - 1]).dot(chord) > 0.0 && (pts[i + 1] - pts[i]).dot(chord) > 0.0;
    if (ordered && offset <= kCollinearTolerance * chord.squaredNorm()) straight[i - 1] = straight[i] = true;
  }
  for (size_t i = 0; i < segments; ++i) {
    const bool has_before = i > 0 && !fixed_point[i], has_after = i + 1 < segments && !fixed_point[i + 1];
    if (!has_before && !has_after) continue;  // a run of one segment is straight anyway
    const bool longer_than_before = !has_before || length[i] > kLongSegmentRatio * length[i - 1];
    const bool longer_than_after = !has_after || length[i] > kLongSegmentRatio * length[i + 1];
    if (longer_than_before && longer_than_after) straight[i] = true;
  }
  return straight;
}

// A run of input points between two fixed (corner or end) points, parametrised by its chord
// length: straight segments as straight lines, each stretch of curved segments by monotone cubics
// in y and z through its own points.
class ContourRun {
 public:
  ContourRun(const std::vector<Vector2d>& points, const std::vector<double>& arc, const std::vector<bool>& straight,
             size_t first, size_t last)
      : points_(points), arc_(arc), straight_(straight), first_(first), last_(last) {
    for (size_t i = first; i < last;) {
      size_t j = i;
      while (j < last && straight[j] == straight[i]) ++j;
      if (!straight[i]) {
        std::vector<double> s, y, z;
        for (size_t k = i; k <= j; ++k) {
          s.push_back(arc[k]);
          y.push_back(points[k].x());
          z.push_back(points[k].y());
        }
        curves_.push_back({i, MonotoneCubic(s, y), MonotoneCubic(s, std::move(z))});
      }
      i = j;
    }
  }
  Vector2d at(double arc_length) const {
    const double s = std::clamp(arc_length, arc_[first_], arc_[last_]);
    const auto upper = std::upper_bound(arc_.begin() + static_cast<long>(first_), arc_.begin() + static_cast<long>(last_), s);
    const size_t segment = std::max(first_, static_cast<size_t>(upper - arc_.begin()) - 1);
    if (straight_[segment]) {
      const double t = (s - arc_[segment]) / (arc_[segment + 1] - arc_[segment]);
      return (1.0 - t) * points_[segment] + t * points_[segment + 1];
    }
    const Curve* curve = &curves_.front();
    for (const Curve& c : curves_)
      if (c.first <= segment) curve = &c;
    return {curve->y(s), curve->z(s)};
  }

 private:
  struct Curve {
    size_t first;
    MonotoneCubic y, z;
  };
  const std::vector<Vector2d>& points_;
  const std::vector<double>& arc_;
  const std::vector<bool>& straight_;
  size_t first_, last_;
  std::vector<Curve> curves_;
};

// A run of polygon points between two fixed points followed by a C1 cubic through them
// (PanelOptions::follow_polyline): on each segment the cubic Hermite interpolant in arc length
// with the tangent at each interior point the chord between its two neighbours (divided by the
// arc length between them) and at the run's ends the slope of the parabola through the end's
// three points. It passes through every
// point, is linear in the points (no thresholds, no slope limiter), and its tangent is
// continuous, so a vertex placed at a given arc length moves smoothly as the points move: along
// the polygon itself the vertices' paths kink wherever they pass a polygon point, which made the
// coefficients of oblique hull cuts kinked in the drift angle. The chord over two segments keeps a
// sliver segment (where a plane passes a mesh vertex) from setting a tangent.
class PolylineRun {
 public:
  PolylineRun(const std::vector<Vector2d>& points, const std::vector<double>& arc, size_t first, size_t last)
      : points_(points), arc_(arc), first_(first), last_(last) {}

  Vector2d at(double arc_length) const {
    const double s = std::clamp(arc_length, arc_[first_], arc_[last_]);
    const auto upper = std::upper_bound(arc_.begin() + static_cast<long>(first_), arc_.begin() + static_cast<long>(last_), s);
    const size_t k = std::min(last_ - 1, std::max(first_, static_cast<size_t>(upper - arc_.begin()) - 1));
    const double h = arc_[k + 1] - arc_[k];
    if (!(h > 0.0)) return points_[k];
    const double t = (s - arc_[k]) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * points_[k] + (t3 - 2 * t2 + t) * h * tangent(k) + (-2 * t3 + 3 * t2) * points_[k + 1] +
           (t3 - t2) * h * tangent(k + 1);
  }

 private:
  Vector2d tangent(size_t i) const {
    if (last_ - first_ < 2) return chord(first_, last_);
    if (i == first_) return endTangent(first_, first_ + 1, first_ + 2);
    if (i == last_) return endTangent(last_, last_ - 1, last_ - 2);
    return chord(i - 1, i + 1);
  }
  // (points[b] - points[a]) / (arc[b] - arc[a])
  Vector2d chord(size_t a, size_t b) const {
    const double length = arc_[b] - arc_[a];
    return length != 0.0 ? Vector2d((points_[b] - points_[a]) / length) : Vector2d::Zero();
  }
  // The derivative at point a of the parabola through a, b and c (a an end of the run).
  Vector2d endTangent(size_t a, size_t b, size_t c) const {
    const double h0 = std::abs(arc_[b] - arc_[a]), h1 = std::abs(arc_[c] - arc_[b]);
    if (!(h0 + h1 > 0.0)) return Vector2d::Zero();
    return ((2.0 * h0 + h1) * chord(a, b) - h0 * chord(b, c)) / (h0 + h1);
  }

  const std::vector<Vector2d>& points_;
  const std::vector<double>& arc_;
  size_t first_, last_;
};

// Drops corners that lie within 0.75 of a panel of a neighbouring fixed point (end or sharper
// corner), so that each kept corner gets its own vertex without pushing its neighbours around.
// All corners are judged at once against their original neighbours, which keeps the result
// mirror-symmetric for a symmetric section (a sequential rule would favour one side).
std::vector<size_t> spacedCorners(const std::vector<size_t>& fixed, const std::vector<Vector2d>& pts,
                                  const std::vector<double>& arc, double clustering, int panels) {
  const size_t count = fixed.size();
  std::vector<double> position(count), sharpness(count);
  for (size_t f = 0; f < count; ++f) {
    position[f] = inverseClusteredArcLength(arc[fixed[f]] / arc.back(), clustering) * panels;
    const bool end = f == 0 || f + 1 == count;
    if (end) {
      sharpness[f] = 1e9;  // ends are always kept
    } else {
      const size_t i = fixed[f];
      const Vector2d before = (pts[i] - pts[i - 1]).normalized(), after = (pts[i + 1] - pts[i]).normalized();
      sharpness[f] = 1.0 - before.dot(after);
    }
  }
  std::vector<size_t> kept;
  for (size_t f = 0; f < count; ++f) {
    const bool end = f == 0 || f + 1 == count;
    const bool crowded_before = !end && position[f] - position[f - 1] < 0.75 && sharpness[f] <= sharpness[f - 1];
    const bool crowded_after = !end && position[f + 1] - position[f] < 0.75 && sharpness[f] <= sharpness[f + 1];
    if (!crowded_before && !crowded_after) kept.push_back(fixed[f]);
  }
  return kept;
}

// The turning angle at a point is measured between the chords to the points at arc distance
// kCornerWindow x (piece length) behind and ahead of it, not between its two segments: a cut of a
// triangulated hull has segments of any length down to zero where the plane passes a mesh vertex,
// and the direction of such a sliver is set by round-off and the triangle's tilt, so a threshold
// on it toggles corners (and the panel distribution with them) on and off as the drift angle
// changes. Over the window a smooth hull turns by window / radius (0.04 m / 2 m = 1 deg at the
// S-175's bilge), far below the corner angle, while a real corner still turns by its full angle.
// Where both segments are longer than the window the chords are the segments themselves.
constexpr double kCornerWindow = 1e-3;

double pieceLength(const ContourPiece& piece) {
  double length = 0.0;
  const size_t n = piece.points.size();
  for (size_t i = 0; i + 1 < n; ++i) length += (piece.points[i + 1] - piece.points[i]).norm();
  if (piece.closed && n > 1) length += (piece.points.front() - piece.points.back()).norm();
  return length;
}

// The point at arc distance `distance` from point i along the polygon, backwards (direction -1)
// or forwards (+1); an open piece stops at its ends.
Vector2d pointAlong(const std::vector<Vector2d>& pts, bool closed, size_t i, double distance, int direction) {
  const size_t n = pts.size();
  size_t current = i;
  for (size_t steps = 0; steps < n; ++steps) {
    const bool at_end = direction < 0 ? current == 0 : current + 1 == n;
    if (at_end && !closed) return pts[current];
    const size_t next = direction < 0 ? (current + n - 1) % n : (current + 1) % n;
    const double segment = (pts[next] - pts[current]).norm();
    if (segment >= distance && segment > 0.0) return pts[current] + (distance / segment) * (pts[next] - pts[current]);
    distance -= segment;
    current = next;
  }
  return pts[current];
}

// Whether the options ask for the wave-length refinement (NaN, negative or zero: no).
bool wantsWaveRefinement(const PanelOptions& options) {
  return options.shortest_wave_number > 0.0 && options.wave_resolution > 0.0 && std::isfinite(options.wave_resolution);
}

// Whether input point i turns by more than the corner angle, both between its own segments and
// between the chords over `window` [m] of arc length either side (kCornerWindow).
bool isCorner(const std::vector<Vector2d>& pts, bool closed, size_t i, double corner_cos, double window) {
  const size_t n = pts.size();
  const Vector2d before = (pts[i] - pts[(i + n - 1) % n]).normalized();
  const Vector2d after = (pts[(i + 1) % n] - pts[i]).normalized();
  if (before.dot(after) >= corner_cos) return false;
  const Vector2d chord_before = (pts[i] - pointAlong(pts, closed, i, window, -1)).normalized();
  const Vector2d chord_after = (pointAlong(pts, closed, i, window, +1) - pts[i]).normalized();
  return chord_before.dot(chord_after) < corner_cos;
}

// Indices of the points kept as vertices: an open piece's ends and corners; a closed piece's
// corners, with `pts` (the piece's points) rotated to start at the first of them (at point 0 for
// a loop without corners, `smooth_loop`) and closed by repeating its first point at the end.
std::vector<size_t> cornersAndEnds(const ContourPiece& piece, const PanelOptions& options, std::vector<Vector2d>& pts,
                                   bool& smooth_loop) {
  const double corner_cos = std::cos(options.corner_angle_deg * kPi / 180.0);
  const double window = kCornerWindow * pieceLength(piece);
  std::vector<size_t> fixed;
  smooth_loop = false;
  if (!piece.closed) {
    fixed.push_back(0);
    for (size_t i = 1; i + 1 < pts.size(); ++i)
      if (isCorner(pts, false, i, corner_cos, window)) fixed.push_back(i);
    fixed.push_back(pts.size() - 1);
    return fixed;
  }
  for (size_t i = 0; i < pts.size(); ++i)
    if (isCorner(pts, true, i, corner_cos, window)) fixed.push_back(i);
  smooth_loop = fixed.empty();
  const size_t first = fixed.empty() ? 0 : fixed.front();
  std::rotate(pts.begin(), pts.begin() + static_cast<long>(first), pts.end());
  for (auto& f : fixed) f -= first;
  if (fixed.empty()) fixed.push_back(0);
  pts.push_back(pts.front());  // close the loop
  fixed.push_back(pts.size() - 1);
  return fixed;
}

// Arc length [m] at each point of a polyline, from 0 at the first.
std::vector<double> arcLengths(const std::vector<Vector2d>& pts) {
  std::vector<double> arc(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) arc[i] = arc[i - 1] + (pts[i] - pts[i - 1]).norm();
  return arc;
}

// Clustering of the panel indices of the fixed points over a whole piece: towards an open piece's
// waterline ends; none for a closed piece.
double pieceClustering(bool closed, const PanelOptions& options) {
  return closed ? 0.0 : std::clamp(options.waterline_clustering, 0.0, 1.0);
}

// Panel index of each fixed point, strictly increasing, first 0 and last `panels`: its clustered
// arc-length fraction of the piece, rounded.
std::vector<int> fixedPointPanelIndices(const panelling::PiecePolyline& piece, int panels, double clustering) {
  const std::vector<size_t>& fixed = piece.fixed;
  std::vector<int> index(fixed.size());
  for (size_t f = 0; f < fixed.size(); ++f) {
    const double u = inverseClusteredArcLength(piece.arc[fixed[f]] / piece.length(), clustering);
    index[f] = static_cast<int>(std::lround(u * panels));
  }
  index.front() = 0;
  index.back() = panels;
  for (size_t f = 1; f < fixed.size(); ++f) index[f] = std::max(index[f], index[f - 1] + 1);
  for (size_t f = fixed.size() - 1; f-- > 0;) index[f] = std::min(index[f], index[f + 1] - 1);
  return index;
}

// Adaptive refinement of user-drawn pieces (PanelOptions::max_turn_per_panel_deg, straight_density,
// panel_growth; docs/theory/SECTION_SOLVER.md, "Panels"): the base positions of each run are replaced,
// run by run, where the target panel length falls below the base panel's:
//   * curved stretches: a base panel that turns by tau > theta_max (the net turning of the input
//     polygon at its points within the panel's length around it, or within the input segment's
//     length, scaled to the panel's, where the points are sparser than the panels) is shortened
//     to theta_max/tau of its length;
//   * straight input segments (in a straight stretch longer than two base panels): the base
//     length divided by straight_density;
//   * short waves (shortest_wave_number K > 0): wave_resolution / K * exp(K |z| / 2), z the depth
//     of the input polygon at that arc length (the wave part of the potential, exp(K z), varies
//     over 1/K near the surface and fades below);
//   * the targets spread with a slope of panel_growth (h(s) <= h(s') + growth |s - s'|), so the
//     panels next to a refined bilge grow gradually along the side instead of jumping back to
//     the base length;
// and each touched run gets max(base count, round(integral ds / h)) panels placed by
// equidistributing ds / h. Untouched runs keep their base vertices exactly (a semicircle at the
// default panels turns by at most 5 deg per panel and is not touched). Everything is evaluated on
// a uniform grid of the arc length plus the base vertices, and the turning is counted per input
// point, so collinear points along a side change nothing. At most kMaxRefinement times the base
// count per piece, plus the rounding of each run (3.25 at worst in 20 000 random contours and
// options): beyond it the targets are relaxed by a common factor found by bisection, so a zigzag
// or a tiny max_turn_per_panel_deg cannot ask for thousands of panels.
constexpr double kMaxRefinement = 3.0;
// Sample intervals of the refinement per base panel (the uniform part of the grid).
constexpr int kSamplesPerBasePanel = 16;

// Signed turning [rad] of the input polygon at each point; the fixed points (ends and kept
// corners) turn by nothing, they are vertices anyway. A closed piece's first point counts at
// the end of the loop (arc length = its length).
std::vector<double> turningAtPoints(const panelling::PiecePolyline& piece) {
  const std::vector<Vector2d>& pts = piece.points;
  const size_t n = pts.size();  // closed pieces: the last point repeats the first
  std::vector<bool> kept(n, false);
  for (size_t f : piece.fixed) kept[f] = true;
  std::vector<double> turn(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    if (kept[i] && !(piece.smooth_loop && i == 0)) continue;  // a smooth loop's start is no corner
    if (i == 0 && !piece.closed) continue;
    const Vector2d before = pts[i] - pts[i > 0 ? i - 1 : n - 2], after = pts[i + 1] - pts[i];
    turn[i] = std::atan2(cross(before, after), before.dot(after));
  }
  if (piece.closed) std::swap(turn[0], turn[n - 1]);
  return turn;
}

// Net turning of the input polygon over a stretch of arc length: the change of direction across
// it, so a sliver segment that zigzags out and back (a cut passing a mesh vertex) adds nothing.
class PolygonTurning {
 public:
  explicit PolygonTurning(const panelling::PiecePolyline& piece)
      : arc_(piece.arc), closed_(piece.closed), cumulative_(piece.points.size() + 1, 0.0) {
    const std::vector<double> turn = turningAtPoints(piece);
    for (size_t i = 0; i < turn.size(); ++i) cumulative_[i + 1] = cumulative_[i] + turn[i];
  }

  // Turning [rad] of the points with arc length in (from, to] [m]; an open piece clamps at its
  // ends, a closed one wraps around.
  double across(double from, double to) const {
    const double total = arc_.back();
    if (!closed_) return upto(std::min(to, total)) - upto(std::max(from, 0.0));
    double sum = 0.0;
    if (from < 0.0) sum += upto(total) - upto(from + total), from = 0.0;
    if (to > total) sum += upto(to - total) - upto(0.0), to = total;
    return sum + upto(to) - upto(from);
  }

 private:
  // turning of the points at arc length <= s, s in [0, total]
  double upto(double s) const {
    return cumulative_[static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin())];
  }

  const std::vector<double>& arc_;
  bool closed_;
  std::vector<double> cumulative_;  // turning of the points before index k
};

// Length [m] of the straight stretch (consecutive straight segments) each input segment belongs
// to, 0 for curved segments.
std::vector<double> straightStretchLengths(const panelling::PiecePolyline& piece) {
  const size_t n = piece.points.size();
  const std::vector<bool>& straight = piece.straight;
  std::vector<double> stretch(n - 1, 0.0);
  for (size_t i = 0; i + 1 < n;) {
    size_t k = i;
    double length = 0.0;
    while (k + 1 < n && straight[k] == straight[i]) length += piece.arc[k + 1] - piece.arc[k], ++k;
    for (size_t q = i; q < k; ++q) stretch[q] = straight[i] ? length : 0.0;
    i = k;
  }
  return stretch;
}

// The input segment at arc length s [m].
size_t segmentAt(const panelling::PiecePolyline& piece, double s) {
  const std::vector<double>& arc = piece.arc;
  return std::min(arc.size() - 2, static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin()) - 1);
}

// Length [m] of a panel at arc length s that turns by at most theta [rad], a base panel of
// length h_base turning by tau > theta shortened to theta / tau of it (infinity where it turns by
// less). Its turning is that of the points within a window of the panel's length, or of the
// input segment's where a curve is given by fewer points than panels (the monotone cubic spreads
// a point's turning over its segments), scaled to the panel's length.
double turningLimitedLength(const panelling::PiecePolyline& piece, const PolygonTurning& turning, size_t segment,
                            double s, double h_base, double theta) {
  const double segment_length = piece.arc[segment + 1] - piece.arc[segment];
  const double window = std::max(h_base, piece.straight[segment] ? 0.0 : segment_length);
  const double tau = std::abs(turning.across(s - 0.5 * window, s + 0.5 * window)) * h_base / window;
  return tau > theta ? h_base * theta / tau : std::numeric_limits<double>::infinity();
}

// Length [m] of a panel at arc length s that resolves waves of wave number K [1/m]:
// wave_resolution / K * exp(K |z| / 2) at the depth z of the input polygon there, floored at
// 1e-6 of the base panel (a wave number of 1e300 must not make it zero).
double waveResolvingLength(const panelling::PiecePolyline& piece, size_t segment, double s, double h_base,
                           double wavenumber, double wave_resolution) {
  const std::vector<double>& arc = piece.arc;
  const double t = std::clamp((s - arc[segment]) / (arc[segment + 1] - arc[segment]), 0.0, 1.0);
  const double depth = -((1.0 - t) * piece.points[segment].y() + t * piece.points[segment + 1].y());
  // exp(K |z| / 2), capped where it no longer binds (h_base is the upper bound anyway)
  const double relax = std::exp(std::min(0.5 * wavenumber * std::max(depth, 0.0), 50.0));
  return std::max(wave_resolution / wavenumber * relax, 1e-6 * h_base);
}

// Target panel length [m] on each sample interval: the shortest of the turning, straight-side and
// wave-length limits that the options ask for (infinity where none binds).
std::vector<double> targetPanelLengths(const panelling::PiecePolyline& piece, const panelling::SampleGrid& grid,
                                       const PanelOptions& options) {
  const PolygonTurning turning(piece);
  const std::vector<double> stretch = straightStretchLengths(piece);
  const double theta = options.max_turn_per_panel_deg * kPi / 180.0;
  // (an infinite or absurdly large wave number is clamped; the floor of waveResolvingLength binds anyway)
  const double wavenumber =
      wantsWaveRefinement(options) ? std::min(options.shortest_wave_number, 1e6 / piece.length()) : 0.0;
  std::vector<double> target(grid.size(), std::numeric_limits<double>::infinity());
  for (size_t j = 0; j < grid.size(); ++j) {
    const double s = grid.mid[j], h_base = grid.base_length[j];
    const size_t segment = segmentAt(piece, s);
    if (theta > 0.0) target[j] = turningLimitedLength(piece, turning, segment, s, h_base, theta);
    // (a straight stretch shorter than two base panels, e.g. a chord read as straight next to a
    // sliver, is left alone)
    if (stretch[segment] > 2.0 * h_base && options.straight_density > 1.0)
      target[j] = std::min(target[j], h_base / options.straight_density);
    if (wavenumber > 0.0)
      target[j] =
          std::min(target[j], waveResolvingLength(piece, segment, s, h_base, wavenumber, options.wave_resolution));
  }
  return target;
}

// The graded panel lengths of the targets, relaxed by a common factor (bisection on it, up to the
// factor at which no target binds) where they would ask for more than max_panels panels.
std::vector<double> cappedPanelLengths(const panelling::SampleGrid& grid, const std::vector<double>& target,
                                       double growth, bool closed, double max_panels) {
  using panelling::gradedPanelLengths;
  using panelling::panelCount;
  const std::vector<double> lengths = gradedPanelLengths(grid, target, 1.0, growth, closed);
  if (!(panelCount(grid, lengths) > max_panels)) return lengths;
  double lo = 1.0, hi = 1.0;
  for (size_t j = 0; j < grid.size(); ++j)
    if (std::isfinite(target[j])) hi = std::max(hi, grid.base_length[j] / target[j]);
  for (int step = 0; step < 50; ++step) {
    const double scale = std::sqrt(lo * hi);
    (panelCount(grid, gradedPanelLengths(grid, target, scale, growth, closed)) > max_panels ? lo : hi) = scale;
  }
  return gradedPanelLengths(grid, target, hi, growth, closed);
}

// The runs that the panel lengths shorten anywhere (below their base panels) placed anew: as many
// panels as the integral of ds / h asks for, at least their base count, at equal shares of it.
// The other runs keep their base positions exactly.
panelling::RunPositions equidistributedRuns(const panelling::PiecePolyline& piece, const panelling::SampleGrid& grid,
                                            const std::vector<double>& lengths, const panelling::RunPositions& base) {
  panelling::RunPositions runs = base;
  size_t j = 0;
  for (size_t r = 0; r < base.size(); ++r) {
    const double s0 = piece.arc[piece.fixed[r]], s1 = piece.arc[piece.fixed[r + 1]];
    std::vector<double> cum{0.0}, at{s0};
    bool touched = false;
    for (; j < grid.size() && grid.mid[j] < s1; ++j) {
      if (lengths[j] < grid.base_length[j] * (1.0 - 1e-9)) touched = true;
      cum.push_back(cum.back() + grid.len[j] / lengths[j]);
      at.push_back(grid.edges[j + 1]);
    }
    if (!touched) continue;
    const int count = std::max(static_cast<int>(base[r].size()) - 1, static_cast<int>(std::lround(cum.back())));
    runs[r] = panelling::equidistributed(at, cum, count, s1);
  }
  return runs;
}

// Vertices of one piece resampled into (at least) `panels` panels (closed pieces: the first vertex
// is not repeated at the end).
std::vector<Vector2d> resamplePiece(const ContourPiece& piece, int panels, const PanelOptions& options) {
  const panelling::PiecePolyline polyline = panelling::polylineOf(piece, panels, options);
  panels = std::max(panels, static_cast<int>(polyline.fixed.size()) - 1);  // a panel per run at least
  panelling::RunPositions positions = panelling::basePositions(polyline, panels, options);
  if (panelling::wantsRefinement(options))
    positions = panelling::refinedPositions(polyline, panels, options, positions);
  return panelling::verticesAt(polyline, positions, options);
}

}  // namespace

namespace panelling {

PiecePolyline polylineOf(const ContourPiece& piece, int panels, const PanelOptions& options) {
  PiecePolyline out;
  out.closed = piece.closed;
  out.points = piece.points;
  const std::vector<size_t> fixed = cornersAndEnds(piece, options, out.points, out.smooth_loop);
  out.arc = arcLengths(out.points);
  std::vector<bool> fixed_point(out.points.size(), false);
  for (size_t f : fixed) fixed_point[f] = true;
  // A cut of a faceted hull mesh is followed exactly (PanelOptions::follow_polyline).
  out.straight = options.follow_polyline ? std::vector<bool>(out.points.size() - 1, true)
                                         : straightSegments(out.points, fixed_point);
  out.fixed = spacedCorners(fixed, out.points, out.arc, pieceClustering(piece.closed, options), panels);
  return out;
}

RunPositions basePositions(const PiecePolyline& piece, int panels, const PanelOptions& options) {
  const std::vector<int> index = fixedPointPanelIndices(piece, panels, pieceClustering(piece.closed, options));
  // Within each run the vertices are clustered towards its ends where these are waterline ends
  // or corners (the potential varies fastest there); a smooth closed loop stays uniform.
  const double run_clustering = piece.smooth_loop ? 0.0 : std::clamp(options.waterline_clustering, 0.0, 1.0);
  const int runs = static_cast<int>(piece.fixed.size()) - 1;
  RunPositions base(runs);
  for (int r = 0; r < runs; ++r) {
    const double s0 = piece.arc[piece.fixed[r]], s1 = piece.arc[piece.fixed[r + 1]];
    const int count = index[r + 1] - index[r];
    for (int i = 0; i <= count; ++i) {
      const double sigma = clusteredArcLength(static_cast<double>(i) / count, run_clustering);
      base[r].push_back(i == count ? s1 : s0 + sigma * (s1 - s0));
    }
  }
  return base;
}

bool wantsRefinement(const PanelOptions& options) {
  // user-drawn pieces only: a hull cut keeps the validated strip discretisation (see PanelOptions)
  return !options.follow_polyline &&
         (options.max_turn_per_panel_deg > 0.0 || options.straight_density > 1.0 || wantsWaveRefinement(options));
}

RunPositions refinedPositions(const PiecePolyline& piece, int panels, const PanelOptions& options,
                              const RunPositions& base) {
  const SampleGrid grid = sampleGrid(base, piece.length(), panels);
  const std::vector<double> target = targetPanelLengths(piece, grid, options);
  const std::vector<double> lengths =
      cappedPanelLengths(grid, target, options.panel_growth, piece.closed, kMaxRefinement * panels);
  return equidistributedRuns(piece, grid, lengths, base);
}

std::vector<Vector2d> verticesAt(const PiecePolyline& piece, const RunPositions& positions,
                                 const PanelOptions& options) {
  const std::vector<Vector2d>& pts = piece.points;
  std::vector<Vector2d> vertices;
  for (size_t r = 0; r + 1 < piece.fixed.size(); ++r) {
    const ContourRun run(pts, piece.arc, piece.straight, piece.fixed[r], piece.fixed[r + 1]);
    const PolylineRun polyline(pts, piece.arc, piece.fixed[r], piece.fixed[r + 1]);
    const int count = static_cast<int>(positions[r].size()) - 1;
    for (int i = 0; i < count; ++i) {
      const double s = positions[r][i];
      Vector2d vertex = i == 0 ? pts[piece.fixed[r]] : (options.follow_polyline ? polyline.at(s) : run.at(s));
      if (!piece.closed) vertex.y() = std::min(vertex.y(), 0.0);  // never above the waterline
      vertices.push_back(vertex);
    }
  }
  if (!piece.closed) vertices.push_back(pts.back());
  return vertices;
}

SampleGrid sampleGrid(const RunPositions& base, double total, int panels) {
  std::vector<double> base_vertices;  // every base vertex once, then the piece's end
  for (const auto& run : base) base_vertices.insert(base_vertices.end(), run.begin(), run.end() - 1);
  base_vertices.push_back(total);
  std::vector<double> x(base_vertices);
  const int uniform = kSamplesPerBasePanel * panels;
  for (int k = 0; k <= uniform; ++k) x.push_back(total * k / uniform);
  std::sort(x.begin(), x.end());
  SampleGrid grid;
  for (double v : x)
    if (grid.edges.empty() || v - grid.edges.back() > 1e-9 * total) grid.edges.push_back(v);
  grid.edges.back() = total;
  grid.total = total;
  for (size_t j = 0; j + 1 < grid.edges.size(); ++j) {
    grid.mid.push_back(0.5 * (grid.edges[j] + grid.edges[j + 1]));
    grid.len.push_back(grid.edges[j + 1] - grid.edges[j]);
    const auto above = std::upper_bound(base_vertices.begin(), base_vertices.end(), grid.mid[j]);
    const size_t p = static_cast<size_t>(above - base_vertices.begin()) - 1;
    grid.base_length.push_back(base_vertices[p + 1] - base_vertices[p]);
  }
  return grid;
}

std::vector<double> gradedPanelLengths(const SampleGrid& grid, const std::vector<double>& target, double scale,
                                       double growth, bool closed) {
  const size_t m = grid.size();
  const std::vector<double>& mid = grid.mid;
  std::vector<double> h(m);
  for (size_t j = 0; j < m; ++j) h[j] = scale * target[j];
  growth = std::max(growth, 0.0);
  // a 1D distance transform, two passes (a closed piece wraps around: twice)
  const double wrap = mid[0] + grid.total - mid[m - 1];  // from the last interval round to the first
  for (int round = 0; round < (closed ? 2 : 1); ++round) {
    for (size_t j = 1; j < m; ++j) h[j] = std::min(h[j], h[j - 1] + growth * (mid[j] - mid[j - 1]));
    if (closed) h[0] = std::min(h[0], h[m - 1] + growth * wrap);
    for (size_t j = m - 1; j-- > 0;) h[j] = std::min(h[j], h[j + 1] + growth * (mid[j + 1] - mid[j]));
    if (closed) h[m - 1] = std::min(h[m - 1], h[0] + growth * wrap);
  }
  for (size_t j = 0; j < m; ++j) h[j] = std::min(h[j], grid.base_length[j]);
  return h;
}

double panelCount(const SampleGrid& grid, const std::vector<double>& lengths) {
  double count = 0.0;
  for (size_t j = 0; j < grid.size(); ++j) count += grid.len[j] / lengths[j];
  return count;
}

std::vector<double> equidistributed(const std::vector<double>& at, const std::vector<double>& cum, int count,
                                    double end) {
  std::vector<double> positions{at.front()};
  size_t k = 1;
  for (int i = 1; i < count; ++i) {
    const double target = cum.back() * i / count;
    while (k + 1 < cum.size() && cum[k] < target) ++k;
    const double t = (target - cum[k - 1]) / (cum[k] - cum[k - 1]);
    positions.push_back(at[k - 1] + t * (at[k] - at[k - 1]));
  }
  positions.push_back(end);
  return positions;
}

}  // namespace panelling

SectionPanels makePanels(const SectionContour& contour, const PanelOptions& options) {
  if (options.panels < 4) throw GeometryError("panel count must be at least 4, got " + std::to_string(options.panels));
  double total_length = 0.0;
  std::vector<double> piece_length;
  for (const auto& piece : contour.pieces) {
    piece_length.push_back(pieceLength(piece));
    total_length += piece_length.back();
  }
  SectionPanels out;
  for (size_t p = 0; p < contour.pieces.size(); ++p) {
    const ContourPiece& piece = contour.pieces[p];
    const int panels = std::max(4, static_cast<int>(std::lround(options.panels * piece_length[p] / total_length)));
    const std::vector<Vector2d> vertices = resamplePiece(piece, panels, options);
    const int offset = static_cast<int>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), vertices.begin(), vertices.end());
    const int count = piece.closed ? static_cast<int>(vertices.size()) : static_cast<int>(vertices.size()) - 1;
    for (int i = 0; i < count; ++i) {
      const int a = offset + i;
      const int b = offset + (piece.closed ? (i + 1) % static_cast<int>(vertices.size()) : i + 1);
      const Vector2d edge = out.vertices[b] - out.vertices[a];
      const double length = edge.norm();
      if (length <= 0.0) continue;
      out.start.push_back(a);
      out.end.push_back(b);
      out.lengths.push_back(length);
      out.tangents.push_back(edge / length);
      out.normals.emplace_back(edge.y() / length, -edge.x() / length);
      out.midpoints.push_back(0.5 * (out.vertices[a] + out.vertices[b]));
    }
    out.area += std::abs(polygonSignedArea(vertices));
    for (const auto& v : vertices) out.draft = std::max(out.draft, -v.y());
    if (!piece.closed) {
      const double y_a = vertices.front().x(), y_b = vertices.back().x();
      out.waterline_breadth += y_b - y_a;
      for (int j = 1; j <= options.lid_points_per_piece; ++j)
        out.lid_points.emplace_back(y_a + (y_b - y_a) * j / (options.lid_points_per_piece + 1), 0.0);
    }
  }
  return out;
}

}  // namespace drift_seakeeping::core
