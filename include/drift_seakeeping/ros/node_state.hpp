// The state the parts of drift_seakeeping_node share (seakeeping_node.hpp): the pending inputs,
// the runtime settings, the computation clock and what diagnostics report, all under one mutex,
// with the condition variable that wakes the worker and the token that cancels computations.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <ros/time.h>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/node_health.hpp"
#include "drift_seakeeping/ros/parameters.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// The outcome of one prediction.
struct PredictionRecord {
  bool ok = true;
  bool early_raos_published = false;  ///< the RAO-only message (has_significant false) went out
  std::string error, trigger;
  double solve_time = 0.0;  ///< [s] RAOs + significant amplitudes
  double rao_time = 0.0;    ///< [s] RAO part only
};

/// What diagnostics report.
struct NodeStatus {
  std::uint64_t predictions = 0, failures = 0, rejected_inputs = 0, tf_failures = 0;
  PredictionRecord last;  ///< of the last prediction
  std::string last_rejection, last_tf_error;
  ros::Time drift_angle, heading, speed, sea_state;  ///< receipt (or data) time of each input
};

/// What reached motion_amplitudes before a prediction failed.
const char* publishedBeforeFailure(bool early_raos_published);

/// The thresholds of the input tracker in `o`.
InputThresholds thresholdsOf(const NodeOptions& o);

/// Shared by NodeInputs, NodeServices, PredictionPublisher, NodeDiagnostics and SeakeepingNode;
/// outlives them all (the node declares it first). The members below `mutex` are guarded by it.
class NodeState {
 public:
  /// The start-up inputs (drift 0, ~initial_heading, ~speed, ~sea_state), pending, and `options`
  /// as the runtime settings.
  explicit NodeState(const NodeOptions& options);
  NodeState(const NodeState&) = delete;
  NodeState& operator=(const NodeState&) = delete;

  /// The settings that can change at runtime (method, frequencies, thresholds, ...; ~reload).
  std::shared_ptr<const NodeOptions> settings();
  /// [s] on a monotonic clock starting with the node.
  double monotonicNow() const;
  /// With `mutex` held: wakes the worker when the tracker has a pending input change.
  void notifyIfPending();

  core::CancellationToken cancel;  ///< cancelled on shutdown (thread-safe, no lock)

  std::mutex mutex;
  std::condition_variable wake;  ///< the worker waits on it for stopping or a pending input
  InputTracker tracker;
  NodeStatus status;
  std::shared_ptr<const NodeOptions> settings_ptr;  ///< what settings() returns
  std::uint64_t settings_generation = 0;  ///< +1 per applied reload or reconfigure
  ComputationClock clock;
  int next_service_id = 0;
  bool stopping = false;  ///< the worker returns

 private:
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
