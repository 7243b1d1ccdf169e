// The core's counterpart of the node under test, for the rostests that compare the node with the
// core: the hull file's model options with the node's strip_count and threads parameters.
#pragma once

#include <string>

#include <ros/ros.h>

#include "drift_seakeeping/seakeeping_options.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping_test {

/// The model options of `hull` (a hull file) with the strips and threads the node `node` (its
/// name, "/drift_seakeeping_node") was given as parameters.
inline drift_seakeeping::core::SeakeepingOptions nodeModelOptions(const std::string& node, const std::string& hull) {
  drift_seakeeping::core::SeakeepingOptions options = drift_seakeeping::core::loadModelOptions(hull);
  int strips = options.strip_count, threads = options.threads;
  ros::param::get(node + "/strip_count", strips);
  ros::param::get(node + "/threads", threads);
  options.strip_count = strips;
  options.threads = threads;
  return options;
}

}  // namespace drift_seakeeping_test
