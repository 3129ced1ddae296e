// The reports of a run from hand-made trial records: stages count as a
// chain, as in the paper's Table I, while each judge's own count is kept
// beside; collisions are failed stages of their own.
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/demand.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "sim/judges.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;

const char* kFlipScenario = R"(name: chain
behavior: flip
trials: 5
seed: 2
locations:
  - [0.75, 0.0, 0.072]
vision: false
)";

const char* kTranslateScenario = R"(name: carry
behavior: translate
trials: 2
seed: 2
waypoints:
  - [0.70, -0.30, 0.13]
  - [0.80,  0.00, 0.15]
)";

Scenario Parse(const char* text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "chain.yaml", &error);
  SPATULA_DEMAND(s.has_value());
  return *s;
}

// A finished flip trial with each judge's own verdict, and the failed stage
// its record would name.
nlohmann::json FlipRecord(int trial, bool scoop, bool pickup, bool flip, bool flip_paper, const char* failed_stage) {
  nlohmann::json j = {{"trial", trial}, {"location_index", 0}, {"status", "ok"}};
  j["scoop"]["success"] = scoop;
  j["pickup"]["success"] = pickup;
  j["flip"] = {{"success", flip}, {"offset_x_m", 0.0}, {"offset_y_m", 0.0}};
  j["flip_paper"]["success"] = flip_paper;
  j["failed_stage"] = failed_stage ? nlohmann::json(failed_stage) : nlohmann::json();
  return j;
}

TEST(ReportChainTest, PickupAndFlipCountOnlyAfterTheStageBeforeThemSucceeded) {
  const std::vector<nlohmann::json> trials = {
      // The scoop failed (say, the patty was shoved ahead of the blade),
      // though it was then carried and landed flipped: nothing after the
      // scoop counts.
      FlipRecord(0, false, true, true, true, "scoop"),
      FlipRecord(1, true, true, true, true, nullptr),
      // Picked up wrongly (still on the grill), flipped anyway: the flip
      // does not count.
      FlipRecord(2, true, false, true, true, "pickup"),
      FlipRecord(3, true, true, false, false, "flip"),
      // The arm hit the grill during the flip: its verdict failed.
      FlipRecord(4, true, true, false, false, "collision")};
  const nlohmann::json r = BuildReport(Parse(kFlipScenario), trials);
  ASSERT_EQ(r["locations"].size(), 1u);
  const nlohmann::json& row = r["locations"][0];
  EXPECT_EQ(row["trials"], 5);
  EXPECT_EQ(row["scoop"], 4);
  EXPECT_EQ(row["pickup"], 3);  // trial 0's pickup does not count
  EXPECT_EQ(row["flip"], 1);    // nor trial 0's or trial 2's flip
  EXPECT_EQ(row["flip_paper"], 1);
  // Each judge's own count, beside.
  EXPECT_EQ(row["alone"], nlohmann::json({{"scoop", 4}, {"pickup", 4}, {"flip", 3}, {"flip_paper", 3}}));
  EXPECT_EQ(r["totals"]["pickup"], 3);
  EXPECT_EQ(r["totals"]["flip"], 1);
  EXPECT_EQ(r["totals"]["alone"]["flip"], 3);
  EXPECT_EQ(r["failures_by_stage"]["collision"], 1);
  EXPECT_EQ(row["failures"]["scoop"], 1);

  // Beside every count its 95 % Wilson interval: 4 of 5 is 37.6-96.4 %.
  const nlohmann::json& scoop = row["intervals"]["scoop"];
  EXPECT_DOUBLE_EQ(scoop["rate"].get<double>(), 0.8);
  EXPECT_NEAR(scoop["lo"].get<double>(), 0.375535, 1e-6);
  EXPECT_NEAR(scoop["hi"].get<double>(), 0.963776, 1e-6);
  EXPECT_NEAR(row["intervals"]["flip"]["lo"].get<double>(), 0.036224, 1e-6);
  EXPECT_NEAR(row["intervals"]["flip_paper"]["hi"].get<double>(), 0.624465, 1e-6);
  EXPECT_EQ(r["totals"]["intervals"]["pickup"], row["intervals"]["pickup"]);

  const std::string csv = ReportCsv(r);
  EXPECT_THAT(csv, HasSubstr("plan_failed,scoop_lo,scoop_hi,pickup_lo,pickup_hi,flip_lo,flip_hi,flip_paper_lo,"
                             "flip_paper_hi\n"));
  EXPECT_THAT(csv, HasSubstr("0,0.75,0,0.072,5,4,3,1,1,0," + scoop["lo"].dump() + "," + scoop["hi"].dump() + ","));
  const std::string md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("| (+0.75, +0.00, 0.072) | 4/5 (37.6-96.4 %) | 3/5 (23.1-88.2 %) | 1/5 (3.6-62.4 %) | "
                            "1/5 (3.6-62.4 %) | collision 1, flip 1, pickup 1, scoop 1 |"));
  EXPECT_THAT(md, HasSubstr("| **total** | **4/5 (37.6-96.4 %)** | **3/5 (23.1-88.2 %)** | **1/5 (3.6-62.4 %)** | "
                            "**1/5 (3.6-62.4 %)** | |"));
  EXPECT_THAT(md, HasSubstr("with its 95 % Wilson score interval in brackets"));
  EXPECT_THAT(md, HasSubstr("Stages count as a chain, as in the paper's Table I: a trial's pickup counts only if "
                            "its scoop succeeded, its flip (either rule) only if its pickup did."));
}

