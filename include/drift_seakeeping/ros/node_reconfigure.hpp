// The dynamic_reconfigure server of drift_seakeeping_node (cfg/Seakeeping.cfg, seakeeping_node.hpp):
// ~set_parameters checks a change as the parameters are at start-up, hands the new runtime
// settings to the node and writes them back to the private parameters, so that ~reload and a
// master restart keep them. A refused change leaves the settings as they are.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include <boost/thread/recursive_mutex.hpp>
#include <dynamic_reconfigure/server.h>
#include <ros/ros.h>

#include <drift_seakeeping/SeakeepingConfig.h>

#include "drift_seakeeping/ros/node_state.hpp"
#include "drift_seakeeping/ros/parameters.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class NodeReconfigure {
 public:
  /// Applies validated runtime settings (SeakeepingNode::applySettings).
  using Apply = std::function<void(const NodeOptions& next)>;
  /// Serves on `pnh` with the present settings of `state` (which outlives this object).
  NodeReconfigure(const ros::NodeHandle& pnh, NodeState& state, Apply apply);
  NodeReconfigure(const NodeReconfigure&) = delete;
  NodeReconfigure& operator=(const NodeReconfigure&) = delete;
  /// Publishes the values of `applied` (after ~reload).
  void update(const NodeOptions& applied);

 private:
  void onReconfigure(::drift_seakeeping::SeakeepingConfig& config, uint32_t level);
  void writeBackParameters(const NodeOptions& applied);

  NodeState& state_;
  ros::NodeHandle pnh_;
  Apply apply_;
  boost::recursive_mutex mutex_;  // of the server
  std::unique_ptr<dynamic_reconfigure::Server<::drift_seakeeping::SeakeepingConfig>> server_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
