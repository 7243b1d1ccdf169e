// Health checks of drift_seakeeping_node for /diagnostics: is a prediction overdue, has a
// computation run past its budget. Pure functions of times on one monotonic clock [s], so they are
// tested without a master (test/ros/test_node_health.cpp). ROS-free.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace drift_seakeeping {
namespace ros_interface {

/// One verdict: warn or not, and why (empty when fine).
struct HealthVerdict {
  bool warn = false;
  std::string message;
};

/// Bookkeeping of the node's computations on a monotonic clock [s]. Not thread-safe (the node
/// guards it with its mutex).
class ComputationClock {
 public:
  /// An input change became pending at `now` (no-op while one is already pending).
  void inputPending(double now);
  /// The worker took the pending change and starts computing it.
  void predictionStarted(double now);
  /// The prediction finished (published or failed) after `duration` [s].
  void predictionFinished(double duration);
  /// A service computation `id` started / finished after `duration` [s].
  void serviceStarted(int id, double now);
  void serviceFinished(int id, double duration);

  /// WARN when an input change has waited longer than `max_age` [s] for its prediction (pending,
  /// or taken and still computing).
  HealthVerdict predictionAge(double now, double max_age) const;
  /// WARN when a running computation has run longer than `budget` [s], or the last finished
  /// prediction or service computation took longer.
  HealthVerdict budget(double now, double budget) const;

  double lastPredictionDuration() const { return last_prediction_duration_; }
  double lastServiceDuration() const { return last_service_duration_; }
  size_t runningServices() const { return services_.size(); }

 private:
  double pending_since_ = -1.0;    ///< arrival of the pending change, < 0 when none
  double computing_since_ = -1.0;  ///< arrival of the change being computed, < 0 when idle
  double prediction_start_ = -1.0;  ///< start of the running prediction, < 0 when idle
  double last_prediction_duration_ = 0.0, last_service_duration_ = 0.0;  ///< [s]
  std::map<int, double> services_;  ///< id -> start of running service computations
};

/// The model's verdict: WARN when the hull description has consistency warnings
/// (core::hullConsistencyWarnings: displacement against the hull's volume, LCG against LCB,
/// GM_T <= 0, ...), naming how many and the first, so that an implausible ship is not shown as
/// a plain "model valid".
HealthVerdict hullVerdict(const std::vector<std::string>& hull_warnings);

}  // namespace ros_interface
}  // namespace drift_seakeeping
