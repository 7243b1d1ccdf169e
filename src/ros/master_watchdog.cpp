// Recovery from a ROS master restart (see master_watchdog.hpp). Uses the master and slave XML-RPC
// APIs (wiki.ros.org/ROS/Master_API, /ROS/Slave_API): getPid, registerPublisher,
// registerSubscriber, registerService on the master; getPublications, getSubscriptions and
// publisherUpdate on this process's own slave server, so roscpp connects to the publishers the
// new master already knows.
#include "drift_seakeeping/ros/master_watchdog.hpp"

#include <chrono>

#include <ros/connection_manager.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/param.h>
#include <ros/ros.h>
#include <ros/service_manager.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace drift_seakeeping {
namespace ros_interface {
namespace {

// The master's pid, or -1 when it does not answer.
int masterPid() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false)) return -1;
  return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(payload) : -1;
}

// A call of this process's own slave API; returns the payload (Invalid on failure).
XmlRpc::XmlRpcValue callSelf(const std::string& method, XmlRpc::XmlRpcValue args) {
  std::string host;
  uint32_t port = 0;
  XmlRpc::XmlRpcValue result, payload;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port)) return payload;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  if (!client.execute(method.c_str(), args, result) || result.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      result.size() != 3 || static_cast<int>(result[0]) != 1)
    return payload;
  return result[2];
}

bool callMaster(const std::string& method, XmlRpc::XmlRpcValue args, XmlRpc::XmlRpcValue& payload) {
  XmlRpc::XmlRpcValue result;
  return ros::master::execute(method, args, result, payload, false);
}

// [[topic, type], ...] of getPublications / getSubscriptions.
XmlRpc::XmlRpcValue ownTopics(const std::string& method) {
  XmlRpc::XmlRpcValue args;
  args[0] = ros::this_node::getName();
  return callSelf(method, args);
}

XmlRpc::XmlRpcValue registration(const std::string& name, const std::string& second) {
  XmlRpc::XmlRpcValue args;
  args[0] = ros::this_node::getName();
  args[1] = name;
  args[2] = second;
  args[3] = ros::XMLRPCManager::instance()->getServerURI();
  return args;
}

int registerPublications() {
  XmlRpc::XmlRpcValue topics = ownTopics("getPublications");
  int count = 0;
  XmlRpc::XmlRpcValue payload;
  for (int i = 0; topics.getType() == XmlRpc::XmlRpcValue::TypeArray && i < topics.size(); ++i)
    count += callMaster("registerPublisher",
                        registration(static_cast<std::string>(topics[i][0]), static_cast<std::string>(topics[i][1])),
                        payload);
  return count;
}

int registerSubscriptions() {
  XmlRpc::XmlRpcValue topics = ownTopics("getSubscriptions");
  int count = 0;
  for (int i = 0; topics.getType() == XmlRpc::XmlRpcValue::TypeArray && i < topics.size(); ++i) {
    const std::string topic = topics[i][0];
    XmlRpc::XmlRpcValue publishers;
    if (!callMaster("registerSubscriber", registration(topic, static_cast<std::string>(topics[i][1])), publishers))
      continue;
    ++count;
    XmlRpc::XmlRpcValue update;
    update[0] = std::string("/master");
    update[1] = topic;
    update[2] = publishers;
    callSelf("publisherUpdate", update);  // connect to publishers the new master already knows
  }
  return count;
}

int registerServices(const std::vector<std::string>& services) {
  const std::string api = "rosrpc://" + ros::network::getHost() + ":" +
                          std::to_string(ros::ConnectionManager::instance()->getTCPPort());
  int count = 0;
  XmlRpc::XmlRpcValue payload;
  for (const std::string& service : services)
    if (ros::ServiceManager::instance()->lookupServicePublication(service))
      count += callMaster("registerService", registration(service, api), payload);
  return count;
}

}  // namespace

MasterWatchdog::MasterWatchdog(std::string parameter_namespace, std::vector<std::string> services, double period)
    : namespace_(std::move(parameter_namespace)), services_(std::move(services)), period_(period) {
  master_pid_ = masterPid();
  thread_ = std::thread(&MasterWatchdog::loop, this);
}

MasterWatchdog::~MasterWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void MasterWatchdog::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    check();
    lock.lock();
    wake_.wait_for(lock, std::chrono::duration<double>(period_), [this] { return stopping_; });
  }
}

void MasterWatchdog::check() {
  const int pid = masterPid();
  if (pid < 0) {
    if (!lost_)
      ROS_ERROR("lost the ROS master at %s: this node's topics and services cannot be found by new peers; it keeps "
                "running and re-registers when a master is back",
                ros::master::getURI().c_str());
    lost_ = true;
    return;
  }
  if (lost_ || pid != master_pid_) {
    master_pid_ = pid;
    lost_ = false;
    recover();
    return;
  }
  // Same master: keep the latest parameters (~reload and dynamic_reconfigure change them).
  XmlRpc::XmlRpcValue parameters;
  if (ros::param::get(namespace_, parameters)) {
    parameters_ = parameters;
    have_parameters_ = true;
  }
}

void MasterWatchdog::recover() {
  if (have_parameters_) ros::param::set(namespace_, parameters_);
  const int publications = registerPublications();
  const int subscriptions = registerSubscriptions();
  const int services = registerServices(services_);
  ROS_WARN("a ROS master is back at %s (pid %d): restored the parameters of %s and re-registered %d publications, "
           "%d subscriptions and %d services",
           ros::master::getURI().c_str(), master_pid_, namespace_.c_str(), publications, subscriptions, services);
}

}  // namespace ros_interface
}  // namespace drift_seakeeping
