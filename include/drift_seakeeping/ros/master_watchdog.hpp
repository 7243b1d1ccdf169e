// Recovery of drift_seakeeping_node from a ROS master restart (docs/reference/ROS_INTERFACE.md, failures).
//
// roscpp registers publishers, subscribers and services with the master once; a restarted master
// knows none of them, and the parameter server starts empty. The watchdog asks the master for its
// pid every `period` seconds. While the master answers with the same pid it keeps a copy of the
// node's private parameters. When the master is gone it logs one ROS_ERROR; when a master answers
// again (or the pid changed: restarted between two checks) it writes the private parameters back
// and registers every publication, subscription and listed service of this process again (the
// same calls roscpp makes at advertise/subscribe time; existing peer connections are kept), then
// logs a ROS_WARN saying what it re-registered.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <xmlrpcpp/XmlRpcValue.h>

namespace drift_seakeeping {
namespace ros_interface {

class MasterWatchdog {
 public:
  /// `parameter_namespace`: the private namespace to restore; `services`: resolved names of the
  /// services to re-register (names this process does not serve are skipped); `period` [s] > 0.
  MasterWatchdog(std::string parameter_namespace, std::vector<std::string> services, double period);
  ~MasterWatchdog();
  MasterWatchdog(const MasterWatchdog&) = delete;
  MasterWatchdog& operator=(const MasterWatchdog&) = delete;

 private:
  void loop();
  void check();
  void recover();

  const std::string namespace_;
  const std::vector<std::string> services_;
  const double period_;
  XmlRpc::XmlRpcValue parameters_;  // worker thread only
  bool have_parameters_ = false;    // worker thread only
  int master_pid_ = -1;             // worker thread only; -1 = master lost or not seen yet
  bool lost_ = false;               // worker thread only

  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
