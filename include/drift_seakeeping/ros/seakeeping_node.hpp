// drift_seakeeping_node: a thin ROS layer over the core's SeakeepingModel (docs/ROS_INTERFACE.md).
//
// Threading: input callbacks (drift_angle, heading or tf, speed, sea_state) only validate, store
// the value in the InputTracker and notify the worker thread, which computes the latest pending
// inputs and publishes. Services run on their own callback queue and spinner, so a long service
// call never delays the input callbacks; but the model serialises computations (one mutex for the
// services and the worker), so it does delay the next prediction. The model keeps its section
// caches between computations. Takes (nh, pnh) and creates no handles of its own.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/model_bridge.hpp"
#include "drift_seakeeping/ros/operability_publisher.hpp"
#include "drift_seakeeping/ros/parameters.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class SeakeepingNode {
 public:
  /// Builds the model (throws std::exception when the hull cannot be meshed), advertises and
  /// subscribes, and starts the worker with the initial inputs (drift 0, ~initial_heading, ~speed,
  /// ~sea_state).
  SeakeepingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeOptions options);
  /// Stops the service spinner and the worker.
  ~SeakeepingNode();
  SeakeepingNode(const SeakeepingNode&) = delete;
  SeakeepingNode& operator=(const SeakeepingNode&) = delete;

 private:
  /// The outcome of one prediction.
  struct PredictionRecord {
    bool ok = true;
    bool early_raos_published = false;  ///< the RAO-only message (has_significant false) went out
    std::string error, trigger;
    double solve_time = 0.0;  ///< [s] RAOs + significant amplitudes
    double rao_time = 0.0;    ///< [s] RAO part only
  };

  /// What diagnostics report; guarded by mutex_.
  struct Status {
    std::uint64_t predictions = 0, failures = 0, rejected_inputs = 0, tf_failures = 0;
    PredictionRecord last;  ///< of the last prediction
    std::string last_rejection, last_tf_error;
    ros::Time drift_angle, heading, speed, sea_state;  ///< receipt (or data) time of each input
  };

  void advertise();
  void subscribe();
  void setUpDiagnostics();

  // inputs: validate, store, notify (never compute)
  void onDriftAngle(const std_msgs::Float64::ConstPtr& msg);
  void onHeading(const std_msgs::Float64::ConstPtr& msg);
  void onSpeed(const std_msgs::Float64::ConstPtr& msg);
  void onSeaState(const ::drift_seakeeping::SeaState::ConstPtr& msg);
  void onTfTimer(const ros::TimerEvent& event);
  void rejectInput(const std::string& reason);
  void notifyIfPending();

  // services (always return true; errors are success = false with a message)
  bool onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                             ::drift_seakeeping::ComputeCoefficients::Response& response);
  bool onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                        ::drift_seakeeping::ComputeMotions::Response& response);

  // worker
  void workerLoop();
  void predict(const InputState& inputs);
  PredictionRecord computeAndPublish(const InputState& inputs);
  void publishChecked(const ::drift_seakeeping::MotionAmplitudes& msg);
  void publishStripsIfChanged(double drift_angle, const ros::Time& stamp);
  void recordPrediction(const PredictionRecord& record);

  // diagnostics
  void diagnoseModel(diagnostic_updater::DiagnosticStatusWrapper& status);
  void diagnosePredictions(diagnostic_updater::DiagnosticStatusWrapper& status);

  const NodeOptions options_;
  ModelBridge model_;
  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue service_queue_;
  ros::AsyncSpinner service_spinner_;
  ros::Publisher motion_publisher_, strip_publisher_;
  ros::Subscriber drift_angle_subscriber_, heading_subscriber_, speed_subscriber_, sea_state_subscriber_;
  ros::ServiceServer coefficients_service_, motions_service_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;  // heading_source tf only
  ros::Timer tf_timer_, diagnostics_timer_;
  diagnostic_updater::Updater updater_;

  std::mutex mutex_;  // tracker_, status_, stopping_
  std::condition_variable wake_;
  InputTracker tracker_;
  Status status_;
  bool stopping_ = false;
  bool strips_published_ = false;     // worker thread only
  double strips_drift_angle_ = 0.0;   // worker thread only [rad]
  std::thread worker_;
  /// point_motions, operability, ~compute_operability (null without ~points / ~criteria);
  /// updated by the worker after each prediction, destroyed after the worker stops.
  std::unique_ptr<OperabilityPublisher> operability_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