TEST(ReportChainTest, ReportsNameTheRealismProfileAndTheBelief) {
  const std::string base = std::string(kFlipScenario) + "perturb:\n  blade_friction: [0.3, 0.5]\n";
  std::string error;
  std::optional<Scenario> paper = ParseScenario(base, "p.yaml", &error);
  ASSERT_TRUE(paper) << error;
  nlohmann::json r = BuildReport(*paper, {FlipRecord(0, true, true, true, true, nullptr)});
  EXPECT_EQ(r["realism"]["profile"], "paper");
  EXPECT_EQ(r["belief"]["blade_friction"]["value"], 0.3);
  EXPECT_EQ(r["belief"]["blade_friction"]["source"], "the low end of perturb.blade_friction");
  EXPECT_EQ(r["belief"]["grill_height_m"]["source"], "each location's z");
  std::string md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("Realism profile `paper` (per trial: camera calibration off by 2 mm"));
  EXPECT_THAT(md, HasSubstr("The robot is told: blade_friction 0.3 (the low end of perturb.blade_friction)"));

  std::optional<Scenario> ideal = ParseScenario(base + "realism: ideal\nbelief:\n  grill_friction: 0.6\n", "i.yaml",
                                                &error);
  ASSERT_TRUE(ideal) << error;
  r = BuildReport(*ideal, {FlipRecord(0, true, true, true, true, nullptr)});
  md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("Realism profile `ideal` (exact sensing without delay"));
  EXPECT_THAT(md, HasSubstr("grill_friction 0.6 (belief)"));
}

TEST(ReportChainTest, MarkdownStatesTheThresholdsTheRunWasJudgedBy) {
  Scenario s = Parse(kFlipScenario);
  s.landing_margin_m = 0.04;
  const nlohmann::json r = BuildReport(s, {FlipRecord(0, true, true, true, true, nullptr)});
  EXPECT_DOUBLE_EQ(r["criteria"]["flip"]["landing_margin_m"].get<double>(), 0.04);
  const std::string md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("its bottom within 3 mm of the blade's top face"));
  EXPECT_THAT(md, HasSubstr("tilted less than 30 degrees from the blade normal"));
  EXPECT_THAT(md, HasSubstr("within 40 mm of the target in x and y, and still there 1 s later"));
  EXPECT_THAT(md, HasSubstr("(failed stage `collision`)"));
}

