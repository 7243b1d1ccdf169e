// drift_seakeeping_node (see seakeeping_node.hpp).
#include "drift_seakeeping/ros/seakeeping_node.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <visualization_msgs/MarkerArray.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/ros/conversions.hpp"
#include "drift_seakeeping/ros/navigation_messages.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

InputState initialInputs(const NodeOptions& o) {
  InputState inputs;
  inputs.drift_angle = 0.0;
  inputs.heading = o.initial_heading;
  inputs.speed = o.speed;
  inputs.sea_state = o.sea_state;
  inputs.stamp = ros::Time::now();
  inputs.sea_state_stamp = inputs.stamp;  // ~sea_state holds from start-up
  inputs.trigger = "start-up";
  return inputs;
}

// The ship condition of a prediction: mu from heading and sea.
ShipCondition conditionFor(const InputState& inputs) {
  ShipCondition condition;
  condition.speed = inputs.speed;
  condition.drift_angle = inputs.drift_angle;
  condition.wave_heading = relativeWaveHeading(inputs.heading, inputs.sea_state.mean_direction);
  return condition;
}

InputThresholds thresholdsOf(const NodeOptions& o) {
  return {o.drift_angle_threshold, o.heading_threshold, o.speed_threshold};
}

size_t nearZeroCount(const ::drift_seakeeping::ComputeMotions::Response& response) {
  size_t n = 0;
  for (auto flag : response.near_zero_encounter) n += flag ? 1 : 0;
  return n;
}

size_t nearZeroCount(const ::drift_seakeeping::ComputeCoefficients::Response& response) {
  size_t n = 0;
  for (const auto& c : response.coefficients) n += c.near_zero_encounter ? 1 : 0;
  return n;
}

size_t rollDampingCount(const ::drift_seakeeping::ComputeMotions::Response& response) {
  size_t n = 0;
  for (auto flag : response.roll_damping_not_converged) n += flag ? 1 : 0;
  return n;
}

size_t rollDampingCount(const ::drift_seakeeping::ComputeCoefficients::Response&) { return 0; }

// Runs one service computation: success with notes, or success = false with the reason.
template <class Response, class Compute>
void answer(const char* service, Response& response, Compute compute) {
  try {
    compute();
    const std::string bad = firstNonFinite(response);
    if (!bad.empty()) throw std::runtime_error("the result is not finite at " + bad + " (not returned)");
    response.success = true;
    const size_t flagged = nearZeroCount(response);
    response.message = flagged == 0 ? "" : std::to_string(flagged) +
                                               " frequencies have |omega_e| below the reliable limit "
                                               "(near_zero_encounter)";
    const size_t unconverged = rollDampingCount(response);
    if (unconverged > 0)
      response.message += (response.message.empty() ? "" : "; ") + std::to_string(unconverged) +
                          " frequencies: the Ikeda roll-amplitude iteration did not converge "
                          "(roll_damping_not_converged)";
  } catch (const std::exception& e) {
    response = Response();
    response.success = false;
    response.message = e.what();
    ROS_WARN_THROTTLE(1.0, "%s: request rejected: %s", service, e.what());
  }
}

