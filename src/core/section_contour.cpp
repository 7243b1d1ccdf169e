// Section contour validation (see section_contour.hpp).
#include "drift_seakeeping/section_contour.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {
namespace {

using Eigen::Vector2d;

std::string describe(const Vector2d& p) {
  std::ostringstream s;
  s << "(y=" << p.x() << ", z=" << p.y() << ")";
  return s.str();
}

std::string pieceName(size_t piece, size_t count) {
  return count > 1 ? "contour piece " + std::to_string(piece) : "contour";
}

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Area enclosed by a piece (open pieces are closed along the waterline).
double pieceArea(const ContourPiece& piece) { return std::abs(polygonSignedArea(piece.points)); }

// A piece thinner than kMinimumFullness of its girth squared (area / girth^2; a circle has
// 1/(4 pi), a 1:1000 slab 2.5e-4) is a plate: its panels face each other at no distance and
// the boundary-integral system is singular (found by fuzz_section_geometry: a collinear closed
// triangle 1e-9 m thick was accepted and the solver threw "singular").
constexpr double kMinimumFullness = 1e-7;
constexpr double kMaxSectionCoordinate = 1e5;  // [m]
// Below 1e-6 m products of panel lengths (~L^4 in the least-squares normal equations) underflow
// and the boundary-integral system turns singular (found by fuzz_section_geometry: a closed
// piece 1e-137 m across passed every relative check, then the solver threw "singular").
constexpr double kMinSectionSize = 1e-6;  // [m]
// Faces that the panels cannot tell apart. Two faces of the contour closer than kMinClearance of
// the section's size make the boundary-integral system singular: cond(D) grows as
// 2 / (gap / size) for a slot or the gap between twin hulls (1.6-2.2, measured with 32 and 200
// panels), the least-squares normal equations square it (FORMULATION.md §2.3), and at
// cond(D) ~ 1e8 their Cholesky factorisation fails; 1e-5 keeps cond(D) under ~2e5 (1e-5 of a
// 20 m section is 0.2 mm). Two faces meeting at a vertex at a small angle (a spike, a knife-edge
// fin) fail earlier, on accuracy: on a 2 m box with a 0.5 m keel fin the energy identity (damping
// against radiated energy) is off by 0.2 % at 1 deg, 0.8 % at 0.3 deg, 7 % at 0.1 deg and 44 % at 0.03 deg
// with 60 panels, where the sway added mass turns negative; 200 panels hold 0.4 % to 0.1 deg.
// Below kMinFaceAngle (0.57 deg, no hull section or drift cut comes near it) a spike is refused.
// Found by fuzz_section_geometry (eight crashes in a 15 min campaign): contours folding
// back on themselves at a vertex passed every check, then the solver threw "singular".
constexpr double kMinClearance = 1e-5;  // smallest gap between faces, as a fraction of the section size
constexpr double kMinFaceAngle = 1e-2;  // [rad] smallest angle between the two faces at a vertex (0.57 deg)

double loopLength(const std::vector<Vector2d>& pts) {
  double length = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) length += (pts[(i + 1) % pts.size()] - pts[i]).norm();
  return length;
}

void requireFullness(const std::vector<Vector2d>& pts, const std::string& name) {
  const double girth = loopLength(pts);
  const double area = std::abs(polygonSignedArea(pts));
  if (!(area > kMinimumFullness * girth * girth))
    throw GeometryError(name + " encloses (almost) no area: " + std::to_string(area) + " m^2 for a girth of " +
                        std::to_string(girth) + " m (a plate, not a section)");
}

double pointSegmentDistance(const Vector2d& p, const Vector2d& s0, const Vector2d& s1) {
  const Vector2d e = s1 - s0;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - s0).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (s0 + t * e - p).norm();
}

