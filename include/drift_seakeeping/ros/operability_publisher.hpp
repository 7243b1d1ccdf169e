// The operability part of drift_seakeeping_node (docs/reference/ROS_INTERFACE.md, "Operability"): latched
// point_motions and operability topics, the ~compute_operability service and the /diagnostics
// alarm when the present heading and speed lie outside the operable set.
//
// Threading: update() runs on the node's worker after each motion prediction and publishes the
// point motions at once (one sea-state cell, milliseconds). The polar (216 cells) runs on this
// class's own thread: it is recomputed only when the sea state or the drift angle changed (the
// polar's axes are the heading and the speed), and at its own rate: at most one polar starts per
// ~polar_period, with the latest sea state and drift angle (the changes in between are
// coalesced). A running polar is not cancelled by newer inputs (at 1 Hz input it would never
// finish), only at shutdown. A heading or speed change re-publishes the last polar with the new
// present cell without waiting. The polars (the background one and ~compute_operability's) run
// on the node's services model, not on the topic model of the predictions: a polar never holds
// the lock a prediction needs. Before each of its model calls a polar waits while a prediction
// holds a claim on the topic model's priority (the CPU is the predictions' first) or a service
// call holds one on the services model's (prediction_priority.hpp), so a service call waits for
// the polar's present model call at most.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <drift_seakeeping/ComputeOperability.h>
#include <drift_seakeeping/OperabilityMap.h>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class OperabilityPublisher {
 public:
  /// Advertises point_motions and operability on `nh` (latched) and ~compute_operability on
  /// `service_node` (the node's service queue). The point motions are computed on `topic_model`
  /// (the predictions'), the polars on `polar_model` (the services'). options.operability must
  /// be set.
  OperabilityPublisher(ros::NodeHandle& nh, ros::NodeHandle& service_node, SharedModel& topic_model,
                       SharedModel& polar_model, const NodeOptions& options);
  ~OperabilityPublisher();
  OperabilityPublisher(const OperabilityPublisher&) = delete;
  OperabilityPublisher& operator=(const OperabilityPublisher&) = delete;

  /// After a motion prediction for `inputs`: publishes point_motions, then re-publishes the polar
  /// with the new present cell or schedules its recomputation. Throws on a failed point solve.
  void update(const InputState& inputs);
  /// /diagnostics task "operability": WARN when the present cell is not operable.
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  /// Cancels a running ~compute_operability and refuses later ones (the node is shutting
  /// down), and cancels a running polar; lock-free atomic stores only, safe in a signal handler.
  void cancelComputations();

 private:
  bool onCompute(::drift_seakeeping::ComputeOperability::Request& request,
                 ::drift_seakeeping::ComputeOperability::Response& response);
  void polarLoop();
  void publishPolarLocked();  // with mutex_ held: present cell from present_, then publish

  const NodeOptions& options_;
  SharedModel& model_;        // the node's topic model: point motions
  SharedModel& polar_model_;  // the node's services model: the polars
  ros::Publisher point_publisher_, polar_publisher_;
  ros::ServiceServer service_;

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool pending_ = false;        // a polar for requested_ is wanted
  bool have_present_ = false;
  InputState present_;          // the latest inputs
  InputState requested_;        // sea state and drift of the wanted polar
  bool have_polar_ = false;
  InputState polar_inputs_;     // sea state and drift of polar_
  ::drift_seakeeping::OperabilityMap polar_;
  std::string last_error_;
  double last_polar_time_ = 0.0;  // [s]
  double present_worst_ratio_ = 0.0;
  std::string present_worst_criterion_;
  core::CancellationToken cancel_;          // the background polar's (stopping)
  std::chrono::steady_clock::time_point next_polar_;  // earliest start of the next polar
  core::CancellationToken service_cancel_;  // ~compute_operability's (shutdown only)
  std::thread thread_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
