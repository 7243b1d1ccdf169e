// Benchmarks of whole decks and of the persistent section cache on the S-175 (config/s175.yaml).
//
// `deck`: the 357-case deck in one model, as `drift_seakeeping_cli motions` runs it
// for a list of conditions: speeds 0, 5, 10 m/s x headings 0, 30, ..., 180 deg x 17 wave lengths
// lambda/Lpp = 0.4, 0.5, ..., 2.0, drift angle 5 deg (ignored by `strip`), cold (new model, no
// cache file). The same deck from the command line:
//   drift_seakeeping_cli motions --hull config/s175.yaml --method M --speed 0,5,10
//       --heading-deg 0:180:30 --drift-deg 5 --wavelength-lpp 0.4:2.0:0.1 --no-cache
// `section_cache`: first use of a model on a hull (40 frequencies, U = 8 m/s, heading 150 deg,
// drift 2 deg) without a cache file (fill and write) and in a new model that finds the file
// (read, spot check), in a temporary directory. Wall and process CPU time are printed: on a
// shared machine CPU time is the steadier figure, wall time the one a user sees.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "benchmark.hpp"
#include "drift_seakeeping/drift_method.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

const HullDescription& s175() {
  static const HullDescription hull = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return hull;
}

SeakeepingOptions s175Options() { return loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml"); }

// Wall and CPU (all threads of the process) milliseconds of one run of fn.
struct Timing {
  double wall_ms, cpu_ms;
};

Timing timeOf(const std::function<void()>& fn) {
  const std::clock_t cpu = std::clock();
  const double wall = secondsOf(fn);
  return {1e3 * wall, 1e3 * double(std::clock() - cpu) / CLOCKS_PER_SEC};
}

Timing medianTiming(std::vector<Timing> runs) {
  std::vector<double> wall, cpu;
  for (const Timing& t : runs) {
    wall.push_back(t.wall_ms);
    cpu.push_back(t.cpu_ms);
  }
  return {median(wall), median(cpu)};
}

std::vector<ShipCondition> deckConditions() {
  std::vector<ShipCondition> out;
  for (double speed : {0.0, 5.0, 10.0})
    for (int heading = 0; heading <= 180; heading += 30) {
      ShipCondition c;
      c.speed = speed;
      c.wave_heading = heading * kPi / 180.0;
      c.drift_angle = 5.0 * kPi / 180.0;
      out.push_back(c);
    }
  return out;
}

std::vector<double> deckFrequencies() {  // deep water: omega = sqrt(2 pi g / lambda)
  std::vector<double> omegas;
  for (int i = 0; i <= 16; ++i)
    omegas.push_back(std::sqrt(2.0 * kPi * s175().water.gravity / ((0.4 + 0.1 * i) * s175().hull.length_between_perpendiculars)));
  return omegas;
}

void benchDeck() {
  const std::vector<ShipCondition> conditions = deckConditions();
  const std::vector<double> omegas = deckFrequencies();
  std::printf("S-175 deck: 3 speeds x 7 headings x %zu wave lengths = %zu cases, drift 5 deg, %d threads, no cache;\n"
              "median of 3 cold runs (new model each)\n",
              omegas.size(), conditions.size() * omegas.size(), SeakeepingOptions().threads);
  std::printf("%-18s %12s %12s\n", "method", "wall ms", "cpu ms");
  for (const DriftMethod* registered : driftMethods()) {  // every registered method
    const StripMethod method = registered->id();
    std::vector<Timing> runs;
    for (int repeat = 0; repeat < 3; ++repeat)
      runs.push_back(timeOf([&] {
        SeakeepingModel model(s175(), s175Options());
        for (const ShipCondition& c : conditions) model.motions(method, c, omegas);
      }));
    const Timing t = medianTiming(runs);
    std::printf("%-18s %12.1f %12.1f\n", methodName(method).c_str(), t.wall_ms, t.cpu_ms);
  }
}

// A temporary cache directory, removed with its files.
struct TemporaryCache {
  std::string path;
  TemporaryCache() {
    std::string pattern = "/tmp/ds_bench_cache_XXXXXX";
    if (mkdtemp(pattern.data())) path = pattern;
  }
  ~TemporaryCache() {
    if (!path.empty()) std::system(("rm -rf '" + path + "'").c_str());
  }
};

void benchSectionCache() {
  std::vector<double> omegas;  // 0.2-1.45 rad/s: resolved at U = 8 m/s, 150 deg (bench_strip_methods.cpp)
  for (int i = 0; i < 40; ++i) omegas.push_back(0.2 + 1.25 * i / 39.0);
  ShipCondition c;
  c.speed = 8.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  c.drift_angle = 2.0 * kPi / 180.0;
  std::printf("S-175, 40 frequencies 0.2-1.45 rad/s, first use of a new model (construction + first motions call), %d threads;\n"
              "median of 3 (each in a new temporary cache directory)\n",
              SeakeepingOptions().threads);
  std::printf("%-18s %22s %22s\n", "method", "no file: wall/cpu ms", "cached: wall/cpu ms");
  for (const DriftMethod* registered : driftMethods()) {  // every registered method
    const StripMethod method = registered->id();
    std::vector<Timing> cold, cached;
    for (int repeat = 0; repeat < 3; ++repeat) {
      TemporaryCache dir;
      SeakeepingOptions options = s175Options();
      options.cache.directory = dir.path;
      auto firstUse = [&] {
        SeakeepingModel model(s175(), options);
        model.motions(method, c, omegas);
      };
      cold.push_back(timeOf(firstUse));
      cached.push_back(timeOf(firstUse));
    }
    const Timing a = medianTiming(cold), b = medianTiming(cached);
    std::printf("%-18s %10.1f / %9.1f %10.1f / %9.1f\n", methodName(method).c_str(), a.wall_ms, a.cpu_ms, b.wall_ms,
                b.cpu_ms);
  }
}

const BenchmarkRegistration kDeck("deck", benchDeck);
const BenchmarkRegistration kSectionCache("section_cache", benchSectionCache);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
