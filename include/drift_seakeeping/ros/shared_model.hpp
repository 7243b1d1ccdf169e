// The node's SeakeepingModel, replaceable at runtime (~reload) while computations run.
//
// get() hands out a shared pointer: a computation keeps the model it started with alive while
// replace() swaps in a new one for the next call. The model itself serialises its computations
// (seakeeping_model.hpp), so one SharedModel may serve several threads.
//
// A model with the ASM drift lattice (options.drift_lattice.enabled, docs/theory/DRIFT_METHODS.md) is
// filled on a background thread from its creation (SeakeepingModel::fillDriftLattice). replace()
// cancels the old model's fill at once; the fill thread is joined when the last user of that model
// lets it go (at the latest in replace() or in the destructor, when no computation holds it).
// The fill runs at a lower scheduling priority (kBackgroundNiceIncrement, its worker threads inherit
// it), so that predictions and service calls, which need the same cores, come first.
//
// priority() is the rule between the model's callers: the node's motion predictions hold a claim
// on it and its background operability polar yields to them between cells (prediction_priority.hpp).
#pragma once

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "drift_seakeeping/cancellation.hpp"
#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/ros/prediction_priority.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

/// Nice increment of the background threads, the drift-lattice fill and the operability polar
/// (and the workers they start): CFS gives a nice-10 thread about a tenth of a nice-0 thread's
/// share of a busy core, so the predictions keep the CPU they need.
constexpr int kBackgroundNiceIncrement = 10;

/// Raises the calling thread's nice value by kBackgroundNiceIncrement. Linux: the nice value is
/// per thread (setpriority on the thread id), inherited by the threads this one creates; failing
/// to lower it only costs latency, so it is not an error.
inline void lowerThisThreadsPriority() {
  const id_t thread = static_cast<id_t>(::syscall(SYS_gettid));
  errno = 0;
  const int current = ::getpriority(PRIO_PROCESS, thread);
  if (errno == 0) ::setpriority(PRIO_PROCESS, thread, current + kBackgroundNiceIncrement);
}

class SharedModel {
 public:
  /// Builds the model; throws std::exception when the hull cannot be meshed.
  SharedModel(const core::HullDescription& description, const core::SeakeepingOptions& options)
      : current_(std::make_shared<Running>(description, options)) {}
  SharedModel(const SharedModel&) = delete;
  SharedModel& operator=(const SharedModel&) = delete;
  ~SharedModel() {
    if (current_) current_->stop_fill.cancel();  // joined by ~Running when the last user is done
  }

  std::shared_ptr<core::SeakeepingModel> get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::shared_ptr<core::SeakeepingModel>(current_, &current_->model);  // keeps the fill alive too
  }
  /// Predictions before background work on this model (prediction_priority.hpp); it outlives
  /// replace(), which swaps the model only.
  PredictionPriority& priority() { return priority_; }
  /// Builds a model of `description` and, when that succeeds, uses it from the next get() on;
  /// throws std::exception (and keeps the current model) when the hull cannot be meshed.
  void replace(const core::HullDescription& description, const core::SeakeepingOptions& options) {
    auto next = std::make_shared<Running>(description, options);  // throws before anything changes
    std::shared_ptr<Running> previous;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      previous = std::move(current_);
      current_ = std::move(next);
    }
    previous->stop_fill.cancel();
  }

 private:
  // A model and its drift-lattice fill thread, cancelled and joined with it.
  struct Running {
    core::SeakeepingModel model;
    core::CancellationToken stop_fill;
    std::thread fill;
    Running(const core::HullDescription& description, const core::SeakeepingOptions& options)
        : model(description, options) {
      if (model.driftLattice())
        fill = std::thread([this] {
          lowerThisThreadsPriority();
          try {
            model.fillDriftLattice(&stop_fill);
          } catch (const std::exception&) {  // cancelled, or a node that cannot be cut: exact cuts there
          }
        });
    }
    Running(const Running&) = delete;
    Running& operator=(const Running&) = delete;
    ~Running() {
      stop_fill.cancel();
      if (fill.joinable()) fill.join();
    }
  };

  mutable std::mutex mutex_;  // current_ (the pointer, not the model)
  std::shared_ptr<Running> current_;
  PredictionPriority priority_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
