// The parameters of the node's on-line sea-state estimate (docs/reference/ROS_INTERFACE.md,
// "Sea state estimated from the ship's motions"): ~sea_state_source and ~sea_state_estimation.
// No generated messages here.
#pragma once

#include <string>
#include <vector>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/point_motions.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// Where the predictions and the operability polar take the sea state from (~sea_state_source):
///  kParameter  ~sea_state, replaced by every sea_state message and by dynamic_reconfigure / ~reload
///              changes of ~sea_state (the latest wins);
///  kTopic      ~sea_state until the first sea_state message, then the messages only (dynamic_reconfigure
///              and ~reload changes of ~sea_state are not applied);
///  kEstimated  ~sea_state until the first valid on-line estimate, then the latest valid estimate
///              (sea_state messages and ~sea_state changes are not applied).
enum class SeaStateSource { kParameter, kTopic, kEstimated };

/// ~sea_state_estimation: the IMU window, its stationarity limits and the estimator's options.
struct SeaStateEstimationOptions {
  /// Run the estimator and publish sea_state_estimate; always on with ~sea_state_source estimated.
  bool enabled = false;
  /// A name of ~points: the IMU sits there, its axes are the body axes (REP 103) and the message's
  /// frame_id is not looked up. Empty: the IMU's pose is the tf2 transform ~frame_id <- frame_id
  /// of the message (~frame_id has its origin at G).
  std::string imu_point;
  double window = 1200.0;      ///< [s] sliding window of IMU samples
  double period = 60.0;        ///< [s] between the starts of two estimates (wall clock)
  double sample_rate = 10.0;   ///< [Hz] the window is resampled to this rate (linear interpolation)
  double max_gap = 1.0;        ///< [s] a longer gap between two samples restarts the window
  double max_heading_change = 10.0 * core::kPi / 180.0;  ///< [rad] largest heading range in a window
  double max_speed_change = 1.0;                         ///< [m/s] largest speed range in a window
  /// The estimator (segment_duration, frequency_count, direction_count, hyperparameters,
  /// min_significant_wave_height; the rest are the core's defaults).
  core::SeaStateEstimatorOptions estimator;
};

/// "parameter", "topic" or "estimated".
const char* seaStateSourceName(SeaStateSource source);

/// ~sea_state_source of the private parameters (default parameter); ConfigError naming it.
SeaStateSource parseSeaStateSource(const core::ConfigNode& params);

/// ~sea_state_estimation of the private parameters (defaults when absent). `points` are the node's
/// ~points (imu_point must name one). Throws ConfigError "sea_state_estimation.<key>: ...".
SeaStateEstimationOptions parseSeaStateEstimation(const core::ConfigNode& params,
                                                  const std::vector<core::ResponsePoint>& points);

/// The estimator runs (enabled, or the source is estimated).
inline bool estimationRuns(SeaStateSource source, const SeaStateEstimationOptions& options) {
  return options.enabled || source == SeaStateSource::kEstimated;
}

/// The parsed fields are equal (the restart-only check of ~reload).
bool sameEstimationSettings(const SeaStateEstimationOptions& a, const SeaStateEstimationOptions& b);

/// One line for the start-up log.
std::string describe(SeaStateSource source, const SeaStateEstimationOptions& options);

}  // namespace ros_interface
}  // namespace drift_seakeeping
