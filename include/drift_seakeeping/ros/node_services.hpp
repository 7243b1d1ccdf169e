// The model services of drift_seakeeping_node (seakeeping_node.hpp): ~compute_coefficients and
// ~compute_motions on the service model, advertised on the node's service queue so that a long
// call never delays the inputs or a prediction. Each request meets the size and cost limits
// first; the computation's time goes into the NodeState's ComputationClock; errors answer
// success = false with the reason.
#pragma once

#include <ros/ros.h>

#include <drift_seakeeping/ComputeCoefficients.h>
#include <drift_seakeeping/ComputeMotions.h>

#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/shared_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class NodeServices {
 public:
  /// Advertises the services on `service_node` (the private namespace on the service queue).
  /// `state` and `service_model` outlive this object.
  NodeServices(ros::NodeHandle& service_node, NodeState& state, SharedModel& service_model);
  NodeServices(const NodeServices&) = delete;
  NodeServices& operator=(const NodeServices&) = delete;

 private:
  // always return true; errors are success = false with a message
  bool onComputeCoefficients(::drift_seakeeping::ComputeCoefficients::Request& request,
                             ::drift_seakeeping::ComputeCoefficients::Response& response);
  bool onComputeMotions(::drift_seakeeping::ComputeMotions::Request& request,
                        ::drift_seakeeping::ComputeMotions::Response& response);
  /// Runs one service computation with its budget bookkeeping.
  template <class Compute>
  void timedServiceCall(Compute compute);
  /// The request's size and cost limits, then `compute(model, method, condition, omegas)` on the
  /// service model, answered into `response`.
  template <class Request, class Response, class Compute>
  void serveModelRequest(const char* service, const Request& request, Response& response, Compute compute);

  NodeState& state_;
  SharedModel& service_model_;  // services and operability polars: never the predictions' lock
  ros::ServiceServer coefficients_service_, motions_service_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
