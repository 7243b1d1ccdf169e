// The acceptance benchmark of the sea-state estimator (sea_state_estimator.hpp,
// docs/theory/SEA_STATE_ESTIMATION.md; its results: docs/validation/SEA_STATE_BENCHMARK.md).
//
// The S-175 (asm): 20-minute windows of motions (heave, roll, pitch, sway, yaw at G) simulated from
// the model's own RAOs at 2 Hz, 200 random frequencies x 36 directions with Rayleigh amplitudes,
// white noise at SNR 20 per channel, estimated with the same RAOs (or perturbed ones). Cases:
//  * single seas: Hs 1-6 m and Tp 6-16 s drawn per window (steepness Hs / lambda_p <= 1/18),
//    JONSWAP gamma 3.3, long-crested and cos-2s with s = 2 and 10, mu every 30 deg, at
//    (U, beta) = (0, 0), (8 m/s, 0), (8 m/s, 5 deg), (8 m/s, 10 deg);
//  * two-peaked seas: a swell (Tp 14 s) and a wind sea (Tp 8 s) 60-90 deg apart, scored per partition;
//  * the estimator's RAOs perturbed (roll damping +-20 %, GM_T +-5 %) on a ship with
//    fraction-of-critical roll damping, head to beam seas at 8 m/s and 5 deg;
//  * low seas (Hs 0.3 and 0.45 m) and non-stationary windows (Hs 2 or 1.75 m, then 3.5 m), which must give
//    no estimate.
// DS_BENCH_SEEDS windows per case (default 20), DS_BENCH_THREADS worker threads (default 2),
// DS_BENCH_GROUPS a text the groups run must contain (default: all), DS_BENCH_PARAMETRIC=0 without the
// parametric fit (default: with it, scored in tables of its own), DS_BENCH_WINDOWS=1 one line per
// single-sea window (nominal sea, estimate, direction error, flags) before the tables.
// Hs errors are given against the nominal sea and against the realised one: the elevation at G
// over the same window (4 standard deviations of the record a wave probe carried by the ship would
// give), which takes out the sampling variability of a 20-minute sea. Each group's acceptance
// bounds are printed with the figures and a pass/fail mark.
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "benchmark.hpp"
#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_simulation.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace bench {
using namespace drift_seakeeping::core;
namespace {

constexpr double kRate = 2.0;         // [Hz]
constexpr double kDuration = 1200.0;  // [s]
constexpr double kSnr = 20.0;         // standard deviation ratio, per channel

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

double degrees(double radians) { return radians * 180.0 / kPi; }

// ---- the cases ----------------------------------------------------------------------------------

struct Condition {
  double speed;     // [m/s]
  double beta_deg;  // drift angle [deg]
  std::string label() const {
    char s[32];
    std::snprintf(s, sizeof s, "U %.0f beta %2.0f", speed, beta_deg);
    return s;
  }
};

enum class CaseKind { kSingle, kTwoPeaked, kPerturbed, kNoEstimate };

/// One window: the sea of its first and (for a non-stationary window) second half.
struct WindowCase {
  CaseKind kind = CaseKind::kSingle;
  std::string group;
  int condition = 0;   // index into the conditions
  int ship = 0;        // 0: the S-175 as configured (Ikeda roll damping); 1: fraction of critical
  std::vector<SeaSpectrum> sea;         // the partitions (their nominal values are the truth)
  std::vector<SeaSpectrum> second_half;  // non-empty: the window's second half has this sea
  std::uint64_t seed = 1;
};

/// What a window gave, per estimator (0: the true RAOs; then the perturbed ones).
struct WindowResult {
  WindowCase c;
  std::vector<SeaStateEstimate> estimates;
  std::vector<double> realised_hs;  // per partition: 4 std of its elevation at G over the window [m]
  double realised_total_hs = 0.0;
  double update_cpu = 0.0;  // [s] of the first estimator's update (forward model built before)
};

/// Hs 1-6 m, Tp 6-16 s, uniform, steepness Hs / (g Tp^2 / 2 pi) at most 1/18.
std::pair<double, double> drawSea(std::uint64_t seed, double gravity) {
  std::mt19937_64 rng(seed * 7919 + 17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    const double hs = 1.0 + 5.0 * u(rng), tp = 6.0 + 10.0 * u(rng);
    if (hs <= gravity * tp * tp / (2.0 * kPi) / 18.0) return {hs, tp};
  }
}

SeaSpectrum sea(double hs, double tp, double mu_deg, double s) {
  SeaSpectrum p{hs, tp, mu_deg * kPi / 180.0};
  p.spreading_exponent = s;
  return p;
}

std::vector<WindowCase> acceptanceCases(const std::vector<Condition>& conditions, int seeds, double gravity) {
  std::vector<WindowCase> cases;
  const std::vector<std::pair<double, std::string>> spreads = {{0.0, "long-crested"}, {2.0, "s=2"}, {10.0, "s=10"}};
  for (std::size_t ci = 0; ci < conditions.size(); ++ci)
    for (const auto& [s, spread_name] : spreads)
      for (int mu_deg = -150; mu_deg <= 180; mu_deg += 30)
        for (int seed = 1; seed <= seeds; ++seed) {
          WindowCase w;
          w.condition = static_cast<int>(ci);
          w.seed = 100000 * ci + 1000 * seed + 10 * (mu_deg + 180) + static_cast<int>(s);
          const auto [hs, tp] = drawSea(w.seed, gravity);
          w.sea = std::vector<SeaSpectrum>{sea(hs, tp, mu_deg, s)};
          const bool following = std::abs(mu_deg) <= 60;
          w.group = conditions[ci].label() + (following ? " following/quartering " : " head to beam ") + spread_name;
          cases.push_back(w);
        }
  // two-peaked seas: swell (Hs 2.5 m, Tp 14 s, s = 10) and wind sea (Hs 3 m, Tp 8 s, s = 4), 0.34 rad/s
  // and 60-90 deg apart
  const std::vector<std::pair<int, int>> two_peaked = {{180, 120}, {180, -90}, {150, -150}, {-120, 180}, {90, 150},
                                                       {-150, -90}};
  for (int ci : {0, 2})
    for (const auto& [swell_mu, wind_mu] : two_peaked)
      for (int seed = 1; seed <= seeds; ++seed) {
        WindowCase w;
        w.kind = CaseKind::kTwoPeaked;
        w.condition = ci;
        w.seed = 900000 + 100000 * ci + 1000 * seed + swell_mu + 360 + wind_mu;
        w.sea = std::vector<SeaSpectrum>{sea(3.0, 8.0, wind_mu, 4.0), sea(2.5, 14.0, swell_mu, 10.0)};
        w.group = conditions[ci].label() + " two-peaked (swell 14 s + wind sea 8 s)";
        cases.push_back(w);
      }
  // the estimator's RAOs perturbed: head to beam seas at 8 m/s and 5 deg, s = 4
  for (int mu_deg : {90, 120, 150, 180, -150, -120, -90})
    for (int seed = 1; seed <= seeds; ++seed) {
      WindowCase w;
      w.kind = CaseKind::kPerturbed;
      w.condition = 2;
      w.ship = 1;
      w.seed = 2000000 + 1000 * seed + mu_deg + 360;
      const auto [hs, tp] = drawSea(w.seed, gravity);
      w.sea = std::vector<SeaSpectrum>{sea(hs, tp, mu_deg, 4.0)};
      w.group = conditions[2].label() + " head to beam s=4, kappa-0.05 ship";
      cases.push_back(w);
    }
  // no estimate expected: low seas and non-stationary windows
  for (std::size_t ci = 0; ci < conditions.size(); ++ci)
    for (int seed = 1; seed <= seeds; ++seed) {
      const int mu_deg = -150 + 30 * (seed % 12);
      WindowCase low;
      low.kind = CaseKind::kNoEstimate;
      low.condition = static_cast<int>(ci);
      low.seed = 3000000 + 1000 * ci + seed;
      low.sea = std::vector<SeaSpectrum>{sea(seed % 2 ? 0.3 : 0.45, 5.0 + seed % 4, mu_deg, 4.0)};
      low.group = conditions[ci].label() + " low sea (Hs 0.3, 0.45 m)";
      cases.push_back(low);
      for (double first_hs : {2.0, 1.75}) {
        WindowCase changing = low;
        changing.seed += first_hs == 2.0 ? 500 : 700;
        changing.sea = std::vector<SeaSpectrum>{sea(first_hs, 9.0, mu_deg, 4.0)};
        changing.second_half = std::vector<SeaSpectrum>{sea(3.5, 9.0, mu_deg, 4.0)};
        char name[96];
        std::snprintf(name, sizeof name, " non-stationary (Hs %.2g m, then 3.5 m: variance x%.0f)", first_hs,
                      3.5 * 3.5 / (first_hs * first_hs));
        changing.group = conditions[ci].label() + name;
        cases.push_back(changing);
      }
    }
  return cases;
}

// ---- simulation and estimation --------------------------------------------------------------------

SeaSimulationOptions simulationOptions(std::uint64_t seed) {
  SeaSimulationOptions sim;
  sim.frequency_count = 200;
  sim.direction_count = 36;
  sim.seed = seed;
  return sim;
}

/// The RAO of the elevation itself (one channel, 1 at every frequency): simulateMotions with it
/// gives the elevation at G over the window.
Eigen::MatrixXcd unitRao(double, const std::vector<double>& omegas) {
  return Eigen::MatrixXcd::Ones(1, static_cast<Eigen::Index>(omegas.size()));
}

struct Simulated {
  Eigen::MatrixXd motions;
  std::vector<double> realised_hs;
  double realised_total_hs = 0.0;
};

/// One half (or the whole) of a window: each partition simulated from its own components.
Simulated simulate(const std::vector<SeaSpectrum>& partitions, std::uint64_t seed, const RaoFunction& raos,
                   std::size_t channels, const Condition& c, double gravity, int samples) {
  const double beta = c.beta_deg * kPi / 180.0;
  Simulated out;
  out.motions = Eigen::MatrixXd::Zero(samples, static_cast<Eigen::Index>(channels));
  Eigen::VectorXd total_elevation = Eigen::VectorXd::Zero(samples);
  for (std::size_t p = 0; p < partitions.size(); ++p) {
    const std::vector<WaveComponent> components = waveComponents({partitions[p]}, simulationOptions(seed + 7 * p));
    out.motions += simulateMotions(components, raos, channels, c.speed, beta, gravity, kRate, samples);
    const Eigen::VectorXd elevation =
        simulateMotions(components, unitRao, 1, c.speed, beta, gravity, kRate, samples).col(0);
    total_elevation += elevation;
    out.realised_hs.push_back(4.0 * std::sqrt((elevation.array() - elevation.mean()).square().mean()));
  }
  out.realised_total_hs = 4.0 * std::sqrt((total_elevation.array() - total_elevation.mean()).square().mean());
  return out;
}

/// The simulation's RAOs: the model's on a fine frequency grid for the headings the cases use
/// (multiples of 10 deg), cubic (Catmull-Rom) in frequency between the nodes; frequencies off the
/// grid or headings off the set go to the model itself. The simulation needs the RAOs at every
/// component's random frequency (7200 per window), which would cost seconds per window.
class RaoTable {
 public:
  static constexpr double kLow = 0.1, kHigh = 4.0, kStep = 0.002;  // [rad/s]

