// Acceptance test: every request the core accepts for the S-175 at 40
// frequencies finishes within a CPU budget and below 500 MB. Sweeps the speed to the Froude
// limit and the frequencies to the highest encounter frequency the sections resolve
// (request_limits.hpp), for all three methods, head and following seas, the drift methods at
// their largest drift angle. Each request runs in a forked child on a fresh model (first use:
// every lattice node solved, the worst case); the parent reads the child's peak resident set
// (wait4 ru_maxrss, which includes the few MB the parent had when it forked) and its CPU time.
//
// Time is measured as CPU time (user + system) of the child, not wall time, so that a loaded CI
// machine cannot make the test fail. Target: 2 s wall on the model's default 2 threads = 4 s CPU.
// The assertion allows 5 s CPU, a margin for slow days: the worst case, drift_correction in
// following seas at Fn = 1 (14 of its 40 frequencies meet the ship below two lattice steps and
// are solved exactly), took 0.99 s CPU on 22 Dec and 4.3 s on 16 Dec, when the machine ran about
// 3 times slower (docs/validation/RELIABILITY.md records every case).
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"

namespace drift_seakeeping::core {
namespace {

// Under AddressSanitizer (scripts/run_sanitizers.sh builds this test with -O1 and ASan + UBSan)
// the same requests take about 5-7 times the CPU and ASan's shadow memory and quarantine add
// some 100-450 MB to the resident set (measured: 8.1 s, 487 MB for the worst case), so there the
// budgets only catch a runaway (unbounded) request, not the targets.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kInstrumented = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kInstrumented = true;
#else
constexpr bool kInstrumented = false;
#endif
#else
constexpr bool kInstrumented = false;
#endif
constexpr double kCpuBudget = kInstrumented ? 40.0 : 5.0;  // [s] of CPU, see above (target 4 s = 2 s x 2 threads)
constexpr double kMemoryBudget = kInstrumented ? 2000.0 : 500.0;  // [MB]
constexpr int kFrequencies = 40;

struct Case {
  StripMethod method;
  double froude;
  double heading_deg;
  double drift_deg;
};

const HullDescription& s175() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

// 40 frequencies from 0.05 rad/s up to the highest omega for which every frequency of the range
// is accepted (following seas: |omega_e| is not monotonic, so the range is scanned).
std::vector<double> frequenciesToTheLimit(const SeakeepingModel& model, StripMethod method, const ShipCondition& c) {
  double top = 0.05;
  for (double w = 0.05; w < 20.0; w += 0.002) {
    if (std::abs(model.encounterFrequency(method, c, w)) > model.maxEncounterFrequency()) break;
    top = w;
  }
  std::vector<double> omegas;
  for (int i = 0; i < kFrequencies; ++i) omegas.push_back(0.05 + (top - 0.05) * i / (kFrequencies - 1));
  return omegas;
}

// 1000 frequencies (max_frequencies) up to the limit, as many of them solved exactly as the
// cost bound of the doors accepts (checkRequestCost: following seas near omega_e = 0), the rest
// spread over the interpolated range.
std::vector<double> worstAcceptedThousand(const SeakeepingModel& model, StripMethod method, const ShipCondition& c) {
  std::vector<double> exact, interpolated;
  for (double w = 0.05; w < 20.0; w += 0.0001) {
    if (std::abs(model.encounterFrequency(method, c, w)) > model.maxEncounterFrequency()) break;
    (model.exactSolveFrequencies(method, c, {w}) == 1 ? exact : interpolated).push_back(w);
  }
  std::size_t allowed = 0;  // the most exact frequencies the bound accepts
  for (std::size_t n = 1; n <= exact.size(); ++n) {
    try {
      model.checkRequestCost(method, c, std::vector<double>(exact.begin(), exact.begin() + n));
      allowed = n;
    } catch (const std::invalid_argument&) {
      break;
    }
  }
  std::vector<double> omegas;
  for (std::size_t i = 0; i < allowed; ++i) omegas.push_back(exact[i * exact.size() / allowed]);
  const std::size_t rest = model.options().limits.max_frequencies - allowed;
  for (std::size_t i = 0; i < rest; ++i) omegas.push_back(interpolated[i * interpolated.size() / rest]);
  return omegas;
}

struct Measured {
  bool ok = false;
  double cpu = 0.0, wall = 0.0, megabytes = 0.0, top_omega = 0.0, top_encounter = 0.0;
  int frequencies = 0, exact = 0;
};

Measured runInChild(const Case& k, bool thousand = false) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {  // child: fresh model, one request
    close(pipe_fd[0]);
    Measured m;
    try {
      SeakeepingModel model(s175(), drift_seakeeping_test::s175Options());
      ShipCondition c;
      c.speed = k.froude * std::sqrt(s175().water.gravity * s175().hull.length_between_perpendiculars);
      c.wave_heading = k.heading_deg * kPi / 180.0;
      c.drift_angle = k.drift_deg * kPi / 180.0;
      const std::vector<double> omegas =
          thousand ? worstAcceptedThousand(model, k.method, c) : frequenciesToTheLimit(model, k.method, c);
      model.checkRequestCost(k.method, c, omegas);  // accepted at the doors
      m.frequencies = static_cast<int>(omegas.size());
      m.exact = static_cast<int>(model.exactSolveFrequencies(k.method, c, omegas));
      const auto start = std::chrono::steady_clock::now();
      const MotionSet motions = model.motions(k.method, c, omegas);
      m.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      m.top_omega = omegas.back();
      for (const auto& f : motions.frequencies)
        m.top_encounter = std::max(m.top_encounter, std::abs(f.encounter_frequency));
      m.ok = motions.frequencies.size() == omegas.size();
      for (const auto& f : motions.frequencies) m.ok = m.ok && f.amplitude.allFinite();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "child: %s\n", e.what());
    }
    if (write(pipe_fd[1], &m, sizeof m) != static_cast<ssize_t>(sizeof m)) _exit(2);
    _exit(0);
  }
  close(pipe_fd[1]);
  Measured m;
  const bool read_all = read(pipe_fd[0], &m, sizeof m) == static_cast<ssize_t>(sizeof m);
  close(pipe_fd[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  if (!read_all || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
  m.cpu = usage.ru_utime.tv_sec + 1e-6 * usage.ru_utime.tv_usec + usage.ru_stime.tv_sec + 1e-6 * usage.ru_stime.tv_usec;
  m.megabytes = usage.ru_maxrss / 1024.0;  // ru_maxrss is in kB on Linux
  return m;
}

// Every method's most frequencies the doors accept at the Froude numbers `froudes` in head seas
// (and, with `following`, at Fn 1 in following seas), each request in a fresh child process.
void expectAcceptedRequestsWithinTimeAndMemory(const std::vector<double>& froudes, bool following) {
  std::vector<Case> cases;
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    const double drift = method == StripMethod::kStrip ? 0.0 : 30.0;  // the drift methods' limit
    for (double froude : froudes) cases.push_back({method, froude, 180.0, drift});
    if (following) cases.push_back({method, 1.0, 0.0, drift});  // following seas at the Froude limit
  }
  for (const Case& k : cases) {
    const Measured m = runInChild(k);
    std::printf("%-16s Fn %.1f mu %5.1f beta %4.1f: omega <= %.3f, |omega_e| <= %.3f rad/s: cpu %.2f s, wall %.2f s, "
                "peak %.0f MB\n",
                methodName(k.method).c_str(), k.froude, k.heading_deg, k.drift_deg, m.top_omega, m.top_encounter, m.cpu,
                m.wall, m.megabytes);
    EXPECT_TRUE(m.ok) << methodName(k.method) << " Fn " << k.froude;
    EXPECT_LT(m.cpu, kCpuBudget) << methodName(k.method) << " Fn " << k.froude << " mu " << k.heading_deg;
    EXPECT_LT(m.megabytes, kMemoryBudget) << methodName(k.method) << " Fn " << k.froude;
  }
}

// The extremes: U = 0 (the highest wave frequencies) and the Froude limit in head and following
// seas (the highest encounter frequencies, the most exact solves near omega_e = 0).
TEST(BoundedCost, EveryAcceptedS175RequestAtTheSpeedLimitsStaysWithinTimeAndMemory) {
  expectAcceptedRequestsWithinTimeAndMemory({0.0, 1.0}, true);
}

// A service speed between them.
TEST(BoundedCost, EveryAcceptedS175RequestAtAServiceSpeedStaysWithinTimeAndMemory) {
  expectAcceptedRequestsWithinTimeAndMemory({0.3}, false);
}

// The worst requests the doors accept (CLI motions, the node's ~compute_motions): 1000
// frequencies in following seas at Fn = 1, beta 30 deg, with as many of them near omega_e = 0
// (solved exactly) as the cost bound allows (request_limits.hpp, max_exact_solve_cost).
TEST(BoundedCost, ThousandFrequenciesWithTheMostExactSolvesStayWithinTimeAndMemory) {
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    const Case k{method, 1.0, 0.0, method == StripMethod::kStrip ? 0.0 : 30.0};
    const Measured m = runInChild(k, true);
    std::printf("%-16s 1000 frequencies, %d exact: cpu %.2f s, wall %.2f s, peak %.0f MB\n", methodName(method).c_str(),
                m.exact, m.cpu, m.wall, m.megabytes);
    EXPECT_TRUE(m.ok) << methodName(method);
    EXPECT_EQ(m.frequencies, 1000) << methodName(method);
    EXPECT_EQ(m.exact, method == StripMethod::kDriftCorrection ? 15 : method == StripMethod::kStrip ? 150 : 60);
    EXPECT_LT(m.cpu, kCpuBudget) << methodName(method);
    EXPECT_LT(m.megabytes, kMemoryBudget) << methodName(method);
  }
}

}  // namespace
}  // namespace drift_seakeeping::core
