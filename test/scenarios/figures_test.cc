// The figures tables from reports of each kind: the counts, their Wilson
// intervals and the README block they are written into.
#include "scenarios/figures.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

nlohmann::json FlipReport(int trials, int scoop, int pickup, int flip) {
  return {{"totals", {{"trials", trials}, {"scoop", scoop}, {"pickup", pickup}, {"flip", flip}}},
          {"planning_time_s", {{"per_trial", {{"median", 0.0612}}}}}};
}

TEST(FiguresTest, FlipRunShowsCountsWithWilsonIntervals) {
  const std::string md = FiguresMarkdown({{"table1", FlipReport(100, 100, 99, 56)}});
  // 100/100: [96.3, 100] %; 56/100: [46.2, 65.3] % (common/proportion_test.cc).
  EXPECT_THAT(md, HasSubstr("| `table1` | 100 | 100/100 (96.3-100.0 %) | 99/100 (94.6-99.8 %) | "
                            "56/100 (46.2-65.3 %) | 0.061 s |"));
  EXPECT_THAT(md, HasSubstr("Wilson"));
  EXPECT_THAT(md, Not(HasSubstr("| bench |")));
}

TEST(FiguresTest, ServiceAndBenchGetTablesOfTheirOwn) {
  const nlohmann::json service = {
      {"totals", {{"shifts", 10}, {"burgers", 50}, {"flipped", 50}, {"transferred", 49}, {"collisions", 0},
                  {"longest_plan_wait_s", 0.15}}}};
  const nlohmann::json bench = {
      {"segments", nlohmann::json::object()},
      {"pickup_and_flip", {{"runs", 80}, {"converged", 80}, {"solve_time_s", {{"median", 0.117}}}}},
      {"warm_from_library", {{"pickup_and_flip", {{"solve_time_s", {{"median", 0.047}}}}}}},
      {"baseline", {{"pickup_and_flip", {{"solve_time_s", {{"median", 0.506}}}}},
                    {"default_over_baseline_median", 0.2312}}}};
  const std::string md = FiguresMarkdown({{"service", service}, {"bench", bench}, {"odd", {{"x", 1}}}});
  EXPECT_THAT(md, HasSubstr("| `service` | 10 | 50 | 50/50 (92.9-100.0 %) | 49/50 (89.5-99.6 %) | 0 | 0.150 s |"));
  EXPECT_THAT(md, HasSubstr("| `bench` | 80 | 80/80 (95.4-100.0 %) | 0.117 s | 0.047 s | 0.506 s | 0.23x |"));
  EXPECT_THAT(md, HasSubstr("`odd`: not a run report or a bench file"));
}

TEST(FiguresTest, ReplacesOnlyTheMarkedBlock) {
  const std::string readme =
      "# spatula\nintro\n<!-- figures:begin -->\nold table\n<!-- figures:end -->\nafter\n";
  std::string out, error;
  ASSERT_TRUE(ReplaceFiguresBlock(readme, "new table\n", &out, &error)) << error;
  EXPECT_EQ(out, "# spatula\nintro\n<!-- figures:begin -->\nnew table\n<!-- figures:end -->\nafter\n");
  EXPECT_FALSE(ReplaceFiguresBlock("no markers\n", "t\n", &out, &error));
  EXPECT_THAT(error, HasSubstr("<!-- figures:begin -->"));
}

TEST(FiguresTest, ASweepSaysWhereItsFlipsCross90And50Percent) {
  nlohmann::json sweep;
  sweep["fields"] = nlohmann::json::array({"realism.pixel_noise_grey"});
  sweep["levels"] = nlohmann::json::array({nlohmann::json::array({"0", "4", "6", "8"})});
  sweep["stages"] = nlohmann::json::array({"scoop", "flip"});
  const int flips[4] = {30, 30, 18, 0};
  for (int k : flips) {
    const nlohmann::json p = {{"successes", k}, {"trials", 30}, {"rate", k / 30.0}};
    sweep["cells"].push_back({{"stages", {{"scoop", p}, {"flip", p}}}});
  }
  const std::string md = FiguresMarkdown({{"pixel_noise", sweep}});
  EXPECT_THAT(md, HasSubstr("| `pixel_noise` | `realism.pixel_noise_grey` 0-8 | flip | 30/30 (88.6-100.0 %) | "
                            "0/30 (0.0-11.4 %) | at or above 90 % up to 4, below from 6 (about 4.5) | "
                            "at or above 50 % up to 6, below from 8 (about 6.33) |"));
  EXPECT_THAT(md, Not(HasSubstr("not a run report")));
}

TEST(FiguresTest, ReplacesANamedBlock) {
  const std::string readme = "a\n<!-- sweeps:begin -->\nold\n<!-- sweeps:end -->\n<!-- figures:begin -->\nx\n";
  std::string out, error;
  ASSERT_TRUE(ReplaceFiguresBlock(readme, "new\n", &out, &error, "sweeps")) << error;
  EXPECT_EQ(out, "a\n<!-- sweeps:begin -->\nnew\n<!-- sweeps:end -->\n<!-- figures:begin -->\nx\n");
  EXPECT_FALSE(ReplaceFiguresBlock(readme, "new\n", &out, &error));  // figures has no end
}

}  // namespace
}  // namespace spatula::scenarios
