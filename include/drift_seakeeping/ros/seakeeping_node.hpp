// drift_seakeeping_node: a thin ROS layer over the core's SeakeepingModel (docs/reference/ROS_INTERFACE.md).
//
// Threading: input callbacks (drift_angle, heading or tf, speed, sea_state) only validate, store
// the value in the InputTracker and notify the worker thread, which computes the latest pending
// inputs and publishes. Services run on their own callback queue and spinner, so a long service
// call never delays the input callbacks. The worker and the services have a model each, so a long
// service call never delays a prediction either. Each model keeps its section caches between
// computations. Shutdown cancels running computations (CancellationToken). ~reload re-reads the
// parameters (docs/reference/ROS_INTERFACE.md, runtime changes). Takes (nh, pnh) and creates no handles of
// its own.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <boost/thread/recursive_mutex.hpp>
#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>
#include <drift_seakeeping/MotionAmplitudes.h>
#include <drift_seakeeping/SeaState.h>
#include <drift_seakeeping/SeakeepingConfig.h>

#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/ros/node_health.hpp"
#include "drift_seakeeping/ros/navigation_input.hpp"
#include "drift_seakeeping/ros/operability_publisher.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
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
  /// Throws std::invalid_argument naming `field` unless 0 <= speed [m/s] <= the Froude limit of
  /// the model's hull (core::checkSpeed, the limit every request meets).
  void checkSpeedOfHull(double speed, const std::string& field);
  void notifyIfPending();

  // navigation inputs (~navigation_input odometry / twist, ~use_current): validate, convert with
  // tf2 and NavigationFilter, store in the tracker, notify
  void subscribeNavigation(const ros::TransportHints& hints);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onTwist(const geometry_msgs::TwistStamped::ConstPtr& msg);
  void onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg);
  /// Pose of `source` in `target` at `stamp` (0: latest; identity when equal), waiting up to
  /// kNavigationTfTimeout; *transform_stamp gets the transform's stamp. Throws
  /// std::invalid_argument naming `field` when tf2 has no such transform.
  RigidTransform lookupRigid(const std::string& target, const std::string& source, const ros::Time& stamp,
                             const std::string& field, ros::Time* transform_stamp = nullptr);
  /// Filter, tracker and notification of one validated sample (throws std::invalid_argument).
  void takeNavigationSample(const NavigationSample& sample, const ros::Time& stamp, const ros::Time& heading_stamp);
  void diagnoseNavigation(diagnostic_updater::DiagnosticStatusWrapper& status);

  // services (always return true; errors are success = false with a message)
  bool onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                             ::drift_seakeeping::ComputeCoefficients::Response& response);
  bool onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                        ::drift_seakeeping::ComputeMotions::Response& response);
  bool onReload(std_srvs::Trigger::Request& request, std_srvs::Trigger::Response& response);
  /// The settings that can change at runtime (method, frequencies, thresholds, ...; ~reload).
  std::shared_ptr<const NodeOptions> settings();
  /// Applies validated options: new models, then the runtime settings; triggers a prediction.
  /// Returns what was applied and the restart-only parameters that differ.
  std::string applyOptions(const NodeOptions& next);
  /// Makes `next` the runtime settings (restart-only fields kept) and triggers a prediction.
  void applySettings(const NodeOptions& next, const char* trigger);
  // dynamic_reconfigure (cfg/Seakeeping.cfg)
  void setUpReconfigure();
  void onReconfigure(::drift_seakeeping::SeakeepingConfig& config, uint32_t level);
  void writeBackParameters(const NodeOptions& applied);
  /// Runs one service computation on the service model with its budget bookkeeping.
  template <class Compute>
  void timedServiceCall(Compute compute);
  /// compute_coefficients and compute_motions: the request's size and cost limits, then
  /// `compute(model, method, condition, omegas)` on the service model, answered into `response`.
  template <class Request, class Response, class Compute>
  void serveModelRequest(const char* service, const Request& request, Response& response, Compute compute);
  double monotonicNow() const;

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
  void diagnoseComputations(diagnostic_updater::DiagnosticStatusWrapper& status);

  const NodeOptions options_;  // as started; settings_ holds what changed at runtime
  SharedModel model_;          // topic predictions (worker thread)
  SharedModel service_model_;  // services and operability polars: never the predictions' lock
  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue service_queue_;
  ros::AsyncSpinner service_spinner_;
  ros::Publisher motion_publisher_, strip_publisher_;
  ros::Subscriber drift_angle_subscriber_, heading_subscriber_, speed_subscriber_, sea_state_subscriber_;
  ros::ServiceServer coefficients_service_, motions_service_;
  ros::ServiceServer reload_service_;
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

  std::shared_ptr<const NodeOptions> settings_;  // guarded by mutex_
  std::uint64_t settings_generation_ = 0;        // guarded by mutex_; +1 per applied reload
  std::uint64_t strips_generation_ = 0;          // worker thread only: generation of the strips
  ComputationClock clock_;                       // guarded by mutex_
  int next_service_id_ = 0;                      // guarded by mutex_
  std::mutex reload_mutex_;                      // one reload at a time
  core::CancellationToken cancel_;               // cancelled on shutdown
  boost::recursive_mutex reconfigure_mutex_;     // of the dynamic_reconfigure server
  std::unique_ptr<dynamic_reconfigure::Server<::drift_seakeeping::SeakeepingConfig>> reconfigure_;
  const std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
  // navigation inputs; guarded by mutex_
  ros::Subscriber odometry_subscriber_, twist_subscriber_, current_subscriber_;
  NavigationFilter navigation_filter_{
      NavigationSettings{options_.low_speed_guard, options_.velocity_time_constant, maxSpeed(options_)}};
  bool has_current_ = false;
  WaterCurrent current_;          // latest current (world frame), valid when has_current_
  ros::Time current_received_;    // its header.stamp (receipt time when 0)
  NavigationInfo navigation_;     // of the latest accepted sample
  NavigationEstimate estimate_;   // of the latest accepted sample
  bool has_navigation_ = false;   // a sample has been accepted
  /// point_motions, operability, ~compute_operability (null without ~points / ~criteria);
  /// updated by the worker after each prediction, destroyed after the worker stops.
  std::unique_ptr<OperabilityPublisher> operability_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
