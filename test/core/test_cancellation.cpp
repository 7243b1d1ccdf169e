// Cancellation of long core computations (cancellation.hpp) and the bounded section cache
// (SeakeepingOptions::section_cache_bytes): a cancel ends a computation after at most one more
// (node, strip) solve per worker thread, leaves nothing half-stored, and the model gives the same
// results afterwards as a fresh one; an evicted lattice node is re-solved to the same values.
// No timing: work is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_models.hpp"

namespace drift_seakeeping::core {
namespace {

const HullDescription& s175() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

ShipCondition drifting() {
  ShipCondition c;
  c.speed = 7.0;
  c.drift_angle = 5.0 * kPi / 180.0;
  c.wave_heading = 150.0 * kPi / 180.0;
  return c;
}

// Largest |a - b| over all frequencies and modes, relative to the largest |b|.
double relativeDifference(const MotionSet& a, const MotionSet& b) {
  double diff = 0.0, scale = 0.0;
  for (size_t i = 0; i < a.frequencies.size(); ++i) {
    diff = std::max(diff, (a.frequencies[i].amplitude - b.frequencies[i].amplitude).cwiseAbs().maxCoeff());
    scale = std::max(scale, b.frequencies[i].amplitude.cwiseAbs().maxCoeff());
  }
  return diff / scale;
}

TEST(Cancellation, CancelledBeforeTheCallThrowsAndTheModelStaysCorrect) {
  const std::vector<double> omegas = {0.3, 0.5, 0.7, 0.9};
  SeakeepingModel model(s175(), drift_seakeeping_test::s175Options());
  CancellationToken token;
  token.cancel();
  for (StripMethod m : {StripMethod::kStrip, StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection}) {
    EXPECT_THROW(model.motions(m, drifting(), omegas, &token), ComputationCancelled);
    EXPECT_THROW(model.coefficients(m, drifting(), omegas, &token), ComputationCancelled);
  }
  token.reset();
  SeakeepingModel fresh(s175(), drift_seakeeping_test::s175Options());
  // the lattice makes results independent of the order of requests: equal to rounding
  for (StripMethod m : {StripMethod::kStrip, StripMethod::kAlternativeStrip, StripMethod::kDriftCorrection})
    EXPECT_LT(relativeDifference(model.motions(m, drifting(), omegas, &token), fresh.motions(m, drifting(), omegas)),
              1e-12)
        << methodName(m);
}

// A drift-correction node solver that, from its `stop_at`-th call on, lets the test thread cancel
// and holds every call until it has: the cancel arrives from another thread in the middle of
// prepare(). Holding every later call (not only the stop_at-th) makes the count independent of
// scheduling: before the cancel at most stop_at - 1 calls run and one per thread waits; after it
// each thread may start one more call (it passed its poll before the cancel), so at most
// stop_at - 1 + 2 threads calls in all.
struct GatedSolver {
  std::atomic<int> calls{0}, calls_after_cancel{0};
  int stop_at = 3;
  std::mutex mutex;
  std::condition_variable cv;
  bool reached = false, cancelled = false;

  SectionFrequencyData operator()(const SectionSolver& s, double w, const Water& water) {
    const int call = ++calls;
    {
      std::unique_lock<std::mutex> lock(mutex);
      if (cancelled) ++calls_after_cancel;
      if (call >= stop_at && !cancelled) {
        reached = true;
        cv.notify_all();
        cv.wait(lock, [&] { return cancelled; });
      }
    }
    return solveFirstOrderNode(s, w, water, DriftCorrectionTerms());
  }
};

TEST(Cancellation, CancelFromAnotherThreadEndsALongDriftCorrectionPrepare) {
  SeakeepingModel model(s175(), drift_seakeeping_test::s175Options());
  const StripSet strips = model.strips(StripMethod::kDriftCorrection, 0.0);
  const SectionSolverOptions options = model.options().section;
  const double step = 0.093;
  const int threads = 2;
  GatedSolver gate;
  SectionDatabase db(strips, options, s175().water, step, threads,
                     [&gate](const SectionSolver& s, double w, const Water& water) { return gate(s, w, water); });
  std::vector<double> wide;  // 30 lattice nodes x 30 strips: ~900 section solves
  for (int i = 0; i < 27; ++i) wide.push_back(0.2 + 0.1 * i);
  CancellationToken token;
  std::atomic<bool> threw_cancelled{false};
  std::thread worker([&] {
    try {
      db.prepare(wide, &token);
    } catch (const ComputationCancelled&) {
      threw_cancelled = true;
    }
  });
  {
    std::unique_lock<std::mutex> lock(gate.mutex);
    gate.cv.wait(lock, [&] { return gate.reached; });
    token.cancel();
    gate.cancelled = true;
    gate.cv.notify_all();
  }
  worker.join();
  EXPECT_TRUE(threw_cancelled);
  // every worker polls before each solve: at most one solve per thread starts after the cancel
  EXPECT_LE(gate.calls_after_cancel.load(), threads);
  EXPECT_LE(gate.calls.load(), gate.stop_at + 2 * threads);
  EXPECT_EQ(db.cachedNodes(), 0u);  // no partial node stored
  // afterwards the database gives what a fresh one gives
  token.reset();
  db.prepare({0.6}, &token);
  SectionDatabase fresh(strips, options, s175().water, step, 1, [](const SectionSolver& s, double w, const Water& water) {
    return solveFirstOrderNode(s, w, water, DriftCorrectionTerms());
  });
  const auto a = db.at(0.6), b = fresh.at(0.6);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].coefficients, b[i].coefficients) << "strip " << i;
    EXPECT_EQ(a[i].first_order_coefficients, b[i].first_order_coefficients) << "strip " << i;
  }
}

TEST(SectionCache, NodesBeyondTheBudgetAreEvictedAndResolvedIdentically) {
  SeakeepingModel model(s175(), drift_seakeeping_test::s175Options());
  const StripSet strips = model.strips(StripMethod::kStrip, 0.0);
  const SectionSolverOptions options = model.options().section;
  const double step = 0.1;
  SectionDatabase unbounded(strips, options, s175().water, step, 2);
  unbounded.prepare({0.45});  // 4 nodes: measure one node's size
  const std::size_t node_bytes = unbounded.cachedBytes() / unbounded.cachedNodes();
  const std::size_t budget = 10 * node_bytes;
  SectionDatabase bounded(strips, options, s175().water, step, 2, solveRadiationNode, budget);
  // a sweep over 3 rad/s of encounter frequency (30 nodes) in requests of one frequency each
  for (double w = 0.25; w < 3.2; w += 0.1) {
    bounded.prepare({w});
    EXPECT_LE(bounded.cachedBytes(), budget) << "after " << w << " rad/s";
  }
  EXPECT_LE(bounded.cachedNodes(), 10u);
  // an evicted range is solved again on demand, to the same values
  for (double w : {0.45, 1.37, 2.9}) {
    const auto a = bounded.at(w), b = unbounded.at(w);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].coefficients, b[i].coefficients) << w << " strip " << i;
  }
  EXPECT_LE(bounded.cachedBytes(), budget);  // at() solves missing stencils through prepare(): same budget
}

}  // namespace
}  // namespace drift_seakeeping::core
