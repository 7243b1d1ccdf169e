// Benchmark of the operability polar (operability.hpp) on the S-175: 36 headings x 6 speeds (0 to
// the service speed), drift 5 deg, ASM, JONSWAP Hs 3 m Tp 10 s long-crested, 41 quadrature
// frequencies, the NORDFORSK default criteria on the file's four points.
//   first use  a new model: hull, strips and the section lattice of the polar's encounter range;
//   cold       a new drift angle on that model (new ASM cuts and sections);
//   warm       a new sea state at a cached drift angle (sections reused, only re-assembly);
// and where the warm time goes: the model's motions at the cells' frequencies vs the point
// transforms, statistics and criteria.
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>

#include "benchmark.hpp"
#include "drift_seakeeping/irregular_sea.hpp"
#include "drift_seakeeping/operability.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

void benchOperability() {
  const std::string path = std::string(DS_CONFIG_DIR) + "/s175.yaml";
  const HullDescription hull = loadHullDescription(path);
  const SeakeepingOptions options = loadModelOptions(path);
  std::unique_ptr<SeakeepingModel> model;
  SeakeepingSetup setup;
  const double startup = secondsOf([&] {
    model = std::make_unique<SeakeepingModel>(hull, options);
    setup = parseSeakeepingSetup(loadYamlFile(path), model->description());
  });
  OperabilityRequest request;
  request.method = StripMethod::kAlternativeStrip;
  request.sea.significant_wave_height = 3.0;
  request.sea.peak_period = 10.0;
  request.drift_angle = 5.0 * kPi / 180.0;
  request.grid = defaultOperabilityGrid(setup.service_speed);
  request.sea_options.frequency_count = 41;
  auto polar = [&] { operabilityPolar(*model, setup.points, setup.criteria, request); };
  const double first_use = secondsOf(polar);
  // Process CPU time as well: on a loaded machine the wall time mostly measures waiting.
  auto cpuSecondsOf = [](const std::function<void()>& fn, double& wall) {
    const std::clock_t start = std::clock();
    wall = secondsOf(fn);
    return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  };
  std::vector<double> cold, warm, cold_cpu, warm_cpu;
  for (int i = 0; i < 3; ++i) {
    request.drift_angle = (6.0 + i) * kPi / 180.0;
    double wall = 0.0;
    cold_cpu.push_back(cpuSecondsOf(polar, wall));
    cold.push_back(wall);
    for (int j = 0; j < 2; ++j) {  // new sea states at this drift angle
      request.sea.peak_period = 9.0 + j + 0.1 * i;
      warm_cpu.push_back(cpuSecondsOf(polar, wall));
      warm.push_back(wall);
    }
  }
  // Where the warm time goes: the motion RAOs alone at the same cells and frequencies.
  const SpectralQuadrature q = spectralQuadrature(request.sea, 41);
  std::vector<double> computed;
  for (double w : q.frequencies)
    if (w <= shortWaveCutoff(*model)) computed.push_back(w);
  const double motions_only = secondsOf([&] {
    for (double heading : request.grid.headings)
      for (double speed : request.grid.speeds)
        model->motions(request.method, ShipCondition{speed, request.drift_angle, heading},
                       model->resolvedFrequencies(request.method, ShipCondition{speed, request.drift_angle, heading},
                                                  computed));  // as pointSeaResponse: resolved components
  });
  std::printf("S-175 operability polar 36 x 6 (U 0-%.2f m/s), drift 5-8 deg, asm, 41 frequencies (%zu below the"
              " Lpp/8 cut-off), %zu criteria, %d threads\n",
              setup.service_speed, computed.size(), setup.criteria.size(), model->options().threads);
  std::printf("model set-up %.3f s, first use %.3f s, cold (new drift) median %.3f s, warm (new sea) median %.3f s\n",
              startup, first_use, median(cold), median(warm));
  std::printf("process CPU time (both threads): cold median %.3f s, warm median %.3f s\n", median(cold_cpu),
              median(warm_cpu));
  std::printf("warm: motions at G alone %.3f s (%.1f us per cell and frequency); point transforms, statistics and"
              " criteria %.3f s\n",
              motions_only, 1e6 * motions_only / (216.0 * computed.size()), median(warm) - motions_only);
}

const BenchmarkRegistration kRegistration("operability", benchOperability);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
