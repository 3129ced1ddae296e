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

}  // namespace
}  // namespace spatula::scenarios
