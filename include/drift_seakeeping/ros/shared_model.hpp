// The node's SeakeepingModel, replaceable at runtime (~reload) while computations run.
//
// get() hands out a shared pointer: a computation keeps the model it started with alive while
// replace() swaps in a new one for the next call. The model itself serialises its computations
// (seakeeping_model.hpp), so one SharedModel may serve several threads.
#pragma once

#include <memory>
#include <mutex>

#include "drift_seakeeping/hull_description.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"

namespace drift_seakeeping {
namespace ros_interface {

class SharedModel {
 public:
  /// Builds the model; throws std::exception when the hull cannot be meshed.
  SharedModel(const core::HullDescription& description, const core::SeakeepingOptions& options)
      : model_(std::make_shared<core::SeakeepingModel>(description, options)) {}
  SharedModel(const SharedModel&) = delete;
  SharedModel& operator=(const SharedModel&) = delete;

  std::shared_ptr<core::SeakeepingModel> get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return model_;
  }
  /// Builds a model of `description` and, when that succeeds, uses it from the next get() on;
  /// throws std::exception (and keeps the current model) when the hull cannot be meshed.
  void replace(const core::HullDescription& description, const core::SeakeepingOptions& options) {
    auto next = std::make_shared<core::SeakeepingModel>(description, options);  // throws before anything changes
    std::lock_guard<std::mutex> lock(mutex_);
    model_ = std::move(next);
  }

 private:
  mutable std::mutex mutex_;  // model_ (the pointer, not the model)
  std::shared_ptr<core::SeakeepingModel> model_;
};

}  // namespace ros_interface
}  // namespace drift_seakeeping