// Why `check` refuses `value` (validateDriftAngle, checkAngle, ...), or "".
template <class Check>
std::string rejection(Check check, double value) {
  try {
    check(value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The inputs of a prediction for log messages.
std::string describeInputs(const InputState& inputs) {
  std::ostringstream out;
  out << std::setprecision(6) << "trigger " << inputs.trigger << ": drift_angle " << inputs.drift_angle
      << " rad, heading " << inputs.heading << " rad, speed " << inputs.speed << " m/s, sea_state Hs "
      << inputs.sea_state.significant_wave_height << " m, Tp " << inputs.sea_state.peak_period << " s, mean_direction "
      << inputs.sea_state.mean_direction << " rad, " << inputs.sea_state.spectrum << " gamma "
      << inputs.sea_state.jonswap_gamma << ", spreading_exponent " << inputs.sea_state.spreading_exponent;
  return out.str();
}

// What reached motion_amplitudes before a prediction failed.
const char* publishedBeforeFailure(bool early_raos_published) {
  return early_raos_published ? "only the early RAOs were published, without significant amplitudes"
                              : "nothing published";
}

std::string age(const ros::Time& now, const ros::Time& then) {
  return then.isZero() ? "never" : std::to_string((now - then).toSec());
}

// The core's request checks and the cost bound of the doors (request_limits.hpp).
void checkedRequestCost(const SeakeepingModel& model, StripMethod method,
                        const ShipCondition& condition, const std::vector<double>& omegas) {
  model.checkRequest(method, condition, omegas);
  model.checkRequestCost(method, condition, omegas);
}

// A service request may carry at most ~max_request_frequencies frequencies.
void checkRequestSize(size_t count, int max_count) {
  if (count > static_cast<size_t>(max_count))
    throw std::invalid_argument("wave_frequencies: at most " + std::to_string(max_count) +
                                " frequencies per request (~max_request_frequencies), got " + std::to_string(count));
}

// The parameters that only take effect at start-up: topics, timers and tf are set up once.
const char* const kRestartOnly[] = {"heading_source", "world_frame", "base_frame", "frame_id",
                                    "tf_rate", "diagnostic_period", "master_check_period",
                                    "navigation_input", "use_current", "low_speed_guard",
                                    "velocity_time_constant", "max_input_age", "max_current_age"};

void keepRestartOnly(const NodeOptions& started, NodeOptions& next) {
  next.heading_source = started.heading_source;
  next.world_frame = started.world_frame;
  next.base_frame = started.base_frame;
  next.frame_id = started.frame_id;
  next.tf_rate = started.tf_rate;
  next.diagnostic_period = started.diagnostic_period;
  next.master_check_period = started.master_check_period;
  // the navigation subscribers and filter are set up once from the start-up options
  next.navigation_input = started.navigation_input;
  next.use_current = started.use_current;
  next.low_speed_guard = started.low_speed_guard;
  next.velocity_time_constant = started.velocity_time_constant;
  next.max_input_age = started.max_input_age;
  next.max_current_age = started.max_current_age;
}

// Restart-only parameters of `next` that differ from the running node's, comma-separated.
std::string restartOnlyChanges(const NodeOptions& started, const NodeOptions& next) {
  const bool differs[] = {next.heading_source != started.heading_source, next.world_frame != started.world_frame,
                          next.base_frame != started.base_frame, next.frame_id != started.frame_id,
                          next.tf_rate != started.tf_rate, next.diagnostic_period != started.diagnostic_period,
                          next.master_check_period != started.master_check_period,
                          next.navigation_input != started.navigation_input, next.use_current != started.use_current,
                          next.low_speed_guard != started.low_speed_guard,
                          next.velocity_time_constant != started.velocity_time_constant,
                          next.max_input_age != started.max_input_age,
                          next.max_current_age != started.max_current_age};
  std::string out;
  for (size_t i = 0; i < sizeof(differs) / sizeof(differs[0]); ++i)
    if (differs[i]) out += std::string(out.empty() ? "" : ", ") + "~" + kRestartOnly[i];
  return out;
}

bool sameSeaState(const ::drift_seakeeping::SeaState& a, const ::drift_seakeeping::SeaState& b) {
  return a.significant_wave_height == b.significant_wave_height && a.peak_period == b.peak_period &&
         a.mean_direction == b.mean_direction && a.spectrum == b.spectrum && a.jonswap_gamma == b.jonswap_gamma &&
         a.spreading_exponent == b.spreading_exponent;
}

using ::drift_seakeeping::SeakeepingConfig;

SeakeepingConfig configOf(const NodeOptions& o) {
  SeakeepingConfig c;
  c.method = methodName(o.method);
  c.drift_angle_threshold = o.drift_angle_threshold;
  c.heading_threshold = o.heading_threshold;
  c.speed_threshold = o.speed_threshold;
  c.early_publication_time = o.early_publication_time;
  c.sea_state_significant_wave_height = o.sea_state.significant_wave_height;
  c.sea_state_peak_period = o.sea_state.peak_period;
  c.sea_state_mean_direction = o.sea_state.mean_direction;
  c.sea_state_spectrum = o.sea_state.spectrum;
  c.sea_state_jonswap_gamma = o.sea_state.jonswap_gamma;
  c.sea_state_spreading_exponent = o.sea_state.spreading_exponent;
  c.max_request_frequencies = o.max_request_frequencies;
  c.max_prediction_age = o.max_prediction_age;
  c.computation_budget = o.computation_budget;
  return c;
}

bool operator==(const SeakeepingConfig& a, const SeakeepingConfig& b) {
  return a.method == b.method && a.drift_angle_threshold == b.drift_angle_threshold &&
         a.heading_threshold == b.heading_threshold && a.speed_threshold == b.speed_threshold &&
         a.early_publication_time == b.early_publication_time &&
         a.sea_state_significant_wave_height == b.sea_state_significant_wave_height &&
         a.sea_state_peak_period == b.sea_state_peak_period && a.sea_state_mean_direction == b.sea_state_mean_direction &&
         a.sea_state_spectrum == b.sea_state_spectrum && a.sea_state_jonswap_gamma == b.sea_state_jonswap_gamma &&
         a.sea_state_spreading_exponent == b.sea_state_spreading_exponent &&
         a.max_request_frequencies == b.max_request_frequencies && a.max_prediction_age == b.max_prediction_age &&
         a.computation_budget == b.computation_budget;
}

// A dynamic_reconfigure request on top of `o`, checked as the parameters are at start-up
// (the .cfg ranges are only clamped by the server). Throws naming the field.
void applyConfig(const SeakeepingConfig& c, NodeOptions& o) {
  const StripMethod method = parseMethod(c.method);
  ::drift_seakeeping::SeaState sea = defaultSeaState();
  sea.significant_wave_height = c.sea_state_significant_wave_height;
  sea.peak_period = c.sea_state_peak_period;
  sea.mean_direction = wrapAngle(checkedAngle(c.sea_state_mean_direction, "sea_state.mean_direction"));
  sea.spectrum = c.sea_state_spectrum;
  sea.jonswap_gamma = c.sea_state_jonswap_gamma;
  sea.spreading_exponent = c.sea_state_spreading_exponent;
  validateSeaState(sea, "sea_state");
  o.method = method;
  o.sea_state = sea;
  o.drift_angle_threshold = c.drift_angle_threshold;
  o.heading_threshold = c.heading_threshold;
  o.speed_threshold = c.speed_threshold;
  o.early_publication_time = c.early_publication_time;
  o.max_request_frequencies = c.max_request_frequencies;
  o.max_prediction_age = c.max_prediction_age;
  o.computation_budget = c.computation_budget;
  validateRuntimeSettings(o);  // non-finite or out-of-range values: refused, naming the field
}

// What a reload did, for its response and the log.
std::string describeChanges(const NodeOptions& next, const NodeOptions& started) {
  std::string out = "new model built (hull " + next.hull.hull.name + ", " +
                    std::to_string(next.hull.hull.sections.size()) + " sections, strip_count " +
                    std::to_string(next.model.strip_count) + ")";
  out += "; method " + methodName(next.method) + ", " + std::to_string(next.wave_frequencies.size()) +
         " wave frequencies, thresholds, sea state and limits applied";
  const std::string ignored = restartOnlyChanges(started, next);
  if (!ignored.empty()) out += "; changed but only applied at a restart: " + ignored;
  return out;
}

}  // namespace

SeakeepingNode::SeakeepingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeOptions options)
    : options_(std::move(options)),
      model_(options_.hull, options_.model),
      service_model_(options_.hull, serviceModelOptions(options_.model)),
      nh_(nh),
      pnh_(pnh),
      service_spinner_(2, &service_queue_),
      updater_(nh, pnh),
      tracker_(initialInputs(options_), thresholdsOf(options_)),
      settings_(std::make_shared<const NodeOptions>(options_)) {
  clock_.inputPending(monotonicNow());  // the start-up prediction
  ROS_INFO_STREAM("drift_seakeeping_node configuration:\n" << describe(options_));
  for (const std::string& w : options_.warnings) ROS_WARN("%s", w.c_str());
  for (const std::string& w : options_.implausible_hull) ROS_WARN("hull: %s", w.c_str());
  const std::shared_ptr<SeakeepingModel> model = model_.get();  // its hull's consistency warnings
  for (const std::string& w : model->warnings()) ROS_WARN("hull: %s", w.c_str());
  advertise();
  if (options_.operability) {
    ros::NodeHandle service_node(pnh_);
    service_node.setCallbackQueue(&service_queue_);
    operability_ = std::make_unique<OperabilityPublisher>(nh_, service_node, model_, service_model_, options_);
  }
  subscribe();
  setUpDiagnostics();
  setUpReconfigure();
  service_spinner_.start();
  worker_ = std::thread(&SeakeepingNode::workerLoop, this);
}

SeakeepingNode::~SeakeepingNode() {
  cancelComputations();  // first: the spinner and the worker wait for their callbacks to return
  service_spinner_.stop();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
  operability_.reset();
}

void SeakeepingNode::advertise() {
  motion_publisher_ = nh_.advertise<::drift_seakeeping::MotionAmplitudes>("motion_amplitudes", 1, true);
  strip_publisher_ = nh_.advertise<visualization_msgs::MarkerArray>("strip_markers", 1, true);
  ros::NodeHandle service_node(pnh_);
  service_node.setCallbackQueue(&service_queue_);
  coefficients_service_ =
      service_node.advertiseService("compute_coefficients", &SeakeepingNode::onComputeCoefficients, this);
  motions_service_ = service_node.advertiseService("compute_motions", &SeakeepingNode::onComputeMotions, this);
  reload_service_ = service_node.advertiseService("reload", &SeakeepingNode::onReload, this);
}

void SeakeepingNode::subscribe() {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (options_.navigation_input != NavigationInput::kTopics) {  // replaces drift_angle, heading, speed, tf timer
    subscribeNavigation(hints);
    sea_state_subscriber_ = nh_.subscribe("sea_state", 10, &SeakeepingNode::onSeaState, this, hints);
    return;
  }
  drift_angle_subscriber_ = nh_.subscribe("drift_angle", 10, &SeakeepingNode::onDriftAngle, this, hints);
  speed_subscriber_ = nh_.subscribe("speed", 10, &SeakeepingNode::onSpeed, this, hints);
  sea_state_subscriber_ = nh_.subscribe("sea_state", 10, &SeakeepingNode::onSeaState, this, hints);
  if (options_.heading_source == HeadingSource::kTopic) {
    heading_subscriber_ = nh_.subscribe("heading", 10, &SeakeepingNode::onHeading, this, hints);
  } else {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
    tf_timer_ = nh_.createTimer(ros::Duration(1.0 / options_.tf_rate), &SeakeepingNode::onTfTimer, this);
  }
}

void SeakeepingNode::setUpDiagnostics() {
  updater_.setHardwareID("none");
  updater_.add("model", this, &SeakeepingNode::diagnoseModel);
  updater_.add("predictions", this, &SeakeepingNode::diagnosePredictions);
  updater_.add("computations", this, &SeakeepingNode::diagnoseComputations);
  if (options_.navigation_input != NavigationInput::kTopics)
    updater_.add("navigation", this, &SeakeepingNode::diagnoseNavigation);
  if (operability_) updater_.add("operability", operability_.get(), &OperabilityPublisher::diagnose);
  // The timer sets the period: update() would skip ticks that come a little early against the
  // updater's own schedule.
  diagnostics_timer_ = nh_.createTimer(ros::Duration(options_.diagnostic_period),
                                       [this](const ros::TimerEvent&) { updater_.force_update(); });
}

// ---------------------------------------------------------------------------------------------
// Inputs

void SeakeepingNode::onDriftAngle(const std_msgs::Float64::ConstPtr& msg) {
  const double beta = msg->data;
  const std::string error = rejection(SeakeepingModel::validateDriftAngle, beta);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(mutex_);
  status_.drift_angle = ros::Time::now();
  tracker_.setDriftAngle(beta, status_.drift_angle);
  notifyIfPending();
}

void SeakeepingNode::onHeading(const std_msgs::Float64::ConstPtr& msg) {
  const std::string error = rejection([](double yaw) { checkAngle(yaw, "heading"); }, msg->data);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(mutex_);
  status_.heading = ros::Time::now();
  tracker_.setHeading(wrapAngle(msg->data), status_.heading);
  notifyIfPending();
}

void SeakeepingNode::onSpeed(const std_msgs::Float64::ConstPtr& msg) {
  const std::string error = rejection([this](double speed) { checkSpeedOfHull(speed, "speed"); }, msg->data);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(mutex_);
  status_.speed = ros::Time::now();
  tracker_.setSpeed(msg->data, status_.speed);
  notifyIfPending();
}

void SeakeepingNode::onSeaState(const ::drift_seakeeping::SeaState::ConstPtr& msg) {
  ::drift_seakeeping::SeaState sea;
  ros::Time stamp;
  try {
    sea = validatedSeaState(*msg);
    stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "sea_state header.stamp");
  } catch (const std::exception& e) {
    return rejectInput(e.what());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_.sea_state = stamp;
  tracker_.setSeaState(sea, status_.sea_state);
  notifyIfPending();
}

void SeakeepingNode::onTfTimer(const ros::TimerEvent&) {
  geometry_msgs::TransformStamped transform;
  try {
    transform = tf_buffer_.lookupTransform(options_.world_frame, options_.base_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "heading from tf: %s", e.what());
    std::lock_guard<std::mutex> lock(mutex_);
    ++status_.tf_failures;
    status_.last_tf_error = e.what();
    return;
  }
  const ros::Time stamp = transform.header.stamp.isZero() ? ros::Time::now() : transform.header.stamp;
  std::lock_guard<std::mutex> lock(mutex_);
  status_.heading = stamp;
  status_.last_tf_error.clear();
  tracker_.setHeading(yawOf(transform.transform.rotation), stamp);
  notifyIfPending();
}

void SeakeepingNode::checkSpeedOfHull(double speed, const std::string& field) {
  const std::shared_ptr<SeakeepingModel> model = model_.get();
  checkSpeed(speed, model->description().hull.length_between_perpendiculars, model->description().water.gravity,
             model->options().limits, field);
}

void SeakeepingNode::rejectInput(const std::string& reason) {
  ROS_WARN_THROTTLE(1.0, "input rejected: %s", reason.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  ++status_.rejected_inputs;
  status_.last_rejection = reason;
}

void SeakeepingNode::notifyIfPending() {
  if (!tracker_.hasPending()) return;
  clock_.inputPending(monotonicNow());
  wake_.notify_one();
}

// ---------------------------------------------------------------------------------------------
// Navigation inputs (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack")

void SeakeepingNode::subscribeNavigation(const ros::TransportHints& hints) {
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  if (options_.navigation_input == NavigationInput::kOdometry)
    odometry_subscriber_ = nh_.subscribe("odometry", 10, &SeakeepingNode::onOdometry, this, hints);
  else
    twist_subscriber_ = nh_.subscribe("twist", 10, &SeakeepingNode::onTwist, this, hints);
  if (options_.use_current) current_subscriber_ = nh_.subscribe("current", 10, &SeakeepingNode::onCurrent, this, hints);
}

// Heading = yaw of base_frame in world_frame: q_WB = q_WP q_PC q_CB (P header.frame_id, C
// child_frame_id); velocity = the twist of C (its origin, in C's axes) moved to B's origin.
void SeakeepingNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  try {
    const ros::Time stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "odometry header.stamp");
    requireFrameId(msg->header.frame_id, "odometry header.frame_id");
    requireFrameId(msg->child_frame_id, "odometry child_frame_id");
    const Eigen::Quaterniond pose = rotationOf(msg->pose.pose.orientation, "odometry pose.pose.orientation");
    const Twist twist = twistOf(msg->twist.twist, "odometry twist.twist");
    const RigidTransform world_from_parent =
        lookupRigid(options_.world_frame, msg->header.frame_id, msg->header.stamp, "odometry header.frame_id");
    const RigidTransform base_from_child =
        lookupRigid(options_.base_frame, msg->child_frame_id, msg->header.stamp, "odometry child_frame_id");
    NavigationSample sample;
    sample.orientation = world_from_parent.rotation * pose * base_from_child.rotation.conjugate();
    sample.velocity = twistOfFrame(twist, base_from_child).linear;
    sample.stamp = stamp.toSec();
    sample.source = "odometry";
    takeNavigationSample(sample, stamp, stamp);
  } catch (const std::invalid_argument& e) {
    rejectInput(e.what());
  }
}

