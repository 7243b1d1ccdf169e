// The dynamic_reconfigure server of drift_seakeeping_node (see node_reconfigure.hpp).
#include "drift_seakeeping/ros/node_reconfigure.hpp"

#include <stdexcept>
#include <utility>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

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

}  // namespace

NodeReconfigure::NodeReconfigure(const ros::NodeHandle& pnh, NodeState& state, Apply apply)
    : state_(state), pnh_(pnh), apply_(std::move(apply)) {
  server_ = std::make_unique<dynamic_reconfigure::Server<SeakeepingConfig>>(mutex_, pnh_);
  server_->updateConfig(configOf(*state_.settings()));  // the validated start-up values
  server_->setCallback([this](SeakeepingConfig& config, uint32_t level) { onReconfigure(config, level); });
}

void NodeReconfigure::update(const NodeOptions& applied) { server_->updateConfig(configOf(applied)); }

void NodeReconfigure::onReconfigure(::drift_seakeeping::SeakeepingConfig& config, uint32_t) {
  const auto current = state_.settings();
  if (configOf(*current) == config) return;  // setCallback's first call, or nothing changed
  NodeOptions next = *current;
  try {
    applyConfig(config, next);
  } catch (const std::exception& e) {
    ROS_WARN("dynamic_reconfigure refused, the node keeps its settings: %s", e.what());
    config = configOf(*current);  // the server publishes what the node really uses
    return;
  }
  apply_(next);
  writeBackParameters(next);
  ROS_INFO("dynamic_reconfigure: method %s, thresholds, sea state and limits applied", methodName(next.method).c_str());
}

// The private parameters follow dynamic_reconfigure, so ~reload and a master restart keep it.
void NodeReconfigure::writeBackParameters(const NodeOptions& o) {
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

}  // namespace ros_interface
}  // namespace drift_seakeeping
