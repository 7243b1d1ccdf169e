// drift_seakeeping_node (see seakeeping_node.hpp).
#include "drift_seakeeping/ros/seakeeping_node.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

// The parameters that only take effect at start-up: topics, timers and tf are set up once.
const char* const kRestartOnly[] = {"heading_source", "world_frame", "base_frame", "frame_id",
                                    "tf_rate", "diagnostic_period", "master_check_period",
                                    "navigation_input", "use_current", "low_speed_guard",
                                    "velocity_time_constant", "max_input_age", "max_current_age",
                                    "sea_state_source", "sea_state_estimation"};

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
  // the imu subscription, the estimation thread and the sea_state subscription are set up once
  next.sea_state_source = started.sea_state_source;
  next.sea_state_estimation = started.sea_state_estimation;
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
                          next.max_current_age != started.max_current_age,
                          next.sea_state_source != started.sea_state_source,
                          !sameEstimationSettings(next.sea_state_estimation, started.sea_state_estimation)};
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

// The names of the registered methods (drift_method.hpp), for ~methods.
static std::vector<std::string> registeredMethodNames() {
  std::vector<std::string> names;
  for (const DriftMethod* m : driftMethods()) names.emplace_back(m->name());
  return names;
}

SeakeepingNode::SeakeepingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeOptions options)
    : options_(std::move(options)),
      model_(options_.hull, options_.model),
      service_model_(options_.hull, serviceModelOptions(options_.model)),
      nh_(nh),
      pnh_(pnh),
      state_(options_),
      service_spinner_(2, &service_queue_) {
  ROS_INFO_STREAM("drift_seakeeping_node configuration:\n" << describe(options_));
  for (const std::string& w : options_.warnings) ROS_WARN("%s", w.c_str());
  for (const std::string& w : options_.implausible_hull) ROS_WARN("hull: %s", w.c_str());
  const std::shared_ptr<SeakeepingModel> model = model_.get();  // its hull's consistency warnings
  for (const std::string& w : model->warnings()) ROS_WARN("hull: %s", w.c_str());
  pnh_.setParam("methods", registeredMethodNames());  // the values ~method and the services accept
  // the parts, in the order the node advertises and subscribes
  prediction_ = std::make_unique<PredictionPublisher>(nh_, state_, model_, options_);
  ros::NodeHandle service_node(pnh_);  // services run on their own queue and spinner
  service_node.setCallbackQueue(&service_queue_);
  services_ = std::make_unique<NodeServices>(service_node, state_, service_model_);
  reload_service_ = service_node.advertiseService("reload", &SeakeepingNode::onReload, this);
  if (options_.operability) {
    operability_ = std::make_unique<OperabilityPublisher>(nh_, service_node, model_, service_model_, options_);
  }
  inputs_ = std::make_unique<NodeInputs>(nh_, state_, model_, options_);
  if (estimationRuns(options_.sea_state_source, options_.sea_state_estimation))
    estimation_ = std::make_unique<SeaStateEstimationInput>(nh_, state_, model_, service_model_, options_);
  diagnostics_ = std::make_unique<NodeDiagnostics>(nh_, pnh_, state_, model_, options_, *inputs_, operability_.get(),
                                                   estimation_.get());
  reconfigure_ = std::make_unique<NodeReconfigure>(pnh_, state_,
                                                   [this](const NodeOptions& next) { applySettings(next, "reconfigure"); });
  service_spinner_.start();
  prediction_->start(operability_.get());
}

SeakeepingNode::~SeakeepingNode() {
  cancelComputations();  // first: the spinner and the worker wait for their callbacks to return
  service_spinner_.stop();
  prediction_->stop();  // the worker uses the operability publisher
  // then the members in reverse order: diagnostics (whose tasks use the inputs and the
  // operability publisher), services, inputs, the stopped worker, the operability publisher
}

// ---------------------------------------------------------------------------------------------
// ~reload, runtime settings and shutdown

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

void SeakeepingNode::cancelComputations() {
  state_.cancel.cancel();
  if (operability_) operability_->cancelComputations();
  if (estimation_) estimation_->cancelComputations();
}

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
  if (reconfigure_) reconfigure_->update(next);
  return describeChanges(next, options_);
}

void SeakeepingNode::applySettings(const NodeOptions& next, const char* trigger) {
  auto applied = std::make_shared<NodeOptions>(next);
  keepRestartOnly(options_, *applied);
  std::lock_guard<std::mutex> lock(state_.mutex);
  const ::drift_seakeeping::SeaState previous_sea = state_.settings_ptr->sea_state;
  state_.settings_ptr = applied;
  ++state_.settings_generation;
  state_.tracker.setThresholds(thresholdsOf(*applied));
  // ~sea_state changes replace the sea state only when it is the source (sea_state_estimation_options.hpp)
  if (options_.sea_state_source == SeaStateSource::kParameter && !sameSeaState(previous_sea, applied->sea_state)) {
    state_.status.sea_state = ros::Time::now();
    state_.tracker.setSeaState(applied->sea_state, state_.status.sea_state);
  }
  state_.tracker.requestComputation(ros::Time::now(), trigger);
  state_.notifyIfPending();
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