// Heading from tf (world_frame -> base_frame at the twist's stamp); the twist in header.frame_id:
// world_frame (a velocity in world axes, rotated into the body) or a frame on the ship.
void SeakeepingNode::onTwist(const geometry_msgs::TwistStamped::ConstPtr& msg) {
  try {
    const ros::Time stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "twist header.stamp");
    requireFrameId(msg->header.frame_id, "twist header.frame_id");
    const Twist twist = twistOf(msg->twist, "twist twist");
    ros::Time heading_stamp;
    const RigidTransform world_from_base = lookupRigid(options_.world_frame, options_.base_frame, msg->header.stamp,
                                                       "twist heading: ~base_frame", &heading_stamp);
    NavigationSample sample;
    sample.orientation = world_from_base.rotation;
    if (msg->header.frame_id == options_.world_frame) {
      sample.velocity = world_from_base.rotation.conjugate() * twist.linear;
    } else {
      const RigidTransform base_from_sensor =
          lookupRigid(options_.base_frame, msg->header.frame_id, msg->header.stamp, "twist header.frame_id");
      sample.velocity = twistOfFrame(twist, base_from_sensor).linear;
    }
    sample.stamp = stamp.toSec();
    sample.source = "twist";
    takeNavigationSample(sample, stamp, heading_stamp.isZero() ? stamp : heading_stamp);
  } catch (const std::invalid_argument& e) {
    rejectInput(e.what());
  }
}

