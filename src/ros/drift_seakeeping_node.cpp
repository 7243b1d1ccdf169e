// drift_seakeeping_node: reads and validates the private parameters, then runs SeakeepingNode
// (docs/reference/ROS_INTERFACE.md). Exits with status 1 and one ROS_FATAL naming the parameter when the
// configuration is invalid.
//
// SIGINT/SIGTERM (Ctrl-C, roslaunch) first cancel the running computations, then request the
// ROS shutdown: roscpp's shutdown waits for service callbacks in progress, so a long computation
// must end before it can finish. `rosnode kill` (no signal) cancels them when the shutdown starts. A restarted master is handled by MasterWatchdog.
#include <atomic>
#include <csignal>

#include <ros/ros.h>

#include "drift_seakeeping/ros/logger_services.hpp"
#include "drift_seakeeping/ros/master_watchdog.hpp"
#include "drift_seakeeping/ros/parameters.hpp"
#include "drift_seakeeping/ros/seakeeping_node.hpp"

namespace {

// set while the node runs; cancelComputations() is one lock-free atomic store, safe in a handler
std::atomic<drift_seakeeping::ros_interface::SeakeepingNode*> g_node{nullptr};

void onShutdownSignal(int) {
  if (auto* node = g_node.load()) node->cancelComputations();
  ros::requestShutdown();                    // a flag, as roscpp's own SIGINT handler does
}

// Returns once the ROS shutdown has begun. `rosnode kill` calls the node's shutdown XML-RPC,
// which sends no signal: roscpp's ros::shutdown() then waits for the service callbacks in
// progress before ros::ok() turns false, so the computations must be cancelled as soon as it
// starts (ros::isShuttingDown()), not when ros::waitForShutdown() returns.
void waitForShutdownStart() {
  while (ros::ok() && !ros::isShuttingDown()) ros::WallDuration(0.02).sleep();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace drift_seakeeping::ros_interface;
  ros::init(argc, argv, "drift_seakeeping_node", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onShutdownSignal);
  std::signal(SIGTERM, onShutdownSignal);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  NodeOptions options;
  try {
    options = loadNodeOptions(pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("invalid parameter %s (private namespace %s); the node exits", e.what(), pnh.getNamespace().c_str());
    return 1;
  }
  const double master_check_period = options.master_check_period;
  try {
    LoggerListService loggers(pnh);  // instead of roscpp's ~get_loggers (logger_services.hpp)
    SeakeepingNode node(nh, pnh, std::move(options));
    g_node = &node;
    const std::string name = ros::this_node::getName();
    MasterWatchdog watchdog(pnh.getNamespace(),
                            {pnh.resolveName("compute_coefficients"), pnh.resolveName("compute_motions"),
                             pnh.resolveName("reload"), pnh.resolveName("set_parameters"), name + "/get_loggers",
                             name + "/set_logger_level"},
                            master_check_period);
    ros::AsyncSpinner spinner(2);  // inputs, tf and diagnostics timers; services have their own
    spinner.start();
    waitForShutdownStart();
    node.cancelComputations();  // also after `rosnode kill` (no signal)
    ros::waitForShutdown();
    g_node = nullptr;
  } catch (const std::exception& e) {
    g_node = nullptr;
    ROS_FATAL("cannot build the seakeeping model from ~hull, ~mass, ~water: %s; the node exits", e.what());
    return 1;
  }
  return 0;
}
