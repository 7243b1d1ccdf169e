// The inputs of drift_seakeeping_node (see node_inputs.hpp).
#include "drift_seakeeping/ros/node_inputs.hpp"

#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ros/conversions.hpp"
#include "drift_seakeeping/ros/navigation_messages.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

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

}  // namespace

NodeInputs::NodeInputs(ros::NodeHandle& nh, NodeState& state, SharedModel& model, const NodeOptions& options)
    : state_(state),
      model_(model),
      options_(options),
      navigation_filter_(
          NavigationSettings{options.low_speed_guard, options.velocity_time_constant, maxSpeed(options)}) {
  subscribe(nh);
}

void NodeInputs::subscribe(ros::NodeHandle& nh) {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  if (options_.navigation_input != NavigationInput::kTopics) {  // replaces drift_angle, heading, speed, tf timer
    subscribeNavigation(nh, hints);
    subscribeSeaState(nh, hints);
    return;
  }
  drift_angle_subscriber_ = nh.subscribe("drift_angle", 10, &NodeInputs::onDriftAngle, this, hints);
  speed_subscriber_ = nh.subscribe("speed", 10, &NodeInputs::onSpeed, this, hints);
  subscribeSeaState(nh, hints);
  if (options_.heading_source == HeadingSource::kTopic) {
    heading_subscriber_ = nh.subscribe("heading", 10, &NodeInputs::onHeading, this, hints);
  } else {
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    tf_timer_ = nh.createTimer(ros::Duration(1.0 / options_.tf_rate), &NodeInputs::onTfTimer, this);
  }
}

// The sea_state topic, unless the sea state is the on-line estimate (~sea_state_source estimated).
void NodeInputs::subscribeSeaState(ros::NodeHandle& nh, const ros::TransportHints& hints) {
  if (options_.sea_state_source == SeaStateSource::kEstimated) return;
  sea_state_subscriber_ = nh.subscribe("sea_state", 10, &NodeInputs::onSeaState, this, hints);
}

void NodeInputs::onDriftAngle(const std_msgs::Float64::ConstPtr& msg) {
  const double beta = msg->data;
  const std::string error = rejection(SeakeepingModel::validateDriftAngle, beta);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.status.drift_angle = ros::Time::now();
  state_.tracker.setDriftAngle(beta, state_.status.drift_angle);
  state_.notifyIfPending();
}

void NodeInputs::onHeading(const std_msgs::Float64::ConstPtr& msg) {
  const std::string error = rejection([](double yaw) { checkAngle(yaw, "heading"); }, msg->data);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.status.heading = ros::Time::now();
  state_.tracker.setHeading(wrapAngle(msg->data), state_.status.heading);
  state_.notifyIfPending();
}

void NodeInputs::onSpeed(const std_msgs::Float64::ConstPtr& msg) {
  const std::string error = rejection([this](double speed) { checkSpeedOfHull(speed, "speed"); }, msg->data);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.status.speed = ros::Time::now();
  state_.tracker.setSpeed(msg->data, state_.status.speed);
  state_.notifyIfPending();
}

void NodeInputs::onSeaState(const ::drift_seakeeping::SeaState::ConstPtr& msg) {
  ::drift_seakeeping::SeaState sea;
  ros::Time stamp;
  try {
    sea = validatedSeaState(*msg);
    stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "sea_state header.stamp");
  } catch (const std::exception& e) {
    return rejectInput(e.what());
  }
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.status.sea_state = stamp;
  state_.tracker.setSeaState(sea, state_.status.sea_state);
  state_.notifyIfPending();
}

void NodeInputs::onTfTimer(const ros::TimerEvent&) {
  geometry_msgs::TransformStamped transform;
  try {
    transform = tf_buffer_.lookupTransform(options_.world_frame, options_.base_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "heading from tf: %s", e.what());
    std::lock_guard<std::mutex> lock(state_.mutex);
    ++state_.status.tf_failures;
    state_.status.last_tf_error = e.what();
    return;
  }
  const ros::Time stamp = transform.header.stamp.isZero() ? ros::Time::now() : transform.header.stamp;
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.status.heading = stamp;
  state_.status.last_tf_error.clear();
  state_.tracker.setHeading(yawOf(transform.transform.rotation), stamp);
  state_.notifyIfPending();
}