void SeakeepingNode::onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg) {
  try {
    const ros::Time stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "current header.stamp");
    requireFrameId(msg->header.frame_id, "current header.frame_id");
    const Eigen::Vector3d velocity = vectorOf(msg->vector, "current vector");
    const RigidTransform world_from_frame =
        lookupRigid(options_.world_frame, msg->header.frame_id, msg->header.stamp, "current header.frame_id");
    std::lock_guard<std::mutex> lock(mutex_);
    current_.velocity = world_from_frame.rotation * velocity;  // a vector: rotation only
    current_.stamp = stamp.toSec();
    current_received_ = stamp;
    has_current_ = true;
  } catch (const std::invalid_argument& e) {
    rejectInput(e.what());
  }
}

RigidTransform SeakeepingNode::lookupRigid(const std::string& target, const std::string& source,
                                           const ros::Time& stamp, const std::string& field,
                                           ros::Time* transform_stamp) {
  if (transform_stamp) *transform_stamp = stamp;
  if (source == target) return RigidTransform();
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(target, source, stamp, kNavigationTfTimeout);
    if (transform_stamp) *transform_stamp = t.header.stamp;
    return rigidTransformOf(t.transform, field);
  } catch (const tf2::TransformException& e) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++status_.tf_failures;
    throw std::invalid_argument(field + " '" + source + "': no transform to '" + target + "': " + e.what());
  }
}

