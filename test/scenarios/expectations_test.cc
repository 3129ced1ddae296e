// A scenario's expect: read, refused where it is wrong (file:line:col, the
// field, what is allowed), kept out of the fingerprint, and judged against
// a report's counts on the point rate or the interval's lower end.
#include "scenarios/expectations.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scenarios/scenario.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;

constexpr const char* kFlip = "name: t\nbehavior: flip\nlocations: [[0.75, 0.0, 0.072], [0.73, -0.18, 0.072]]\n";
constexpr const char* kService = "name: t\nbehavior: service\nburgers: [{at_s: 0, location: [0.75, 0.0, 0.072]}]\n";

Scenario Parse(const std::string& text) {
  std::string error;
  const std::optional<Scenario> s = ParseScenario(text, "t.yaml", &error);
  EXPECT_TRUE(s) << error;
  return s ? *s : Scenario{};
}

std::string Refusal(const std::string& text) {
  std::string error;
  EXPECT_FALSE(ParseScenario(text, "t.yaml", &error));
  return error;
}

TEST(ExpectParseTest, ReadsTotalAndPerLocationEntries) {
  const Scenario s = Parse(std::string(kFlip) +
                           "expect:\n  total:\n    flip: {min_rate: 0.9, on: lower}\n    scoop: {min_rate: 1}\n"
                           "  per_location:\n    flip: {min_rate: 0.5}\n");
  ASSERT_EQ(s.expect.size(), 3u);
  EXPECT_EQ(s.expect[0].stage, "flip");
  EXPECT_FALSE(s.expect[0].per_location);
  EXPECT_TRUE(s.expect[0].on_lower);
  EXPECT_DOUBLE_EQ(s.expect[0].min_rate, 0.9);
  EXPECT_EQ(s.expect[1].stage, "scoop");
  EXPECT_FALSE(s.expect[1].on_lower);  // on: point by default
  EXPECT_TRUE(s.expect[2].per_location);
  EXPECT_EQ(s.expect[2].line, 9);
}

TEST(ExpectParseTest, IsNotInTheFingerprint) {
  const Scenario without = Parse(kFlip);
  const Scenario with = Parse(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.9}}}\n");
  EXPECT_EQ(ScenarioFingerprint(without), ScenarioFingerprint(with));
}

TEST(ExpectParseTest, RefusesAnUnknownStageWithTheStagesAllowed) {
  const std::string e = Refusal(std::string(kFlip) + "expect:\n  total:\n    flipped: {min_rate: 0.9}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:6:5: expect.total.flipped: unknown key (did you mean 'flip'?)"));
  EXPECT_THAT(e, HasSubstr("allowed: scoop, pickup, flip, flip_paper"));
}

TEST(ExpectParseTest, RefusesARateOutsideZeroToOne) {
  const std::string e = Refusal(std::string(kFlip) + "expect: {total: {flip: {min_rate: 95}}}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:4:"));
  EXPECT_THAT(e, HasSubstr("expect.total.flip.min_rate"));
  EXPECT_THAT(e, HasSubstr("[0, 1]"));
}

TEST(ExpectParseTest, RefusesAMissingRateAndAnUnknownBound) {
  EXPECT_THAT(Refusal(std::string(kFlip) + "expect: {total: {flip: {on: lower}}}\n"),
              HasSubstr("expect.total.flip.min_rate: is required"));
  EXPECT_THAT(Refusal(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.9, on: upper}}}\n"),
              HasSubstr("expect.total.flip.on: 'upper' is not a bound; allowed: point"));
  EXPECT_THAT(Refusal(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.9, at: lower}}}\n"),
              HasSubstr("expect.total.flip.at: unknown key"));
  EXPECT_THAT(Refusal(std::string(kFlip) + "expect: {total: {flip: 0.9}}\n"),
              HasSubstr("expect.total.flip: expected a mapping {min_rate: R, on: point or lower}"));
  EXPECT_THAT(Refusal(std::string(kFlip) + "expect: {everywhere: {flip: {min_rate: 0.9}}}\n"),
              HasSubstr("expect.everywhere: unknown key; allowed: total, per_location"));
}

