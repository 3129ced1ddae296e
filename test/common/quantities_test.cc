// The table of validated quantities: one range per quantity and one message
// naming the quantity, the value and the range.
#include "common/quantities.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula {
namespace {

using ::testing::HasSubstr;

TEST(QuantitiesTest, AcceptsTheClosedRangeAndNothingElse) {
  std::string error = "stale";
  EXPECT_TRUE(CheckInRange(kBladeFriction, 0.05, &error));
  EXPECT_EQ(error, "");
  EXPECT_TRUE(CheckInRange(kBladeFriction, 2.0, &error));
  EXPECT_TRUE(CheckInRange(kBladeFriction, 0.4, nullptr));
  EXPECT_FALSE(CheckInRange(kBladeFriction, 0.049, &error));
  EXPECT_FALSE(CheckInRange(kBladeFriction, 2.001, &error));
  EXPECT_FALSE(CheckInRange(kBladeFriction, std::nan(""), &error));
  EXPECT_FALSE(CheckInRange(kBladeFriction, INFINITY, &error));
}

TEST(QuantitiesTest, MessageNamesTheQuantityTheValueAndTheRange) {
  std::string error;
  EXPECT_FALSE(CheckInRange(kBladeFriction, 5, &error));
  EXPECT_EQ(error, "blade_friction = 5 is out of range [0.05, 2]");
  EXPECT_FALSE(CheckInRange(kScoopPressM, 0.01, &error));
  EXPECT_EQ(error, "scoop_press_m = 0.01 m is out of range [0, 0.005] m");
  EXPECT_FALSE(CheckInRange(kGrillFriction, std::nan(""), &error));
  EXPECT_EQ(error, "grill_friction = nan is not a finite number; allowed: [0.05, 2]");
  EXPECT_EQ(RangeText(kBurgerMassKg), "[0.02, 0.5] kg");
}

TEST(QuantitiesTest, NodeCountsMustBeOddIntegersInRange) {
  std::string error;
  EXPECT_TRUE(CheckInRange(kNumNodes, 21, &error)) << error;
  EXPECT_TRUE(CheckInRange(kNumNodes, 5, &error)) << error;
  EXPECT_TRUE(CheckInRange(kNumNodes, 61, &error)) << error;
  EXPECT_FALSE(CheckInRange(kNumNodes, 20, &error));
  EXPECT_EQ(error, "num_nodes = 20 is not odd; allowed: odd integers in [5, 61]");
  EXPECT_FALSE(CheckInRange(kNumNodes, 21.5, &error));
  EXPECT_THAT(error, HasSubstr("is not odd"));
  EXPECT_FALSE(CheckInRange(kNumNodes, 99999, &error));
  EXPECT_EQ(error, "num_nodes = 99999 is out of range [5, 61]");
  EXPECT_FALSE(CheckInRange(kNumNodes, 3, &error));
}

TEST(QuantitiesTest, AnUnboundedUpperEndStillRejectsInfinity) {
  std::string error;
  EXPECT_TRUE(CheckInRange(kTimeWeight, 1e6, &error)) << error;
  EXPECT_FALSE(CheckInRange(kTimeWeight, -1, &error));
  EXPECT_EQ(error, "time_weight = -1 is out of range [0, inf]");
  EXPECT_FALSE(CheckInRange(kTimeWeight, INFINITY, &error));
}

}  // namespace
}  // namespace spatula
