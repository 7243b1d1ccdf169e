// The /diagnostics health checks of the node (node_health.hpp) on a synthetic clock: a prediction
// is overdue exactly when an input change has waited longer than ~max_prediction_age, and a
// computation is over budget exactly when it runs (or ran) longer than ~computation_budget.
#include <gtest/gtest.h>

#include "drift_seakeeping/ros/node_health.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

TEST(PredictionAge, IdleNodeIsNeverOverdue) {
  ComputationClock clock;
  EXPECT_FALSE(clock.predictionAge(1e6, 5.0).warn);  // no input waits, however old the last prediction
  clock.inputPending(10.0);
  clock.predictionStarted(10.1);
  clock.predictionFinished(0.05);
  EXPECT_FALSE(clock.predictionAge(1e6, 5.0).warn);
}

TEST(PredictionAge, PendingInputTurnsOverdueAfterMaxAge) {
  ComputationClock clock;
  clock.inputPending(100.0);
  clock.inputPending(103.0);  // refreshes the same pending change: its wait started at 100 s
  EXPECT_FALSE(clock.predictionAge(105.0, 5.0).warn);
  const HealthVerdict v = clock.predictionAge(105.5, 5.0);
  EXPECT_TRUE(v.warn);
  EXPECT_NE(v.message.find("5.500 s"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("~max_prediction_age"), std::string::npos) << v.message;
}

TEST(PredictionAge, WaitCountsWhileTheChangeIsComputed) {
  ComputationClock clock;
  clock.inputPending(0.0);
  clock.predictionStarted(4.0);  // waited 4 s in the queue (e.g. behind a slow model)
  EXPECT_FALSE(clock.predictionAge(4.9, 5.0).warn);
  EXPECT_TRUE(clock.predictionAge(5.1, 5.0).warn);
  clock.predictionFinished(1.1);
  EXPECT_FALSE(clock.predictionAge(5.2, 5.0).warn);
}

TEST(PredictionAge, ChangeArrivingDuringAComputationWaitsFromItsArrival) {
  ComputationClock clock;
  clock.inputPending(0.0);
  clock.predictionStarted(0.0);
  clock.inputPending(1.0);  // next change, queued behind the running prediction
  clock.predictionFinished(2.0);
  EXPECT_FALSE(clock.predictionAge(5.9, 5.0).warn);
  EXPECT_TRUE(clock.predictionAge(6.1, 5.0).warn);
}

TEST(Budget, RunningAndFinishedComputations) {
  ComputationClock clock;
  EXPECT_FALSE(clock.budget(0.0, 2.0).warn);
  clock.serviceStarted(7, 10.0);
  EXPECT_FALSE(clock.budget(11.9, 2.0).warn);
  HealthVerdict v = clock.budget(12.5, 2.0);
  EXPECT_TRUE(v.warn);
  EXPECT_NE(v.message.find("service computation has been running for 2.500 s"), std::string::npos) << v.message;
  EXPECT_EQ(clock.runningServices(), 1u);
  clock.serviceFinished(7, 2.6);
  EXPECT_EQ(clock.runningServices(), 0u);
  v = clock.budget(13.0, 2.0);  // the last one was too slow: WARN until a faster one finishes
  EXPECT_TRUE(v.warn);
  EXPECT_NE(v.message.find("last service computation took 2.600 s"), std::string::npos) << v.message;
  clock.serviceStarted(8, 13.0);
  clock.serviceFinished(8, 0.1);
  EXPECT_FALSE(clock.budget(13.2, 2.0).warn);

  clock.inputPending(20.0);
  clock.predictionStarted(20.0);
  EXPECT_FALSE(clock.budget(21.0, 2.0).warn);
  v = clock.budget(22.5, 2.0);
  EXPECT_TRUE(v.warn);
  EXPECT_NE(v.message.find("prediction has been running for 2.500 s"), std::string::npos) << v.message;
  clock.predictionFinished(0.5);
  EXPECT_FALSE(clock.budget(23.0, 2.0).warn);
}

TEST(HullVerdict, ConsistencyWarningsMakeTheModelWarn) {
  // a hull whose displacement or LCG contradicts its geometry, or with GM_T <= 0, used to show
  // OK "model valid"
  EXPECT_FALSE(hullVerdict({}).warn);
  const HealthVerdict one = hullVerdict({"mass.kg: the transverse metacentric height GM_T = -19 m is negative"});
  EXPECT_TRUE(one.warn);
  EXPECT_EQ(one.message, "model valid with 1 hull warning: mass.kg: the transverse metacentric height GM_T = -19 m is negative");
  EXPECT_EQ(hullVerdict({"a", "b"}).message, "model valid with 2 hull warnings: a");
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
