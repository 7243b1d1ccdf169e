// The /diagnostics of drift_seakeeping_node (see node_diagnostics.hpp).
#include "drift_seakeeping/ros/node_diagnostics.hpp"

#include <string>
#include <vector>

#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

std::string age(const ros::Time& now, const ros::Time& then) {
  return then.isZero() ? "never" : std::to_string((now - then).toSec());
}

}  // namespace

NodeDiagnostics::NodeDiagnostics(const ros::NodeHandle& nh, const ros::NodeHandle& pnh, NodeState& state,
                                 SharedModel& model, const NodeOptions& options, NodeInputs& inputs,
                                 OperabilityPublisher* operability, SeaStateEstimationInput* estimation)
    : state_(state), model_(model), updater_(nh, pnh) {
  updater_.setHardwareID("none");
  updater_.add("model", this, &NodeDiagnostics::diagnoseModel);
  updater_.add("predictions", this, &NodeDiagnostics::diagnosePredictions);
  updater_.add("computations", this, &NodeDiagnostics::diagnoseComputations);
  if (options.navigation_input != NavigationInput::kTopics)
    updater_.add("navigation", &inputs, &NodeInputs::diagnoseNavigation);
  if (operability) updater_.add("operability", operability, &OperabilityPublisher::diagnose);
  if (estimation) updater_.add("sea_state_estimation", estimation, &SeaStateEstimationInput::diagnose);
  // The timer sets the period: update() would skip ticks that come a little early against the
  // updater's own schedule.
  ros::NodeHandle timer_node(nh);
  timer_ = timer_node.createTimer(ros::Duration(options.diagnostic_period),
                                  [this](const ros::TimerEvent&) { updater_.force_update(); });
}

void NodeDiagnostics::diagnoseModel(diagnostic_updater::DiagnosticStatusWrapper& status) {
  const auto s = state_.settings();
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

void NodeDiagnostics::diagnosePredictions(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(state_.mutex);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  const HealthVerdict overdue = state_.clock.predictionAge(state_.monotonicNow(), state_.settings_ptr->max_prediction_age);
  if (overdue.warn) {
    status.summary(Level::WARN, overdue.message);
  } else if (!state_.status.last.ok) {
    status.summary(Level::WARN, std::string("last prediction failed (") +
                                    publishedBeforeFailure(state_.status.last.early_raos_published) +
                                    "): " + state_.status.last.error);
  } else if (!state_.status.last_tf_error.empty()) {
    status.summary(Level::WARN, "no heading from tf: " + state_.status.last_tf_error);
  } else {
    status.summary(Level::OK, "last prediction published");
  }
  const ros::Time now = ros::Time::now();
  status.add("predictions", state_.status.predictions);
  status.add("failed predictions", state_.status.failures);
  status.add("rejected inputs", state_.status.rejected_inputs);
  status.add("last rejected input", state_.status.last_rejection);
  status.add("last trigger", state_.status.last.trigger);
  status.add("last solve time [ms]", 1000.0 * state_.status.last.solve_time);
  status.add("last RAO time [ms]", 1000.0 * state_.status.last.rao_time);
  status.add("drift_angle input age [s]", age(now, state_.status.drift_angle));
  status.add("heading input age [s]", age(now, state_.status.heading));
  status.add("speed input age [s]", age(now, state_.status.speed));
  status.add("sea_state input age [s]", age(now, state_.status.sea_state));
  status.add("tf failures", state_.status.tf_failures);
}

void NodeDiagnostics::diagnoseComputations(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(state_.mutex);
  using Level = diagnostic_updater::DiagnosticStatusWrapper;
  const HealthVerdict slow = state_.clock.budget(state_.monotonicNow(), state_.settings_ptr->computation_budget);
  if (slow.warn) {
    status.summary(Level::WARN, slow.message);
  } else {
    status.summary(Level::OK, "computations within budget");
  }
  status.add("running service computations", state_.clock.runningServices());
  status.add("last prediction time [ms]", 1000.0 * state_.clock.lastPredictionDuration());
  status.add("last service time [ms]", 1000.0 * state_.clock.lastServiceDuration());
  status.add("computation budget [s]", state_.settings_ptr->computation_budget);
  status.add("max prediction age [s]", state_.settings_ptr->max_prediction_age);
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
