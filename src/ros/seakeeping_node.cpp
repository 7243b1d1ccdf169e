// drift_seakeeping_node (see seakeeping_node.hpp). Includes generated messages: never include the
// core facade here; the model is reached through ModelBridge.
#include "drift_seakeeping/ros/seakeeping_node.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <visualization_msgs/MarkerArray.h>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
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

// The model request of a prediction: the node's method and frequencies, mu from heading and sea.
ModelRequest requestFor(const InputState& inputs, const NodeOptions& o) {
  ModelRequest request;
  request.method = o.method;
  request.speed = inputs.speed;
  request.drift_angle = inputs.drift_angle;
  request.wave_heading = relativeWaveHeading(inputs.heading, inputs.sea_state.mean_direction);
  request.wave_frequencies = o.wave_frequencies;
  return request;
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
  } catch (const std::exception& e) {
    response = Response();
    response.success = false;
    response.message = e.what();
    ROS_WARN_THROTTLE(1.0, "%s: request rejected: %s", service, e.what());
  }
}

// Why `check` refuses `value` (validateSpeed, validateDriftAngle), or "".
std::string rejection(void (*check)(double), double value) {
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

}  // namespace

SeakeepingNode::SeakeepingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeOptions options)
    : options_(std::move(options)),
      model_(options_.hull, options_.model),
      nh_(nh),
      pnh_(pnh),
      service_spinner_(2, &service_queue_),
      updater_(nh, pnh),
      tracker_(initialInputs(options_), thresholdsOf(options_)) {
  ROS_INFO_STREAM("drift_seakeeping_node configuration:\n" << describe(options_));
  for (const std::string& w : options_.warnings) ROS_WARN("%s", w.c_str());
  for (const std::string& w : options_.hull.warnings) ROS_WARN("hull: %s", w.c_str());
  advertise();
  if (options_.operability) {
    ros::NodeHandle service_node(pnh_);
    service_node.setCallbackQueue(&service_queue_);
    operability_ = std::make_unique<OperabilityPublisher>(nh_, service_node, model_, options_);
  }
  subscribe();
  setUpDiagnostics();
  service_spinner_.start();
  worker_ = std::thread(&SeakeepingNode::workerLoop, this);
}

SeakeepingNode::~SeakeepingNode() {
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
}

void SeakeepingNode::subscribe() {
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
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
  const std::string error = rejection(validateDriftAngle, beta);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(mutex_);
  status_.drift_angle = ros::Time::now();
  tracker_.setDriftAngle(beta, status_.drift_angle);
  notifyIfPending();
}

void SeakeepingNode::onHeading(const std_msgs::Float64::ConstPtr& msg) {
  if (!std::isfinite(msg->data)) return rejectInput("heading must be a finite ENU yaw in rad, got " + std::to_string(msg->data));
  std::lock_guard<std::mutex> lock(mutex_);
  status_.heading = ros::Time::now();
  tracker_.setHeading(wrapAngle(msg->data), status_.heading);
  notifyIfPending();
}

void SeakeepingNode::onSpeed(const std_msgs::Float64::ConstPtr& msg) {
  const std::string error = rejection(validateSpeed, msg->data);
  if (!error.empty()) return rejectInput(error);
  std::lock_guard<std::mutex> lock(mutex_);
  status_.speed = ros::Time::now();
  tracker_.setSpeed(msg->data, status_.speed);
  notifyIfPending();
}

void SeakeepingNode::onSeaState(const ::drift_seakeeping::SeaState::ConstPtr& msg) {
  SeaStateSpec sea;
  try {
    sea = fromMsg(*msg);
  } catch (const std::exception& e) {
    return rejectInput(e.what());
  }
  std::lock_guard<std::mutex> lock(mutex_);
  status_.sea_state = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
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

void SeakeepingNode::rejectInput(const std::string& reason) {
  ROS_WARN_THROTTLE(1.0, "input rejected: %s", reason.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  ++status_.rejected_inputs;
  status_.last_rejection = reason;
}

void SeakeepingNode::notifyIfPending() {
  if (tracker_.hasPending()) wake_.notify_one();
}

// ---------------------------------------------------------------------------------------------
// Services

bool SeakeepingNode::onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                                           ::drift_seakeeping::ComputeCoefficients::Response& response) {
  answer("compute_coefficients", response,
         [&] { fillCoefficientsResponse(model_.coefficients(toModelRequest(request, options_.method)), response); });
  return true;
}

bool SeakeepingNode::onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                                      ::drift_seakeeping::ComputeMotions::Response& response) {
  answer("compute_motions", response,
         [&] { fillMotionsResponse(model_.motions(toModelRequest(request, options_.method)), response); });
  return true;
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
    }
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
  const ModelRequest request = requestFor(inputs, options_);
  PredictionRecord record;
  record.trigger = inputs.trigger;
  try {
    const MotionResult raos = model_.motions(request);
    record.rao_time = secondsSince(start);
    if (record.rao_time > options_.early_publication_time) {  // cold: new sections were solved
      publishChecked(toMotionAmplitudes(raos, inputs, request.wave_heading, nullptr, options_.frame_id));
      record.early_raos_published = true;
    }
    const Vector5 significant = model_.significantAmplitudes(request, inputs.sea_state, options_.spectral_frequencies,
                                                             options_.spectral_directions);
    publishChecked(toMotionAmplitudes(raos, inputs, request.wave_heading, &significant, options_.frame_id));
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
  const bool depends_on_drift = options_.method == "asm";
  if (strips_published_ && (!depends_on_drift || drift_angle == strips_drift_angle_)) return;
  const StripSet strips = model_.strips(options_.method, drift_angle);
  strip_publisher_.publish(stripMarkers(strips, model_.centreOfGravityHeight(), options_.frame_id, stamp));
  strips_published_ = true;
  strips_drift_angle_ = drift_angle;
}

void SeakeepingNode::recordPrediction(const PredictionRecord& record) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++status_.predictions;
  if (!record.ok) ++status_.failures;
  status_.last = record;
}

// ---------------------------------------------------------------------------------------------
// Diagnostics

void SeakeepingNode::diagnoseModel(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const HullDescription& h = options_.hull;
  const Hydrostatics& hydro = model_.hydrostatics();
  status.summaryf(diagnostic_updater::DiagnosticStatusWrapper::OK, "model valid: %s, method %s", h.hull.name.c_str(),
                  options_.method.c_str());
  status.add("hull", h.hull.name);
  status.add("sections", h.hull.sections.size());
  status.add("displacement [t]", hydro.displacement_mass / 1000.0);
  status.add("GM transverse [m]", hydro.gm_transverse);
  status.add("method", options_.method);
  status.add("strip_count", options_.model.strip_count);
  status.add("wave frequencies", options_.wave_frequencies.size());
  status.add("hull warnings", h.warnings.size());
}

void SeakeepingNode::diagnosePredictions(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  if (!status_.last.ok) {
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

}  // namespace ros_interface
}  // namespace drift_seakeeping
