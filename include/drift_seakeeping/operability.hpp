// Operability polar: for one sea state and drift angle, every criterion's ratio over a grid of
// wave headings relative to the ship x speeds, the worst ratio and the criterion that sets it,
// the operable cells (worst ratio <= 1) and the operable heading sectors at one speed
// (docs/reference/OPERABILITY.md section 4).
//
// The grid heading is the relative wave heading mu of conventions.hpp (mean direction the waves
// travel towards, from the ship x axis, CCW: 180 deg head seas, 0 following, 90 waves travelling
// towards port). The drift angle is held at the given value over the whole grid unless a drift
// angle per heading is given: in reality wind and wave drift change with heading and speed, so a
// constant drift is exact only at the present cell (docs/reference/OPERABILITY.md discusses it).
//
// Cost: the section lattice of a drift angle is solved once (SeakeepingModel caches it); every
// cell only re-assembles the strips at its encounter frequencies (docs/validation/PERFORMANCE.md).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/point_motions.hpp"
#include "drift_seakeeping/seakeeping_criteria.hpp"

namespace drift_seakeeping::core {

/// Points, criteria and the service speed of a hull file (top-level keys `points`, `criteria`,
/// `operability: {service_speed}`; docs/reference/HULL_FORMAT.md).
struct SeakeepingSetup {
  std::vector<ResponsePoint> points;
  std::vector<Criterion> criteria;
  double service_speed = 0.0;  ///< [m/s] > 0; 0 when the file gives none
};

/// Reads the optional keys `points`, `criteria` and `operability` of a configuration root (the
/// same tree parseHullDescription reads). Without `points` the list is empty and the default
/// criteria fail naming the missing point. Throws ConfigError naming the field.
SeakeepingSetup parseSeakeepingSetup(const ConfigNode& root, const HullDescription& description);

/// Headings mu [rad] and speeds U [m/s] of the polar.
struct OperabilityGrid {
  std::vector<double> headings;
  std::vector<double> speeds;
};

/// 0, 10, ..., 350 deg and `speed_count` speeds evenly from 0 to service_speed [m/s] (> 0).
OperabilityGrid defaultOperabilityGrid(double service_speed, int speed_count = 6);

struct OperabilityRequest {
  StripMethod method = StripMethod::kAlternativeStrip;
  SeaSpectrum sea;                        ///< its mean_direction is replaced by each grid heading
  double drift_angle = 0.0;               ///< beta [rad], held over the grid
  std::vector<double> drift_per_heading;  ///< optional beta [rad] per grid heading (overrides drift_angle)
  OperabilityGrid grid;
  PointSeaOptions sea_options;
  /// Optional: the method's formulation choice (SeakeepingModel::motions).
  std::optional<FormulationChoice> formulation;
  /// Also evaluate the polar of every model variant of the uncertainty band (motion_spread.hpp)
  /// and mark the cells whose verdict differs between them (OperabilityPolar::uncertain).
  bool mark_uncertain = false;
  /// Optional: called before each of the cells' model calls (one per quadrature direction, also
  /// in the band's variants; PointSeaOptions::before_model_call), e.g. to let more urgent calls on
  /// the same model go first (the node's predictions, prediction_priority.hpp). The polar does not
  /// depend on it.
  std::function<void()> before_model_call;
};

/// Throws std::invalid_argument naming the field: empty or non-finite grid.headings, grid.speeds
/// (also speeds < 0), drift_angle (|beta| >= 90 deg) or a drift_per_heading of the wrong size.
void validateOperabilityRequest(const OperabilityRequest& request);

struct OperabilityPolar {
  std::vector<double> headings;              ///< mu [rad]
  std::vector<double> speeds;                ///< U [m/s]
  std::vector<std::string> criterion_names;  ///< one per criterion, in the given order
  std::vector<std::string> criterion_points; ///< their point names ("" for motions at G)
  /// value/limit per cell and criterion: ratios[(h * speeds + s) * criteria + c].
  std::vector<double> ratios;
  std::vector<double> values;                ///< the values themselves (SI), same layout
  std::vector<double> limits;                ///< one per criterion (SI)
  std::vector<double> worst_ratio;           ///< per cell h * speeds + s
  std::vector<int> worst_criterion;          ///< index of the criterion that sets it
  std::vector<bool> operable;                ///< worst ratio <= 1
  /// Per cell, with OperabilityRequest::mark_uncertain: the verdict flips inside the band (some
  /// variant of spreadVariants() finds the cell operable and another not); empty otherwise.
  std::vector<bool> uncertain;

  size_t cell(size_t heading, size_t speed) const { return heading * speeds.size() + speed; }
  double ratio(size_t heading, size_t speed, size_t criterion) const {
    return ratios[cell(heading, speed) * criterion_names.size() + criterion];
  }
};

/// The limits of `model` on a request: at most limits.max_operability_cells cells, every grid
/// speed within the hull's Froude limit (checkSpeed, "grid.speeds[i]"), every heading and
/// drift angle as the model's requests (checkAngle "grid.headings[i]", checkDriftAngle of the
/// method). Throws std::invalid_argument naming the field.
void checkOperabilityRequest(const SeakeepingModel& model, const OperabilityRequest& request);

/// The polar (throws like validateOperabilityRequest and checkOperabilityRequest;
/// ComputationCancelled when cancelled).
OperabilityPolar operabilityPolar(SeakeepingModel& model, const std::vector<ResponsePoint>& points,
                                  const std::vector<Criterion>& criteria, const OperabilityRequest& request,
                                  const CancellationToken* cancel = nullptr);

/// A run of consecutive operable grid headings, from `first` to `last` counter-clockwise [rad].
struct HeadingSector {
  double first = 0.0;
  double last = 0.0;
};

/// Operable heading sectors at speed index `speed`. The headings are taken in increasing order
/// (wrapped to [0, 2 pi)); a sector wraps through 0 when the grid closes the circle with its own
/// step. All operable: one sector from the smallest to the largest heading.
std::vector<HeadingSector> operableSectors(const OperabilityPolar& polar, size_t speed);

/// Index of the grid value nearest to `value` (headings: by angular distance).
size_t nearestHeadingIndex(const std::vector<double>& headings, double heading);
size_t nearestSpeedIndex(const std::vector<double>& speeds, double speed);

}  // namespace drift_seakeeping::core
