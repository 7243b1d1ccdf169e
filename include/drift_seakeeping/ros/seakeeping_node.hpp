// drift_seakeeping_node: a thin ROS layer over the core's SeakeepingModel (docs/reference/ROS_INTERFACE.md).
//
// SeakeepingNode is the composition root: it builds the two models and the NodeState the parts
// share, then the parts, and applies ~reload and the changes of dynamic_reconfigure itself.
//   NodeInputs           subscriptions, tf timer, navigation inputs: validate, store, wake the worker
//   PredictionPublisher  the worker thread: predict, motion_amplitudes, strip_markers
//   NodeServices         ~compute_coefficients, ~compute_motions on the service queue and model
//   OperabilityPublisher point_motions, operability, ~compute_operability (with ~points, ~criteria)
//   SeaStateEstimationInput  imu, sea_state_estimate: the on-line sea-state estimate (when it runs)
//   NodeDiagnostics      the diagnostic_updater and its tasks
//   NodeReconfigure      the dynamic_reconfigure server (cfg/Seakeeping.cfg)
// Threading: input callbacks only validate, store the value in the InputTracker and notify the
// worker thread, which computes the latest pending inputs and publishes. Services run on their own
// callback queue and spinner, so a long service call never delays the input callbacks. The worker
// and the services have a model each, so a long service call never delays a prediction either.
// Each model keeps its section caches between computations. Shutdown cancels running computations
// (CancellationToken). Takes (nh, pnh) and creates no handles of its own.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include "drift_seakeeping/ros/node_diagnostics.hpp"
#include "drift_seakeeping/ros/node_inputs.hpp"
#include "drift_seakeeping/ros/node_reconfigure.hpp"
#include "drift_seakeeping/ros/node_services.hpp"
#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/operability_publisher.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/prediction_publisher.hpp"
#include "drift_seakeeping/ros/sea_state_estimation_input.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class SeakeepingNode {
 public:
  /// Builds the model (throws std::exception when the hull cannot be meshed), advertises and
  /// subscribes, and starts the worker with the initial inputs (drift 0, ~initial_heading, ~speed,
  /// ~sea_state).
  SeakeepingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeOptions options);
  /// Cancels running computations, then stops the service spinner and the worker.
  ~SeakeepingNode();
  /// Cancels running computations and refuses new ones (the node is shutting down); idempotent.
  void cancelComputations();
  /// Re-reads and validates the private parameters and applies them (as ~reload does). Returns
  /// false with the reason, keeping the current model and settings, when they are invalid.
  bool reload(std::string& message);
  SeakeepingNode(const SeakeepingNode&) = delete;
  SeakeepingNode& operator=(const SeakeepingNode&) = delete;

 private:
  /// ~reload (always returns true; a refusal is success = false with the reason).
  bool onReload(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// Applies validated options: new models, then the runtime settings; triggers a prediction.
  /// Returns what was applied and the restart-only parameters that differ.
  std::string applyOptions(const NodeOptions& next);
  /// Makes `next` the runtime settings (restart-only fields kept) and triggers a prediction.
  void applySettings(const NodeOptions& next, const char* trigger);

  // Declaration order is destruction order reversed: the parts go before what they use.
  const NodeOptions options_;  // as started; state_.settings() holds what changed at runtime
  SharedModel model_;          // topic predictions (worker thread)
  SharedModel service_model_;  // services and operability polars: never the predictions' lock
  ros::NodeHandle nh_, pnh_;
  NodeState state_;  // shared by the parts below, destroyed after them
  ros::CallbackQueue service_queue_;
  ros::AsyncSpinner service_spinner_;
  ros::ServiceServer reload_service_;

  std::mutex reload_mutex_;                      // one reload at a time
  std::unique_ptr<NodeReconfigure> reconfigure_;  // dynamic_reconfigure: applySettings
  /// point_motions, operability, ~compute_operability (null without ~points / ~criteria);
  /// updated by the worker after each prediction, destroyed after the worker stops.
  std::unique_ptr<OperabilityPublisher> operability_;
  /// The worker: motion_amplitudes, strip_markers, the operability update; stopped first.
  std::unique_ptr<PredictionPublisher> prediction_;
  /// Subscriptions, tf timer, navigation inputs: into state_'s tracker.
  std::unique_ptr<NodeInputs> inputs_;
  /// imu -> sea_state_estimate and, with ~sea_state_source estimated, the sea state (null when the
  /// estimate does not run); its thread uses both models and state_.
  std::unique_ptr<SeaStateEstimationInput> estimation_;
  /// ~compute_coefficients, ~compute_motions on the service queue and model.
  std::unique_ptr<NodeServices> services_;
  /// The diagnostic tasks (also of inputs_ and operability_): destroyed first.
  std::unique_ptr<NodeDiagnostics> diagnostics_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
