// The model services of drift_seakeeping_node (see node_services.hpp).
#include "drift_seakeeping/ros/node_services.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/ros/conversions.hpp"

namespace drift_seakeeping {
namespace ros_interface {
using namespace drift_seakeeping::core;
namespace {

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

}  // namespace

NodeServices::NodeServices(ros::NodeHandle& service_node, NodeState& state, SharedModel& service_model)
    : state_(state), service_model_(service_model) {
  coefficients_service_ =
      service_node.advertiseService("compute_coefficients", &NodeServices::onComputeCoefficients, this);
  motions_service_ = service_node.advertiseService("compute_motions", &NodeServices::onComputeMotions, this);
}

template <class Compute>
void NodeServices::timedServiceCall(Compute compute) {
  int id = 0;
  const double start = state_.monotonicNow();
  {
    std::lock_guard<std::mutex> lock(state_.mutex);
    id = state_.next_service_id++;
    state_.clock.serviceStarted(id, start);
  }
  try {
    compute();
  } catch (...) {
    std::lock_guard<std::mutex> lock(state_.mutex);
    state_.clock.serviceFinished(id, state_.monotonicNow() - start);
    throw;
  }
  std::lock_guard<std::mutex> lock(state_.mutex);
  state_.clock.serviceFinished(id, state_.monotonicNow() - start);
}

template <class Request, class Response, class Compute>
void NodeServices::serveModelRequest(const char* service, const Request& request, Response& response,
                                       Compute compute) {
  const auto s = state_.settings();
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

bool NodeServices::onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                                           ::drift_seakeeping::ComputeCoefficients::Response& response) {
  serveModelRequest("compute_coefficients", request, response,
                    [&](SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                        const std::vector<double>& omegas) {
                      toMessage(model.coefficients(method, condition, omegas, &state_.cancel), response);
                    });
  return true;
}

bool NodeServices::onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                                      ::drift_seakeeping::ComputeMotions::Response& response) {
  serveModelRequest("compute_motions", request, response,
                    [&](SeakeepingModel& model, StripMethod method, const ShipCondition& condition,
                        const std::vector<double>& omegas) {
                      toMessage(model.motions(method, condition, omegas, &state_.cancel), response);
                    });
  return true;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