void SeakeepingNode::takeNavigationSample(const NavigationSample& sample, const ros::Time& stamp,
                                          const ros::Time& heading_stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  const NavigationEstimate estimate = navigation_filter_.update(sample, has_current_ ? &current_ : nullptr);
  NavigationInfo info;
  info.velocity_source = sample.source;
  info.velocity_stamp = stamp;
  info.heading_stamp = heading_stamp;
  info.current_applied = estimate.current_applied;
  if (estimate.current_applied) {
    info.current_stamp = current_received_;
    info.current_east = current_.velocity.x();
    info.current_north = current_.velocity.y();
  }
  info.speed_over_ground = estimate.speed_over_ground;
  info.low_speed = estimate.low_speed;
  if (estimate.astern)
    ROS_WARN_THROTTLE(10.0, "%s: moving astern below ~low_speed_guard (%g m/s): taken as at rest (speed 0), the "
                      "model has no astern speeds", sample.source.c_str(), options_.low_speed_guard);
  navigation_ = info;
  estimate_ = estimate;
  has_navigation_ = true;
  status_.drift_angle = status_.speed = stamp;
  status_.heading = heading_stamp;
  tracker_.setNavigation(estimate.drift_angle, estimate.heading, estimate.speed, info, stamp);
  notifyIfPending();
}

// ---------------------------------------------------------------------------------------------
// Services

template <class Request, class Response, class Compute>
void SeakeepingNode::serveModelRequest(const char* service, const Request& request, Response& response,
                                       Compute compute) {
  const auto s = settings();
  answer(service, response, [&] {
    checkRequestSize(request.wave_frequencies.size(), s->max_request_frequencies);
    timedServiceCall([&] {
      const PredictionPriority::Claim before_the_polar = service_model_.priority().claim();
      const auto model = service_model_.get();
      const StripMethod method = methodOf(request.method, s->method);
      const ShipCondition condition = conditionOf(request);
      const std::vector<double> omegas = frequenciesOf(request);
      checkedRequestCost(*model, method, condition, omegas);
      compute(*model, method, condition, omegas);
    });
  });
}

bool SeakeepingNode::onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                                           ::drift_seakeeping::ComputeCoefficients::Response& response) {
  serveModelRequest("compute_coefficients", request, response,
                    [&](SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                        const std::vector<double>& omegas) {
                      toMessage(model.coefficients(method, condition, omegas, &cancel_), response);
                    });
  return true;
}

bool SeakeepingNode::onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                                      ::drift_seakeeping::ComputeMotions::Response& response) {
  serveModelRequest("compute_motions", request, response,
                    [&](SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                        const std::vector<double>& omegas) {
                      toMessage(model.motions(method, condition, omegas, &cancel_), response);
                    });
  return true;
}

bool SeakeepingNode::onReload(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& response) {
  std::string message;
  response.success = reload(message);
  response.message = message;
  if (response.success) {
    ROS_INFO("~reload: %s", message.c_str());
  } else {
    ROS_WARN("~reload refused, the node keeps its model and settings: %s", message.c_str());
  }
  return true;
}

template <class Compute>
void SeakeepingNode::timedServiceCall(Compute compute) {
  int id = 0;
  const double start = monotonicNow();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_service_id_++;
    clock_.serviceStarted(id, start);
  }
  try {
    compute();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    clock_.serviceFinished(id, monotonicNow() - start);
    throw;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  clock_.serviceFinished(id, monotonicNow() - start);
}

// ---------------------------------------------------------------------------------------------
// Runtime changes and shutdown

void SeakeepingNode::cancelComputations() {
  cancel_.cancel();
  if (operability_) operability_->cancelComputations();
}

