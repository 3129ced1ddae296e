// The vision benchmark on a handful of images: its figures are computed
// from what the detector did, and its seeds keep clear of the tuning ones.
#include "trials/vision_bench.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

TEST(VisionBenchTest, TuningSeedsAreRefused) {
  VisionBenchOptions o;
  o.model_path = test::KitchenModelPath();
  o.first_seed = 5;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("tuned the detector"));
  const VisionBenchResult r = RunVisionBench(o);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.images, 0);
}

TEST(VisionBenchTest, ASmallRunCountsEveryImageAndScoresTheDetections) {
  VisionBenchOptions o;
  o.model_path = test::KitchenModelPath();
  o.images = 24;
  o.empty_fraction = 0.25;
  o.occluded_fraction = 0.25;
  o.keep_records = true;
  const VisionBenchResult r = RunVisionBench(o);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.images, 24);
  EXPECT_EQ(r.patty_images + r.empty_images, r.images);
  EXPECT_GT(r.empty_images, 0);
  EXPECT_GT(r.occluded_images, 0);
  ASSERT_EQ(r.records.size(), 24u);
  // The rate is the records' own count of detections within 5 mm.
  int hits = 0;
  for (const VisionBenchRecord& rec : r.records) {
    if (rec.kind != "empty" && rec.error_m >= 0 && rec.error_m <= o.found_within_m) ++hits;
    if (rec.kind == "empty") EXPECT_LT(rec.error_m, 0);
  }
  EXPECT_EQ(r.detected.successes, hits);
  EXPECT_EQ(r.detected.trials, r.patty_images);
  EXPECT_GE(r.detected.rate, 0.0);
  EXPECT_LE(r.error_p50_m, r.error_p90_m);
  EXPECT_LE(r.error_p90_m, r.error_max_m);
  const nlohmann::json j = VisionBenchToJson(o, r);
  for (const char* key : {"detection_rate", "false_detections_per_empty_image", "position_error_mm",
                          "position_error_true_camera_mm", "records"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["detection_rate"]["successes"], hits);
  // The same seeds, the same figures.
  VisionBenchOptions again = o;
  again.keep_records = false;
  const VisionBenchResult s = RunVisionBench(again);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.detected.successes, r.detected.successes);
  EXPECT_EQ(s.error_p50_m, r.error_p50_m);
}

}  // namespace
}  // namespace spatula::trials
