// The wetted contour of one 2D section: its pieces and their validation.
//
// Section axes (conventions.hpp): y to port, z up, still waterline z = 0, fluid in z < 0. A
// section is one or more pieces:
//   * open (surface-piercing): a polyline from one waterline point (z = 0) under the body to the
//     other. After validation it runs from the starboard (smaller y) end to the port end, so the
//     body lies on its left and the normal (t_z, -t_y) points into the fluid;
//   * closed (fully submerged, e.g. a bulb cut off from the waterline by a drift-angle plane):
//     a loop, counter-clockwise after validation (first point not repeated).
// The user's points are only a shape description: makePanels() (section_panelling.hpp) resamples
// every piece into the solver's own straight panels, so results do not depend on how densely the
// points were given.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace drift_seakeeping::core {

/// Invalid section geometry; the message names the problem (and the piece / point).
class GeometryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One piece of a section contour, points (y, z) [m].
struct ContourPiece {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;  ///< true: fully submerged loop; false: surface-piercing polyline
};

/// The wetted contour of one section (one or more disjoint pieces).
struct SectionContour {
  std::vector<ContourPiece> pieces;

  /// A single surface-piercing piece from a list of (y, z) points.
  static SectionContour singlePiece(std::vector<Eigen::Vector2d> points);
  /// Cross-sectional area below the waterline [m^2].
  double area() const;
  /// Sum of the waterline breadths of the surface-piercing pieces [m].
  double waterlineBreadth() const;
  /// Depth of the deepest point below the waterline [m] (>= 0).
  double draft() const;
  /// Largest extent of the contour [m], the length scale of geometric tolerances.
  double lengthScale() const;
};

/// Checks a contour and returns it cleaned (duplicate points removed, waterline ends snapped to
/// z = 0 within 1e-9 of the length scale) and oriented as described above. Throws GeometryError
/// for fewer than 3 points, non-finite coordinates, points above the waterline, an open piece
/// that does not start and end on z = 0 or touches it in between, a closed piece that reaches the
/// waterline, coinciding waterline ends, and self-intersections (also between pieces).
SectionContour validatedContour(const SectionContour& contour);

/// Signed area of a closed polygon [m^2] (shoelace; counter-clockwise positive, the last point
/// joined to the first).
double polygonSignedArea(const std::vector<Eigen::Vector2d>& loop);

}  // namespace drift_seakeeping::core
