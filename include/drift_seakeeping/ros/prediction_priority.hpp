// Lets the node's urgent model calls go before its operability polars
// (docs/reference/ROS_INTERFACE.md, "Latency"): each SharedModel has one; the motion predictions
// claim the topic model's, the service calls the services' model's.
//
// A model serialises its calls with a std::mutex, which is not fair: a polar takes it again for
// each of its model calls straight after the last, so a caller waiting for it could be kept out
// for many of them. An urgent caller holds a Claim for its whole computation; a polar calls
// yieldToPredictions() before each model call, which waits while a claim is held. A service call
// then waits for the polar's present model call at most, and a prediction (whose model the polar
// does not use) has the cores to itself. The polar's results do not depend on when its calls run.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>

#include "drift_seakeeping/cancellation.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class PredictionPriority {
 public:
  /// Held by a prediction for its whole computation (RAII); claims may overlap.
  class Claim {
   public:
    explicit Claim(PredictionPriority& priority) : priority_(&priority) { priority_->acquire(); }
    ~Claim() {
      if (priority_) priority_->release();
    }
    Claim(Claim&& other) noexcept : priority_(other.priority_) { other.priority_ = nullptr; }
    Claim(const Claim&) = delete;
    Claim& operator=(const Claim&) = delete;
    Claim& operator=(Claim&&) = delete;

   private:
    PredictionPriority* priority_;
  };

  Claim claim() { return Claim(*this); }

  bool predictionPending() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return claims_ > 0;
  }

  /// For background work between its steps: returns at once when no prediction holds a claim,
  /// else when the last claim is released or `cancel` is cancelled. The token is polled every
  /// kCancelPoll because a cancellation (a signal handler's atomic store) cannot notify.
  void yieldToPredictions(const core::CancellationToken* cancel = nullptr) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (claims_ == 0) return;
    ++yields_;
    while (claims_ > 0 && !(cancel && cancel->cancelled())) released_.wait_for(lock, kCancelPoll);
  }

  /// How many yieldToPredictions() calls found a claim and waited (the diagnostics' count).
  std::size_t yields() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return yields_;
  }

 private:
  static constexpr std::chrono::milliseconds kCancelPoll{10};

  void acquire() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++claims_;
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --claims_;
    }
    released_.notify_all();
  }

  mutable std::mutex mutex_;
  std::condition_variable released_;
  std::size_t claims_ = 0;
  std::size_t yields_ = 0;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