  RaoTable(RaoFunction exact, std::size_t channels) : exact_(std::move(exact)) {
    std::vector<double> omegas;
    for (int i = 0; kLow + i * kStep <= kHigh + 1e-12; ++i) omegas.push_back(kLow + i * kStep);
    for (int h = 0; h < 36; ++h) {
      table_.push_back(exact_(wrapAngle(h * kPi / 18.0), omegas));
      if (static_cast<std::size_t>(table_.back().rows()) != channels) throw std::logic_error("RaoTable: channels");
    }
  }

  Eigen::MatrixXcd operator()(double heading, const std::vector<double>& omegas) const {
    const double index = heading * 18.0 / kPi;
    const long h = std::lround(index);
    if (std::abs(index - h) > 1e-9) return exact_(heading, omegas);
    const Eigen::MatrixXcd& t = table_[static_cast<std::size_t>((h % 36 + 36) % 36)];
    Eigen::MatrixXcd out(t.rows(), static_cast<Eigen::Index>(omegas.size()));
    for (std::size_t k = 0; k < omegas.size(); ++k) {
      const double x = (omegas[k] - kLow) / kStep;
      const long i = static_cast<long>(std::floor(x));
      if (i < 1 || i + 2 >= t.cols()) {
        out.col(static_cast<Eigen::Index>(k)) = exact_(heading, {omegas[k]}).col(0);
        continue;
      }
      const double u = x - i;  // Catmull-Rom weights of the nodes i-1 .. i+2
      const double w0 = ((-u + 2.0) * u - 1.0) * u / 2.0, w1 = ((3.0 * u - 5.0) * u * u + 2.0) / 2.0,
                   w2 = ((-3.0 * u + 4.0) * u + 1.0) * u / 2.0, w3 = (u - 1.0) * u * u / 2.0;
      out.col(static_cast<Eigen::Index>(k)) = w0 * t.col(i - 1) + w1 * t.col(i) + w2 * t.col(i + 1) + w3 * t.col(i + 2);
    }
    return out;
  }

