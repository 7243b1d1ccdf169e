// Test helpers of the node rostests: Inbox collects the messages of one topic and waits
// (condition variable, no polling) for one that satisfies a predicate (needs a spinner serving the
// global callback queue); waits for a subscriber and for the node's services; the main() of a
// node rostest (runNodeTests).
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

namespace drift_seakeeping_test {

template <class Msg>
class Inbox {
 public:
  Inbox(ros::NodeHandle& nh, const std::string& topic) {
    subscriber_ = nh.subscribe(topic, 1000, &Inbox::receive, this);
  }

  /// Number of messages so far (a mark for waitFor's `from`).
  size_t count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_.size();
  }

  std::vector<Msg> all() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
  }

  /// Waits up to timeout [s] for a message with index >= from that `accept`s; copies it to *found.
  bool waitFor(const std::function<bool(const Msg&)>& accept, double timeout, Msg* found = nullptr, size_t from = 0) {
    std::unique_lock<std::mutex> lock(mutex_);
    size_t next = from;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (true) {
      for (; next < messages_.size(); ++next)
        if (accept(messages_[next])) {
          if (found) *found = messages_[next];
          return true;
        }
      if (cv_.wait_until(lock, deadline) == std::cv_status::timeout && next == messages_.size()) return false;
    }
  }

 private:
  void receive(const typename Msg::ConstPtr& msg) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      messages_.push_back(*msg);
    }
    cv_.notify_all();
  }

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Msg> messages_;
  ros::Subscriber subscriber_;
};

/// Waits until `publisher` has at least one subscriber (up to timeout [s]).
inline bool waitForSubscriber(const ros::Publisher& publisher, double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (publisher.getNumSubscribers() == 0) {
    if (ros::WallTime::now() > deadline) return false;
    ros::WallDuration(0.01).sleep();
  }
  return true;
}

/// Waits until drift_seakeeping_node serves ~compute_motions (it builds its model first), up to
/// timeout [s].
inline bool waitForNodeServices(double timeout = 60.0) {
  return ros::service::waitForService("/drift_seakeeping_node/compute_motions", ros::Duration(timeout));
}

/// The main() of a node rostest: gtest and ROS initialised as node `name`, a spinner of two
/// threads serving the inboxes, the node's services and those of `more_nodes` (their
/// compute_motions) awaited, then every test; 1 when a node does not come up.
inline int runNodeTests(int argc, char** argv, const std::string& name, const std::vector<std::string>& more_nodes = {}) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  if (!waitForNodeServices()) return 1;
  for (const std::string& node : more_nodes)
    if (!ros::service::waitForService(node + "/compute_motions", ros::Duration(60.0))) return 1;
  return RUN_ALL_TESTS();
}

}  // namespace drift_seakeeping_test
