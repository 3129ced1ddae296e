#include "trials/service_verdicts.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// A flip run every judge passed, tracked from shift time kStartS: go_to
// [0, 1], scoop [1, 1.5], pickup [1.5, 2], flip [2, 2.5], turn_back [2.5, 3.5].
constexpr double kStartS = 40.0;

sim::JudgedRun AllPassed() {
  sim::JudgedRun run;
  run.segments = {{"go_to", 0.0, 1.0}, {"scoop", 1.0, 0.5}, {"pickup", 1.5, 0.5}, {"flip", 2.0, 0.5},
                  {"turn_back", 2.5, 1.0}};
  run.judged_scoop = run.judged_pickup = run.judged_flip = true;
  run.scoop.success = run.pickup.success = run.flip.success = true;
  run.scoop.message = "on the blade";
  run.pickup.message = "held";
  run.flip.message = "flipped, landed 12 mm from the target";
  return run;
}

ShiftCollision At(double run_time_s, const std::string& what) { return {kStartS + run_time_s, what}; }

TEST(ServiceVerdictsTest, AFlipEveryJudgePassedWithoutCollisionsIsFlipped) {
  const ServiceVerdict v = JudgeServiceFlip(AllPassed(), kStartS, {});
  EXPECT_TRUE(v.success);
  EXPECT_EQ(v.message, "flipped, landed 12 mm from the target");
}

// The blade running into the neighbour as it scoops: the scoop fails, and
// with it the flip, though the patty flipped and landed on its target.
TEST(ServiceVerdictsTest, ACollisionInTheScoopFailsTheFlip) {
  const ServiceVerdict v = JudgeServiceFlip(AllPassed(), kStartS, {At(1.2, "blade touches burger2 at t = 41.20 s")});
  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.message, HasSubstr("scoop: on the blade; collision: blade touches burger2"));
}

TEST(ServiceVerdictsTest, ThePattyTouchedByTheBladeInThePickupFailsTheFlip) {
  const ServiceVerdict v = JudgeServiceFlip(AllPassed(), kStartS, {At(1.7, "blade touches burger3 at t = 41.70 s")});
  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.message, HasSubstr("pickup: held; collision: blade touches burger3"));
}

// The flipped patty coming down on its neighbour: the two patties touch
// after the pickup, in the flip's stage.
TEST(ServiceVerdictsTest, ALandingOnANeighbourFailsTheFlip) {
  const ServiceVerdict v =
      JudgeServiceFlip(AllPassed(), kStartS, {At(2.8, "burger1 touches burger2 at t = 42.80 s")});
  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.message, HasSubstr("collision: burger1 touches burger2"));
}

// Chained as the flip trial's: a failed scoop or pickup fails the flip even
// when the flip's own judge passed it.
TEST(ServiceVerdictsTest, AFailedScoopOrPickupFailsTheFlip) {
  sim::JudgedRun run = AllPassed();
  run.scoop.success = false;
  run.scoop.message = "not on the blade";
  ServiceVerdict v = JudgeServiceFlip(run, kStartS, {});
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.message, "scoop: not on the blade");
  run = AllPassed();
  run.pickup.success = false;
  run.pickup.message = "slid off";
  v = JudgeServiceFlip(run, kStartS, {});
  EXPECT_FALSE(v.success);
  EXPECT_EQ(v.message, "pickup: slid off");
  run = AllPassed();
  run.judged_flip = false;
  EXPECT_FALSE(JudgeServiceFlip(run, kStartS, {}).success);
}

TEST(ServiceVerdictsTest, ACollisionDuringATransferFailsIt) {
  sim::TransferVerdict verdict;
  verdict.success = true;
  verdict.message = "on its spot";
  EXPECT_TRUE(JudgeServiceTransfer(verdict, {}).success);
  const ServiceVerdict v = JudgeServiceTransfer(verdict, {{50.0, "blade touches burger1 at t = 50.00 s"}});
  EXPECT_FALSE(v.success);
  EXPECT_THAT(v.message, HasSubstr("collision: blade touches burger1"));
}

}  // namespace
}  // namespace spatula::trials
