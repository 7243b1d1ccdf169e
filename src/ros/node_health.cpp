// Health checks of drift_seakeeping_node (see node_health.hpp).
#include "drift_seakeeping/ros/node_health.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace drift_seakeeping {
namespace ros_interface {
namespace {

std::string seconds(double value) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << value << " s";
  return out.str();
}

}  // namespace

void ComputationClock::inputPending(double now) {
  if (pending_since_ < 0.0) pending_since_ = now;
}

void ComputationClock::predictionStarted(double now) {
  computing_since_ = pending_since_ < 0.0 ? now : pending_since_;
  pending_since_ = -1.0;
  prediction_start_ = now;
}

void ComputationClock::predictionFinished(double duration) {
  computing_since_ = -1.0;
  prediction_start_ = -1.0;
  last_prediction_duration_ = duration;
}

void ComputationClock::serviceStarted(int id, double now) { services_[id] = now; }

void ComputationClock::serviceFinished(int id, double duration) {
  services_.erase(id);
  last_service_duration_ = duration;
}

HealthVerdict ComputationClock::predictionAge(double now, double max_age) const {
  double since = computing_since_;
  if (since < 0.0 || (pending_since_ >= 0.0 && pending_since_ < since)) since = pending_since_;
  if (since < 0.0 || now - since <= max_age) return {};
  return {true, "prediction overdue: an input change has waited " + seconds(now - since) +
                    " for its prediction (~max_prediction_age " + seconds(max_age) + ")"};
}

HealthVerdict ComputationClock::budget(double now, double budget) const {
  if (prediction_start_ >= 0.0 && now - prediction_start_ > budget)
    return {true, "a prediction has been running for " + seconds(now - prediction_start_) +
                      " (~computation_budget " + seconds(budget) + ")"};
  for (const auto& service : services_)
    if (now - service.second > budget)
      return {true, "a service computation has been running for " + seconds(now - service.second) +
                        " (~computation_budget " + seconds(budget) + ")"};
  if (last_prediction_duration_ > budget)
    return {true, "the last prediction took " + seconds(last_prediction_duration_) + " (~computation_budget " +
                      seconds(budget) + ")"};
  if (last_service_duration_ > budget)
    return {true, "the last service computation took " + seconds(last_service_duration_) +
                      " (~computation_budget " + seconds(budget) + ")"};
  return {};
}

HealthVerdict hullVerdict(const std::vector<std::string>& hull_warnings) {
  if (hull_warnings.empty()) return {};
  return {true, "model valid with " + std::to_string(hull_warnings.size()) + " hull warning" +
                    (hull_warnings.size() == 1 ? "" : "s") + ": " + hull_warnings.front()};
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
