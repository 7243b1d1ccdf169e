// The shared state of drift_seakeeping_node's parts (see node_state.hpp).
#include "drift_seakeeping/ros/node_state.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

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

}  // namespace

const char* publishedBeforeFailure(bool early_raos_published) {
  return early_raos_published ? "only the early RAOs were published, without significant amplitudes"
                              : "nothing published";
}

InputThresholds thresholdsOf(const NodeOptions& o) {
  return {o.drift_angle_threshold, o.heading_threshold, o.speed_threshold};
}

NodeState::NodeState(const NodeOptions& options)
    : tracker(initialInputs(options), thresholdsOf(options)),
      settings_ptr(std::make_shared<const NodeOptions>(options)) {
  clock.inputPending(monotonicNow());  // the start-up prediction
}

std::shared_ptr<const NodeOptions> NodeState::settings() {
  std::lock_guard<std::mutex> lock(mutex);
  return settings_ptr;
}

double NodeState::monotonicNow() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void NodeState::notifyIfPending() {
  if (!tracker.hasPending()) return;
  clock.inputPending(monotonicNow());
  wake.notify_one();
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
