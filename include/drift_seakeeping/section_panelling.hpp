// The solver's panels of one 2D section: a validated contour (section_contour.hpp) resampled
// into straight panels, clustered towards the waterline ends and corners and refined where the
// base distribution is too coarse (docs/theory/SECTION_SOLVER.md, "Panels").
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "drift_seakeeping/section_contour.hpp"

namespace drift_seakeeping::core {

/// How the solver discretises a section.
struct PanelOptions {
  /// Base number of panels over all pieces (shared in proportion to their lengths, at least 4 per
  /// piece); the adaptive refinement below adds panels to user-drawn pieces where this base
  /// distribution is too coarse, so a section may get more. 48 keeps every semicircle coefficient
  /// (no refinement there) within 0.35 % of the multipole solution over omega^2 R/g = 0.05-3.5
  /// (40 panels: 0.49 %), see test_section_solver_semicircle; with the refinement a heeled
  /// rectangle with 1 m bilges meets 0.5 % too (89 panels, test_section_straight_segments).
  int panels = 48;
  /// Clustering towards the ends of each run between fixed vertices (waterline ends and
  /// corners; a smooth closed piece stays uniform): 0 uniform in arc length, 1 cosine spacing.
  /// 0.6 makes the end panels about a third of the middle ones.
  double waterline_clustering = 0.6;
  /// Turning angle [deg] above which an input point is kept as a corner vertex (chines, bilge
  /// corners). Between corners, straight input segments (collinear points, or a segment more than
  /// 4 times longer than its neighbours) are kept straight and the other stretches are resampled
  /// along a monotone cubic through their points (docs/theory/SECTION_SOLVER.md).
  double corner_angle_deg = 25.0;
  /// Interior waterline ("lid") points per surface-piercing piece where the interior relation is
  /// imposed to remove irregular frequencies (FORMULATION.md §2.4); 0 switches the remedy off.
  int lid_points_per_piece = 5;
  /// Resample along a C1 cubic through the input points (Hermite in arc length, the tangent at
  /// a point the chord between its neighbours; no straight-segment detection, no slope limiter).
  /// For contours that are plane cuts of a hull, whose points slide along the hull and whose
  /// segment lengths and turning angles change with the cut's position and drift angle: the
  /// panels, and with them the coefficients, then move smoothly with both (along the straight
  /// segments a vertex's path kinks wherever it passes a point; docs/theory/SECTION_SOLVER.md, "Hull
  /// cuts"). Only hard corners (corner_angle_deg, measured over a window) stay vertices.
  bool follow_polyline = false;
  /// Adaptive refinement of user-drawn pieces (not of hull cuts, follow_polyline; at most about
  /// 3 times the base count per piece; docs/theory/SECTION_SOLVER.md, "Panels"): where a base panel turns by more
  /// than this angle [deg] (a small bilge radius), its length is reduced so that it turns by at
  /// most this much; 0 switches the curvature refinement off.
  double max_turn_per_panel_deg = 10.0;
  /// Straight stretches longer than two base panels (long sides, flat bottoms) get this many
  /// times the base density (1: none). With both off the base distribution is used as it is.
  double straight_density = 1.5;
  /// Away from refined stretches the target panel length grows by at most this fraction of the
  /// distance (neighbouring panels differ by up to about 20 %).
  double panel_growth = 0.2;
  /// Wave-length refinement of user-drawn pieces: the largest wave number K = omega^2/g [1/m] the
  /// panels must resolve (the shortest wave of a request; 0: none, the default, so a solver's
  /// panels do not depend on frequency unless asked). Near the free surface the potential varies
  /// over 1/K (its wave part as exp(K z)), so the panel length is limited to
  /// wave_resolution / K * exp(K |z| / 2) [m], which relaxes with depth as the wave part fades.
  double shortest_wave_number = 0.0;
  /// K h at the waterline under the wave-length refinement (0.05: a semicircle at the default 48
  /// base panels within 0.25 % of the multipole solution at omega^2 R/g = 5 and 10, where the
  /// plain 48 panels are 1.1-1.3 % off; test_section_solver_semicircle).
  double wave_resolution = 0.05;
};

/// The solver's panels of one section.
struct SectionPanels {
  std::vector<Eigen::Vector2d> vertices;       ///< panel end points [m]
  std::vector<int> start, end;                 ///< vertex indices of each panel
  std::vector<Eigen::Vector2d> midpoints;      ///< collocation points [m]
  std::vector<Eigen::Vector2d> tangents;       ///< unit tangents along the contour
  std::vector<Eigen::Vector2d> normals;        ///< unit normals out of the body into the fluid
  std::vector<double> lengths;                 ///< panel lengths [m]
  std::vector<Eigen::Vector2d> lid_points;     ///< interior waterline points (z = 0) [m]
  double area = 0.0;                           ///< submerged area of the panelled section [m^2]
  double waterline_breadth = 0.0;              ///< [m]
  double draft = 0.0;                          ///< depth of the deepest vertex [m]