// Distance between segments [a, b] and [c, d] that do not intersect.
double segmentGap(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

// True when segments [a, b] and [c, d] intersect (touching counts), with tolerance tol.
bool segmentsIntersect(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d, double tol) {
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) - tol || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) - tol ||
      std::max(a.y(), b.y()) < std::min(c.y(), d.y()) - tol || std::max(c.y(), d.y()) < std::min(a.y(), b.y()) - tol)
    return false;
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  const double scale_ab = (b - a).norm(), scale_cd = (d - c).norm();
  const bool ab_straddles = (d1 > tol * scale_ab && d2 < -tol * scale_ab) || (d1 < -tol * scale_ab && d2 > tol * scale_ab);
  const bool cd_straddles = (d3 > tol * scale_cd && d4 < -tol * scale_cd) || (d3 < -tol * scale_cd && d4 > tol * scale_cd);
  if (ab_straddles && cd_straddles) return true;
  // touching or collinear overlap: a point of one segment lies on the other
  return segmentGap(a, b, c, d) <= tol;
}

struct Segment {
  size_t piece, index;
  Vector2d a, b;
};

std::string segmentName(const Segment& s, size_t piece_count) {
  return "segment " + std::to_string(s.index) + " of " + pieceName(s.piece, piece_count) + " " + describe(s.a) +
         "-" + describe(s.b);
}

// Contour length along each piece, to tell a gap between two faces (the contour runs out and back
// between them) from a short run of one face.
class ContourRuns {
 public:
  explicit ContourRuns(const SectionContour& contour) : contour_(contour), girth_at_(contour.pieces.size()) {
    for (size_t p = 0; p < contour.pieces.size(); ++p) {
      const auto& pts = contour.pieces[p].points;
      auto& g = girth_at_[p];  // g[i]: contour length from point 0 to point i (g[n]: the closed loop)
      g.push_back(0.0);
      for (size_t i = 0; i < pts.size(); ++i) g.push_back(g.back() + (pts[(i + 1) % pts.size()] - pts[i]).norm());
    }
  }
  // contour length strictly between two segments of one piece (the shorter way round a closed one)
  double between(const Segment& a, const Segment& b) const {
    const auto& g = girth_at_[a.piece];
    const size_t lo = std::min(a.index, b.index), hi = std::max(a.index, b.index);
    const double inner = g[hi] - g[lo + 1];
    return contour_.pieces[a.piece].closed ? std::min(inner, g.back() - g[hi + 1] + g[lo]) : inner;
  }

 private:
  const SectionContour& contour_;
  std::vector<std::vector<double>> girth_at_;
};

std::string narrowGapMessage(const Segment& first, const Segment& second, size_t pieces, double gap,
                             double clearance) {
  std::ostringstream msg;
  msg << "section contour nearly touches itself: " << segmentName(first, pieces) << " comes within " << gap
      << " m of " << segmentName(second, pieces) << "; faces closer than 1e-5 of the section's size (" << clearance
      << " m) cannot be told apart by the panels";
  return msg.str();
}

// Refuses a contour that crosses or touches itself (within tol), or whose faces that do not share
// a vertex come closer than `clearance` (kMinClearance of its size). A crossing is reported in
// preference to a narrow gap.
void checkSelfIntersections(const SectionContour& contour, double tol, double clearance) {
  std::vector<Segment> segments;
  for (size_t p = 0; p < contour.pieces.size(); ++p) {
    const auto& pts = contour.pieces[p].points;
    const size_t count = contour.pieces[p].closed ? pts.size() : pts.size() - 1;
    for (size_t i = 0; i < count; ++i) segments.push_back({p, i, pts[i], pts[(i + 1) % pts.size()]});
  }
  // sweep along y: only segments whose y-ranges overlap (widened by the clearance) can meet
  std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) {
    return std::min(a.a.x(), a.b.x()) < std::min(b.a.x(), b.b.x());
  });
  const size_t pieces = contour.pieces.size();
  const ContourRuns runs(contour);
  std::string narrow_gap;  // the first pair closer than the clearance, reported if nothing crosses
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const double s_end = std::max(s.a.x(), s.b.x()) + std::max(tol, clearance);
    for (size_t j = i + 1; j < segments.size() && std::min(segments[j].a.x(), segments[j].b.x()) <= s_end; ++j) {
      const Segment& t = segments[j];
      if (s.piece == t.piece) {
        const size_t n = contour.pieces[s.piece].closed ? contour.pieces[s.piece].points.size() : 0;
        const size_t lo = std::min(s.index, t.index), hi = std::max(s.index, t.index);
        const bool adjacent = (hi == lo + 1) || (n > 0 && lo == 0 && hi == n - 1);
        if (adjacent) continue;  // they share a vertex: checkFaceAngles looks at the angle there
      }
      const bool s_first = s.piece < t.piece || (s.piece == t.piece && s.index < t.index);
      const Segment& first = s_first ? s : t;
      const Segment& second = s_first ? t : s;
      if (segmentsIntersect(s.a, s.b, t.a, t.b, tol))
        throw GeometryError("section contour intersects itself: " + segmentName(first, pieces) + " meets " +
                            segmentName(second, pieces));
      // a gap has fluid between the faces: the contour from one to the other runs out and back,
      // longer than twice the clearance (segments joined by a run shorter than that are one face)
      const double gap = segmentGap(s.a, s.b, t.a, t.b);
      if (narrow_gap.empty() && gap < clearance && (s.piece != t.piece || runs.between(s, t) > 2.0 * clearance))
        narrow_gap = narrowGapMessage(first, second, pieces, gap, clearance);
    }
  }
  if (!narrow_gap.empty()) throw GeometryError(narrow_gap);
}