  /// The largest |table - model| over random frequencies at one heading, relative to each
  /// channel's largest |RAO| there (the interpolation's error, printed with the results).
  double interpolationError(double heading, std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.2, 2.0);
    std::vector<double> omegas(400);
    for (double& w : omegas) w = u(rng);
    const Eigen::MatrixXcd a = (*this)(heading, omegas), b = exact_(heading, omegas);
    double worst = 0.0;
    for (Eigen::Index j = 0; j < a.rows(); ++j) {
      const double scale = b.row(j).cwiseAbs().maxCoeff();
      if (scale > 0.0) worst = std::max(worst, (a.row(j) - b.row(j)).cwiseAbs().maxCoeff() / scale);
    }
    return worst;
  }

 private:
  RaoFunction exact_;
  std::vector<Eigen::MatrixXcd> table_;  // per heading h * 10 deg: channels x grid
};

struct Estimators {
  std::vector<RaoFunction> truth;                 // per condition and ship: the simulation's RAOs
  std::vector<std::vector<RaoFunction>> estimated;  // per condition and ship: estimator RAOs (first = truth)
};

class Worker {
 public:
  Worker(const Estimators& raos, const std::vector<MotionChannel>& channels, const std::vector<Condition>& conditions,
         double gravity, bool parametric)
      : raos_(raos), channels_(channels), conditions_(conditions), gravity_(gravity) {
    options_.parametric_fit = parametric;
  }

