#include "scenarios/sweep_crossings.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

// A one-field sweep report with the flip counts `k` of `n` per level.
Json OneField(const std::vector<std::string>& levels, const std::vector<int>& k, int n) {
  Json r;
  r["fields"] = Json::array({"realism.pixel_noise_grey"});
  r["levels"] = Json::array({Json(levels)});
  r["stages"] = Json::array({"flip"});
  r["cells"] = Json::array();
  for (size_t i = 0; i < levels.size(); ++i) {
    const double rate = n > 0 ? static_cast<double>(k[i]) / n : 0;
    r["cells"].push_back({{"stages", {{"flip", {{"successes", k[i]}, {"trials", n}, {"rate", rate}}}}}});
  }
  return r;
}

TEST(SweepCrossingsTest, FindsTheFirstLevelBelowAndInterpolates) {
  // 30/30, 30/30, 18/30 (0.6), 0/30: below 90 % from 6, about 4 + 2 * (1 - 0.9) / (1 - 0.6) = 4.5.
  const auto c = SweepCrossings(OneField({"0", "4", "6", "8"}, {30, 30, 18, 0}, 30));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].stage, "flip");
  EXPECT_DOUBLE_EQ(c[0].threshold, 0.9);
  EXPECT_EQ(c[0].last_at_or_above, "4");
  EXPECT_EQ(c[0].first_below, "6");
  EXPECT_NEAR(c[0].interpolated_level, 4.5, 1e-12);
  EXPECT_FALSE(c[0].recovers);
  // 50 %: 0.6 at 6, 0 at 8: about 6 + 2 * (0.6 - 0.5) / 0.6.
  EXPECT_EQ(c[1].last_at_or_above, "6");
  EXPECT_EQ(c[1].first_below, "8");
  EXPECT_NEAR(c[1].interpolated_level, 6 + 2 * 0.1 / 0.6, 1e-12);
  EXPECT_EQ(SweepCrossingText(c[0]), "at or above 90 % up to 4, below from 6 (about 4.5)");
}

TEST(SweepCrossingsTest, SaysWhenNeverOrAlwaysBelow) {
  const auto never = SweepCrossings(OneField({"0.1", "0.2"}, {30, 28}, 30), {0.9});
  ASSERT_EQ(never.size(), 1u);
  EXPECT_TRUE(never[0].first_below.empty());
  EXPECT_EQ(SweepCrossingText(never[0]), "at or above 90 % at every level");
  const auto always = SweepCrossings(OneField({"0.1", "0.2"}, {20, 10}, 30), {0.9});
  EXPECT_EQ(always[0].first_below, "0.1");
  EXPECT_TRUE(always[0].last_at_or_above.empty());
  EXPECT_TRUE(std::isnan(always[0].interpolated_level));
  EXPECT_EQ(SweepCrossingText(always[0]), "below 90 % at every level");
}

TEST(SweepCrossingsTest, NotesARecoveryAndLeavesWordsUninterpolated) {
  const auto c = SweepCrossings(OneField({"low", "mid", "high"}, {30, 20, 29}, 30), {0.9});
  EXPECT_EQ(c[0].first_below, "mid");
  EXPECT_TRUE(c[0].recovers);
  EXPECT_TRUE(std::isnan(c[0].interpolated_level));
  EXPECT_EQ(SweepCrossingText(c[0]), "at or above 90 % only at low, high");
  const Json j = SweepCrossingsToJson(c);
  EXPECT_TRUE(j[0]["interpolated_level"].is_null());
  EXPECT_EQ(j[0]["first_below"], "mid");
  EXPECT_EQ(j[0]["recovers"], true);
}

TEST(SweepCrossingsTest, SkipsCellsWithoutTrials) {
  Json r = OneField({"0", "2", "4"}, {30, 0, 10}, 30);
  r["cells"][1]["stages"]["flip"]["trials"] = 0;
  const auto c = SweepCrossings(r, {0.9});
  EXPECT_EQ(c[0].last_at_or_above, "0");
  EXPECT_EQ(c[0].first_below, "4");
  EXPECT_EQ(c[0].levels_at_or_above, std::vector<std::string>{"0"});
}

TEST(SweepCrossingsTest, FallsFromTheFirstLevelWithoutAnEarlierOne) {
  const auto c = SweepCrossings(OneField({"0.1", "0.2", "0.3"}, {25, 20, 10}, 30), {0.5});
  EXPECT_EQ(c[0].last_at_or_above, "0.2");
  EXPECT_EQ(c[0].first_below, "0.3");
  const auto first = SweepCrossings(OneField({"0.1", "0.2"}, {20, 28}, 30), {0.9});
  EXPECT_EQ(SweepCrossingText(first[0]), "at or above 90 % only at 0.2");
}

TEST(SweepCrossingsTest, TwoFieldsCrossAlongTheSecondPerLevelOfTheFirst) {
  Json r;
  r["fields"] = Json::array({"a", "b"});
  r["levels"] = Json::array({Json::array({"0", "1"}), Json::array({"0", "2"})});
  r["stages"] = Json::array({"flip"});
  const int k[4] = {10, 10, 10, 0};  // row a=0: never below; row a=1: below from b=2
  for (int i = 0; i < 4; ++i) {
    r["cells"].push_back({{"stages", {{"flip", {{"successes", k[i]}, {"trials", 10}, {"rate", k[i] / 10.0}}}}}});
  }
  const auto c = SweepCrossings(r, {0.9});
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].fixed_levels, std::vector<std::string>{"0"});
  EXPECT_TRUE(c[0].first_below.empty());
  EXPECT_EQ(c[1].fixed_levels, std::vector<std::string>{"1"});
  EXPECT_EQ(c[1].first_below, "2");
  EXPECT_NEAR(c[1].interpolated_level, 0.2, 1e-12);
}

}  // namespace
}  // namespace spatula::scenarios
