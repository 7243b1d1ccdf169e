// Benchmarks of the 3D methods on the S-175 (config/s175.yaml): 40 wave frequencies, one heading,
// each method, cold (new drift angle: new strips for ASM, new lattice nodes) and warm (only the
// heading changed: the section lattice is reused, only interpolation, strip integration and the
// 5x5 (6x6 with surge) solves remain).
#include <cstdio>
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

double millisecondsOf(const std::function<void()>& fn) { return 1e3 * secondsOf(fn); }

// One row: model construction, first use, cold (new drift angle) and warm (heading changed).
void benchMethod(const HullDescription& hull, const SeakeepingOptions& options, StripMethod method,
                 const std::string& label, const std::vector<double>& omegas) {
  std::unique_ptr<SeakeepingModel> model;
  const double startup = millisecondsOf([&] { model = std::make_unique<SeakeepingModel>(hull, options); });
  ShipCondition c;
  c.speed = 8.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  c.drift_angle = 2.0 * kPi / 180.0;
  const double first_use = millisecondsOf([&] { model->motions(method, c, omegas); });  // fills the lattice
  // cold: a new drift angle (ASM: new cuts and sections; others: new encounter range only)
  std::vector<double> cold;
  for (int i = 0; i < 5; ++i) {
    c.drift_angle = (3.0 + i) * kPi / 180.0;
    cold.push_back(millisecondsOf([&] { model->motions(method, c, omegas); }));
  }
  // warm: only the heading changes, by a small amount as an autopilot's would
  std::vector<double> warm;
  for (int i = 0; i < 21; ++i) {
    c.wave_heading = (150.0 + 0.5 * (i % 3)) * kPi / 180.0;
    warm.push_back(millisecondsOf([&] { model->motions(method, c, omegas); }));
  }
  std::printf("%-26s %11.1f %13.1f %10.1f %14.2f %12.1f\n", label.c_str(), startup, first_use, median(cold),
              median(warm), 1e3 * median(warm) / omegas.size());
}

void benchStripMethods() {
  const HullDescription hull = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const SeakeepingOptions options = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  const std::vector<double> omegas = fortyFrequencies();
  std::printf("S-175, 40 frequencies 0.2-1.45 rad/s, U = 8 m/s, %d threads\n", SeakeepingOptions().threads);
  std::printf("%-26s %11s %13s %10s %14s %12s\n", "method", "model ms", "first use ms", "cold ms", "warm ms (med)",
              "per freq us");
  for (const DriftMethod* registered : driftMethods())  // every registered method
    benchMethod(hull, options, registered->id(), methodName(registered->id()), omegas);
  // the 3D-corrected section flow (formulation.section_flow: unified) on the same strips
  SeakeepingOptions unified = options;
  unified.section_flow = SectionFlow::kUnified;
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip})
    benchMethod(hull, unified, method, methodName(method) + " section_flow=unified", omegas);
  // the surge mode (formulation.surge: slender_body), alone and with the unified flow
  SeakeepingOptions surge = options, unified_surge = unified;
  surge.surge = unified_surge.surge = SurgeMode::kSlenderBody;
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip}) {
    benchMethod(hull, surge, method, methodName(method) + " surge", omegas);
    benchMethod(hull, unified_surge, method, methodName(method) + " unified+surge", omegas);
  }
}

const BenchmarkRegistration kRegistration("strip_methods", benchStripMethods);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
