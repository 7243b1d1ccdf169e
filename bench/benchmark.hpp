// Benchmark registry of drift_seakeeping_bench: each bench_*.cpp registers its benchmarks with a
// static BenchmarkRegistration; the executable runs all of them (or those named on the command
// line) and prints the figures. Timings are printed, never asserted.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace drift_seakeeping {
namespace bench {

using BenchmarkFunction = std::function<void()>;

std::map<std::string, BenchmarkFunction>& benchmarkRegistry();

struct BenchmarkRegistration {
  BenchmarkRegistration(const std::string& name, BenchmarkFunction run) { benchmarkRegistry()[name] = std::move(run); }
};

/// Wall-clock time [s] of one run of fn.
inline double secondsOf(const std::function<void()>& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Median of a set of timings.
inline double median(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

/// The S-175 benches' 40 wave frequencies, 0.2-1.45 rad/s [rad/s]: at U = 8 m/s and heading
/// 150 deg (+-7 deg of drift) the highest meets the ship at omega_e = 3.0 rad/s, inside the
/// 3.09 rad/s the 24-panel sections resolve (request_limits.hpp).
inline std::vector<double> fortyFrequencies() {
  std::vector<double> omegas;
  for (int i = 0; i < 40; ++i) omegas.push_back(0.2 + 1.25 * i / 39.0);
  return omegas;
}

/// Median wall-clock time [s] of `repeats` runs of fn (after one warm-up run).
inline double medianSeconds(const std::function<void()>& fn, int repeats) {
  fn();
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) times.push_back(secondsOf(fn));
  return median(times);
}

}  // namespace bench
}  // namespace drift_seakeeping
