// Cooperative cancellation of long core computations (section solves, frequency loops).
//
// A caller that may need to stop a computation (the ROS node on shutdown, a superseded topic
// prediction) owns a CancellationToken and passes its address to SeakeepingModel::motions() /
// coefficients(). The core polls it between section solves and between frequencies and throws
// ComputationCancelled; nothing is left half-updated (the section database only stores complete
// lattice nodes). A null token means "never cancelled".
#pragma once

#include <atomic>
#include <stdexcept>

namespace drift_seakeeping::core {

class CancellationToken {
 public:
  /// Requests cancellation; safe from any thread (e.g. a signal-driven shutdown hook).
  void cancel() noexcept { cancelled_.store(true, std::memory_order_relaxed); }
  /// Clears a request so that the token can be reused for the next computation.
  void reset() noexcept { cancelled_.store(false, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

/// Thrown by the core when its token was cancelled; callers treat it as "no result", not as an
/// input error.
struct ComputationCancelled : std::runtime_error {
  ComputationCancelled() : std::runtime_error("computation cancelled") {}
};

/// Throws ComputationCancelled when `token` is non-null and cancelled.
inline void throwIfCancelled(const CancellationToken* token) {
  if (token && token->cancelled()) throw ComputationCancelled();
}

}  // namespace drift_seakeeping::core