void NodeInputs::checkSpeedOfHull(double speed, const std::string& field) {
  const std::shared_ptr<SeakeepingModel> model = model_.get();
  checkSpeed(speed, model->description().hull.length_between_perpendiculars, model->description().water.gravity,
             model->options().limits, field);
}

void NodeInputs::rejectInput(const std::string& reason) {
  ROS_WARN_THROTTLE(1.0, "input rejected: %s", reason.c_str());
  std::lock_guard<std::mutex> lock(state_.mutex);
  ++state_.status.rejected_inputs;
  state_.status.last_rejection = reason;
}

// ---------------------------------------------------------------------------------------------
// Navigation inputs (docs/reference/ROS_INTERFACE.md, "Wiring into a navigation stack")

void NodeInputs::subscribeNavigation(ros::NodeHandle& nh, const ros::TransportHints& hints) {
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
  if (options_.navigation_input == NavigationInput::kOdometry)
    odometry_subscriber_ = nh.subscribe("odometry", 10, &NodeInputs::onOdometry, this, hints);
  else
    twist_subscriber_ = nh.subscribe("twist", 10, &NodeInputs::onTwist, this, hints);
  if (options_.use_current) current_subscriber_ = nh.subscribe("current", 10, &NodeInputs::onCurrent, this, hints);
}

// Heading = yaw of base_frame in world_frame: q_WB = q_WP q_PC q_CB (P header.frame_id, C
// child_frame_id); velocity = the twist of C (its origin, in C's axes) moved to B's origin.
void NodeInputs::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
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
void NodeInputs::onTwist(const geometry_msgs::TwistStamped::ConstPtr& msg) {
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

void NodeInputs::onCurrent(const geometry_msgs::Vector3Stamped::ConstPtr& msg) {
  try {
    const ros::Time stamp = notInTheFuture(stampOrReceipt(msg->header.stamp), ros::Time::now(), "current header.stamp");
    requireFrameId(msg->header.frame_id, "current header.frame_id");
    const Eigen::Vector3d velocity = vectorOf(msg->vector, "current vector");
    const RigidTransform world_from_frame =
        lookupRigid(options_.world_frame, msg->header.frame_id, msg->header.stamp, "current header.frame_id");
    std::lock_guard<std::mutex> lock(state_.mutex);
    current_.velocity = world_from_frame.rotation * velocity;  // a vector: rotation only
    current_.stamp = stamp.toSec();
    current_received_ = stamp;
    has_current_ = true;
  } catch (const std::invalid_argument& e) {
    rejectInput(e.what());
  }
}

RigidTransform NodeInputs::lookupRigid(const std::string& target, const std::string& source,
                                           const ros::Time& stamp, const std::string& field,
                                           ros::Time* transform_stamp) {
  if (transform_stamp) *transform_stamp = stamp;
  if (source == target) return RigidTransform();
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(target, source, stamp, kNavigationTfTimeout);
    if (transform_stamp) *transform_stamp = t.header.stamp;
    return rigidTransformOf(t.transform, field);
  } catch (const tf2::TransformException& e) {
    std::lock_guard<std::mutex> lock(state_.mutex);
    ++state_.status.tf_failures;
    throw std::invalid_argument(field + " '" + source + "': no transform to '" + target + "': " + e.what());
  }
}

void NodeInputs::takeNavigationSample(const NavigationSample& sample, const ros::Time& stamp,
                                          const ros::Time& heading_stamp) {
  std::lock_guard<std::mutex> lock(state_.mutex);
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
  state_.status.drift_angle = state_.status.speed = stamp;
  state_.status.heading = heading_stamp;
  state_.tracker.setNavigation(estimate.drift_angle, estimate.heading, estimate.speed, info, stamp);
  state_.notifyIfPending();
}

void NodeInputs::diagnoseNavigation(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(state_.mutex);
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
