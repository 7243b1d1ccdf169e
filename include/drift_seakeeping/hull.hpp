// The hull model: a smooth wetted surface interpolated from the offsets and its watertight,
// mirror-symmetric triangulation (docs/theory/SECTIONS.md).
//
// Construction (steps 1-3 in the input axes of hull_description.hpp: half-breadth, height above
// the base line; the mesh of step 4 in the hull frame of conventions.hpp):
//  1. every section is clipped at the draft (a point is added on the waterline), a y = 0 point
//     is prepended when its first point lies off the centre plane, and sections lying wholly
//     above the waterline at the ends of the hull are dropped;
//  2. each section is taken as the polygon through its points and parametrised by its girth
//     fraction u in [0, 1] (chord length, u = 0 keel, 1 waterline). All sections are resampled at
//     the same number of girth points: the union of all sections' point fractions (merged where
//     closer than 1 % of the girth), each moved onto the section's own point when one lies that
//     close (so every input polygon is reproduced at its station), filled uniformly so that no
//     step exceeds 1/40 of the girth; when all sections have the same number of corners (hard
//     chines), the fractions are re-mapped so that corresponding corners share one fraction;
//  3. along x, each girth row (half-breadth and height of the m-th girth point) is interpolated
//     by a monotone cubic (PCHIP), straight where the data are collinear (SurfaceRow), evaluated
//     at four stations per input interval (the heights are kept non-decreasing along the girth);
//  4. the mesh joins consecutive stations by triangles on both sides, closes the ends with flat
//     faces where the end sections have area (transom, bow or bulb faces) and the top with the
//     waterplane ("lid"). The port vertex is the exact mirror image of the starboard vertex.
// The hydrostatics integrate the mesh; the strips cut the smooth surface of step 3 along its girth
// rows (rowHalfBreadth, rowHeight; strip_sections.hpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/interpolation.hpp"

namespace drift_seakeeping::core {

/// What a mesh triangle belongs to.
enum class HullFaceKind : unsigned char {
  kSide,  ///< port or starboard hull surface
  kEnd,   ///< flat face closing the hull at an end station (transom, bow or bulb face)
  kLid    ///< the still-waterplane area, z = 0 (not a wetted surface)
};

/// Volume enclosed by a closed mesh and its centroid.
struct VolumeMoments {
  double volume = 0.0;                          ///< [m^3], > 0 for an outward-oriented mesh
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< [m] in the mesh's axes
};

/// Closed triangulated surface of the displaced volume.
struct HullMesh {
  /// Vertices [m] in body axes: x from the AP forward, y to port, z up from the still waterline
  /// (z = 0 exactly on the waterline, < 0 under water).
  std::vector<Eigen::Vector3d> vertices;
  /// Vertex indices of each triangle, counter-clockwise seen from outside (outward normals).
  std::vector<std::array<int, 3>> triangles;
  std::vector<HullFaceKind> kinds;  ///< one per triangle

  /// Enclosed volume and centroid by the divergence theorem: every outward triangle (a, b, c)
  /// spans with the origin a tetrahedron of signed volume a.(b x c)/6 and centroid (a + b + c)/4
  /// (origin at the first vertex to limit cancellation).
  VolumeMoments volumeMoments() const;
};

/// One row of the hull surface along x (the half-breadth or the height of one girth point at
/// the input stations): the monotone cubic (PCHIP) through the data, except on intervals whose
/// data are collinear with a neighbouring interval's (a planar side, a knuckle line in plan
/// view), which are kept straight (PCHIP would bend an interval between a sloping and a constant
/// one). On constant stretches the two agree. Constant beyond the ends.
class SurfaceRow {
 public:
  SurfaceRow(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  /// Value at x on the data interval i (x_i <= x <= x_i+1; the ends give the data exactly, as
  /// operator() does), and the x-derivative there (one-sided at the ends) when `slope` is given.
  double evaluate(std::size_t i, double x, double* slope = nullptr) const;
  /// Largest |x-derivative| over the data interval i.
  double maxAbsSlope(std::size_t i) const;
  /// The data interval containing x (clamped to the first and last).
  std::size_t interval(double x) const;
  /// The cubic on data interval i in Hermite form: end values y0, y1 and end slopes d0, d1 (a
  /// straight interval has both slopes equal to its chord's).
  void hermite(std::size_t i, double& y0, double& y1, double& d0, double& d1) const;

 private:
  MonotoneCubic cubic_;
  std::vector<double> x_, y_;
  std::vector<bool> straight_;  // per interval [x_i, x_i+1]
};

class Hull {
 public:
  /// Validates the geometry (ConfigError, see validateHullGeometry) and builds the surface.
  explicit Hull(const HullGeometry& geometry);

