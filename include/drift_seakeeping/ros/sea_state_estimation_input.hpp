// The on-line sea-state estimate of drift_seakeeping_node (docs/reference/ROS_INTERFACE.md, "Sea
// state estimated from the ship's motions"; docs/theory/SEA_STATE_ESTIMATION.md, "On line"): the
// ship as a wave buoy.
//
// The imu callback only validates a sensor_msgs/Imu message, turns it into the estimator's channels
// (dynamic specific force and angular rate in body axes) and appends it, with the ship's heading,
// speed and drift angle of that moment, to the sliding window (imu_window.hpp). A thread of this
// class, at the background priority of the operability polar (lowerThisThreadsPriority), starts an
// estimate every ~sea_state_estimation/period when the window is full and holds new samples: a
// window whose heading or speed varied too much gives "no estimate" (non_stationary); otherwise
// core::SeaStateEstimator with the RAOs at the window's mean speed and drift angle. The RAOs come
// from the node's services model (never the lock a prediction needs), and before each of its model
// calls the estimate waits while a prediction or a service call holds a claim
// (prediction_priority.hpp), so it never delays the prediction path. Every window gives one latched
// DirectionalSpectrum on sea_state_estimate; with ~sea_state_source estimated a valid estimate
// becomes the node's sea state (seaStateOfEstimate, sea_state_estimate_message.hpp), a window
// without one keeps the previous.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <drift_seakeeping/DirectionalSpectrum.h>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/ros/imu_window.hpp"
#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/sea_state_estimate_message.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class SeaStateEstimationInput {
 public:
  /// Subscribes to imu on `nh`, advertises sea_state_estimate (latched) and starts the estimation
  /// thread. The references outlive this object; `topic_model` is the predictions' (its priority
  /// only), `estimate_model` the services' (the RAOs).
  SeaStateEstimationInput(ros::NodeHandle& nh, NodeState& state, SharedModel& topic_model,
                          SharedModel& estimate_model, const NodeOptions& options);
  ~SeaStateEstimationInput();
  SeaStateEstimationInput(const SeaStateEstimationInput&) = delete;
  SeaStateEstimationInput& operator=(const SeaStateEstimationInput&) = delete;

  /// Cancels a running estimate (lock-free, safe in a signal handler).
  void cancelComputations() { cancel_.cancel(); }
  /// /diagnostics task "sea_state_estimation": window fill, last estimate's age, flags, CPU time;
  /// WARN without imu samples (none yet, or none for two periods and at least 5 s) or estimate.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

 private:
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  /// The message in the estimator's channels with the present `settings` (hull, points); throws
  /// std::invalid_argument naming the field.
  ImuSample sampleOf(const sensor_msgs::Imu& msg, const NodeOptions& settings);
  void reject(const std::string& reason);
  void loop();
  /// One window of the sensor at `offset` [m] from G: the message (and, with ~sea_state_source
  /// estimated, the node's sea state).
  void update(const std::vector<ImuSample>& samples, const Eigen::Vector3d& offset);
  ::drift_seakeeping::DirectionalSpectrum estimateWindow(const std::vector<ImuSample>& samples,
                                                         const WindowCondition& condition,
                                                         const Eigen::Vector3d& offset);
  void useEstimate(const ::drift_seakeeping::DirectionalSpectrum& msg);

  NodeState& state_;
  SharedModel& topic_model_;
  SharedModel& estimate_model_;
  const NodeOptions& options_;  // as started
  const SeaStateEstimationOptions& settings_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;  // without imu_point
  ros::Publisher publisher_;

  std::mutex mutex_;  // the members below
  std::condition_variable wake_;
  bool stopping_ = false;
  ImuWindow window_;
  std::string frame_;                          // of the samples in the window
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();  // [m] the IMU from G in body axes
  double last_estimated_time_ = -1.0;          // [s] end of the last window estimated
  std::uint64_t received_ = 0, rejected_ = 0, updates_ = 0, estimates_ = 0;
  std::string last_rejection_;
  bool have_message_ = false;
  ::drift_seakeeping::DirectionalSpectrum last_;  // the last published message
  ros::WallTime last_receipt_;                   // of the last accepted sample
  ros::WallTime last_update_;                    // when it was published
  ros::WallTime last_valid_;                     // when the last valid estimate was published

  core::CancellationToken cancel_;
  std::thread thread_;
  ros::Subscriber subscriber_;  // last: destroyed first
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
