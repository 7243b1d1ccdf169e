// Benchmark of the sea-state estimator (sea_state_estimator.hpp, docs/theory/SEA_STATE_ESTIMATION.md;
// its results: docs/validation/SEA_STATE_BENCHMARK.md) on
// the S-175: 20-minute windows of motions simulated from the model's own RAOs (asm), sampled at
// 2 Hz with white noise at SNR 20, estimated with the same RAOs. A reduced case set (the machine
// allows no more): Hs 3 m, Tp 10 s JONSWAP, cos-2s s = 4 and long-crested, mu every 30 deg,
// (U, beta) = (0, 0), (8 m/s, 0), (8 m/s, 10 deg), DS_BENCH_SEEDS seeds per case (default 3), and
// a low sea (Hs 0.3 m) for the "no estimate" rate; at 8 m/s in spread beam-to-head seas the same
// windows are also estimated with the RAOs of a ship whose GM_T is 5 % larger or smaller (KG moved). Printed per group: the median and 90th percentile
// of |Hs| and |Tp| errors, their median bias, the RMS direction error, the port/starboard hit rate
// where |sin mu| > 0.3, the share of windows without an estimate and flagged ambiguous, and the CPU
// time of one update (the forward model cached) and of building the forward model.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "benchmark.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

double cpuSecondsOf(const std::function<void()>& fn) {
  const std::clock_t start = std::clock();
  fn();
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

struct Group {
  std::vector<double> hs_error, tp_error, direction_error;  // relative, relative, deg
  int windows = 0, no_estimate = 0, ambiguous = 0, side_cases = 0, side_right = 0;
};

void benchSeaState() {
  const std::string path = std::string(DS_CONFIG_DIR) + "/s175.yaml";
  SeakeepingOptions options = loadModelOptions(path);
  SeakeepingModel model(loadHullDescription(path), options);
  const std::vector<MotionChannel> channels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw};
  const char* seeds_env = std::getenv("DS_BENCH_SEEDS");
  const int seeds = seeds_env ? std::max(1, std::atoi(seeds_env)) : 3;
  const double rate = 2.0, duration = 1200.0, g = model.description().water.gravity;
  struct Condition {
    double speed, beta_deg;
  };
  // the estimator's RAOs perturbed: GM_T +-5 % through KG (the simulation keeps the true ship)
  std::vector<std::pair<std::string, std::unique_ptr<SeakeepingModel>>> perturbed;
  for (double factor : {1.05, 0.95}) {
    HullDescription d = model.description();
    d.mass.kg -= (factor - 1.0) * model.hydrostatics().gm_transverse;
    char label[32];
    std::snprintf(label, sizeof label, "GM %+.0f%%", 100.0 * (factor - 1.0));
    perturbed.emplace_back(label, std::make_unique<SeakeepingModel>(d, options));
  }
  std::map<std::string, Group> groups;
  auto record = [&](Group& group, const SeaStateEstimate& e, double mu) {
    ++group.windows;
    const std::string flags = joinFlags(e.flags);
    if (flags.find("following_sea_ambiguity") != std::string::npos) ++group.ambiguous;
    if (!e.valid) {
      ++group.no_estimate;
      return;
    }
    group.hs_error.push_back(e.significant_wave_height / 3.0 - 1.0);
    group.tp_error.push_back(e.peak_period / 10.0 - 1.0);
    group.direction_error.push_back(wrapAngle(e.mean_direction - mu) * 180.0 / kPi);
    if (std::abs(std::sin(mu)) > 0.3) {
      ++group.side_cases;
      if (std::sin(e.mean_direction) * std::sin(mu) > 0.0) ++group.side_right;
    }
  };
  std::vector<double> update_cpu, build_cpu;
  for (const Condition& c : {Condition{0.0, 0.0}, Condition{8.0, 0.0}, Condition{8.0, 10.0}}) {
    const double beta = c.beta_deg * kPi / 180.0;
    const RaoFunction raos = modelRaoFunction(model, StripMethod::kAlternativeStrip, c.speed, beta, channels);
    SeaStateEstimator estimator(raos, channels, c.speed, beta, g);
    std::vector<SeaStateEstimator> perturbed_estimators;
    if (c.speed > 0.0)
      for (auto& [label, m] : perturbed)
        perturbed_estimators.emplace_back(modelRaoFunction(*m, StripMethod::kAlternativeStrip, c.speed, beta, channels),
                                          channels, c.speed, beta, g);
    bool built = false;
    for (double spreading : {4.0, 0.0}) {
      for (int mu_deg = -150; mu_deg <= 180; mu_deg += 30) {
        const double mu = mu_deg * kPi / 180.0;
        const bool following = std::cos(mu) > 0.1;  // 0, +-30, +-60 deg
        char name[96];
        std::snprintf(name, sizeof name, "U %.0f beta %2.0f %s %s", c.speed, c.beta_deg,
                      following ? "following/quartering (|mu| <= 60)" : "beam to head (|mu| >= 90)   ",
                      spreading > 0 ? "s=4" : "long-crested");
        Group& group = groups[name];
        for (int seed = 1; seed <= seeds; ++seed) {
          SeaSpectrum sea{3.0, 10.0, mu};
          sea.spreading_exponent = spreading;
          SeaSimulationOptions sim;
          sim.frequency_count = 200;
          sim.direction_count = 36;
          sim.seed = static_cast<std::uint64_t>(1000 * seed + mu_deg + 500);
          Eigen::MatrixXd x = simulateMotions(waveComponents({sea}, sim), raos, channels.size(), c.speed, beta, g,
                                              rate, static_cast<int>(duration * rate));
          addMeasurementNoise(x, 20.0, sim.seed + 1);
          if (!built) {  // the first update builds the forward model
            build_cpu.push_back(cpuSecondsOf([&] { estimator.estimate(x, rate); }));
            built = true;
          }
          SeaStateEstimate e;
          update_cpu.push_back(cpuSecondsOf([&] { e = estimator.estimate(x, rate); }));
          record(group, e, mu);
          if (!following && spreading > 0.0)
            for (std::size_t p = 0; p < perturbed_estimators.size(); ++p) {
              const std::string label = std::string(name) + " est. " + perturbed[p].first;
              record(groups[label], perturbed_estimators[p].estimate(x, rate), mu);
            }
        }
      }
    }
    // the low sea: no estimate expected
    SeaSpectrum low{0.3, 7.0, 150.0 * kPi / 180.0};
    low.spreading_exponent = 4.0;
    Group& group = groups[std::string("U ") + std::to_string(static_cast<int>(c.speed)) + " beta " +
                          std::to_string(static_cast<int>(c.beta_deg)) + " low sea Hs 0.3 m"];
    for (int seed = 1; seed <= seeds; ++seed) {
      SeaSimulationOptions sim;
      sim.seed = static_cast<std::uint64_t>(seed);
      sim.frequency_count = 200;
      sim.direction_count = 36;
      Eigen::MatrixXd x = simulateMotions(waveComponents({low}, sim), raos, channels.size(), c.speed, beta, g, rate,
                                          static_cast<int>(duration * rate));
      addMeasurementNoise(x, 20.0, sim.seed + 1);
      const SeaStateEstimate e = estimator.estimate(x, rate);
      ++group.windows;
      if (!e.valid) ++group.no_estimate;
    }
  }
  std::printf("S-175, asm, 20-min windows at 2 Hz, SNR 20, Hs 3 m Tp 10 s JONSWAP, mu every 30 deg, %d seeds per case\n",
              seeds);
  std::printf("%-75s %4s | %6s %6s %6s | %6s %6s %6s | %6s | %6s | %5s %5s\n", "group", "n", "Hs med", "|Hs|50",
              "|Hs|90", "Tp med", "|Tp|50", "|Tp|90", "dirRMS", "side", "none", "ambig");
  for (const auto& [name, grp] : groups) {
    std::vector<double> ahs, atp;
    double sq = 0.0;
    for (double v : grp.hs_error) ahs.push_back(std::abs(v));
    for (double v : grp.tp_error) atp.push_back(std::abs(v));
    for (double v : grp.direction_error) sq += v * v;
    const double rms = grp.direction_error.empty() ? std::nan("") : std::sqrt(sq / grp.direction_error.size());
    std::printf("%-75s %4d | %+5.1f%% %5.1f%% %5.1f%% | %+5.1f%% %5.1f%% %5.1f%% | %5.1f | %5.0f%% | %4.0f%% %4.0f%%\n",
                name.c_str(), grp.windows, 100 * quantile(grp.hs_error, 0.5), 100 * quantile(ahs, 0.5),
                100 * quantile(ahs, 0.9), 100 * quantile(grp.tp_error, 0.5), 100 * quantile(atp, 0.5),
                100 * quantile(atp, 0.9), rms, grp.side_cases ? 100.0 * grp.side_right / grp.side_cases : std::nan(""),
                100.0 * grp.no_estimate / grp.windows, 100.0 * grp.ambiguous / grp.windows);
  }
  std::printf("CPU per update (forward model cached): median %.3f s, max %.3f s; first update with the forward"
              " model's RAOs: median %.3f s\n",
              quantile(update_cpu, 0.5), quantile(update_cpu, 1.0), quantile(build_cpu, 0.5));
}

const BenchmarkRegistration kRegistration("sea_state", benchSeaState);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
