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

// Straight input segments (issue 8 item 5): segment i runs from point i to point i + 1.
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

// Adaptive refinement of user-drawn pieces (PanelOptions::max_turn_per_panel_deg, straight_density,
// panel_growth; docs/SECTION_SOLVER.md, "Panels"). `base` holds the arc-length positions of the
// base vertices of each run (first and last: the run's fixed points) and is replaced, run by run,
// where the target panel length falls below the base panel's:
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

// Whether the options ask for the wave-length refinement (NaN, negative or zero: no).
bool wantsWaveRefinement(const PanelOptions& options) {
  return options.shortest_wave_number > 0.0 && options.wave_resolution > 0.0 && std::isfinite(options.wave_resolution);
}

// `count` panels from at.front() to `end` with equal shares of the integral of ds / h, given as
// its running sum `cum` at the arc lengths `at` (cum.front() = 0; at.back() is `end` up to the
// sampling's merge tolerance): the vertex positions, both ends included.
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

void refinePanelPositions(const std::vector<Vector2d>& pts, const std::vector<double>& arc,
                          const std::vector<bool>& straight, const std::vector<size_t>& fixed, bool closed,
                          bool smooth_loop, int panels, const PanelOptions& options, std::vector<std::vector<double>>& base) {
  const size_t n = pts.size();  // closed pieces: the last point repeats the first
  const double total = arc.back();
  std::vector<bool> kept(n, false);
  for (size_t f : fixed) kept[f] = true;
  // signed turning of the input polygon at each point (kept corners and ends excluded: they are
  // vertices); a window's turning is the net change of direction across it, so a sliver segment
  // that zigzags out and back (a cut passing a mesh vertex) adds nothing
  std::vector<double> turn(n, 0.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    if (kept[i] && !(smooth_loop && i == 0)) continue;  // a smooth loop's start is no corner
    if (i == 0 && !closed) continue;
    const Vector2d before = pts[i] - pts[i > 0 ? i - 1 : n - 2], after = pts[i + 1] - pts[i];
    turn[i] = std::atan2(cross(before, after), before.dot(after));
  }
  if (closed) std::swap(turn[0], turn[n - 1]);  // the loop's first point counts at arc length `total`
  std::vector<double> cumulative(n + 1, 0.0);  // turning of the points before index k
  for (size_t i = 0; i < n; ++i) cumulative[i + 1] = cumulative[i] + turn[i];
  // net turning of the points with arc length in (from, to]; open pieces clamp at the ends, closed wrap
  auto turning = [&](double from, double to) {
    auto upto = [&](double s) {  // turning of the points at arc length <= s, s in [0, total]
      return cumulative[static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin())];
    };
    if (!closed) return upto(std::min(to, total)) - upto(std::max(from, 0.0));
    double sum = 0.0;
    if (from < 0.0) sum += upto(total) - upto(from + total), from = 0.0;
    if (to > total) sum += upto(to - total) - upto(0.0), to = total;
    return sum + upto(to) - upto(from);
  };
  // length of the straight stretch (consecutive straight segments) each segment belongs to
  std::vector<double> stretch(n - 1, 0.0);
  for (size_t i = 0; i + 1 < n;) {
    size_t k = i;
    double length = 0.0;
    while (k + 1 < n && straight[k] == straight[i]) length += arc[k + 1] - arc[k], ++k;
    for (size_t q = i; q < k; ++q) stretch[q] = straight[i] ? length : 0.0;
    i = k;
  }
  // sample intervals: a uniform grid and the base vertices
  std::vector<double> all_base;
  for (const auto& run : base) all_base.insert(all_base.end(), run.begin(), run.end() - 1);
  all_base.push_back(total);
  std::vector<double> x(all_base);
  const int grid = 16 * panels;
  for (int k = 0; k <= grid; ++k) x.push_back(total * k / grid);
  std::sort(x.begin(), x.end());
  std::vector<double> xs;
  for (double v : x)
    if (xs.empty() || v - xs.back() > 1e-9 * total) xs.push_back(v);
  xs.back() = total;
  const size_t m = xs.size() - 1;
  std::vector<double> mid(m), len(m), h_base(m), h_target(m, std::numeric_limits<double>::infinity());
  const double theta = options.max_turn_per_panel_deg * kPi / 180.0;
  // (an infinite or absurdly large wave number is clamped; the floor below binds anyway)
  const double wavenumber = wantsWaveRefinement(options) ? std::min(options.shortest_wave_number, 1e6 / total) : 0.0;
  for (size_t j = 0; j < m; ++j) {
    mid[j] = 0.5 * (xs[j] + xs[j + 1]);
    len[j] = xs[j + 1] - xs[j];
    const size_t p = static_cast<size_t>(std::upper_bound(all_base.begin(), all_base.end(), mid[j]) - all_base.begin()) - 1;
    h_base[j] = all_base[p + 1] - all_base[p];
    const size_t segment = std::min(n - 2, static_cast<size_t>(std::upper_bound(arc.begin(), arc.end(), mid[j]) - arc.begin()) - 1);
    if (theta > 0.0) {
      // turning per base panel: the turning of the points within a window of the panel's length,
      // or of the input segment's where a curve is given by fewer points than panels (the
      // monotone cubic spreads a point's turning over its segments)
      const double window = std::max(h_base[j], straight[segment] ? 0.0 : arc[segment + 1] - arc[segment]);
      const double tau = std::abs(turning(mid[j] - 0.5 * window, mid[j] + 0.5 * window)) * h_base[j] / window;
      if (tau > theta) h_target[j] = h_base[j] * theta / tau;
    }
    // (a straight stretch shorter than two base panels, e.g. a chord read as straight next to a
    // sliver, is left alone)
    if (stretch[segment] > 2.0 * h_base[j] && options.straight_density > 1.0)
      h_target[j] = std::min(h_target[j], h_base[j] / options.straight_density);
    if (wavenumber > 0.0) {
      const double t = std::clamp((mid[j] - arc[segment]) / (arc[segment + 1] - arc[segment]), 0.0, 1.0);
      const double depth = -((1.0 - t) * pts[segment].y() + t * pts[segment + 1].y());
      // exp(K |z| / 2), capped where it no longer binds (h_base is the upper bound anyway)
      const double relax = std::exp(std::min(0.5 * wavenumber * std::max(depth, 0.0), 50.0));
      // (floored at 1e-6 of the base panel: a wave number of 1e300 must not make it zero)
      h_target[j] = std::min(h_target[j], std::max(options.wave_resolution / wavenumber * relax, 1e-6 * h_base[j]));
    }
  }
  // spread the targets (a 1D distance transform, two passes; closed pieces wrap around)
  auto graded = [&](double scale) {
    std::vector<double> h(m);
    for (size_t j = 0; j < m; ++j) h[j] = scale * h_target[j];
    const double growth = std::max(options.panel_growth, 0.0);
    for (int round = 0; round < (closed ? 2 : 1); ++round) {
      for (size_t j = 1; j < m; ++j) h[j] = std::min(h[j], h[j - 1] + growth * (mid[j] - mid[j - 1]));
      if (closed) h[0] = std::min(h[0], h[m - 1] + growth * (mid[0] + total - mid[m - 1]));
      for (size_t j = m - 1; j-- > 0;) h[j] = std::min(h[j], h[j + 1] + growth * (mid[j + 1] - mid[j]));
      if (closed) h[m - 1] = std::min(h[m - 1], h[0] + growth * (mid[0] + total - mid[m - 1]));
    }
    for (size_t j = 0; j < m; ++j) h[j] = std::min(h[j], h_base[j]);
    return h;
  };
  auto count_of = [&](const std::vector<double>& lengths) {
    double count = 0.0;
    for (size_t j = 0; j < m; ++j) count += len[j] / lengths[j];
    return count;
  };
  std::vector<double> h = graded(1.0);
  if (count_of(h) > kMaxRefinement * panels) {
    // relax the targets uniformly: bisection on their scale, up to the scale at which none binds
    double lo = 1.0, hi = 1.0;
    for (size_t j = 0; j < m; ++j)
      if (std::isfinite(h_target[j])) hi = std::max(hi, h_base[j] / h_target[j]);
    for (int step = 0; step < 50; ++step) {
      const double scale = std::sqrt(lo * hi);
      (count_of(graded(scale)) > kMaxRefinement * panels ? lo : hi) = scale;
    }
    h = graded(hi);
  }
  size_t j = 0;
  for (size_t r = 0; r < base.size(); ++r) {
    const double s0 = arc[fixed[r]], s1 = arc[fixed[r + 1]];
    std::vector<double> cum{0.0}, at{s0};
    bool touched = false;
    for (; j < m && mid[j] < s1; ++j) {
      if (h[j] < h_base[j] * (1.0 - 1e-9)) touched = true;
      cum.push_back(cum.back() + len[j] / h[j]);
      at.push_back(xs[j + 1]);
    }
    if (!touched) continue;
    const int count = std::max(static_cast<int>(base[r].size()) - 1, static_cast<int>(std::lround(cum.back())));
    base[r] = equidistributed(at, cum, count, s1);
  }
}

