// spatula compare's statistics on run folders whose tables are known: the
// paired test when the runs drew the same trials, Fisher's otherwise, the
// Holm-corrected gate, the trials that changed verdict, and bad input.
#include "scenarios/run_compare.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "run_fixture.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;
using test::FixtureTrial;

constexpr double kRelTol = 1e-9;  // the references are exact fractions

// 20 trials, 10 at each location, all passing.
std::vector<FixtureTrial> AllPass() {
  std::vector<FixtureTrial> t(20);
  for (int i = 0; i < 20; ++i) t[i].location_index = i / 10;
  return t;
}

const StageComparison& Row(const std::vector<StageComparison>& rows, const std::string& scope,
                           const std::string& stage) {
  const auto it = std::find_if(rows.begin(), rows.end(),
                               [&](const StageComparison& r) { return r.scope == scope && r.stage == stage; });
  EXPECT_NE(it, rows.end()) << scope << " " << stage;
  return *it;
}

RunComparison Compare(const std::string& a, const std::string& b, double alpha = 0.05) {
  RunComparison c;
  std::string error;
  CompareOptions options;
  options.alpha = alpha;
  EXPECT_TRUE(CompareRuns(a, b, options, &c, &error)) << error;
  return c;
}

TEST(RunCompareTest, PairedRunsUseMcNemarOnTheDiscordantTrials) {
  // Flip: A fails trials 10 and 11, which B flips; B fails trials 0-9, which
  // A flips. 10 and 2 discordant pairs: binom.test(2, 12) = 0.03857.
  std::vector<FixtureTrial> a = AllPass(), b = AllPass();
  a[10].failed = a[11].failed = "flip";
  for (int i = 0; i < 10; ++i) b[i].failed = "flip";
  const auto da = test::FixtureDir("paired_a"), db = test::FixtureDir("paired_b");
  test::WriteFixtureRun(da, 1, a, "fp_default");
  test::WriteFixtureRun(db, 1, b, "fp_told_other");
  const RunComparison c = Compare(da.string(), db.string());
  EXPECT_TRUE(c.paired);
  EXPECT_THAT(c.reason, HasSubstr("every trial drew the same world"));
  const StageComparison& flip = Row(c.totals, "total", "flip");
  EXPECT_EQ(flip.only_a, 10);
  EXPECT_EQ(flip.only_b, 2);
  EXPECT_NEAR(flip.p, 0.03857421875, kRelTol);
  // Holm over the four stages: flip and flip_paper share the smallest p.
  EXPECT_NEAR(flip.p_holm, 4 * 0.03857421875, kRelTol);
  EXPECT_EQ(flip.verdict, "no significant change");
  EXPECT_FALSE(c.regression);
  EXPECT_EQ(c.changed.size(), 12u);
  // At alpha 0.2 the same tables are a regression.
  EXPECT_TRUE(Compare(da.string(), db.string(), 0.2).regression);
}

TEST(RunCompareTest, ALargePairedLossIsARegressionWithItsTrialsListed) {
  std::vector<FixtureTrial> b = AllPass();
  for (int i = 0; i < 12; ++i) b[i].failed = "flip";
  b[19].failed = "scoop";
  const auto da = test::FixtureDir("loss_a"), db = test::FixtureDir("loss_b");
  test::WriteFixtureRun(da, 3, AllPass());
  test::WriteFixtureRun(db, 3, b);
  const RunComparison c = Compare(da.string(), db.string());
  const StageComparison& flip = Row(c.totals, "total", "flip");
  EXPECT_NEAR(flip.p, 2.0 / 8192, kRelTol);  // 13 lost, none gained: 2 / 2^13
  EXPECT_EQ(flip.verdict, "regression");
  EXPECT_TRUE(c.regression);
  ASSERT_EQ(c.changed.size(), 13u);
  EXPECT_EQ(c.changed.back().trial, 19);
  EXPECT_EQ(c.changed.back().a_failed, "");
  EXPECT_EQ(c.changed.back().b_failed, "scoop");
  EXPECT_EQ(c.changed.back().stages, (std::vector<std::string>{"scoop", "pickup", "flip", "flip_paper"}));
  EXPECT_EQ(c.changed.back().location, "location 1 (0.73, -0.18, 0.072)");
  // Per location: location 0 lost all ten flips (2 / 2^10), not gating.
  const StageComparison& loc0 = Row(c.locations, "location 0 (0.75, 0.00, 0.072)", "flip");
  EXPECT_NEAR(loc0.p, 2.0 / 1024, kRelTol);
  EXPECT_FALSE(loc0.gating);
  EXPECT_THAT(ComparisonMarkdown(c), HasSubstr("**significant regression** in "));
  EXPECT_TRUE(ComparisonJson(c)["regression"].get<bool>());
}

