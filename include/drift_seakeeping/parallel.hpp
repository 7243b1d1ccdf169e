// Minimal parallel loop over independent work items (section solves), std::thread based.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace drift_seakeeping::core {

/// Runs work(i) for i in [0, count) on up to `threads` threads (items are taken dynamically, so
/// uneven item costs balance out). The first exception thrown by an item is rethrown; after it no
/// further items are started (a cancelled computation, cancellation.hpp, then ends after the items
/// already running instead of throwing once per remaining item).
inline void parallelFor(int count, int threads, const std::function<void(int)>& work) {
  threads = std::max(1, std::min(threads, count));
  if (threads == 1) {
    for (int i = 0; i < count; ++i) work(i);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto run = [&] {
    for (int i = next++; i < count && !failed.load(); i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace drift_seakeeping::core
