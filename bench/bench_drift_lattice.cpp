// Benchmark of the ASM drift-angle lattice (drift_lattice.hpp) on the S-175: a drift change on a
// filled lattice against a heading change on exact cuts (the exact path's warm case), 41
// frequencies, U = 8 m/s, mu = 150 deg, 40 changes each; medians of the wall times and the mean
// process CPU time (all threads). docs/validation/PERFORMANCE.md, "Drift changes at interpolation cost".
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "benchmark.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

double radians(double degrees) { return degrees * kPi / 180.0; }

struct Timed {
  double median_wall_ms, mean_cpu_ms;
};

// `change(i)` sets up the i-th request, `run()` computes it.
Timed timeChanges(int changes, const std::function<void(int)>& change, const std::function<void()>& run) {
  std::vector<double> wall;
  double cpu = 0.0;
  for (int i = 0; i < changes; ++i) {
    change(i);
    const std::clock_t c0 = std::clock();
    wall.push_back(1e3 * secondsOf(run));
    cpu += 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
  }
  return {median(wall), cpu / changes};
}

void benchDriftLattice() {
  const HullDescription hull = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const SeakeepingOptions exact_options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  SeakeepingOptions options = exact_options;
  options.drift_lattice.enabled = true;  // default step, 1 deg
  SeakeepingModel lattice(hull, options), exact(hull, exact_options);
  const double fill = secondsOf([&] { lattice.fillDriftLattice(); });
  std::vector<double> omegas;
  for (int i = 0; i <= 40; ++i) omegas.push_back(0.2 + 1.0 * i / 40.0);
  ShipCondition c;
  c.speed = 8.0;
  c.wave_heading = radians(150.0);
  constexpr int kChanges = 40;
  const Timed drift = timeChanges(
      kChanges, [&](int i) { c.drift_angle = radians(-10.0 + 20.0 * ((i * 7919) % 400) / 400.0 + 0.013); },
      [&] { lattice.motions(StripMethod::kAlternativeStrip, c, omegas); });
  c.drift_angle = radians(3.0);
  exact.motions(StripMethod::kAlternativeStrip, c, omegas);  // the exact cut set of this drift angle
  const Timed heading = timeChanges(
      kChanges, [&](int i) { c.wave_heading = radians(150.0 + 0.01 * i); },
      [&] { exact.motions(StripMethod::kAlternativeStrip, c, omegas); });
  std::printf("S-175 drift lattice (1 deg over |beta| <= 10 deg), 41 frequencies, U = 8 m/s, mu = 150 deg, %d threads\n",
              options.threads);
  std::printf("lattice fill %.2f s; drift change on the lattice: median %.2f ms wall, mean %.2f ms CPU;\n"
              "heading change on exact cuts: median %.2f ms wall, mean %.2f ms CPU\n",
              fill, drift.median_wall_ms, drift.mean_cpu_ms, heading.median_wall_ms, heading.mean_cpu_ms);
}

const BenchmarkRegistration kRegistration("drift_lattice", benchDriftLattice);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