TEST(RunCompareTest, AnImprovementIsNotARegression) {
  std::vector<FixtureTrial> a = AllPass();
  for (int i = 0; i < 12; ++i) a[i].failed = "pickup";
  const auto da = test::FixtureDir("gain_a"), db = test::FixtureDir("gain_b");
  test::WriteFixtureRun(da, 4, a);
  test::WriteFixtureRun(db, 4, AllPass());
  const RunComparison c = Compare(da.string(), db.string());
  EXPECT_EQ(Row(c.totals, "total", "pickup").verdict, "improvement");
  EXPECT_FALSE(c.regression);
}

TEST(RunCompareTest, OtherSeedsAreComparedUnpairedWithFisher) {
  std::vector<FixtureTrial> b = AllPass();
  for (int i = 0; i < 12; ++i) b[i].failed = "flip";
  const auto da = test::FixtureDir("unpaired_a"), db = test::FixtureDir("unpaired_b");
  test::WriteFixtureRun(da, 1, AllPass());
  test::WriteFixtureRun(db, 2, b);
  const RunComparison c = Compare(da.string(), db.string());
  EXPECT_FALSE(c.paired);
  EXPECT_THAT(c.reason, HasSubstr("the seeds differ"));
  EXPECT_THAT(c.test, HasSubstr("Fisher"));
  EXPECT_NEAR(Row(c.totals, "total", "flip").p, 4.5095150768120733e-05, 1e-6 * 4.5e-5);  // 20/20 vs 8/20
  EXPECT_TRUE(c.changed.empty());
}

TEST(RunCompareTest, ARunAgainstItselfHasNoChange) {
  std::vector<FixtureTrial> a = AllPass();
  a[3].failed = "flip";
  const auto da = test::FixtureDir("self");
  test::WriteFixtureRun(da, 1, a);
  const RunComparison c = Compare(da.string(), da.string());
  EXPECT_TRUE(c.paired);
  for (const StageComparison& r : c.totals) {
    EXPECT_DOUBLE_EQ(r.p, 1.0);
    EXPECT_EQ(r.verdict, "no significant change");
  }
  EXPECT_TRUE(c.changed.empty());
  EXPECT_FALSE(c.regression);
}

TEST(RunCompareTest, RefusesWhatIsNotTwoRunsOfOneBehaviour) {
  RunComparison c;
  std::string error;
  const auto da = test::FixtureDir("refuse_a"), db = test::FixtureDir("refuse_b");
  test::WriteFixtureRun(da, 1, AllPass());
  EXPECT_FALSE(CompareRuns(da.string(), (da / "nowhere").string(), {}, &c, &error));
  EXPECT_THAT(error, HasSubstr("no such run folder"));
  test::WriteFixtureRun(db, 1, AllPass(), "fp", {{"behavior", "translate"}});
  EXPECT_FALSE(CompareRuns(da.string(), db.string(), {}, &c, &error));
  EXPECT_THAT(error, HasSubstr("different behaviours"));
  const auto service = test::FixtureDir("refuse_service");
  std::ofstream(service / "shifts.jsonl") << "{}\n";
  EXPECT_FALSE(CompareRuns(da.string(), service.string(), {}, &c, &error));
  EXPECT_THAT(error, HasSubstr("service run"));
  CompareOptions bad;
  bad.alpha = 0.7;
  EXPECT_FALSE(CompareRuns(da.string(), da.string(), bad, &c, &error));
  EXPECT_THAT(error, HasSubstr("--alpha = 0.7 must be in (0, 0.5]"));
}

TEST(RunCompareTest, RefusesAnUnreadableLog) {
  const auto da = test::FixtureDir("torn_a");
  test::WriteFixtureRun(da, 1, AllPass());
  std::filesystem::remove(da / "report.json");
  RunComparison c;
  std::string error;
  EXPECT_FALSE(CompareRuns(da.string(), da.string(), {}, &c, &error));
  EXPECT_THAT(error, HasSubstr("report.json"));
}

}  // namespace
}  // namespace spatula::scenarios
