// Strip sections of a hull: ordinary transverse strips (drift angle 0) and the drift-angle cuts
// of the Alternative Strip Method (FORMULATION.md §3.5, docs/theory/SECTIONS.md).
//
// The hull surface (hull.hpp) is cut by the vertical planes
//     xi' = (x - x_ref) cos(beta) + y sin(beta) = const,
// perpendicular to the track t = (cos beta, sin beta, 0), beta = atan2(v, u) > 0 when the ship
// moves towards port (conventions.hpp). In each plane the section coordinates are
//     s = -(x - x_ref) sin(beta) + y cos(beta)   (along l = (-sin beta, cos beta, 0), to the port
//                                                 side of the track, from the track axis through
//                                                 the reference point),
//     z  up from the still waterline (fluid z < 0),
// which at beta = 0 are exactly the section axes (y, z). The planes are the centres of the strips
// (midpoint rule) spanning the wetted hull's [min, max] of xi': equal strips, except that at a
// drift angle the xi' extremes of a significant flat end face (transom, barge bow) are strip
// boundaries too, with each interval between boundaries split into equal strips
// (docs/theory/SECTIONS.md section 2). A hull given by offsets is cut on its smooth surface, one point
// per girth row and side found by a 1D root search, so the cuts move smoothly with the plane and
// with beta (section 3); a mesh hull (mesh_hull.hpp), or an offsets hull at |tan beta| times
// Hull::maxRowSlope() >= 1 (where a row could meet a plane twice), is cut on its triangle mesh
// (section 4).
#pragma once

#include <vector>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/section_contour.hpp"

namespace drift_seakeeping::core {

constexpr int kDefaultStripCount = 30;
/// The step of a strip's neighbour cuts in strip widths (StripSection::slope_step).
constexpr double kSlopeStepFraction = 0.1;

/// One strip: the hull's cut by one plane xi' = position.
struct StripSection {
  /// xi' [m]: along the track from the reference point (= x - x_ref at beta = 0).
  double position = 0.0;
  /// Strip width along the track [m] (the midpoint-rule weight; not the same for all strips
  /// when the strips resolve an end face, see buildStrips).
  double spacing = 0.0;
  /// s [m] where the plane crosses the centre plane y = 0: exactly -position * tan(beta)
  /// (x - x_ref = position / cos(beta) there).
  double centerline_offset = 0.0;
  /// The cut in the plane's (s, z) axes, z = 0 the waterline, fluid z < 0; passes
  /// validatedContour() unchanged. Open pieces run from the smaller-s waterline end under the
  /// body to the larger-s end, closed (fully submerged) pieces counter-clockwise. No pieces: the
  /// plane cuts nothing, or only pieces of negligible area (< 1e-4 Hull::maxSectionArea()).
  SectionContour contour;
  /// The cuts at position + slope_step and position - slope_step (empty beyond the hull, and for
  /// cutHull's single cuts): the hull's slope along the strip axis at this strip
  /// (longitudinal_slope.hpp). slope_step = kSlopeStepFraction * spacing [m].
  SectionContour contour_ahead, contour_behind;
  double slope_step = 0.0;
  double area = 0.0;               ///< submerged area [m^2]
  double waterline_breadth = 0.0;  ///< sum of the open pieces' waterline breadths [m]

  bool empty() const { return contour.pieces.empty(); }
};

/// A set of strips at one drift angle.
struct StripSet {
  double drift_angle = 0.0;  ///< beta [rad]
  double reference_x = 0.0;  ///< x_ref [m from the AP]: origin of position and s
  std::vector<StripSection> strips;

  /// Midpoint-rule integrals over the strips: sum(area * spacing) [m^3] and
  /// sum(waterline_breadth * spacing) [m^2].
  double integratedVolume() const;
  double integratedWaterplaneArea() const;
};

/// Cuts the hull at `strip_count` planes perpendicular to the track at drift angle beta [rad],
/// |beta| < pi/2; positions are measured from x_ref [m from the AP] (usually the LCG). The strips
/// tile [min, max] of xi'. They are equal, except where an end face is large enough that its
/// oblique ramp (B_face |sin beta| long) matters (face area x ramp / 2 > 1e-4 A_max L'): then
/// the ramp's ends are strip boundaries, and each interval between boundaries gets equal strips
/// in proportion to its length (at least one). beta = 0 gives the ordinary, uniform transverse
/// strips. Throws std::invalid_argument on bad arguments.
StripSet buildStrips(const Hull& hull, double drift_angle, int strip_count, double reference_x);

/// One cut at xi' = position [m] (from x_ref) at drift angle beta [rad]; spacing is left 0.
/// A plane outside the hull gives an empty strip.
StripSection cutHull(const Hull& hull, double drift_angle, double reference_x, double position);

}  // namespace drift_seakeeping::core