TEST(ExpectParseTest, ServiceTakesItsStagesInTotalOnly) {
  const Scenario s = Parse(std::string(kService) + "expect: {total: {transferred: {min_rate: 0.8}}}\n");
  ASSERT_EQ(s.expect.size(), 1u);
  EXPECT_EQ(s.expect[0].stage, "transferred");
  EXPECT_THAT(Refusal(std::string(kService) + "expect: {per_location: {flipped: {min_rate: 0.8}}}\n"),
              HasSubstr("expect.per_location: is for flip"));
  EXPECT_THAT(Refusal(std::string(kService) + "expect: {total: {flip: {min_rate: 0.8}}}\n"),
              HasSubstr("allowed: flipped, transferred"));
}

// A flip report's counts: the total and two locations.
nlohmann::json FlipReport(int total_flips, int loc0_flips, int loc1_flips) {
  return {{"totals", {{"trials", 20}, {"flip", total_flips}, {"scoop", 20}}},
          {"locations",
           {{{"location", {0.75, 0.0, 0.072}}, {"trials", 10}, {"flip", loc0_flips}, {"scoop", 10}},
            {{"location", {0.73, -0.18, 0.072}}, {"trials", 10}, {"flip", loc1_flips}, {"scoop", 10}}}}};
}

TEST(ExpectJudgeTest, PointAndLowerBoundJudgeDifferently) {
  // 19 of 20 = 0.95; its Wilson interval's lower end is 0.764.
  const Scenario point = Parse(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.9}}}\n");
  const Scenario lower = Parse(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.9, on: lower}}}\n");
  const nlohmann::json report = FlipReport(19, 10, 9);
  const std::vector<ExpectationVerdict> p = JudgeExpectations(point, report), l = JudgeExpectations(lower, report);
  ASSERT_EQ(p.size(), 1u);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_TRUE(p[0].passed);
  EXPECT_FALSE(l[0].passed);
  EXPECT_NEAR(l[0].measured.lo, 0.7639, 1e-4);
  EXPECT_EQ(l[0].name, "total flip >= 0.9 (lower 95 % bound)");
}

TEST(ExpectJudgeTest, PerLocationJudgesEveryRow) {
  const Scenario s = Parse(std::string(kFlip) + "expect: {per_location: {flip: {min_rate: 0.95}}}\n");
  const std::vector<ExpectationVerdict> v = JudgeExpectations(s, FlipReport(19, 10, 9));
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v[0].passed);
  EXPECT_FALSE(v[1].passed);
  EXPECT_EQ(v[1].scope, "location 1 (0.73, -0.18, 0.072)");
  EXPECT_EQ(v[1].location_index, 1);
}

TEST(ExpectJudgeTest, NothingMeasuredFails) {
  const Scenario s = Parse(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0}}}\n");
  const std::vector<ExpectationVerdict> v = JudgeExpectations(s, nlohmann::json{{"totals", {{"trials", 0}}}});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_FALSE(v[0].passed);
}

TEST(ExpectJudgeTest, ServiceCountsPatties) {
  const Scenario s = Parse(std::string(kService) + "expect: {total: {flipped: {min_rate: 0.9}}}\n");
  const nlohmann::json report = {{"totals", {{"burgers", 50}, {"flipped", 44}, {"transferred", 50}}}};
  const std::vector<ExpectationVerdict> v = JudgeExpectations(s, report);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].measured.trials, 50);
  EXPECT_FALSE(v[0].passed);  // 0.88 < 0.9
}

TEST(ExpectJudgeTest, JsonAndFailureLineCarryTheMeasurement) {
  const Scenario s = Parse(std::string(kFlip) + "expect: {total: {flip: {min_rate: 0.95, on: lower}}}\n");
  nlohmann::json report = FlipReport(11, 6, 5);
  report["expectations"] = ExpectationsJson(JudgeExpectations(s, report));
  const nlohmann::json& v = report["expectations"][0];
  EXPECT_EQ(v["scope"], "total");
  EXPECT_EQ(v["on"], "lower");
  EXPECT_EQ(v["k"], 11);
  EXPECT_EQ(v["n"], 20);
  EXPECT_FALSE(v["passed"].get<bool>());
  ASSERT_EQ(FailedExpectations(report).size(), 1u);
  EXPECT_EQ(ExpectationFailureLine(v),
            "total flip 11/20 = 55 % [34.2 %, 74.2 %] (95 % Wilson): lower bound 34.2 % < 95 %");
  EXPECT_THAT(ExpectationsMarkdown(report), HasSubstr("**fails**"));
}

}  // namespace
}  // namespace spatula::scenarios