std::shared_ptr<const NodeOptions> SeakeepingNode::settings() {
  std::lock_guard<std::mutex> lock(mutex_);
  return settings_;
}

double SeakeepingNode::monotonicNow() const { return secondsSince(epoch_); }

bool SeakeepingNode::reload(std::string& message) {
  std::lock_guard<std::mutex> one_at_a_time(reload_mutex_);
  NodeOptions next;
  try {
    next = loadNodeOptions(pnh_);
    message = applyOptions(next);
  } catch (const std::exception& e) {
    message = e.what();
    return false;
  }
  for (const std::string& w : next.warnings) ROS_WARN("~reload: %s", w.c_str());
  for (const std::string& w : next.implausible_hull) ROS_WARN("~reload: hull: %s", w.c_str());
  const std::shared_ptr<SeakeepingModel> model = model_.get();  // the new model
  for (const std::string& w : model->warnings()) ROS_WARN("~reload: hull: %s", w.c_str());
  return true;
}

std::string SeakeepingNode::applyOptions(const NodeOptions& next) {
  // A new model (its caches start empty): a hull that cannot be meshed throws in the first
  // replace and the node keeps both models. The worker and the services switch at their next
  // computation; one that is running finishes on the old model (whose drift-lattice fill, if
  // any, is cancelled now and joined when that computation lets the model go).
  model_.replace(next.hull, next.model);
  service_model_.replace(next.hull, serviceModelOptions(next.model));
  applySettings(next, "reload");
  if (reconfigure_) reconfigure_->updateConfig(configOf(next));
  return describeChanges(next, options_);
}

void SeakeepingNode::applySettings(const NodeOptions& next, const char* trigger) {
  auto applied = std::make_shared<NodeOptions>(next);
  keepRestartOnly(options_, *applied);
  std::lock_guard<std::mutex> lock(mutex_);
  const ::drift_seakeeping::SeaState previous_sea = settings_->sea_state;
  settings_ = applied;
  ++settings_generation_;
  tracker_.setThresholds(thresholdsOf(*applied));
  if (!sameSeaState(previous_sea, applied->sea_state)) {
    status_.sea_state = ros::Time::now();
    tracker_.setSeaState(applied->sea_state, status_.sea_state);
  }
  tracker_.requestComputation(ros::Time::now(), trigger);
  notifyIfPending();
}

// ---------------------------------------------------------------------------------------------
// dynamic_reconfigure

void SeakeepingNode::setUpReconfigure() {
  reconfigure_ = std::make_unique<dynamic_reconfigure::Server<::drift_seakeeping::SeakeepingConfig>>(
      reconfigure_mutex_, pnh_);
  reconfigure_->updateConfig(configOf(*settings()));  // the validated start-up values
  reconfigure_->setCallback(
      [this](::drift_seakeeping::SeakeepingConfig& config, uint32_t level) { onReconfigure(config, level); });
}

void SeakeepingNode::onReconfigure(::drift_seakeeping::SeakeepingConfig& config, uint32_t) {
  const auto current = settings();
  if (configOf(*current) == config) return;  // setCallback's first call, or nothing changed
  NodeOptions next = *current;
  try {
    applyConfig(config, next);
  } catch (const std::exception& e) {
    ROS_WARN("dynamic_reconfigure refused, the node keeps its settings: %s", e.what());
    config = configOf(*current);  // the server publishes what the node really uses
    return;
  }
  applySettings(next, "reconfigure");
  writeBackParameters(next);
  ROS_INFO("dynamic_reconfigure: method %s, thresholds, sea state and limits applied", methodName(next.method).c_str());
}

// The private parameters follow dynamic_reconfigure, so ~reload and a master restart keep it.
void SeakeepingNode::writeBackParameters(const NodeOptions& o) {
  pnh_.setParam("method", methodName(o.method));
  pnh_.setParam("drift_angle_threshold", o.drift_angle_threshold);
  pnh_.setParam("heading_threshold", o.heading_threshold);
  pnh_.setParam("speed_threshold", o.speed_threshold);
  pnh_.setParam("early_publication_time", o.early_publication_time);
  pnh_.setParam("max_request_frequencies", o.max_request_frequencies);
  pnh_.setParam("max_prediction_age", o.max_prediction_age);
  pnh_.setParam("computation_budget", o.computation_budget);
  pnh_.setParam("sea_state/significant_wave_height", o.sea_state.significant_wave_height);
  pnh_.setParam("sea_state/peak_period", o.sea_state.peak_period);
  pnh_.setParam("sea_state/mean_direction", o.sea_state.mean_direction);
  pnh_.setParam("sea_state/spectrum", o.sea_state.spectrum);
  pnh_.setParam("sea_state/jonswap_gamma", o.sea_state.jonswap_gamma);
  pnh_.setParam("sea_state/spreading_exponent", o.sea_state.spreading_exponent);
}

// ---------------------------------------------------------------------------------------------
// Worker

void SeakeepingNode::workerLoop() {
  while (true) {
    InputState inputs;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || tracker_.hasPending(); });
      if (stopping_) return;
      inputs = tracker_.takePending();
      clock_.predictionStarted(monotonicNow());
    }
    const PredictionPriority::Claim prediction_first = model_.priority().claim();  // the polar waits meanwhile
    predict(inputs);
  }
}

