// A replay's comparison: every field but the clocks' and the artifacts'
// counts, at any depth, and each difference is named with both values.
#include "scenarios/record_compare.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::scenarios {
namespace {

using ::testing::ElementsAre;
using ::testing::Field;

const nlohmann::json kRecord = nlohmann::json::parse(R"({
  "trial": 3, "status": "ok", "failed_stage": null, "wall_time_s": 12.5,
  "chain": {"scoop": true, "flip": false},
  "planning": [{"name": "go_to", "solve_time_s": 0.25, "iterations": 17}],
  "flip": {"landing_error_m": 0.0123456789012345},
  "plots": {"fig7": "fig7.png"}})");

TEST(RecordCompareTest, AClockOrAnArtifactAloneDiffersNowhere) {
  nlohmann::json other = kRecord;
  other["wall_time_s"] = 99.0;
  other["planning"][0]["solve_time_s"] = 7.0;
  other.erase("plots");
  other["video"] = {{"mp4", "trial_0003.mp4"}, {"frames", 120}};
  EXPECT_TRUE(CompareRecords(kRecord, other).empty());
}

TEST(RecordCompareTest, ANestedFieldThatDiffersIsNamedWithBothValues) {
  nlohmann::json other = kRecord;
  other["planning"][0]["iterations"] = 18;
  other["flip"]["landing_error_m"] = 0.0123456789012346;  // the last digit: bit for bit means bit for bit
  const std::vector<FieldDifference> d = CompareRecords(kRecord, other);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].pointer, "/flip/landing_error_m");
  EXPECT_EQ(d[1].pointer, "/planning/0/iterations");
  EXPECT_EQ(d[1].stored, "17");
  EXPECT_EQ(d[1].replayed, "18");
}

TEST(RecordCompareTest, AFieldOnlyOneRecordHasIsADifference) {
  nlohmann::json other = kRecord;
  other["chain"].erase("flip");
  other["extra"] = "x";
  EXPECT_THAT(CompareRecords(kRecord, other),
              ElementsAre(Field(&FieldDifference::replayed, "(absent)"), Field(&FieldDifference::stored, "(absent)")));
}

TEST(RecordCompareTest, TheListsNameTheRecordsClockFields) {
  for (const char* key : {"solve_time_s", "wall_time_s", "forward_model_s", "planning_time_s", "plan_s",
                          "landing_aim_replans_s", "total_s", "process_wall_s", "longest_planning_s"}) {
    EXPECT_TRUE(IsUncomparedField(key)) << key;
  }
  EXPECT_FALSE(IsUncomparedField("landing_s"));  // a simulated time, not a clock's
  EXPECT_FALSE(IsUncomparedField("status"));
}

}  // namespace
}  // namespace spatula::scenarios