  WindowResult run(const WindowCase& w) {
    const Condition& c = conditions_[w.condition];
    const int key = 2 * w.condition + w.ship;
    const int samples = static_cast<int>(kDuration * kRate);
    WindowResult r;
    r.c = w;
    Simulated s;
    if (w.second_half.empty()) {
      s = simulate(w.sea, w.seed, raos_.truth[key], channels_.size(), c, gravity_, samples);
    } else {
      const Simulated a = simulate(w.sea, w.seed, raos_.truth[key], channels_.size(), c, gravity_, samples / 2);
      const Simulated b = simulate(w.second_half, w.seed + 99, raos_.truth[key], channels_.size(), c, gravity_,
                                   samples - samples / 2);
      s.motions.resize(samples, static_cast<Eigen::Index>(channels_.size()));
      s.motions << a.motions, b.motions;
      s.realised_hs = b.realised_hs;
      s.realised_total_hs = b.realised_total_hs;
    }
    addMeasurementNoise(s.motions, kSnr, w.seed + 1);
    r.realised_hs = s.realised_hs;
    r.realised_total_hs = s.realised_total_hs;
    const std::size_t count = w.kind == CaseKind::kPerturbed ? raos_.estimated[key].size() : 1;
    for (std::size_t e = 0; e < count; ++e) {
      SeaStateEstimator& estimator = estimatorFor(key, e);
      const double start = threadCpuSeconds();
      r.estimates.push_back(estimator.estimate(s.motions, kRate));
      if (e == 0) r.update_cpu = threadCpuSeconds() - start;
    }
    return r;
  }

  std::vector<double> build_cpu;  // [s] of the first update of each estimator (the forward model built)

 private:
  SeaStateEstimator& estimatorFor(int key, std::size_t e) {
    const int id = 16 * key + static_cast<int>(e);
    auto it = estimators_.find(id);
    if (it == estimators_.end()) {
      const Condition& c = conditions_[key / 2];
      it = estimators_
               .emplace(id, std::make_unique<SeaStateEstimator>(raos_.estimated[key][e], channels_, c.speed,
                                                                c.beta_deg * kPi / 180.0, gravity_, options_))
               .first;
      // the first update builds the forward model: measure it once on a zero record
      Eigen::MatrixXd quiet = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(kDuration * kRate),
                                                    static_cast<Eigen::Index>(channels_.size()));
      const double start = threadCpuSeconds();
      it->second->estimate(quiet, kRate);
      build_cpu.push_back(threadCpuSeconds() - start);
    }
    return *it->second;
  }

  const Estimators& raos_;
  const std::vector<MotionChannel>& channels_;
  const std::vector<Condition>& conditions_;
  double gravity_;
  SeaStateEstimatorOptions options_;
  std::map<int, std::unique_ptr<SeaStateEstimator>> estimators_;
};

// ---- scoring --------------------------------------------------------------------------------------

bool hasFlag(const SeaStateEstimate& e, const std::string& flag) {
  return std::find(e.flags.begin(), e.flags.end(), flag) != e.flags.end();
}

bool finiteEstimate(const SeaStateEstimate& e) {
  if (!e.valid) return true;
  return std::isfinite(e.significant_wave_height) && std::isfinite(e.peak_period) &&
         std::isfinite(e.mean_direction) && std::isfinite(e.directional_spread) && e.spectrum.allFinite();
}

/// Per-group statistics of single-sea windows.
struct Scores {
  std::vector<double> hs_nominal, hs_realised, tp;  // signed relative errors
  std::vector<double> direction;                    // signed [deg]
  int windows = 0, no_estimate = 0, ambiguous = 0, side_cases = 0, side_right = 0, non_finite = 0;
  int usable_or_flagged = 0;  // following seas: within +-15 % (Hs, Tp) or flagged ambiguous / no estimate

  /// exempt_flagged: an estimate flagged following_sea_ambiguity is counted, not scored.
  void add(const SeaStateEstimate& e, const SeaSpectrum& truth, double realised_hs, bool exempt_flagged) {
    ++windows;
    if (!finiteEstimate(e)) ++non_finite;
    const bool ambiguous_flag = hasFlag(e, "following_sea_ambiguity");
    if (ambiguous_flag) ++ambiguous;
    if (!e.valid) {
      ++no_estimate;
      ++usable_or_flagged;
      return;
    }
    const double hs = e.significant_wave_height / truth.significant_wave_height - 1.0;
    const double tp_error = e.peak_period / truth.peak_period - 1.0;
    if (ambiguous_flag || (std::abs(hs) <= 0.15 && std::abs(tp_error) <= 0.15)) ++usable_or_flagged;
    if (ambiguous_flag && exempt_flagged) return;
    hs_nominal.push_back(hs);
    hs_realised.push_back(e.significant_wave_height / realised_hs - 1.0);
    tp.push_back(tp_error);
    direction.push_back(degrees(wrapAngle(e.mean_direction - truth.mean_direction)));
    if (std::abs(std::sin(truth.mean_direction)) > 0.3) {
      ++side_cases;
      if (std::sin(e.mean_direction) * std::sin(truth.mean_direction) > 0.0) ++side_right;
    }
  }
  double within(const std::vector<double>& v, double bound) const {
    if (v.empty()) return std::nan("");
    return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double x) { return std::abs(x) <= bound; })) /
           v.size();
  }
  /// The same share over every window of the group: a window without an estimate is a miss.
  double withinOfAll(const std::vector<double>& v, double bound) const {
    if (v.empty()) return std::nan("");
    return within(v, bound) * v.size() / std::max(1, windows);
  }
  double directionRms() const {
    if (direction.empty()) return std::nan("");
    double sq = 0.0;
    for (double d : direction) sq += d * d;
    return std::sqrt(sq / direction.size());
  }
  double sideRate() const { return side_cases ? static_cast<double>(side_right) / side_cases : std::nan(""); }
};

