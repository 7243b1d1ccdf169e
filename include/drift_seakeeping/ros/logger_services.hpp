// ~get_loggers of drift_seakeeping_node without rosconsole's get_loggers.
//
// On Debian bookworm (rosconsole 1.14.3 with log4cxx 1.0.0), roscpp's own ~get_loggers service
// (rosconsole's ros::console::get_loggers, which rqt_logger_level calls) breaks the logging
// system: later log lines are lost and the process dies with SIGSEGV at shutdown (topic_tools
// relay does the same). The node replaces that one service with this one, which lists the loggers
// through log4cxx::LogManager::getCurrentLoggers() and their effective levels, in the same
// roscpp/GetLoggers format. ~set_logger_level is roscpp's own and unaffected.
#pragma once

#include <ros/ros.h>
#include <roscpp/GetLoggers.h>

namespace drift_seakeeping {
namespace ros_interface {

class LoggerListService {
 public:
  /// Withdraws roscpp's `<node>/get_loggers` and advertises this one under the same name on
  /// `private_node` (the node's private namespace), served by its callback queue.
  explicit LoggerListService(ros::NodeHandle& private_node);

 private:
  bool onGetLoggers(roscpp::GetLoggers::Request& request, roscpp::GetLoggers::Response& response);

  ros::ServiceServer server_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
