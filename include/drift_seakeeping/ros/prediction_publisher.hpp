// The worker of drift_seakeeping_node (seakeeping_node.hpp): one thread that takes the latest
// pending inputs from the NodeState, predicts on the topic model and publishes motion_amplitudes
// (early RAOs when cold, then significant amplitudes), strip_markers when the strips changed, and
// hands the inputs to the OperabilityPublisher.
#pragma once

#include <cstdint>
#include <string>
#include <thread>

#include <ros/ros.h>

#include <drift_seakeeping/MotionAmplitudes.h>

#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/operability_publisher.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class PredictionPublisher {
 public:
  /// Advertises motion_amplitudes and strip_markers (latched) on `nh`; the worker starts with
  /// start(). `state`, `model` and `options` outlive this object.
  PredictionPublisher(ros::NodeHandle& nh, NodeState& state, SharedModel& model, const NodeOptions& options);
  /// Stops the worker.
  ~PredictionPublisher();
  /// Starts the worker; after each successful prediction it updates `operability` (may be null,
  /// must outlive the worker).
  void start(OperabilityPublisher* operability);
  /// Makes the worker return after its current prediction and joins it; idempotent.
  void stop();
  PredictionPublisher(const PredictionPublisher&) = delete;
  PredictionPublisher& operator=(const PredictionPublisher&) = delete;

 private:
  void workerLoop();
  void predict(const InputState& inputs);
  PredictionRecord computeAndPublish(const InputState& inputs);
  void publishChecked(const ::drift_seakeeping::MotionAmplitudes& msg);
  void publishStripsIfChanged(double drift_angle, const ros::Time& stamp);
  void recordPrediction(const PredictionRecord& record);

  NodeState& state_;
  SharedModel& model_;
  const NodeOptions& options_;  // as started (frame_id)
  ros::Publisher motion_publisher_, strip_publisher_;
  OperabilityPublisher* operability_ = nullptr;
  // worker thread only
  bool strips_published_ = false;
  double strips_drift_angle_ = 0.0;      // [rad]
  std::uint64_t strips_generation_ = 0;  // settings generation of the strips
  std::thread worker_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