void printScoresHeader() {
  std::printf("%-66s %4s | %6s %6s %6s | %6s %6s | %6s %6s | %6s %5s | %5s %5s | %s\n", "group", "n", "Hs bias",
              "<=10%", "<=10%r", "Tp bias", "<=10%", "dirRMS", "dir90", "side", "nan", "none", "ambig", "acceptance");
}

void printScores(const std::string& name, const Scores& s, const std::string& verdict) {
  std::vector<double> abs_dir;
  for (double d : s.direction) abs_dir.push_back(std::abs(d));
  std::printf("%-66s %4d | %+5.1f%% %5.0f%% %5.0f%% | %+5.1f%% %5.0f%% | %6.1f %6.1f | %5.0f%% %5d | %4.0f%% %4.0f%% | %s\n",
              name.c_str(), s.windows, 100 * quantile(s.hs_nominal, 0.5), 100 * s.within(s.hs_nominal, 0.10),
              100 * s.within(s.hs_realised, 0.10), 100 * quantile(s.tp, 0.5), 100 * s.within(s.tp, 0.10),
              s.directionRms(), quantile(abs_dir, 0.9), 100 * s.sideRate(), s.non_finite,
              100.0 * s.no_estimate / std::max(1, s.windows), 100.0 * s.ambiguous / std::max(1, s.windows),
              verdict.c_str());
}

std::string mark(bool ok) { return ok ? "pass" : "FAIL"; }

/// Head to beam seas: Hs and Tp bias <= 5 %, 90 % of the windows within +-10 % (a window without an
/// estimate counts as outside), direction RMS <= 10 deg, side
/// right in >= 95 % (|sin mu| > 0.3). The Hs bounds are judged on the realised Hs (the nominal
/// one's figures are printed too).
std::string headSeaVerdict(const Scores& s) {
  const double hs_bias = quantile(s.hs_realised, 0.5), tp_bias = quantile(s.tp, 0.5);
  const bool bias = std::abs(hs_bias) <= 0.05 && std::abs(tp_bias) <= 0.05;
  const bool spread = s.withinOfAll(s.hs_realised, 0.10) >= 0.9 && s.withinOfAll(s.tp, 0.10) >= 0.9;
  const bool direction = s.directionRms() <= 10.0;
  const bool side = !(s.side_cases > 0) || s.sideRate() >= 0.95;
  const bool none = s.no_estimate == 0 && s.non_finite == 0;
  char out[160];
  std::snprintf(out, sizeof out, "bias %s, 90%% %s, dir %s, side %s, always an estimate %s", mark(bias).c_str(),
                mark(spread).c_str(), mark(direction).c_str(), mark(side).c_str(), mark(none).c_str());
  return out;
}

/// Following and stern-quartering seas: within +-15 % (Hs, Tp) or flagged; direction RMS of the
/// unflagged <= 20 deg. At U = 0 they are held to the head-sea bounds' 15 % / 20 deg.
std::string followingSeaVerdict(const Scores& s) {
  const double ok = static_cast<double>(s.usable_or_flagged) / std::max(1, s.windows);
  const bool direction = s.direction.empty() || s.directionRms() <= 20.0;
  char out[160];
  std::snprintf(out, sizeof out, "within 15%% or flagged %.0f%% (>= 90%%) %s, dir %s", 100 * ok,
                mark(ok >= 0.9).c_str(), mark(direction).c_str());
  return out;
}

/// Two-peaked seas: each true partition matched to the estimated partition nearest in peak
/// frequency (each estimated one used once); a partition is right when its Hs is within +-20 % and
/// its direction within +-20 deg.
struct PartitionScores {
  int windows = 0, separated = 0, both_right = 0, non_finite = 0;
  std::vector<double> hs_error[2], direction_error[2];  // [0] wind sea, [1] swell

  void add(const WindowResult& r) {
    ++windows;
    const SeaStateEstimate& e = r.estimates[0];
    if (!finiteEstimate(e)) ++non_finite;
    if (!e.valid || e.partitions.size() < 2) return;
    ++separated;
    std::vector<bool> used(e.partitions.size(), false);
    int right = 0;
    for (int p = 0; p < 2; ++p) {
      const SeaSpectrum& truth = r.c.sea[p];
      int best = -1;
      double best_distance = 1e300;
      for (std::size_t q = 0; q < e.partitions.size(); ++q) {
        if (used[q]) continue;
        const double d = std::abs(std::log(e.partitions[q].summary.peak_period / truth.peak_period));
        if (d < best_distance) best_distance = d, best = static_cast<int>(q);
      }
      used[best] = true;
      const GridSpectrumSummary& found = e.partitions[best].summary;
      const double hs = found.significant_wave_height / truth.significant_wave_height - 1.0;
      const double dir = degrees(wrapAngle(found.mean_direction - truth.mean_direction));
      hs_error[p].push_back(hs);
      direction_error[p].push_back(dir);
      if (std::abs(hs) <= 0.20 && std::abs(dir) <= 20.0) ++right;
    }
    if (right == 2) ++both_right;
  }
};

