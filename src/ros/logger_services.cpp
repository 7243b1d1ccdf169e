// ~get_loggers without rosconsole's get_loggers (see logger_services.hpp).
#include "drift_seakeeping/ros/logger_services.hpp"

#include <log4cxx/helpers/transcoder.h>
#include <log4cxx/logger.h>
#include <log4cxx/logmanager.h>
#include <ros/service_manager.h>

namespace drift_seakeeping {
namespace ros_interface {
namespace {

// The rosconsole name of a log4cxx level ("debug" ... "fatal"), as roscpp's get_loggers gives it.
std::string levelName(const log4cxx::LevelPtr& level) {
  const int value = level ? level->toInt() : log4cxx::Level::INFO_INT;
  if (value <= log4cxx::Level::DEBUG_INT) return "debug";
  if (value <= log4cxx::Level::INFO_INT) return "info";
  if (value <= log4cxx::Level::WARN_INT) return "warn";
  if (value <= log4cxx::Level::ERROR_INT) return "error";
  return "fatal";
}

}  // namespace

LoggerListService::LoggerListService(ros::NodeHandle& private_node) {
  ros::ServiceManager::instance()->unadvertiseService(private_node.resolveName("get_loggers"));
  server_ = private_node.advertiseService("get_loggers", &LoggerListService::onGetLoggers, this);
}

bool LoggerListService::onGetLoggers(roscpp::GetLoggers::Request&, roscpp::GetLoggers::Response& response) {
  for (const log4cxx::LoggerPtr& logger : log4cxx::LogManager::getCurrentLoggers()) {
    roscpp::Logger entry;
    std::string name;
    log4cxx::helpers::Transcoder::encode(logger->getName(), name);
    entry.name = name;
    entry.level = levelName(logger->getEffectiveLevel());
    response.loggers.push_back(entry);
  }
  return true;
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
