// The /diagnostics of drift_seakeeping_node (seakeeping_node.hpp): the diagnostic_updater and its
// timer, with the tasks "model", "predictions", "computations", and the parts' own "navigation"
// (NodeInputs), "operability" (OperabilityPublisher) and "sea_state_estimation"
// (SeaStateEstimationInput) when those are on.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include "drift_seakeeping/ros/node_inputs.hpp"
#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/operability_publisher.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/sea_state_estimation_input.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class NodeDiagnostics {
 public:
  /// Sets up the updater on (nh, pnh) and updates it every ~diagnostic_period. `inputs`,
  /// `operability` and `estimation` (both may be null) and the other references outlive this object.
  NodeDiagnostics(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeState& state, SharedModel& model,
                  const NodeOptions& options, NodeInputs& inputs, OperabilityPublisher* operability,
                  SeaStateEstimationInput* estimation = nullptr);
  NodeDiagnostics(const NodeDiagnostics&) = delete;
  NodeDiagnostics& operator=(const NodeDiagnostics&) = delete;

 private:
  void diagnoseModel(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnosePredictions(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnoseComputations(diagnostic_updater::DiagnosticStatusWrapper& status);

  NodeState& state_;
  SharedModel& model_;  // the topic model: hydrostatics and hull warnings
  diagnostic_updater::Updater updater_;
  ros::Timer timer_;  // last: stops before the updater goes
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