void SeakeepingNode::predict(const InputState& inputs) {
  const PredictionRecord record = computeAndPublish(inputs);
  recordPrediction(record);
  if (!record.ok) return;
  try {
    if (operability_) operability_->update(inputs);  // point motions now, the polar on its own thread
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "point_motions (%s) not published: %s", describeInputs(inputs).c_str(), e.what());
  }
  try {
    publishStripsIfChanged(inputs.drift_angle, inputs.stamp);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(1.0, "strip markers for drift_angle %g rad not published: %s", inputs.drift_angle, e.what());
  }
}

SeakeepingNode::PredictionRecord SeakeepingNode::computeAndPublish(const InputState& inputs) {
  const Clock::time_point start = Clock::now();
  const auto s = settings();
  const ShipCondition condition = conditionFor(inputs);
  const std::shared_ptr<SeakeepingModel> model = model_.get();  // one model for the whole prediction
  PredictionRecord record;
  record.trigger = inputs.trigger;
  try {
    // frequencies whose encounter waves are shorter than the sections resolve are left out of
    // this prediction (its wave_frequencies say which were computed), not the whole prediction
    const size_t configured = s->wave_frequencies.size();
    const std::vector<double> omegas = model->resolvedFrequencies(s->method, condition, s->wave_frequencies);
    if (omegas.size() < configured)
      ROS_WARN_THROTTLE(10.0, "prediction (%s): %zu of the %zu ~wave_frequencies left out, their encounter "
                        "frequency is above what the sections resolve (docs/validation/RELIABILITY.md)",
                        describeInputs(inputs).c_str(), configured - omegas.size(), configured);
    if (omegas.empty()) throw std::invalid_argument("wave_frequencies: none is resolved at this speed and heading");
    const MotionSet raos = model->motions(s->method, condition, omegas, &cancel_);
    record.rao_time = secondsSince(start);
    size_t unconverged = 0;
    for (const FrequencyMotions& f : raos.frequencies) unconverged += f.roll_damping_not_converged ? 1 : 0;
    if (unconverged > 0)
      ROS_WARN_THROTTLE(10.0, "prediction (%s): at %zu frequencies the Ikeda roll-amplitude iteration did not "
                        "converge; its last estimate is used (roll_damping_not_converged)",
                        describeInputs(inputs).c_str(), unconverged);
    if (record.rao_time > s->early_publication_time) {  // cold: new sections were solved
      publishChecked(toMotionAmplitudes(raos, inputs, nullptr, options_.frame_id));
      record.early_raos_published = true;
    }
    // the sea's mean direction relative to the ship is the condition's mu; the sea state is
    // integrated over its own spectrum (~spectral_frequencies, ~spectral_directions)
    const IrregularSeaResponse sea =
        irregularSeaResponse(*model, s->method, condition, toSeaSpectrum(inputs.sea_state, condition.wave_heading),
                             s->spectral_frequencies, s->spectral_directions);
    const Eigen::VectorXd& significant = sea.statistics.significant_amplitude;
    if (s->publish_spread) {
      const MotionSpread spread = motionSpread(*model, raos, &cancel_);
      publishChecked(toMotionAmplitudes(raos, inputs, &significant, options_.frame_id, &spread));
    } else {
      publishChecked(toMotionAmplitudes(raos, inputs, &significant, options_.frame_id));
    }
  } catch (const ComputationCancelled&) {
    record.ok = false;
    record.error = "cancelled: the node is shutting down";
  } catch (const std::exception& e) {
    record.ok = false;
    record.error = e.what();
    ROS_WARN_THROTTLE(1.0, "prediction (%s) failed, %s: %s", describeInputs(inputs).c_str(),
                      publishedBeforeFailure(record.early_raos_published), e.what());
  }
  record.solve_time = secondsSince(start);
  return record;
}

void SeakeepingNode::publishChecked(const ::drift_seakeeping::MotionAmplitudes& msg) {
  const std::string bad = firstNonFinite(msg);
  if (!bad.empty()) throw std::runtime_error("non-finite " + bad + " in the prediction");
  motion_publisher_.publish(msg);
}

void SeakeepingNode::publishStripsIfChanged(double drift_angle, const ros::Time& stamp) {
  const auto s = settings();
  std::uint64_t generation = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    generation = settings_generation_;
  }
  const bool depends_on_drift = s->method == StripMethod::kAlternativeStrip;
  if (generation != strips_generation_) strips_published_ = false;  // reloaded: method or hull may differ
  if (strips_published_ && (!depends_on_drift || drift_angle == strips_drift_angle_)) return;
  const std::shared_ptr<SeakeepingModel> model = model_.get();
  const StripSet strips = model->strips(s->method, drift_angle);
  strip_publisher_.publish(stripMarkers(strips, model->centreOfGravityHeight(), options_.frame_id, stamp));
  strips_published_ = true;
  strips_drift_angle_ = drift_angle;
  strips_generation_ = generation;
}

void SeakeepingNode::recordPrediction(const PredictionRecord& record) {
  std::lock_guard<std::mutex> lock(mutex_);
  clock_.predictionFinished(record.solve_time);
  ++status_.predictions;
  if (!record.ok) ++status_.failures;
  status_.last = record;
}

// ---------------------------------------------------------------------------------------------
// Diagnostics