  int panelCount() const { return static_cast<int>(midpoints.size()); }
};

/// Resamples a validated contour into panels (waterline clustering, corners kept).
SectionPanels makePanels(const SectionContour& validated_contour, const PanelOptions& options);

/// The stages of the panel placer of makePanels(), one validated piece at a time
/// (docs/theory/SECTION_SOLVER.md, "Panels"):
///   1. polylineOf: the piece's points in arc length, its fixed points (waterline ends, corners)
///      and the input segments kept straight;
///   2. basePositions: the base panels of each run between fixed points, clustered towards the
///      run's ends;
///   3. refinedPositions (user-drawn pieces, wantsRefinement): shorter panels where the base ones
///      turn too much, along long straight sides and near the waterline for short waves;
///   4. verticesAt: the panel vertices at those arc lengths, along the piece's shape.
/// Exposed for their unit tests (test_section_panelling).
namespace panelling {

/// A validated piece prepared for panelling.
struct PiecePolyline {
  /// Input points [m]; a closed piece's start at its first corner and end with its first point again.
  std::vector<Eigen::Vector2d> points;
  std::vector<double> arc;              ///< arc length of each point from the first [m]
  std::vector<bool> straight;           ///< per input segment (point i to i + 1): kept a straight line
  std::vector<size_t> fixed;            ///< points kept as vertices, ascending: first 0, last the end
  bool closed = false;                  ///< a fully submerged loop
  bool smooth_loop = false;             ///< a closed piece without corners (its panels stay uniform)

  double length() const { return arc.back(); }  ///< [m]
};

/// Arc-length positions [m] of the panel vertices of each run between consecutive fixed points:
/// run r from arc[fixed[r]] to arc[fixed[r + 1]], both ends included.
using RunPositions = std::vector<std::vector<double>>;

/// Stage 1; `panels`: the piece's base panel count (corners closer than 0.75 of a base panel to a
/// sharper neighbour are dropped).
PiecePolyline polylineOf(const ContourPiece& validated_piece, int panels, const PanelOptions& options);
/// Stage 2: `panels` (at least one per run) base panels, their ends at the fixed points.
RunPositions basePositions(const PiecePolyline& piece, int panels, const PanelOptions& options);
/// Whether the options ask for stage 3.
bool wantsRefinement(const PanelOptions& options);
/// Stage 3 from the base positions of `panels` panels: every run whose panels the targets shorten
/// is placed anew with at least its base count; the others keep their base positions.
RunPositions refinedPositions(const PiecePolyline& piece, int panels, const PanelOptions& options,
                              const RunPositions& base);
/// Stage 4: the vertices [m] (a closed piece's first one not repeated at the end).
std::vector<Eigen::Vector2d> verticesAt(const PiecePolyline& piece, const RunPositions& positions,
                                        const PanelOptions& options);

/// The sample intervals on which stage 3 evaluates its target panel lengths: a uniform grid of
/// 16 intervals per base panel merged with the base vertices, over [0, total].
struct SampleGrid {
  std::vector<double> edges;        ///< interval ends [m], ascending from 0 to total
  std::vector<double> mid, len;     ///< mid-point and length of each interval [m]
  std::vector<double> base_length;  ///< length of the base panel holding each interval [m]
  double total = 0.0;               ///< the piece's length [m]

  size_t size() const { return mid.size(); }
};

SampleGrid sampleGrid(const RunPositions& base, double total, int panels);
/// Panel lengths [m] per interval: scale times the targets, spread so that they grow by at most
/// `growth` per metre of arc length (h(s) <= h(s') + growth |s - s'|; a closed piece wraps around),
/// and never longer than the base panels.
std::vector<double> gradedPanelLengths(const SampleGrid& grid, const std::vector<double>& target, double scale,
                                       double growth, bool closed);
/// The number of panels of those lengths: the integral of ds / h.
double panelCount(const SampleGrid& grid, const std::vector<double>& lengths);
/// `count` panels from at.front() to `end` with equal shares of the integral of ds / h, given as
/// its running sum `cum` at the arc lengths `at` (cum.front() = 0; at.back() is `end` up to the
/// sampling's merge tolerance): the vertex positions, both ends included.
std::vector<double> equidistributed(const std::vector<double>& at, const std::vector<double>& cum, int count,
                                    double end);

}  // namespace panelling

}  // namespace drift_seakeeping::core