TEST(ReportChainTest, ATranslateRunWithACollisionIsNotARunPassed) {
  nlohmann::json clean = {{"trial", 0}, {"status", "ok"}, {"failed_stage", nullptr}};
  clean["legs"] = {{{"success", true}, {"slip_m", 0.001}, {"target_error_m", 0.002}}};
  nlohmann::json hit = {{"trial", 1}, {"status", "ok"}, {"failed_stage", "collision"}};
  hit["legs"] = {{{"success", false}, {"collision", true}, {"slip_m", 0.001}, {"target_error_m", 0.002}}};
  const nlohmann::json r = BuildReport(Parse(kTranslateScenario), {clean, hit});
  EXPECT_EQ(r["totals"]["runs_passed"], 1);
  EXPECT_EQ(r["totals"]["legs_passed"], 1);
  EXPECT_EQ(r["failures_by_stage"]["collision"], 1);
  // 1 of 2 legs and runs: 9.5-90.5 % (Wilson, 95 %).
  EXPECT_NEAR(r["totals"]["intervals"]["runs_passed"]["lo"].get<double>(), 0.094531, 1e-6);
  EXPECT_NEAR(r["totals"]["intervals"]["legs_passed"]["hi"].get<double>(), 0.905469, 1e-6);
  EXPECT_NEAR(r["legs"][0]["interval"]["lo"].get<double>(), 0.094531, 1e-6);
  EXPECT_THAT(ReportMarkdown(r), HasSubstr("| **1/2 (9.5-90.5 %)** |"));
  EXPECT_THAT(ReportMarkdown(r), HasSubstr("Runs with every leg passed: 1/2 (9.5-90.5 %)."));
  EXPECT_THAT(ReportCsv(r), HasSubstr(",success_lo,success_hi\n"));
}

// The rules a report states are the judges' thresholds as the report
// records them (sim/judges.h owns them), not copies.
TEST(ReportChainTest, TheTranslateAndPaperFlipRulesStateTheJudgesThresholds) {
  nlohmann::json leg = {{"trial", 0}, {"status", "ok"}, {"failed_stage", nullptr}};
  leg["legs"] = {{{"success", true}, {"slip_m", 0.001}, {"target_error_m", 0.002}, {"tracking_error_m", 0.001}}};
  nlohmann::json r = BuildReport(Parse(kTranslateScenario), {leg});
  const sim::TranslateVerdict translate;
  EXPECT_DOUBLE_EQ(r["criteria"]["translate"]["max_slip_m"].get<double>(), translate.max_slip_m);
  EXPECT_DOUBLE_EQ(r["criteria"]["translate"]["max_target_error_m"].get<double>(), translate.max_target_error_m);
  EXPECT_THAT(ReportMarkdown(r), HasSubstr("slips at most 10 mm on the blade and arrives within 20 mm of the key"));
  r["criteria"]["translate"]["max_slip_m"] = 0.004;
  EXPECT_THAT(ReportMarkdown(r), HasSubstr("slips at most 4 mm on the blade"));

  nlohmann::json f = BuildReport(Parse(kFlipScenario), {FlipRecord(0, true, true, true, true, nullptr)});
  EXPECT_THAT(ReportMarkdown(f), HasSubstr("| flip, paper (>= 60 % contact) |"));
  f["criteria"]["flip"]["min_contact_fraction"] = 0.7;
  EXPECT_THAT(ReportMarkdown(f), HasSubstr("| flip, paper (>= 70 % contact) |"));
}

}  // namespace
// report.json's kitchen, for the map: the model's grill, reach box, robot
// base and the overhead camera's view on the grill's top plane.
TEST(ReportChainTest, TheReportDescribesTheKitchenForTheMap) {
  const nlohmann::json r = BuildReport(Parse(kFlipScenario), {FlipRecord(0, true, true, true, true, nullptr)});
  ASSERT_TRUE(r.contains("kitchen"));
  const nlohmann::json& k = r["kitchen"];
  EXPECT_EQ(k["grill"]["x_m"], nlohmann::json({0.45, 1.05}));
  EXPECT_EQ(k["reach"]["y_m"], nlohmann::json({-0.55, 0.25}));
  EXPECT_EQ(k["robot_base_m"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(k["camera"]["position_m"], nlohmann::json({0.75, -0.15, 1.3}));
  // A 45 degree, 4:3 view from 1.228 m above the grill, centred under the
  // camera: 1.017 m along the image's height (world x) by 1.356 m.
  const nlohmann::json& f = k["camera"]["footprint_m"];
  ASSERT_EQ(f.size(), 4u);
  const double half_x = 1.228 * std::tan(22.5 * M_PI / 180), half_y = half_x * 640 / 480;
  EXPECT_NEAR(f[0][0].get<double>(), 0.75 + half_x, 1e-9);
  EXPECT_NEAR(f[0][1].get<double>(), -0.15 + half_y, 1e-9);
  EXPECT_NEAR(f[2][0].get<double>(), 0.75 - half_x, 1e-9);
  EXPECT_NEAR(f[2][1].get<double>(), -0.15 - half_y, 1e-9);
}

}  // namespace spatula::scenarios