void SeakeepingNode::diagnoseModel(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const auto s = settings();
  const HullDescription& h = s->hull;
  const std::shared_ptr<SeakeepingModel> model = model_.get();
  const Hydrostatics hydro = model->hydrostatics();
  std::vector<std::string> findings = s->implausible_hull;  // accepted by ~accept_implausible_hull: first
  findings.insert(findings.end(), model->warnings().begin(), model->warnings().end());
  const HealthVerdict hull = hullVerdict(findings);
  if (hull.warn) {
    status.summary(diagnostic_updater::DiagnosticStatusWrapper::WARN, hull.message);
  } else {
    status.summaryf(diagnostic_updater::DiagnosticStatusWrapper::OK, "model valid: %s, method %s", h.hull.name.c_str(),
                    methodName(s->method).c_str());
  }
  status.add("hull", h.hull.name);
  status.add("sections", h.hull.sections.size());
  status.add("displacement [t]", hydro.displacement_mass / 1000.0);
  status.add("GM transverse [m]", hydro.gm_transverse);
  status.add("method", methodName(s->method));
  status.add("strip_count", s->model.strip_count);
  status.add("wave frequencies", s->wave_frequencies.size());
  status.add("hull warnings", findings.size());
}

void SeakeepingNode::diagnosePredictions(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  const HealthVerdict overdue = clock_.predictionAge(monotonicNow(), settings_->max_prediction_age);
  if (overdue.warn) {
    status.summary(Level::WARN, overdue.message);
  } else if (!status_.last.ok) {
    status.summary(Level::WARN, std::string("last prediction failed (") +
                                    publishedBeforeFailure(status_.last.early_raos_published) +
                                    "): " + status_.last.error);
  } else if (!status_.last_tf_error.empty()) {
    status.summary(Level::WARN, "no heading from tf: " + status_.last_tf_error);
  } else {
    status.summary(Level::OK, "last prediction published");
  }
  const ros::Time now = ros::Time::now();
  status.add("predictions", status_.predictions);
  status.add("failed predictions", status_.failures);
  status.add("rejected inputs", status_.rejected_inputs);
  status.add("last rejected input", status_.last_rejection);
  status.add("last trigger", status_.last.trigger);
  status.add("last solve time [ms]", 1000.0 * status_.last.solve_time);
  status.add("last RAO time [ms]", 1000.0 * status_.last.rao_time);
  status.add("drift_angle input age [s]", age(now, status_.drift_angle));
  status.add("heading input age [s]", age(now, status_.heading));
  status.add("speed input age [s]", age(now, status_.speed));
  status.add("sea_state input age [s]", age(now, status_.sea_state));
  status.add("tf failures", status_.tf_failures);
}

void SeakeepingNode::diagnoseComputations(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  const HealthVerdict slow = clock_.budget(monotonicNow(), settings_->computation_budget);
  if (slow.warn) {
    status.summary(Level::WARN, slow.message);
  } else {
    status.summary(Level::OK, "computations within budget");
  }
  status.add("running service computations", clock_.runningServices());
  status.add("last prediction time [ms]", 1000.0 * clock_.lastPredictionDuration());
  status.add("last service time [ms]", 1000.0 * clock_.lastServiceDuration());
  status.add("computation budget [s]", settings_->computation_budget);
  status.add("max prediction age [s]", settings_->max_prediction_age);
}

void SeakeepingNode::diagnoseNavigation(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  const ros::Time now = ros::Time::now();
  const std::string source = navigationInputName(options_.navigation_input);
  std::vector<std::string> errors, problems;
  if (!has_navigation_) {
    problems.push_back("no " + source + " message accepted yet");
  } else {
    InputAges ages;
    ages.velocity = (now - navigation_.velocity_stamp).toSec();
    ages.heading = (now - navigation_.heading_stamp).toSec();
    ages.separate_heading = navigation_.heading_stamp != navigation_.velocity_stamp;
    judgeInputAges(ages, options_.max_input_age, source, errors, problems);
  }
  if (options_.use_current && !has_current_) problems.push_back("no current received: velocities are over ground");
  const double current_age = (now - current_received_).toSec();
  if (options_.use_current && has_current_ && current_age > options_.max_current_age)
    problems.push_back("stale current: " + secondsText(current_age) + " s old (max_current_age " +
                       secondsText(options_.max_current_age) + " s), still applied");
  if (!errors.empty() || !problems.empty()) {
    errors.insert(errors.end(), problems.begin(), problems.end());
    std::string summary = errors.front();
    for (size_t i = 1; i < errors.size(); ++i) summary += "; " + errors[i];
    status.summary(errors.size() > problems.size() ? Level::ERROR : Level::WARN, summary);
  } else {
    status.summary(Level::OK, std::string("navigation inputs fresh, current ") +
                                  (navigation_.current_applied ? "applied" : "not applied") +
                                  (navigation_.low_speed ? "; low speed: drift angle held" : "") +
                                  (estimate_.astern ? "; slow astern: taken as at rest" : ""));
  }
  status.add("navigation_input", source);
  status.add("velocity age [s]", has_navigation_ ? secondsText((now - navigation_.velocity_stamp).toSec()) : "never");
  status.add("heading age [s]", has_navigation_ ? secondsText((now - navigation_.heading_stamp).toSec()) : "never");
  status.add("current applied", navigation_.current_applied ? "yes" : "no");
  status.add("current east [m/s]", navigation_.current_east);
  status.add("current north [m/s]", navigation_.current_north);
  status.add("current age [s]", has_current_ ? secondsText(current_age) : "never");
  status.add("speed over ground [m/s]", estimate_.speed_over_ground);
  status.add("speed through water [m/s]", estimate_.speed);
  status.add("drift angle [rad]", estimate_.drift_angle);
  status.add("heading [rad]", estimate_.heading);
  status.add("low speed (drift angle held)", navigation_.low_speed ? "yes" : "no");
  status.add("low_speed_guard [m/s]", options_.low_speed_guard);
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