void printPartitionScores(const std::string& name, const PartitionScores& s) {
  char part[2][64];
  for (int p = 0; p < 2; ++p) {
    std::vector<double> ahs, adir;
    double sq = 0.0;
    for (double v : s.hs_error[p]) ahs.push_back(std::abs(v));
    for (double v : s.direction_error[p]) adir.push_back(std::abs(v)), sq += v * v;
    std::snprintf(part[p], sizeof part[p], "%5.1f%% %6.1f %6.1f", 100 * quantile(ahs, 0.9), quantile(adir, 0.9),
                  adir.empty() ? std::nan("") : std::sqrt(sq / adir.size()));
  }
  std::printf("%-66s %4d | %8.0f%% | %9.0f%% | %-34s | %-34s | %d\n", name.c_str(), s.windows,
              100.0 * s.separated / std::max(1, s.windows), 100.0 * s.both_right / std::max(1, s.windows), part[0],
              part[1], s.non_finite);
}

// ---- the benchmark --------------------------------------------------------------------------------

int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::max(1, std::atoi(v)) : fallback;
}

/// The simulation's RAOs of one condition as a RaoTable, with its cost and interpolation error.
RaoFunction tabulated(const RaoFunction& exact, std::size_t channels, const Condition& c) {
  std::shared_ptr<RaoTable> table;
  const double cpu = secondsOf([&] { table = std::make_shared<RaoTable>(exact, channels); });
  std::printf("%s: simulation RAO table %.0f s; its largest interpolation error (relative to each channel's peak)"
              " at mu 90, 150 deg: %.1e, %.1e\n",
              c.label().c_str(), cpu, table->interpolationError(kPi / 2.0, 1), table->interpolationError(5.0 * kPi / 6.0, 2));
  std::fflush(stdout);
  return [table](double heading, const std::vector<double>& omegas) { return (*table)(heading, omegas); };
}

Estimators makeRaos(SeakeepingModel& ikeda_ship, const SeakeepingOptions& options,
                    const std::vector<Condition>& conditions, const std::vector<MotionChannel>& channels,
                    std::vector<std::unique_ptr<SeakeepingModel>>& keep) {
  // ship 1: fraction-of-critical roll damping (kappa 0.05), and its perturbations
  SeakeepingOptions kappa = options;
  kappa.roll_damping.model = RollDampingModel::kFractionOfCritical;
  kappa.roll_damping.fraction_of_critical = 0.05;
  const HullDescription& d = ikeda_ship.description();
  keep.push_back(std::make_unique<SeakeepingModel>(d, kappa));
  SeakeepingModel& kappa_ship = *keep.back();
  std::vector<SeakeepingModel*> perturbed = {&kappa_ship};
  for (double factor : {0.8, 1.2}) {
    SeakeepingOptions o = kappa;
    o.roll_damping.fraction_of_critical *= factor;
    keep.push_back(std::make_unique<SeakeepingModel>(d, o));
    perturbed.push_back(keep.back().get());
  }
  for (double factor : {1.05, 0.95}) {
    HullDescription moved = d;
    moved.mass.kg -= (factor - 1.0) * kappa_ship.hydrostatics().gm_transverse;
    keep.push_back(std::make_unique<SeakeepingModel>(moved, kappa));
    perturbed.push_back(keep.back().get());
  }
  Estimators e;
  for (const Condition& c : conditions) {
    const double beta = c.beta_deg * kPi / 180.0;
    const StripMethod asm_method = StripMethod::kAlternativeStrip;
    const RaoFunction ikeda = modelRaoFunction(ikeda_ship, asm_method, c.speed, beta, channels);
    e.truth.push_back(tabulated(ikeda, channels.size(), c));
    e.estimated.push_back({ikeda});
    const RaoFunction kappa_raos = modelRaoFunction(kappa_ship, asm_method, c.speed, beta, channels);
    const bool kappa_used = c.speed == 8.0 && c.beta_deg == 5.0;  // the perturbation cases' condition
    e.truth.push_back(kappa_used ? tabulated(kappa_raos, channels.size(), c) : kappa_raos);
    e.estimated.emplace_back();
    for (SeakeepingModel* m : perturbed)
      e.estimated.back().push_back(modelRaoFunction(*m, asm_method, c.speed, beta, channels));
  }
  return e;
}

/// The parametric fit of an estimate as an estimate: Hs of all partitions together, Tp and mean
/// direction of the largest, one SpectrumPartition per fitted partition; the flags of the estimate.
SeaStateEstimate parametricAsEstimate(const SeaStateEstimate& e) {
  SeaStateEstimate out;
  out.flags = e.flags;
  out.valid = e.valid && e.parametric.valid;
  if (!out.valid) return out;
  double m0 = 0.0;
  for (const SeaSpectrum& p : e.parametric.partitions) {
    m0 += p.significant_wave_height * p.significant_wave_height / 16.0;
    SpectrumPartition part;
    part.summary.significant_wave_height = p.significant_wave_height;
    part.summary.peak_period = p.peak_period;
    part.summary.mean_direction = wrapAngle(p.mean_direction);
    part.summary.directional_spread = spreadOfSpreadingExponent(p.spreading_exponent);
    out.partitions.push_back(part);
  }
  out.significant_wave_height = 4.0 * std::sqrt(m0);
  out.peak_period = e.parametric.partitions[0].peak_period;
  out.mean_direction = wrapAngle(e.parametric.partitions[0].mean_direction);
  out.directional_spread = out.partitions[0].summary.directional_spread;
  out.spectrum = Eigen::VectorXd::Zero(1);
  return out;
}