// Refuses a piece that folds back on itself: at a vertex the faces on either side meet at less
// than kMinFaceAngle, a spike or slit of no thickness (their panels coincide).
void checkFaceAngles(const ContourPiece& piece, const std::string& name) {
  const auto& pts = piece.points;
  const size_t n = pts.size();
  const size_t first = piece.closed ? 0 : 1, last = piece.closed ? n : n - 1;
  for (size_t i = first; i < last; ++i) {
    const Vector2d back = pts[(i + n - 1) % n] - pts[i], ahead = pts[(i + 1) % n] - pts[i];
    const double angle = std::atan2(std::abs(cross(back, ahead)), back.dot(ahead));
    if (angle < kMinFaceAngle) {
      std::ostringstream msg;
      msg << "the " << name << " folds back on itself at point " << i << " " << describe(pts[i])
          << ": the faces either side of it meet at " << angle * 180.0 / kPi
          << " deg, a spike too thin for the panels (at least 0.57 deg is needed)";
      throw GeometryError(msg.str());
    }
  }
}

ContourPiece validatedPiece(const ContourPiece& input, size_t index, size_t count, double tol) {
  const std::string name = pieceName(index, count);
  if (input.points.size() < 3)
    throw GeometryError(name + " has " + std::to_string(input.points.size()) + " points; at least 3 are needed");
  for (size_t i = 0; i < input.points.size(); ++i) {
    if (!std::isfinite(input.points[i].x()) || !std::isfinite(input.points[i].y()))
      throw GeometryError("point " + std::to_string(i) + " of the " + name + " is not a finite number");
    // beyond 1e5 m K y overflows the wave functions (found by fuzz_section_geometry: a 1e100 m
    // section gave NaN coefficients); no floating structure is 100 km across
    if (input.points[i].cwiseAbs().maxCoeff() > kMaxSectionCoordinate)
      throw GeometryError("point " + std::to_string(i) + " of the " + name + " " + describe(input.points[i]) +
                          " is more than 1e5 m from the origin");
  }
  ContourPiece piece;
  piece.closed = input.closed;
  for (const Vector2d& p : input.points)
    if (piece.points.empty() || (p - piece.points.back()).norm() > tol) piece.points.push_back(p);
  if (piece.closed && piece.points.size() > 1 && (piece.points.front() - piece.points.back()).norm() <= tol)
    piece.points.pop_back();
  if (piece.points.size() < 3)
    throw GeometryError(name + " has fewer than 3 distinct points");
  auto& pts = piece.points;
  if (piece.closed) {
    for (size_t i = 0; i < pts.size(); ++i)
      if (pts[i].y() >= -tol)
        throw GeometryError("closed " + name + " must be fully submerged, but point " + std::to_string(i) + " " +
                            describe(pts[i]) + " is on or above the waterline z = 0");
    const double area = polygonSignedArea(pts);
    if (std::abs(area) <= tol * tol) throw GeometryError("closed " + name + " encloses no area");
    if (area < 0.0) std::reverse(pts.begin(), pts.end());
    checkFaceAngles(piece, "closed " + name);
    return piece;
  }
  if (std::abs(pts.front().y()) > tol)
    throw GeometryError(name + " must start on the waterline z = 0; its first point is " + describe(pts.front()));
  if (std::abs(pts.back().y()) > tol)
    throw GeometryError(name + " must end on the waterline z = 0; its last point is " + describe(pts.back()));
  pts.front().y() = 0.0;
  pts.back().y() = 0.0;
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    if (pts[i].y() > tol)
      throw GeometryError("point " + std::to_string(i) + " " + describe(pts[i]) + " of the " + name +
                          " is above the waterline z = 0");
    if (pts[i].y() >= -tol)
      throw GeometryError("point " + std::to_string(i) + " " + describe(pts[i]) + " of the " + name +
                          " touches the waterline between its ends; give the parts as separate pieces");
  }
  if (std::abs(pts.back().x() - pts.front().x()) <= tol)
    throw GeometryError("the two waterline points of the " + name + " coincide at y = " +
                        std::to_string(pts.front().x()));
  if (pts.front().x() > pts.back().x()) std::reverse(pts.begin(), pts.end());
  checkFaceAngles(piece, name);
  return piece;
}

}  // namespace

