// Shards: --shard's text and its errors, each shard's share of the units
// (together every unit exactly once), and which folders a shard resumes in.
#include "scenarios/shard.h"

#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;

TEST(ShardTest, ParsesIndexAndCount) {
  Shard s;
  std::string error;
  ASSERT_TRUE(ParseShard("2/5", &s, &error)) << error;
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(ShardText(s), "2/5");
  ASSERT_TRUE(ParseShard("0/1", &s, &error)) << error;
  EXPECT_TRUE(s.whole());
}

TEST(ShardTest, BadTextsNameTheFlagTheValueAndTheRange) {
  for (const char* bad : {"4/4", "5/4", "-1/4", "0/0", "1", "a/b", "1/4/2", "1/", "/4", " 1/4", "1/4x", ""}) {
    Shard s;
    std::string error;
    EXPECT_FALSE(ParseShard(bad, &s, &error)) << bad;
    EXPECT_THAT(error, HasSubstr("--shard '" + std::string(bad) + "'"));
    EXPECT_THAT(error, HasSubstr("I in [0, N-1]"));
  }
}

TEST(ShardTest, SharesCoverEveryUnitOnceByIndexModCount) {
  std::vector<int> all;
  for (int i = 0; i < 23; ++i) all.push_back(i);
  constexpr int kCount = 4;
  std::multiset<int> seen;
  for (int k = 0; k < kCount; ++k) {
    for (const int i : ShardShare({k, kCount}, all)) {
      EXPECT_EQ(i % kCount, k);
      seen.insert(i);
    }
  }
  EXPECT_EQ(seen, std::multiset<int>(all.begin(), all.end()));
}

TEST(ShardTest, ShareIsTakenByTheRunWideIndex) {
  // A sweep cell's trials 0..4 are 10..14 run-wide: shard 1 of 4 holds 13.
  EXPECT_EQ(ShardShare({1, 4}, {0, 1, 2, 3, 4}, 10), (std::vector<int>{3}));
  EXPECT_EQ(ShardShare({2, 4}, {0, 1, 2, 3, 4}, 10), (std::vector<int>{0, 4}));
}

TEST(ShardTest, ResumesOnlyAsTheSameShard) {
  const nlohmann::json recorded = ShardJson({1, 4}, 0);
  EXPECT_EQ(ShardRefusal(recorded, {1, 4}, 0), "");
  EXPECT_THAT(ShardRefusal(recorded, {2, 4}, 0), HasSubstr("holds shard 1/4, not 2/4"));
  EXPECT_THAT(ShardRefusal(recorded, {1, 3}, 0), HasSubstr("holds shard 1/4, not 1/3"));
  EXPECT_THAT(ShardRefusal(recorded, {0, 1}, 0), HasSubstr("spatula merge"));
  EXPECT_THAT(ShardRefusal(nullptr, {1, 4}, 0), HasSubstr("holds a whole run"));
  EXPECT_EQ(ShardRefusal(nullptr, {0, 1}, 0), "");
}

}  // namespace
}  // namespace spatula::scenarios