// Vertices of one piece resampled into `panels` panels (closed pieces: the first vertex is not
// repeated at the end).
std::vector<Vector2d> resamplePiece(const ContourPiece& piece, int panels, const PanelOptions& options) {
  std::vector<Vector2d> pts = piece.points;
  const double corner_cos = std::cos(options.corner_angle_deg * kPi / 180.0);
  const double window = kCornerWindow * pieceLength(piece);
  auto is_corner = [&](size_t i) {
    const size_t n = pts.size();
    const Vector2d before = (pts[i] - pts[(i + n - 1) % n]).normalized();
    const Vector2d after = (pts[(i + 1) % n] - pts[i]).normalized();
    if (before.dot(after) >= corner_cos) return false;
    const Vector2d chord_before = (pts[i] - pointAlong(pts, piece.closed, i, window, -1)).normalized();
    const Vector2d chord_after = (pointAlong(pts, piece.closed, i, window, +1) - pts[i]).normalized();
    return chord_before.dot(chord_after) < corner_cos;
  };
  std::vector<size_t> fixed;
  bool closed_without_corners = false;
  if (piece.closed) {
    for (size_t i = 0; i < pts.size(); ++i)
      if (is_corner(i)) fixed.push_back(i);
    closed_without_corners = fixed.empty();
    const size_t first = fixed.empty() ? 0 : fixed.front();
    std::rotate(pts.begin(), pts.begin() + static_cast<long>(first), pts.end());
    for (auto& f : fixed) f -= first;
    if (fixed.empty()) fixed.push_back(0);
    pts.push_back(pts.front());  // close the loop
    fixed.push_back(pts.size() - 1);
  } else {
    fixed.push_back(0);
    for (size_t i = 1; i + 1 < pts.size(); ++i)
      if (is_corner(i)) fixed.push_back(i);
    fixed.push_back(pts.size() - 1);
  }
  std::vector<double> arc(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) arc[i] = arc[i - 1] + (pts[i] - pts[i - 1]).norm();
  const double total = arc.back();
  const double clustering = piece.closed ? 0.0 : std::clamp(options.waterline_clustering, 0.0, 1.0);
  std::vector<bool> fixed_point(pts.size(), false);
  for (size_t f : fixed) fixed_point[f] = true;
  // A cut of a faceted hull mesh is followed exactly (PanelOptions::follow_polyline).
  const std::vector<bool> straight =
      options.follow_polyline ? std::vector<bool>(pts.size() - 1, true) : straightSegments(pts, fixed_point);
  fixed = spacedCorners(fixed, pts, arc, clustering, panels);
  const int runs = static_cast<int>(fixed.size()) - 1;
  panels = std::max(panels, runs);
  // panel index of each fixed point, strictly increasing, first 0 and last `panels`
  std::vector<int> index(fixed.size());
  std::vector<double> u_fixed(fixed.size());
  for (size_t f = 0; f < fixed.size(); ++f) {
    u_fixed[f] = inverseClusteredArcLength(arc[fixed[f]] / total, clustering);
    index[f] = static_cast<int>(std::lround(u_fixed[f] * panels));
  }
  index.front() = 0;
  index.back() = panels;
  for (size_t f = 1; f < fixed.size(); ++f) index[f] = std::max(index[f], index[f - 1] + 1);
  for (size_t f = fixed.size() - 1; f-- > 0;) index[f] = std::min(index[f], index[f + 1] - 1);
  // Within each run the vertices are clustered towards its ends where these are waterline ends
  // or corners (the potential varies fastest there); a smooth closed loop stays uniform.
  const double run_clustering = closed_without_corners ? 0.0 : std::clamp(options.waterline_clustering, 0.0, 1.0);
  // base vertex positions (arc length) of each run
  std::vector<std::vector<double>> base(runs);
  for (int r = 0; r < runs; ++r) {
    const int count = index[r + 1] - index[r];
    for (int i = 0; i <= count; ++i) {
      const double sigma = clusteredArcLength(static_cast<double>(i) / count, run_clustering);
      base[r].push_back(i == count ? arc[fixed[r + 1]] : arc[fixed[r]] + sigma * (arc[fixed[r + 1]] - arc[fixed[r]]));
    }
  }
  // user-drawn pieces only: a hull cut keeps the validated strip discretisation (see PanelOptions)
  if (!options.follow_polyline &&
      (options.max_turn_per_panel_deg > 0.0 || options.straight_density > 1.0 || wantsWaveRefinement(options)))
    refinePanelPositions(pts, arc, straight, fixed, piece.closed, closed_without_corners, panels, options, base);
  std::vector<Vector2d> vertices;
  for (int r = 0; r < runs; ++r) {
    const ContourRun run(pts, arc, straight, fixed[r], fixed[r + 1]);
    const PolylineRun polyline(pts, arc, fixed[r], fixed[r + 1]);
    const int count = static_cast<int>(base[r].size()) - 1;
    for (int i = 0; i < count; ++i) {
      Vector2d vertex =
          i == 0 ? pts[fixed[r]] : (options.follow_polyline ? polyline.at(base[r][i]) : run.at(base[r][i]));
      if (!piece.closed) vertex.y() = std::min(vertex.y(), 0.0);  // never above the waterline
      vertices.push_back(vertex);
    }
  }
  if (!piece.closed) vertices.push_back(pts.back());
  return vertices;
}

}  // namespace

SectionPanels makePanels(const SectionContour& contour, const PanelOptions& options) {
  if (options.panels < 4) throw GeometryError("panel count must be at least 4, got " + std::to_string(options.panels));
  double total_length = 0.0;
  std::vector<double> piece_length;
  for (const auto& piece : contour.pieces) {
    double length = 0.0;
    const size_t n = piece.points.size();
    for (size_t i = 0; i + 1 < n; ++i) length += (piece.points[i + 1] - piece.points[i]).norm();
    if (piece.closed) length += (piece.points.front() - piece.points.back()).norm();
    piece_length.push_back(length);
    total_length += length;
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