/// Following and stern-quartering seas at speed may be flagged ambiguous instead of estimated.
bool exemptsFlagged(const WindowCase& c) {
  return c.group.find("following") != std::string::npos && c.group.rfind("U 0", 0) != 0;
}

const char* kPerturbationNames[] = {"true RAOs", "roll damping -20%", "roll damping +20%", "GM +5%", "GM -5%"};

void report(const std::vector<WindowResult>& results, const std::vector<double>& build_cpu, int seeds, double wall,
            bool parametric) {
  std::map<std::string, Scores> single, single_parametric;
  std::map<std::string, PartitionScores> two_peaked, two_peaked_parametric;
  std::map<std::string, std::vector<Scores>> perturbed;
  std::vector<double> update_cpu;
  for (const WindowResult& r : results) {
    update_cpu.push_back(r.update_cpu);
    switch (r.c.kind) {
      case CaseKind::kSingle:
      case CaseKind::kNoEstimate:
        single[r.c.group].add(r.estimates[0], r.c.sea[0], r.realised_total_hs, exemptsFlagged(r.c));
        if (parametric && r.c.kind == CaseKind::kSingle)
          single_parametric[r.c.group].add(parametricAsEstimate(r.estimates[0]), r.c.sea[0], r.realised_total_hs,
                                           exemptsFlagged(r.c));
        break;
      case CaseKind::kTwoPeaked:
        two_peaked[r.c.group].add(r);
        if (parametric) {
          WindowResult fitted = r;
          fitted.estimates[0] = parametricAsEstimate(r.estimates[0]);
          two_peaked_parametric[r.c.group].add(fitted);
        }
        break;
      case CaseKind::kPerturbed: {
        std::vector<Scores>& s = perturbed[r.c.group];
        s.resize(r.estimates.size());
        for (std::size_t e = 0; e < r.estimates.size(); ++e)
          s[e].add(r.estimates[e], r.c.sea[0], r.realised_total_hs, false);
        break;
      }
    }
  }
  std::printf("S-175, asm, 20-min windows at 2 Hz, SNR 20, %d seeds per case; Hs 1-6 m, Tp 6-16 s drawn per window\n",
              seeds);
  std::printf("Columns: Hs bias = median signed error against the nominal Hs; <=10%% = share within +-10 %% of the"
              " nominal Hs, <=10%%r = of the realised Hs (the elevation at G over the window); Tp against the"
              " nominal Tp; dirRMS, dir90 [deg] = RMS and 90th percentile of |direction error|; side = port/starboard"
              " right where |sin mu| > 0.3; nan = estimates with a non-finite field; none = no estimate; ambig ="
              " flagged following_sea_ambiguity (not scored in following seas at speed). The shares are of the"
              " estimates; the head-sea verdict's 90 %% counts a window without an estimate as a miss\n\n");
  printScoresHeader();
  for (const auto& [name, s] : single) {
    std::string verdict;
    if (name.find("low sea") != std::string::npos || name.find("non-stationary") != std::string::npos) {
      const double none = static_cast<double>(s.no_estimate) / std::max(1, s.windows);
      char out[96];
      std::snprintf(out, sizeof out, "no estimate %.0f%% (100%%) %s", 100 * none, mark(none == 1.0).c_str());
      verdict = out;
    } else if (name.find("following") != std::string::npos && name.find("U 0") != 0) {
      verdict = followingSeaVerdict(s);
    } else {
      verdict = headSeaVerdict(s);
    }
    printScores(name, s, verdict);
  }
  std::printf("\nRAOs perturbed (the simulation keeps the true ship; bounds: twice the true RAOs' |Hs|, |Tp| 90th"
              " percentile and direction RMS, no NaN)\n");
  printScoresHeader();
  for (const auto& [name, s] : perturbed) {
    std::vector<double> ahs, atp;
    for (double v : s[0].hs_realised) ahs.push_back(std::abs(v));
    for (double v : s[0].tp) atp.push_back(std::abs(v));
    const double hs90 = quantile(ahs, 0.9), tp90 = quantile(atp, 0.9), rms = s[0].directionRms();
    for (std::size_t e = 0; e < s.size(); ++e) {
      std::vector<double> bhs, btp;
      for (double v : s[e].hs_realised) bhs.push_back(std::abs(v));
      for (double v : s[e].tp) btp.push_back(std::abs(v));
      char verdict[160];
      std::snprintf(verdict, sizeof verdict, "|Hs|90 %.1f%%, |Tp|90 %.1f%%: %s", 100 * quantile(bhs, 0.9),
                    100 * quantile(btp, 0.9),
                    mark(quantile(bhs, 0.9) <= 2 * hs90 && quantile(btp, 0.9) <= 2 * tp90 &&
                         s[e].directionRms() <= 2 * rms && s[e].non_finite == 0)
                        .c_str());
      printScores(name + ", est. " + kPerturbationNames[e], s[e], verdict);
    }
  }
  std::printf("\nTwo-peaked seas (each partition right: Hs within +-20 %%, direction within +-20 deg)\n");
  std::printf("%-66s %4s | %9s | %10s | %-34s | %-34s | %s\n", "group", "n", "separated", "both right",
              "wind sea: |Hs|90, |dir|90, dirRMS", "swell: |Hs|90, |dir|90, dirRMS", "nan");
  for (const auto& [name, s] : two_peaked) printPartitionScores(name, s);
  if (parametric) {
    std::printf("\nThe parametric fit (one or two JONSWAP cos-2s partitions; Hs of all, Tp and direction of the"
                " largest), single seas\n");
    printScoresHeader();
    for (const auto& [name, s] : single_parametric) {
      const bool following_at_speed = name.find("following") != std::string::npos && name.find("U 0") != 0;
      printScores(name, s, following_at_speed ? followingSeaVerdict(s) : headSeaVerdict(s));
    }
    std::printf("\nThe parametric fit, two-peaked seas\n");
    for (const auto& [name, s] : two_peaked_parametric) printPartitionScores(name, s);
  }
  std::printf("\nCPU of one update (thread CPU time, forward model cached%s): median %.3f s, 90th percentile %.3f s,"
              " max %.3f s; first update of an estimator (forward model built): median %.3f s, max %.3f s\n",
              parametric ? ", the parametric fit included" : "", quantile(update_cpu, 0.5), quantile(update_cpu, 0.9),
              quantile(update_cpu, 1.0),
              quantile(build_cpu, 0.5), quantile(build_cpu, 1.0));
  std::printf("%zu windows, %.0f s wall\n", results.size(), wall);
}

