// Parameters of drift_seakeeping_node: XmlRpc -> ConfigNode conversion and the NodeOptions
// struct, filled and validated in one function (cartographer_ros NodeOptions style).
//
// Every error is a ConfigError whose message starts with the parameter's private name, e.g.
//   "~wave_frequencies.step: must be > 0 rad/s, got -0.1"
//   "~hull.sections[3].z: values must not decrease (...)"  (the core's hull validation)
// Parameter table with defaults, ranges and units: docs/reference/ROS_INTERFACE.md.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <drift_seakeeping/SeaState.h>

#include "drift_seakeeping/config_node.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/ros/input_tracker.hpp"
#include "drift_seakeeping/ros/sea_state_estimation_options.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping {

namespace core {
struct SeakeepingSetup;  // operability.hpp
}

namespace ros_interface {

/// The core options of the node's models before the parameters: the core's defaults, except that
/// the per-drift-angle ASM lattices are not cached on disk (one file per drift angle does not suit
/// a continuously changing estimate), the core's cap on frequencies per request is lifted to
/// 100000 (the node caps requests itself, ~max_request_frequencies) and the ASM drift lattice is
/// enabled (the topic model interpolates drift changes, docs/theory/DRIFT_METHODS.md; the services'
/// model has it off, serviceModelOptions).
core::SeakeepingOptions nodeModelOptions();
/// The options of the node's services' model: the topic model's (NodeOptions::model) without the
/// ASM drift lattice, so that the services always answer with exact cuts.
core::SeakeepingOptions serviceModelOptions(core::SeakeepingOptions options);

enum class HeadingSource { kTopic, kTf };
/// Where heading, speed and drift angle come from (docs/reference/ROS_INTERFACE.md, "Wiring into a
/// navigation stack"): the std_msgs/Float64 topics, nav_msgs/Odometry, or TwistStamped + tf.
enum class NavigationInput { kTopics, kOdometry, kTwist };

/// The validated configuration of the node.
struct NodeOptions {
  core::HullDescription hull;  ///< ~hull, ~mass, ~water (docs/reference/HULL_FORMAT.md)
  /// The options of the topic model: ~model, ~strip_count, ~threads, ~section_cache_dir on top
  /// of nodeModelOptions (the services' model: serviceModelOptions of them).
  core::SeakeepingOptions model = nodeModelOptions();
  core::StripMethod method = core::StripMethod::kAlternativeStrip;  ///< ~method (core::parseMethod)
  std::vector<double> wave_frequencies;  ///< ~wave_frequencies omega [rad/s], increasing, > 0
  double speed = 5.0;            ///< ~speed U [m/s] until a speed message arrives
  double initial_heading = 0.0;  ///< ~initial_heading [rad] ENU yaw until a heading arrives
  ::drift_seakeeping::SeaState sea_state = defaultSeaState();  ///< ~sea_state (mean_direction ENU, towards)
  int spectral_frequencies = 60;  ///< ~spectral_frequencies: quadrature frequencies of the sea state
  int spectral_directions = 9;    ///< ~spectral_directions: directions when spreading_exponent > 0
  HeadingSource heading_source = HeadingSource::kTopic;  ///< ~heading_source: "topic" or "tf"
  std::string world_frame = "map";      ///< ~world_frame (ENU, REP 105)
  std::string base_frame = "base_link";  ///< ~base_frame (REP 103 body frame)
  std::string frame_id;                 ///< ~frame_id of outputs and strip markers (default base_frame)
  double tf_rate = 20.0;                ///< ~tf_rate [Hz] of heading look-ups with heading_source tf
  double drift_angle_threshold = 0.2 * core::kPi / 180.0;  ///< ~drift_angle_threshold [rad]
  double heading_threshold = 1.0 * core::kPi / 180.0;      ///< ~heading_threshold [rad]
  double speed_threshold = 0.1;                      ///< ~speed_threshold [m/s]
  /// ~early_publication_time [s]: when the RAOs of a change took longer than this (new sections had
  /// to be solved), they are published at once (has_significant false) before the sea-state
  /// integration, then the complete message. 0 always publishes the RAOs first.
  double early_publication_time = 0.1;
  /// ~diagnostic_period [s] of /diagnostics; diagnostic_updater reads the same parameter.
  double diagnostic_period = 1.0;
  /// ~max_request_frequencies: most wave_frequencies one service request may carry (more are
  /// refused naming the field), so that one call cannot hold a service thread for minutes.
  int max_request_frequencies = 1000;
  /// ~max_prediction_age [s]: /diagnostics WARN when an input change has waited longer than this
  /// for its prediction (the last prediction is older than this and a newer input is pending).
  double max_prediction_age = 5.0;
  /// ~computation_budget [s]: /diagnostics WARN when a prediction or service computation runs
  /// (or the last one ran) longer than this.
  double computation_budget = 2.0;
  /// ~master_check_period [s]: how often the node checks that the ROS master is there (and the
  /// same one); after a master restart it restores its parameters and re-registers.
  double master_check_period = 1.0;
  /// ~navigation_input: "none" (Float64 drift_angle, heading, speed), "odometry" or "twist".
  NavigationInput navigation_input = NavigationInput::kTopics;
  bool use_current = false;              ///< ~use_current: subtract the `current` topic (Vector3Stamped)
  /// ~publish_spread: add the drift effect's uncertainty band (*_amplitude_min, *_amplitude_max,
  /// core::motionSpread) to motion_amplitudes; costs up to 3 times a prediction's RAOs.
  bool publish_spread = false;
  double low_speed_guard = 0.5;          ///< ~low_speed_guard [m/s]: below it the drift angle is held
  double velocity_time_constant = 0.0;   ///< ~velocity_time_constant [s] low-pass of U and beta; 0 off
  double max_input_age = 1.0;            ///< ~max_input_age [s]: older navigation inputs -> diagnostics WARN
  double max_current_age = 60.0;         ///< ~max_current_age [s]: older currents -> diagnostics WARN
  /// ~points, ~criteria, ~operability (docs/reference/OPERABILITY.md): null when neither ~points nor
  /// ~criteria is set (then the node has no point_motions, operability or compute_operability).
  std::shared_ptr<const core::SeakeepingSetup> operability;
  /// ~polar_period [s]: at most one operability polar starts per period (start to start); the
  /// sea-state and drift changes in between are coalesced into the next one. 0: after every
  /// change. Keeps the polar's CPU (about 1 s per polar for the S-175) off most predictions.
  double polar_period = 10.0;
  /// ~accept_implausible_hull: use a grossly implausible hull (core::implausibleHullFindings)
  /// instead of refusing it at load; its findings then make the model diagnostic WARN.
  bool accept_implausible_hull = false;
  /// ~sea_state_source: where the predictions and the polar take the sea state from (restart only).
  SeaStateSource sea_state_source = SeaStateSource::kParameter;
  /// ~sea_state_estimation: the on-line estimate from the imu topic (restart only).
  SeaStateEstimationOptions sea_state_estimation;
  /// The implausible-hull findings accepted by ~accept_implausible_hull (empty otherwise).
  std::vector<std::string> implausible_hull;
  /// Non-fatal findings (unknown top-level parameters); the hull's consistency warnings are the
  /// model's (core::SeakeepingModel::warnings).
  std::vector<std::string> warnings;
};

/// Converts a parameter value (as returned by getParam on a namespace) into a ConfigNode:
/// int -> integer, double -> number, bool, string, array -> list, struct -> map. A string that is a
/// decimal number with an exponent ("24609.6e3", "1e3") becomes a number, because rosparam's
/// YAML 1.1 loader leaves such YAML 1.2 floats as strings (the YAML front end reads them as
/// numbers). `path` names the value in errors (date/time and binary values are rejected).
core::ConfigNode toConfigNode(const XmlRpc::XmlRpcValue& value, const std::string& path);

/// Fills and validates NodeOptions from the tree of the node's private namespace (a map whose
/// keys are the parameter names without "~"). Throws ConfigError naming the parameter.
NodeOptions parseNodeOptions(const core::ConfigNode& private_parameters);

/// Reads the whole private namespace of `private_node` from the parameter server and parses it.
/// Throws ConfigError.
NodeOptions loadNodeOptions(const ros::NodeHandle& private_node);

/// The highest speed the model takes for the node's hull [m/s]: the Froude limit of its
/// request limits, limits.max_froude_number sqrt(g Lpp) (core::checkSpeed).
double maxSpeed(const NodeOptions& options);

/// Checks a sea state against the core's limits (core::checkSeaState: Hs, Tp, spreading exponent;
/// core::checkAngle: mean_direction) and the spectrum and gamma; `path` prefixes the field names
/// ("~sea_state", "sea_state"). Throws ConfigError, e.g. "sea_state.peak_period: must be a finite
/// number in [1, 40] s, got 0".
void validateSeaState(const ::drift_seakeeping::SeaState& sea, const std::string& path);

/// `angle` [rad] when it is finite and at most core::kMaxAngleMagnitude in magnitude (the check
/// before wrapping); throws ConfigError naming `field`.
double checkedAngle(double angle, const std::string& field);

/// The settings that dynamic_reconfigure and ~reload change at run time (thresholds,
/// early_publication_time, max_prediction_age, computation_budget, max_request_frequencies),
/// checked as at start-up: throws ConfigError naming the first bad one (NaN is refused).
void validateRuntimeSettings(const NodeOptions& options);

/// The frequencies of {min, max, step} [rad/s]: min, min + step, ... up to max (inclusive within
/// 1e-9 step). Throws ConfigError with paths under `path`.
std::vector<double> frequencyRange(double min, double max, double step, const std::string& path);

/// "none", "odometry" or "twist" (the ~navigation_input value).
const char* navigationInputName(NavigationInput input);

/// The effective configuration, one "name: value" per line, for the start-up log.
std::string describe(const NodeOptions& options);

}  // namespace ros_interface
}  // namespace drift_seakeeping
