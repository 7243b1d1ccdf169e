// Benchmark of the uncertainty band (motion_spread.hpp) against the single default result on the
// S-175: 40 wave frequencies, 8 m/s, heading 150 deg, in the same run so that the ratios hold on a
// noisy machine. First use (every database filled: the ASM cuts, the ordinary strips and, for the
// band, the drift correction's cross-flow strips), a new drift angle (new cuts), and warm (only
// the heading changed).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "benchmark.hpp"
#include "drift_seakeeping/motion_spread.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

struct Timings {
  double first_use = 0.0, cold = 0.0, warm = 0.0;  // [ms]
};

// `call` on a fresh model: first use at 2 deg, the median of 5 new drift angles, the median of 21
// heading changes.
Timings timed(const HullDescription& hull, const SeakeepingOptions& options,
              const std::function<void(SeakeepingModel&, const ShipCondition&)>& call) {
  SeakeepingModel model(hull, options);
  ShipCondition c;
  c.speed = 8.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  c.drift_angle = 2.0 * kPi / 180.0;
  Timings t;
  t.first_use = 1e3 * secondsOf([&] { call(model, c); });
  std::vector<double> cold, warm;
  for (int i = 0; i < 5; ++i) {
    c.drift_angle = (3.0 + i) * kPi / 180.0;
    cold.push_back(1e3 * secondsOf([&] { call(model, c); }));
  }
  for (int i = 0; i < 21; ++i) {
    c.wave_heading = (150.0 + 0.5 * (i % 3)) * kPi / 180.0;
    warm.push_back(1e3 * secondsOf([&] { call(model, c); }));
  }
  t.cold = median(cold);
  t.warm = median(warm);
  return t;
}

void benchSpread() {
  const HullDescription hull = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const SeakeepingOptions options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const std::vector<double> omegas = fortyFrequencies();
  const Timings single = timed(hull, options, [&](SeakeepingModel& m, const ShipCondition& c) {
    m.motions(StripMethod::kAlternativeStrip, c, omegas);
  });
  const Timings band = timed(hull, options, [&](SeakeepingModel& m, const ShipCondition& c) {
    motionSpread(m, m.motions(StripMethod::kAlternativeStrip, c, omegas));
  });
  std::printf("S-175, 40 frequencies 0.2-1.45 rad/s, U = 8 m/s, mu = 150 deg, asm (consistent), %d threads\n",
              options.threads);
  std::printf("%-22s %13s %10s %14s\n", "", "first use ms", "cold ms", "warm ms (med)");
  std::printf("%-22s %13.1f %10.1f %14.2f\n", "motions", single.first_use, single.cold, single.warm);
  std::printf("%-22s %13.1f %10.1f %14.2f\n", "motions + band", band.first_use, band.cold, band.warm);
  std::printf("%-22s %13.2f %10.2f %14.2f\n", "ratio", band.first_use / single.first_use, band.cold / single.cold,
              band.warm / single.warm);
}

const BenchmarkRegistration kRegistration("spread", benchSpread);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