  const HullGeometry& geometry() const { return geometry_; }
  const std::string& name() const { return geometry_.name; }
  double draft() const { return geometry_.draft; }                                                ///< [m]
  double lengthBetweenPerpendiculars() const { return geometry_.length_between_perpendiculars; }  ///< [m]
  /// Aft and forward ends of the wetted hull [m from the AP].
  double xAft() const { return stations_.front(); }
  double xFore() const { return stations_.back(); }
  /// Mesh stations [m from the AP] (the input wetted stations and the interpolated ones).
  const std::vector<double>& meshStations() const { return stations_; }
  /// Nominal girth fractions u of the mesh rows (0 keel, 1 waterline); each section's own
  /// fractions are moved onto its input points (see the header comment).
  const std::vector<double>& girthFractions() const { return girth_; }
  /// Indices of the input sections that were dropped because they lie wholly above the draft.
  const std::vector<int>& drySections() const { return dry_sections_; }

  const HullMesh& mesh() const { return mesh_; }

  /// Interpolated starboard half of the wetted section at x [m from the AP], keel to waterline:
  /// points (half-breadth [m], height above the base line [m]). Empty outside [xAft, xFore].
  std::vector<Eigen::Vector2d> halfSection(double x) const;
  /// Half-breadth of the interpolated waterline at x [m]; 0 outside the hull.
  double waterlineHalfBreadth(double x) const;

  /// The smooth surface along one girth row (the curves the plane cuts of strip_sections.hpp
  /// intersect, docs/theory/SECTIONS.md section 3). For xAft() <= x <= xFore():
  /// rowHalfBreadth(m, x) and rowHeight(m, x) are bitwise halfSection(x)[m] (half-breadth,
  /// height above the base line), `slope` receives d(half-breadth)/dx. `interval` is
  /// surfaceInterval(x), the interval between input sections that contains x.
  std::size_t surfaceInterval(double x) const { return row_breadth_.front().interval(x); }
  double rowHalfBreadth(std::size_t m, double x, std::size_t interval, double* slope = nullptr) const;
  double rowHeight(std::size_t m, double x, std::size_t interval) const;
  /// Largest |d(half-breadth)/dx| of any girth row anywhere on the hull: a plane cut at drift
  /// angle beta meets each row exactly once when |tan beta| times this is below 1.
  double maxRowSlope() const { return max_row_slope_; }
  /// True for hulls given by offsets (the smooth rows above define the surface); false for a
  /// mesh hull (mesh_hull.hpp), whose surface is its triangles.
  bool hasSmoothSurface() const { return !geometry_.mesh; }
  /// Largest transverse section area of the mesh stations [m^2]: the reference for "negligible"
  /// strip pieces (strip_sections.hpp).
  double maxSectionArea() const { return max_section_area_; }
  /// Largest extent of the wetted hull [m] (length, breadth or draft): the scale of geometric
  /// tolerances.
  double lengthScale() const { return length_scale_; }

 private:
  /// Half-sections (half-breadth, height above base) at the mesh stations, keel to waterline.
  std::vector<std::vector<Eigen::Vector2d>> stationHalfSections() const;
  void buildMesh(const std::vector<std::vector<Eigen::Vector2d>>& half_sections);

  HullGeometry geometry_;
  std::vector<int> dry_sections_;
  std::vector<double> girth_;               // common girth fractions u
  std::vector<SurfaceRow> row_breadth_;  // half-breadth along x, one per girth fraction
  std::vector<SurfaceRow> row_height_;   // height above base along x, one per girth fraction
  // per girth row m and input interval i, the rows below m whose height cubic can reach row m's
  // there (competitors_[competitor_begin_[m][i] .. competitor_begin_[m][i + 1]]): the clamp of
  // halfSection() makes a row's height the largest of its own and of these
  std::vector<std::vector<int>> competitor_begin_;
  std::vector<int> competitors_;
  double max_row_slope_ = 0.0;
  std::vector<double> stations_;            // mesh stations [m from the AP]
  HullMesh mesh_;
  double max_section_area_ = 0.0;
  double length_scale_ = 0.0;
};

}  // namespace drift_seakeeping::core
