// PredictionPriority (prediction_priority.hpp), the rule that lets the node's predictions go before
// the background operability polar: background work that yields between its steps does not go on
// while a prediction holds a claim, goes on when the last claim is released, and stops waiting when
// its cancellation token is cancelled (the node's shutdown). No timing is asserted: the checks "has
// not gone on" hold however slow the machine is.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "drift_seakeeping/ros/prediction_priority.hpp"

namespace drift_seakeeping {
namespace ros_interface {
namespace {

// A background step that yields first, then records that it ran.
struct YieldingStep {
  PredictionPriority& priority;
  const core::CancellationToken* cancel = nullptr;
  std::atomic<bool> ran{false};
  void run() {
    priority.yieldToPredictions(cancel);
    ran = true;
  }
};

TEST(PredictionPriority, WithoutAClaimTheBackgroundGoesOnAtOnce) {
  PredictionPriority priority;
  EXPECT_FALSE(priority.predictionPending());
  YieldingStep step{priority};
  step.run();
  EXPECT_TRUE(step.ran);
  EXPECT_EQ(priority.yields(), 0u);
}

TEST(PredictionPriority, TheBackgroundWaitsWhileAPredictionHoldsAClaim) {
  PredictionPriority priority;
  YieldingStep step{priority};
  std::thread background;
  {
    const PredictionPriority::Claim claim = priority.claim();
    EXPECT_TRUE(priority.predictionPending());
    background = std::thread([&] { step.run(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(step.ran);  // the prediction still holds its claim
  }
  background.join();  // returns only once the step ran after the release
  EXPECT_TRUE(step.ran);
  EXPECT_FALSE(priority.predictionPending());
  EXPECT_EQ(priority.yields(), 1u);
}

TEST(PredictionPriority, OverlappingClaimsKeepTheBackgroundWaitingUntilTheLast) {
  PredictionPriority priority;
  YieldingStep step{priority};
  auto first = std::make_unique<PredictionPriority::Claim>(priority);
  auto second = std::make_unique<PredictionPriority::Claim>(priority);
  std::thread background([&] { step.run(); });
  first.reset();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(step.ran);  // one claim is still held
  second.reset();
  background.join();
  EXPECT_TRUE(step.ran);
}

TEST(PredictionPriority, CancellationEndsTheWait) {
  PredictionPriority priority;
  core::CancellationToken cancel;
  YieldingStep step{priority, &cancel};
  const PredictionPriority::Claim claim = priority.claim();
  std::thread background([&] { step.run(); });
  cancel.cancel();  // an atomic store only, as from the node's signal handler
  background.join();  // the wait polls the token
  EXPECT_TRUE(step.ran);
  EXPECT_TRUE(priority.predictionPending());
}

}  // namespace
}  // namespace ros_interface
}  // namespace drift_seakeeping