// DS_BENCH_WINDOWS=1: one line per window and single sea (the true RAOs' estimate): the group,
// the nominal sea, its realised Hs (the elevation at G), the estimate and its flags, to see where a
// group's errors come from.
void printWindows(const std::vector<WindowResult>& results) {
  std::printf("group | seed | mu Hs Tp (nominal) | Hs (realised) | Hs Tp mu (estimate) | direction error [deg] | stationarity ratio | "
              "flags\n");
  for (const WindowResult& r : results) {
    if (r.c.sea.size() != 1 || r.estimates.empty()) continue;
    const SeaSpectrum& truth = r.c.sea[0];
    const SeaStateEstimate& e = r.estimates[0];
    std::string flags;
    for (const std::string& f : e.flags) flags += (flags.empty() ? "" : ",") + f;
    std::printf("%s | %llu | %6.1f %5.2f %5.2f | %5.2f | %5.2f %5.2f %6.1f | %+6.1f | %.3f | %s\n", r.c.group.c_str(),
                static_cast<unsigned long long>(r.c.seed), degrees(truth.mean_direction), truth.significant_wave_height,
                truth.peak_period, r.realised_total_hs, e.significant_wave_height, e.peak_period, degrees(e.mean_direction),
                degrees(wrapAngle(e.mean_direction - truth.mean_direction)), e.stationarity_ratio, flags.c_str());
  }
}

void benchSeaState() {
  const std::string path = std::string(DS_CONFIG_DIR) + "/s175.yaml";
  const SeakeepingOptions options = loadModelOptions(path);
  SeakeepingModel model(loadHullDescription(path), options);
  const std::vector<MotionChannel> channels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw};
  const int seeds = envInt("DS_BENCH_SEEDS", 20), threads = envInt("DS_BENCH_THREADS", 2);
  const char* parametric_env = std::getenv("DS_BENCH_PARAMETRIC");
  const bool parametric = !(parametric_env && std::string(parametric_env) == "0");
  const double gravity = model.description().water.gravity;
  const std::vector<Condition> conditions = {{0.0, 0.0}, {8.0, 0.0}, {8.0, 5.0}, {8.0, 10.0}};
  std::vector<std::unique_ptr<SeakeepingModel>> keep;
  const Estimators raos = makeRaos(model, options, conditions, channels, keep);
  std::vector<WindowCase> cases = acceptanceCases(conditions, seeds, gravity);
  if (const char* only = std::getenv("DS_BENCH_GROUPS"))  // a subset: groups whose name contains it
    cases.erase(std::remove_if(cases.begin(), cases.end(),
                               [&](const WindowCase& w) { return w.group.find(only) == std::string::npos; }),
                cases.end());

  std::vector<WindowResult> results(cases.size());
  std::vector<double> build_cpu;
  std::mutex build_mutex;
  std::atomic<std::size_t> next{0};
  const double wall = secondsOf([&] {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] {
        Worker worker(raos, channels, conditions, gravity, parametric);
        for (std::size_t i = next++; i < cases.size(); i = next++) results[i] = worker.run(cases[i]);
        std::lock_guard<std::mutex> lock(build_mutex);
        build_cpu.insert(build_cpu.end(), worker.build_cpu.begin(), worker.build_cpu.end());
      });
    for (std::thread& t : pool) t.join();
  });
  if (std::getenv("DS_BENCH_WINDOWS")) printWindows(results);
  report(results, build_cpu, seeds, wall, parametric);
}

const BenchmarkRegistration kRegistration("sea_state", benchSeaState);

}  // namespace
}  // namespace bench
}  // namespace drift_seakeeping