double polygonSignedArea(const std::vector<Eigen::Vector2d>& loop) {
  double twice = 0.0;
  for (size_t i = 0; i < loop.size(); ++i) twice += cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * twice;
}

SectionContour SectionContour::singlePiece(std::vector<Eigen::Vector2d> points) {
  SectionContour contour;
  contour.pieces.push_back({std::move(points), false});
  return contour;
}

double SectionContour::area() const {
  double sum = 0.0;
  for (const auto& piece : pieces) sum += pieceArea(piece);
  return sum;
}

double SectionContour::waterlineBreadth() const {
  double sum = 0.0;
  for (const auto& piece : pieces)
    if (!piece.closed && piece.points.size() > 1) sum += std::abs(piece.points.back().x() - piece.points.front().x());
  return sum;
}

double SectionContour::draft() const {
  double deepest = 0.0;
  for (const auto& piece : pieces)
    for (const auto& p : piece.points) deepest = std::min(deepest, p.y());
  return -deepest;
}

double SectionContour::lengthScale() const {
  double lo_y = 0, hi_y = 0, lo_z = 0, hi_z = 0;
  bool first = true;
  for (const auto& piece : pieces)
    for (const auto& p : piece.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
      if (first) {
        lo_y = hi_y = p.x();
        lo_z = hi_z = p.y();
        first = false;
      }
      lo_y = std::min(lo_y, p.x());
      hi_y = std::max(hi_y, p.x());
      lo_z = std::min(lo_z, p.y());
      hi_z = std::max(hi_z, p.y());
    }
  const double scale = std::max(hi_y - lo_y, hi_z - lo_z);
  return scale > 0.0 ? scale : 1.0;
}

SectionContour validatedContour(const SectionContour& contour) {
  if (contour.pieces.empty()) throw GeometryError("section contour has no points");
  if (!(contour.lengthScale() >= kMinSectionSize)) {
    char size[32];
    std::snprintf(size, sizeof size, "%.3g", contour.lengthScale());
    throw GeometryError(std::string("section contour is ") + size + " m across, smaller than the 1e-06 m the solver resolves");
  }
  const double tol = 1e-9 * contour.lengthScale();
  SectionContour out;
  for (size_t i = 0; i < contour.pieces.size(); ++i)
    out.pieces.push_back(validatedPiece(contour.pieces[i], i, contour.pieces.size(), tol));
  checkSelfIntersections(out, tol, kMinClearance * contour.lengthScale());
  // waterline intervals of surface-piercing pieces must be disjoint (no piece inside another)
  std::vector<std::pair<double, double>> intervals;
  for (const auto& piece : out.pieces)
    if (!piece.closed) intervals.emplace_back(piece.points.front().x(), piece.points.back().x());
  std::sort(intervals.begin(), intervals.end());
  for (size_t i = 1; i < intervals.size(); ++i)
    if (intervals[i].first <= intervals[i - 1].second + tol)
      throw GeometryError("surface-piercing contour pieces overlap at the waterline near y = " +
                          std::to_string(intervals[i].first));
  for (size_t i = 0; i < out.pieces.size(); ++i)  // after the self-intersections (a bow tie has no area)
    requireFullness(out.pieces[i].points, (out.pieces[i].closed ? "closed " : "") + pieceName(i, out.pieces.size()));
  return out;
}

}  // namespace drift_seakeeping::core
