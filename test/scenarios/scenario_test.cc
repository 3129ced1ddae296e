// Scenario files: every kind of bad input gets one message naming the file,
// the line, the field and what is allowed; good files read as written.
#include "scenarios/scenario.h"

#include <cmath>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/demand.h"
#include "common/quantities.h"
#include "common/resources.h"
#include "planner/world.h"
#include "common/utf8.h"
#include "scenarios/runner.h"
#include "sim/perturbation.h"
#include "trials/flip_trial.h"

namespace spatula::scenarios {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const char* kGood = R"(name: t
behavior: flip
trials: 3
seed: 5
locations:
  - [0.64, -0.33, 0.073]
  - [0.75, 0.0, 0.072]
perturb:
  position_m: 0.005
  grill_height_m: 0.001
  blade_friction: [0.35, 0.5]
  grill_friction: 0.8
vision: false
)";

// The message for `text`, which must not parse.
std::string ErrorOf(const std::string& text) {
  std::string error;
  const std::optional<Scenario> s = ParseScenario(text, "bad.yaml", &error);
  EXPECT_FALSE(s.has_value()) << text;
  return error;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  SPATULA_DEMAND(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST(ScenarioTest, AGoodFileReadsAsWritten) {
  std::string error;
  const std::optional<Scenario> s = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->name, "t");
  EXPECT_EQ(s->behavior, Behavior::kFlip);
  EXPECT_EQ(s->trials, 3);
  EXPECT_EQ(s->seed, 5u);
  ASSERT_EQ(s->locations.size(), 2u);
  EXPECT_DOUBLE_EQ(s->locations[0].z(), 0.073);
  EXPECT_EQ(s->point_lines, (std::vector<int>{6, 7}));
  EXPECT_DOUBLE_EQ(s->perturb.position_m, 0.005);
  ASSERT_TRUE(s->perturb.blade_friction.has_value());
  EXPECT_DOUBLE_EQ(s->perturb.blade_friction->hi, 0.5);
  ASSERT_TRUE(s->perturb.grill_friction.has_value());  // one number: a fixed value
  EXPECT_DOUBLE_EQ(s->perturb.grill_friction->lo, 0.8);
  EXPECT_DOUBLE_EQ(s->perturb.grill_friction->hi, 0.8);
  EXPECT_FALSE(s->perturb.burger_mass_kg.has_value());
  EXPECT_FALSE(s->vision);
}

TEST(ScenarioTest, AMisspeltKeyIsNamedWithItsLineAndASuggestion) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials:", "trails:")),
              AllOf(StartsWith("bad.yaml:3:1: trails: unknown key"), HasSubstr("did you mean 'trials'?"),
                    HasSubstr("allowed: name, description, behavior, trials")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "grill_height_m:", "grill_hieght_m:")),
              AllOf(StartsWith("bad.yaml:10:3: perturb.grill_hieght_m: unknown key"),
                    HasSubstr("did you mean 'grill_height_m'?")));
}

TEST(ScenarioTest, TheCameraSelfCalibratesUnlessTold) {
  std::string error;
  const std::optional<Scenario> on = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(on) << error;
  EXPECT_TRUE(on->camera_markers);
  const std::optional<Scenario> off = ParseScenario(std::string(kGood) + "camera_markers: false\n", "good.yaml", &error);
  ASSERT_TRUE(off) << error;
  EXPECT_FALSE(off->camera_markers);
  // Unset, it leaves the scenario's fingerprint as it was; set, it is a
  // different experiment.
  EXPECT_NE(ScenarioFingerprint(*on), ScenarioFingerprint(*off));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "camera_markers: 2\n"), HasSubstr("camera_markers: expected true or false"));
}

TEST(ScenarioTest, AWrongTypeIsNamed) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials: 3", "trials: three")),
              AllOf(StartsWith("bad.yaml:3:9: trials: expected an integer in [1, 1000]"), HasSubstr("'three'")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials: 3", "trials: 2.5")), HasSubstr("trials: expected an integer"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "vision: false", "vision: maybe")),
              AllOf(StartsWith("bad.yaml:13:9: vision: expected true or false"), HasSubstr("'maybe'")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "  - [0.64, -0.33, 0.073]", "  - [0.64, -0.33]")),
              StartsWith("bad.yaml:6:5: locations[0]: expected [x, y, z] in m"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "position_m: 0.005", "position_m: [0, 1]")),
              AllOf(StartsWith("bad.yaml:9:15: perturb.position_m: expected a number in [0, 0.05] m"),
                    HasSubstr("got a list")));
}

TEST(ScenarioTest, BrokenYamlGivesItsPosition) {
  EXPECT_THAT(ErrorOf("name: t\nbehavior: [flip\ntrials: 2\n"), AllOf(StartsWith("bad.yaml:"), HasSubstr("not valid YAML")));
  EXPECT_THAT(ErrorOf("- just\n- a list\n"), HasSubstr("a scenario is a mapping"));
}

TEST(ScenarioTest, OutOfRangeNanAndInvertedRangesAreNamed) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials: 3", "trials: 0")),
              StartsWith("bad.yaml:3:9: trials: trials = 0 is out of range [1, 1000]"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "position_m: 0.005", "position_m: 0.2")),
              StartsWith("bad.yaml:9:15: perturb.position_m: placement_radius_m = 0.2 m is out of range [0, 0.05] m"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "position_m: 0.005", "position_m: .nan")),
              HasSubstr("perturb.position_m: placement_radius_m = nan is not a finite number; allowed: [0, 0.05] m"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "0.75, 0.0, 0.072", "0.75, nan, 0.072")),
              AllOf(StartsWith("bad.yaml:7:"), HasSubstr("locations[1].y")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "[0.35, 0.5]", "[0.5, 0.35]")),
              AllOf(StartsWith("bad.yaml:11:19: perturb.blade_friction: [0.5, 0.35] is inverted")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "[0.35, 0.5]", "[0.35, 5]")),
              HasSubstr("perturb.blade_friction[1]: blade_friction = 5 is out of range [0.05, 2]"));
}

TEST(ScenarioTest, UnknownBehaviourAndMissingKeysAreNamed) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "behavior: flip", "behavior: juggle")),
              AllOf(StartsWith("bad.yaml:2:11: behavior: 'juggle' is not a behaviour"),
                    HasSubstr("allowed: flip, translate")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "behavior: flip\n", "")), HasSubstr("behavior: is required"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "behavior: flip", "behavior: translate")),
              HasSubstr("locations: is for flip; a translate scenario lists waypoints"));
}

const char* kService = R"(name: s
behavior: service
shifts: 4
seed: 3
cook_s: [90, 60]
burgers:
  - {at_s: 0,  location: [0.64, -0.33, 0.072]}
  - {at_s: 8,  location: [0.75, 0.00, 0.072]}
  - {at_s: 15, location: [0.70, -0.15, 0.072]}
tray: [0.50, 0.57, 0.06]
perturb:
  position_m: 0.005
  burger_diameter_m: [0.095, 0.105]
)";

// The parsed service scenario `text`, which must parse.
Scenario ServiceOf(const std::string& text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "service.yaml", &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s.value_or(Scenario{});
}

TEST(ServiceScenarioTest, AGoodFileReadsAsWritten) {
  const Scenario s = ServiceOf(kService);
  EXPECT_EQ(s.behavior, Behavior::kService);
  EXPECT_STREQ(BehaviorName(s.behavior), "service");
  EXPECT_EQ(s.shifts, 4);
  EXPECT_DOUBLE_EQ(s.cook_side1_s, 90);
  EXPECT_DOUBLE_EQ(s.cook_side2_s, 60);
  ASSERT_EQ(s.burgers.size(), 3u);
  EXPECT_DOUBLE_EQ(s.burgers[1].at_s, 8);
  EXPECT_DOUBLE_EQ(s.burgers[2].location_W.y(), -0.15);
  EXPECT_EQ(s.burgers[0].line, 7);
  EXPECT_EQ(s.burgers[2].line, 9);
  EXPECT_DOUBLE_EQ(s.tray_W.y(), 0.57);
  EXPECT_EQ(s.tray_line, 10);
  // Service runs shifts: no trials of its own, and its robot is told the grill of its patties.
  EXPECT_TRUE(DrawTrials(s).empty());
  EXPECT_DOUBLE_EQ(TrialBelief(s, 0).grill_height_m, 0.072);
  std::string error;
  EXPECT_TRUE(CheckReachable(s, &error)) << error;
}

TEST(ServiceScenarioTest, ItsFieldsAreCheckedWithTheirLineAndRange) {
  EXPECT_THAT(ErrorOf(Replace(kService, "shifts: 4", "shifts: 101")),
              StartsWith("bad.yaml:3:9: shifts: shifts = 101 is out of range [1, 100]"));
  EXPECT_THAT(ErrorOf(Replace(kService, "shifts: 4", "shifts: two")),
              StartsWith("bad.yaml:3:9: shifts: expected an integer in [1, 100], got 'two'"));
  EXPECT_THAT(ErrorOf(Replace(kService, "[90, 60]", "[90, 1000]")),
              StartsWith("bad.yaml:5:14: cook_s[1]: cook_s = 1000 s is out of range [5, 600] s"));
  EXPECT_THAT(ErrorOf(Replace(kService, "[90, 60]", "[90]")),
              StartsWith("bad.yaml:5:9: cook_s: expected [first side, second side], two numbers in [5, 600] s, got "
                         "a list of 1"));
  EXPECT_THAT(ErrorOf(Replace(kService, "[90, 60]", "[.nan, 60]")),
              HasSubstr("cook_s[0]: cook_s = nan is not a finite number"));
  EXPECT_THAT(ErrorOf(Replace(kService, "at_s: 8,", "at_s: 4000,")),
              StartsWith("bad.yaml:8:12: burgers[1].at_s: at_s = 4000 s is out of range [0, 3600] s"));
  EXPECT_THAT(ErrorOf(Replace(kService, "at_s: 8,", "at_z: 8,")),
              AllOf(StartsWith("bad.yaml:8:6: burgers[1].at_z: unknown key (did you mean 'at_s'?)"),
                    HasSubstr("allowed: at_s, location")));
  EXPECT_THAT(ErrorOf(Replace(kService, "at_s: 8,  ", "")),
              StartsWith("bad.yaml:8:5: burgers[1].at_s: is required"));
  EXPECT_THAT(ErrorOf(Replace(kService, "[0.75, 0.00, 0.072]", "[0.75, 0.00]")),
              StartsWith("bad.yaml:8:26: burgers[1].location: expected [x, y, z] in m"));
  EXPECT_THAT(ErrorOf(Replace(kService, "[0.75, 0.00, 0.072]", "[0.75, 0.00, 0.073]")),
              AllOf(StartsWith("bad.yaml:8:39: burgers[1].location.z: 0.073 m differs from burgers[0]'s 0.072 m"),
                    HasSubstr("allowed: the same z for every patty")));
  EXPECT_THAT(ErrorOf(Replace(kService, "  - {at_s: 0,  location: [0.64, -0.33, 0.072]}", "  - [0.64, -0.33, 0.072]")),
              StartsWith("bad.yaml:7:5: burgers[0]: expected a mapping {at_s: s, location: [x, y, z]}"));
  EXPECT_THAT(ErrorOf(Replace(kService, "tray: [0.50, 0.57, 0.06]", "tray: 0.5")),
              StartsWith("bad.yaml:10:7: tray: expected [x, y, z] in m, got '0.5'"));
  std::string many = "burgers:\n";  // with the two kept: 15
  for (int i = 0; i < 13; ++i) many += "  - {at_s: 0, location: [0.7, 0, 0.072]}\n";
  EXPECT_THAT(ErrorOf(Replace(Replace(kService, "  - {at_s: 0,  location: [0.64, -0.33, 0.072]}\n", ""),
                              "burgers:\n", many)),
              HasSubstr("burgers: lists 15 patties; allowed: 1 to 12"));
  EXPECT_THAT(ErrorOf(Replace(kService, "burgers:", "burgers: []\nxburgers:")), HasSubstr("xburgers: unknown key"));
  EXPECT_THAT(ErrorOf("name: s\nbehavior: service\n"), StartsWith("bad.yaml:1:1: burgers: is required for behavior service"));
  EXPECT_THAT(ErrorOf("name: s\nbehavior: service\nburgers: []\n"),
              StartsWith("bad.yaml:3:10: burgers: expected a non-empty list"));
}

TEST(ServiceScenarioTest, KeysOfOtherBehavioursAreRefusedBothWays) {
  EXPECT_THAT(ErrorOf(std::string(kService) + "trials: 3\n"),
              StartsWith("bad.yaml:14:9: trials: is for flip and translate; a service scenario repeats whole shifts"));
  EXPECT_THAT(ErrorOf(std::string(kService) + "locations: [[0.7, 0, 0.072]]\n"),
              HasSubstr("locations: is for flip; a service scenario lists burgers"));
  EXPECT_THAT(ErrorOf(std::string(kService) + "vision: false\n"), HasSubstr("vision: is for flip"));
  EXPECT_THAT(ErrorOf(std::string(kService) + "camera_markers: false\n"),
              HasSubstr("camera_markers: is for flip and translate; a service robot always self-calibrates"));
  EXPECT_THAT(ErrorOf(std::string(kService) + "trial_timeout_s: 10\n"), HasSubstr("shift_timeout_s"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "shifts: 2\n"),
              StartsWith("bad.yaml:14:9: shifts: is for behavior service; a flip scenario does not take it"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "tray: [0.5, 0.57, 0.06]\n"), HasSubstr("tray: is for behavior service"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "behavior: flip", "behavior: juggle")),
              HasSubstr("allowed: flip, translate, service"));
  // The flip options reach a service's flips.
  const Scenario s = ServiceOf(std::string(kService) + "planner:\n  flip_max_height_m: 0.3\n");
  EXPECT_DOUBLE_EQ(*s.planner.flip_max_height_m, 0.3);
}

TEST(ServiceScenarioTest, UnreachableCrowdedAndOffTrayLayoutsAreNamedWithTheirLine) {
  std::string error;
  Scenario s = ServiceOf(Replace(kService, "[0.70, -0.15, 0.072]", "[1.30, -0.15, 0.072]"));
  EXPECT_FALSE(CheckReachable(s, &error));
  EXPECT_THAT(error, AllOf(StartsWith("service.yaml:9: burgers[2].location: (1.3, -0.15) m grown by perturb.position_m"),
                           HasSubstr("is not reachable")));
  // One grill, not where the model's is.
  std::string high = kService;
  for (size_t at = high.find("0.072]"); at != std::string::npos; at = high.find("0.072]")) high.replace(at, 6, "0.2]");
  s = ServiceOf(high);
  EXPECT_FALSE(CheckReachable(s, &error));
  EXPECT_THAT(error, StartsWith("service.yaml:7: burgers[0].location: z = 0.2 m is not the grill height"));
  // Two patties closer than the largest diameter (0.105) + 1 cm + twice the placement radius (0.01).
  s = ServiceOf(Replace(kService, "[0.70, -0.15, 0.072]", "[0.75, 0.12, 0.072]"));
  EXPECT_FALSE(CheckReachable(s, &error));
  EXPECT_THAT(error, AllOf(StartsWith("service.yaml:9: burgers[2].location: (0.75, 0.12) m is 0.120 m from "
                                      "burgers[1]'s (0.75, 0) m; allowed: at least 0.125 m apart"),
                           HasSubstr("diameter 0.105 m")));
  // Just far enough apart passes.
  s = ServiceOf(Replace(kService, "[0.70, -0.15, 0.072]", "[0.75, 0.126, 0.072]"));
  EXPECT_TRUE(CheckReachable(s, &error)) << error;
  // The tray point: off the face, or above it.
  s = ServiceOf(Replace(kService, "tray: [0.50, 0.57, 0.06]", "tray: [0.50, 0.75, 0.06]"));
  EXPECT_FALSE(CheckReachable(s, &error));
  EXPECT_THAT(error, AllOf(StartsWith("service.yaml:10: tray: (0.5, 0.75, 0.06) m is not on the tray's top face"),
                           HasSubstr("centre (0.5, 0.57, 0.06) m")));
  s = ServiceOf(Replace(kService, "tray: [0.50, 0.57, 0.06]", "tray: [0.50, 0.57, 0.08]"));
  EXPECT_FALSE(CheckReachable(s, &error));
  EXPECT_THAT(error, HasSubstr("z within 0.005 m of 0.06 m"));
  s = ServiceOf(Replace(kService, "tray: [0.50, 0.57, 0.06]", "tray: [0.58, 0.50, 0.063]"));
  EXPECT_TRUE(CheckReachable(s, &error)) << error;
}

TEST(ServiceScenarioTest, TheFingerprintAndReportNameTheServiceFields) {
  const Scenario s = ServiceOf(kService);
  const nlohmann::json j = ServiceSpecJson(s);
  EXPECT_EQ(j["shifts"], 4);
  EXPECT_EQ(j["cook_s"], nlohmann::json({90.0, 60.0}));
  ASSERT_EQ(j["burgers"].size(), 3u);
  EXPECT_EQ(j["burgers"][1]["at_s"], 8.0);
  EXPECT_EQ(j["tray"][1], 0.57);
  // Each decides the results.
  const std::string base = ScenarioFingerprint(s);
  EXPECT_NE(base, ScenarioFingerprint(ServiceOf(Replace(kService, "shifts: 4", "shifts: 5"))));
  EXPECT_NE(base, ScenarioFingerprint(ServiceOf(Replace(kService, "[90, 60]", "[90, 61]"))));
  EXPECT_NE(base, ScenarioFingerprint(ServiceOf(Replace(kService, "at_s: 8,", "at_s: 9,"))));
  EXPECT_NE(base, ScenarioFingerprint(ServiceOf(Replace(kService, "0.57, 0.06]", "0.58, 0.06]"))));
  EXPECT_TRUE(ServiceSpecJson(ServiceOf(kGood)).empty());
}

TEST(ScenarioTest, UnreachableLocationsAreNamedWithTheirLine) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(Replace(kGood, "0.75, 0.0, 0.072", "1.30, 0.0, 0.072"), "far.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_FALSE(CheckReachable(*s, &error));
  EXPECT_THAT(error, AllOf(StartsWith("far.yaml:7: locations[1]: (1.3, 0) m"), HasSubstr("is not reachable"),
                           HasSubstr("x in [")));
  // A location at the edge is unreachable once the placement radius grows it.
  s = ParseScenario(Replace(kGood, "0.75, 0.0, 0.072", "0.95, 0.0, 0.072"), "edge.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_FALSE(CheckReachable(*s, &error));
  EXPECT_THAT(error, HasSubstr("grown by perturb.position_m"));
  // And a z that is not the grill.
  s = ParseScenario(Replace(kGood, "0.75, 0.0, 0.072", "0.75, 0.0, 0.2"), "z.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_FALSE(CheckReachable(*s, &error));
  EXPECT_THAT(error, AllOf(HasSubstr("locations[1]: z = 0.2 m is not the grill height"), HasSubstr("allowed")));
}

TEST(ScenarioTest, UnreachableWaypointsAreNamedWithTheirLine) {
  const std::string translate = R"(name: w
behavior: translate
waypoints:
  - [0.70, -0.30, 0.13]
  - WAYPOINT
)";
  std::string error;
  std::optional<Scenario> s = ParseScenario(Replace(translate, "WAYPOINT", "[1.2, 0.0, 0.1]"), "box.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_FALSE(CheckReachable(*s, &error));
  EXPECT_THAT(error, StartsWith("box.yaml:5: waypoints[1]: (1.2, 0, 0.1) m is outside the spatula's workspace box ["));
  // Inside the box, beyond the arm.
  s = ParseScenario(Replace(translate, "WAYPOINT", "[1.0, 0.75, 0.95]"), "far.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_FALSE(CheckReachable(*s, &error));
  EXPECT_THAT(error, StartsWith("far.yaml:5: waypoints[1]: (1, 0.75, 0.95) m is not reachable with the blade flat "
                                "(inverse kinematics: "));
}

TEST(ScenarioTest, PlannerSettingsReadAndAreChecked) {
  const std::string with = std::string(kGood) +
                           "planner:\n  flip_max_height_m: 0.3\n  flip_contact_fraction: 0.65\n  scoop_press_m: 0.0015\n";
  std::string error;
  const std::optional<Scenario> s = ParseScenario(with, "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  ASSERT_TRUE(s->planner.flip_max_height_m.has_value());
  EXPECT_DOUBLE_EQ(*s->planner.flip_max_height_m, 0.3);
  EXPECT_DOUBLE_EQ(*s->planner.flip_contact_fraction, 0.65);
  EXPECT_DOUBLE_EQ(*s->planner.scoop_press_m, 0.0015);
  const std::optional<Scenario> plain = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(plain.has_value());
  EXPECT_FALSE(plain->planner.flip_max_height_m.has_value());
  // They decide the results, so --resume must tell the two apart.
  EXPECT_NE(ScenarioFingerprint(*s), ScenarioFingerprint(*plain));
  EXPECT_THAT(ErrorOf(Replace(with, "flip_max_height_m: 0.3", "flip_max_height_m: 0.05")),
              StartsWith("bad.yaml:15:22: planner.flip_max_height_m: flip_max_height_m = 0.05 m is out of range [0.15, 1] m"));
  EXPECT_THAT(ErrorOf(Replace(with, "flip_contact_fraction", "flip_contact_fractoin")),
              AllOf(HasSubstr("planner.flip_contact_fractoin: unknown key"),
                    HasSubstr("did you mean 'flip_contact_fraction'?")));
  EXPECT_THAT(ErrorOf(Replace(with, "scoop_press_m: 0.0015", "scoop_press_m: 0.01")),
              HasSubstr("planner.scoop_press_m: scoop_press_m = 0.01 m is out of range [0, 0.005] m"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner: 0.3\n"), HasSubstr("planner: expected a mapping"));
}

TEST(ScenarioTest, PlannerCostReadsAndReachesTheOptions) {
  std::string error;
  const std::optional<Scenario> paper =
      ParseScenario(std::string(kGood) + "planner:\n  cost: paper\n", "good.yaml", &error);
  ASSERT_TRUE(paper.has_value()) << error;
  ASSERT_TRUE(paper->planner.cost.has_value());
  EXPECT_EQ(*paper->planner.cost, planner::CostModel::kPaper);
  EXPECT_EQ(ScenarioPlannerOptions(paper->planner).cost, planner::CostModel::kPaper);
  EXPECT_EQ(PlannerSpecJson(paper->planner, false).dump(), R"({"cost":"paper"})");
  const std::optional<Scenario> weights = ParseScenario(
      std::string(kGood) + "planner:\n  velocity_weight: 7\n  time_weight: 1200\n", "good.yaml", &error);
  ASSERT_TRUE(weights.has_value()) << error;
  const planner::PlannerOptions o = ScenarioPlannerOptions(weights->planner);
  EXPECT_EQ(o.cost, planner::CostModel::kNatural);
  EXPECT_DOUBLE_EQ(o.velocity_weight, 7);
  EXPECT_DOUBLE_EQ(o.time_weight, 1200);
  // Unset keys keep the library's defaults.
  const std::optional<Scenario> plain = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(plain.has_value());
  const planner::PlannerOptions defaults;
  EXPECT_DOUBLE_EQ(ScenarioPlannerOptions(plain->planner).velocity_weight, defaults.velocity_weight);
  EXPECT_DOUBLE_EQ(ScenarioPlannerOptions(plain->planner).flip_max_height_m, defaults.flip_max_height_m);
  EXPECT_NE(ScenarioFingerprint(*paper), ScenarioFingerprint(*plain));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  cost: cheap\n"),
              StartsWith("bad.yaml:15:9: planner.cost: expected natural or paper, got 'cheap'"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  velocity_weight: -1\n"),
              HasSubstr("planner.velocity_weight: velocity_weight = -1 is out of range [0, 1000000]"));
}

TEST(ScenarioTest, PlannerTranscriptionReadsAndReachesTheOptions) {
  std::string error;
  const std::optional<Scenario> paper =
      ParseScenario(std::string(kGood) + "planner:\n  transcription: paper\n", "good.yaml", &error);
  ASSERT_TRUE(paper.has_value()) << error;
  ASSERT_TRUE(paper->planner.transcription.has_value());
  EXPECT_EQ(ScenarioPlannerOptions(paper->planner).transcription, planner::Transcription::kPaper);
  EXPECT_EQ(PlannerSpecJson(paper->planner, false).dump(), R"({"transcription":"paper"})");
  const std::optional<Scenario> plain = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(plain.has_value()) << error;
  EXPECT_EQ(ScenarioPlannerOptions(plain->planner).transcription, planner::PlannerOptions{}.transcription);
  EXPECT_EQ(planner::PlannerOptions{}.transcription, planner::Transcription::kAuto);
  EXPECT_NE(ScenarioFingerprint(*paper), ScenarioFingerprint(*plain));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  transcription: fast\n"),
              StartsWith("bad.yaml:15:18: planner.transcription: expected paper, condensed or auto, got 'fast'"));
}

TEST(ScenarioTest, PlannerKindReadsAndNamesTheRegisteredPlanners) {
  std::string error;
  const std::optional<Scenario> task_space =
      ParseScenario(std::string(kGood) + "planner:\n  kind: task_space\n", "good.yaml", &error);
  ASSERT_TRUE(task_space.has_value()) << error;
  EXPECT_EQ(ScenarioPlannerKind(task_space->planner), "task_space");
  EXPECT_EQ(PlannerSpecJson(task_space->planner, false).dump(), R"({"kind":"task_space"})");
  const std::optional<Scenario> plain = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(plain.has_value()) << error;
  EXPECT_EQ(ScenarioPlannerKind(plain->planner), "collocation");
  // Unset, the kind is not in the fingerprint: the shipped scenarios keep theirs.
  EXPECT_EQ(PlannerSpecJson(plain->planner, false).dump(), "{}");
  EXPECT_NE(ScenarioFingerprint(*task_space), ScenarioFingerprint(*plain));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  kind: magic\n"),
              StartsWith("bad.yaml:15:9: planner.kind: expected collocation or task_space, got 'magic'"));
}

TEST(ScenarioTest, PlannerLinearSolverReadsAndReachesTheOptions) {
  std::string error;
  const std::optional<Scenario> mumps =
      ParseScenario(std::string(kGood) + "planner:\n  linear_solver: mumps\n", "good.yaml", &error);
  ASSERT_TRUE(mumps.has_value()) << error;
  ASSERT_TRUE(mumps->planner.linear_solver.has_value());
  EXPECT_EQ(ScenarioPlannerOptions(mumps->planner).solver.linear_solver, planner::LinearSolver::kMumps);
  EXPECT_EQ(PlannerSpecJson(mumps->planner, false).dump(), R"({"linear_solver":"mumps"})");
  const std::optional<Scenario> plain = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(plain.has_value()) << error;
  EXPECT_EQ(ScenarioPlannerOptions(plain->planner).solver.linear_solver, planner::LinearSolver::kAuto);
  // Unset, it is not in the scenario's JSON: older fingerprints still hold.
  EXPECT_EQ(PlannerSpecJson(plain->planner, true).count("linear_solver"), 0u);
  EXPECT_NE(ScenarioFingerprint(*mumps), ScenarioFingerprint(*plain));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  linear_solver: ma27\n"),
              StartsWith("bad.yaml:15:18: planner.linear_solver: expected mumps, dense or auto, got 'ma27'"));
}

// One table of validated quantities: a scenario file, the world
// perturbation, the flip trial's options and the planner's options reject the
// same value with the same message (the command line's tests in
// test/CMakeLists.txt pin it too).
TEST(ValidatedQuantitiesTest, EveryLayerRejectsTheSameValueWithTheSameRange) {
  std::string expected;
  ASSERT_FALSE(CheckInRange(kBladeFriction, 5, &expected));
  EXPECT_EQ(expected, "blade_friction = 5 is out of range [0.05, 2]");
  EXPECT_THAT(ErrorOf(Replace(kGood, "[0.35, 0.5]", "[0.35, 5]")), HasSubstr(expected));
  std::string error;
  sim::WorldPerturbation world;
  world.blade_friction = 5;
  EXPECT_FALSE(world.IsValid(&error));
  EXPECT_EQ(error, expected);
  trials::Belief belief;  // what the robot is told
  belief.blade_friction = 5;
  EXPECT_FALSE(belief.IsValid(&error));
  EXPECT_EQ(error, "belief: " + expected);
  planner::PlannerOptions planner;
  planner.mu = 5;  // the cone's friction is the blade's
  EXPECT_FALSE(planner.IsValid(&error));
  EXPECT_EQ(error, expected);
  // And a value every layer used to accept somewhere is now refused by all.
  world.blade_friction = belief.blade_friction = planner.mu = 0.02;
  EXPECT_FALSE(world.IsValid(&error));
  EXPECT_FALSE(belief.IsValid(&error));
  EXPECT_FALSE(planner.IsValid(&error));
  EXPECT_THAT(ErrorOf(Replace(kGood, "[0.35, 0.5]", "0.02")), HasSubstr("blade_friction = 0.02 is out of range"));

  // The burger's mass: the scenario's draw range and the perturbation.
  ASSERT_FALSE(CheckInRange(kBurgerMassKg, 0.6, &expected));
  EXPECT_THAT(ErrorOf(Replace(kGood, "grill_friction: 0.8", "grill_friction: 0.8\n  burger_mass_kg: [0.1, 0.6]")),
              HasSubstr(expected));
  world = {};
  world.burger_mass_kg = 0.6;
  EXPECT_FALSE(world.IsValid(&error));
  EXPECT_EQ(error, expected);

  // A planner setting: the scenario's planner key, the planner, the trial.
  ASSERT_FALSE(CheckInRange(kFlipContactFraction, 0.2, &expected));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "planner:\n  flip_contact_fraction: 0.2\n"), HasSubstr(expected));
  planner = {};
  planner.flip_contact_fraction = 0.2;
  EXPECT_FALSE(planner.IsValid(&error));
  EXPECT_EQ(error, expected);
  trials::FlipTrialOptions trial;
  trial.planner.flip_contact_fraction = 0.2;
  EXPECT_FALSE(trial.IsValid(&error));
  EXPECT_EQ(error, "planner: " + expected);
}

TEST(ScenarioTest, TextThatIsNotUtf8IsRefusedWithItsLineEvenInAComment) {
  // Latin-1 "é" (0xE9), as an editor in another encoding saves it.
  EXPECT_THAT(ErrorOf(Replace(kGood, "vision: false\n", "vision: false\n# caf\xe9\n")),
              AllOf(StartsWith("bad.yaml:14:6: (file): the text is not valid UTF-8 (byte 0xE9)"),
                    HasSubstr("save the file as UTF-8")));
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: t\xff")),
              StartsWith("bad.yaml:1:8: (file): the text is not valid UTF-8 (byte 0xFF)"));
  // An overlong "/" and a UTF-16 surrogate written as UTF-8.
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: \xc0\xaf")), HasSubstr("not valid UTF-8 (byte 0xC0)"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: \xed\xa0\x80")), HasSubstr("not valid UTF-8 (byte 0xED)"));
  // A UTF-16 file (yaml-cpp would read it; scenario.json could not hold it as it is).
  EXPECT_THAT(ErrorOf(std::string("\xff\xfen\0a\0", 6)),
              StartsWith("bad.yaml:1:1: (file): the text is not valid UTF-8"));
  // Real UTF-8 reads, and a byte-order mark in front is allowed.
  std::string error;
  const std::string text = "\xef\xbb\xbf" + Replace(kGood, "name: t", "name: Caf\xc3\xa9 grill \xe2\x9c\x93");
  const std::optional<Scenario> s = ParseScenario(text, "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->name, "Caf\xc3\xa9 grill \xe2\x9c\x93");
  EXPECT_NO_THROW(nlohmann::json({{"name", s->name}}).dump());
}

TEST(ScenarioTest, ControlCharactersAreRefusedInTheFileAndInQuotedText) {
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", std::string("name: t\0u", 9))),
              StartsWith("bad.yaml:1:8: (file): control character U+0000 is not allowed"));
  // yaml-cpp would take 0x04 for the end of the file and silently drop the rest.
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials: 3", "trials: 3\x04")),
              StartsWith("bad.yaml:3:10: (file): control character U+0004"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "trials: 3", "trials: \xc2\x85" "3")), HasSubstr("control character U+0085"));
  // Escapes in a quoted string make control characters too.
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: \"t\\e[2J\"")),
              StartsWith("bad.yaml:1:7: name: contains the control character U+001B; it is one line of text"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: \"a\\0b\"")),
              HasSubstr("name: contains the control character U+0000"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "name: t", "name: \"a\\nb\"")),
              HasSubstr("name: contains the control character U+000A"));
  // A description may have several lines and tabs; CRLF line ends read.
  std::string error;
  const std::optional<Scenario> s = ParseScenario(
      Replace(Replace(kGood, "name: t\n", "name: t\r\ndescription: \"one\\n\\ttwo\"\r\n"), "trials: 3", "trials:\t3"),
      "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_EQ(s->description, "one\n\ttwo");
}

TEST(ScenarioTest, EmptyHugeAndDeeplyNestedFilesAreRefusedWithALine) {
  for (const char* empty : {"", "\n\n", "# only a comment\n", "~\n"}) {
    EXPECT_THAT(ErrorOf(empty), StartsWith("bad.yaml:1:1: (file): holds no scenario")) << empty;
  }
  EXPECT_THAT(ErrorOf("---\n"), StartsWith("bad.yaml:2:1: (file): holds no scenario"));  // where the document ends
  EXPECT_THAT(ErrorOf("just text\n"), StartsWith("bad.yaml:1:1: (file): a scenario is a mapping"));
  // A file past the limit is refused before yaml-cpp reads it (which takes
  // about a second a megabyte).
  const std::string huge = std::string(kGood) + "# " + std::string(kMaxScenarioBytes, 'x') + "\n";
  EXPECT_THAT(ErrorOf(huge),
              AllOf(StartsWith("bad.yaml:14:"), HasSubstr("(file): the file is longer than 262144 bytes")));
  const std::string deep = Replace(kGood, "0.75, 0.0, 0.072", std::string(5000, '[') + "0" + std::string(5000, ']'));
  // (yaml-cpp's mark is where its scanner has read to.)
  EXPECT_THAT(ErrorOf(deep), AllOf(StartsWith("bad.yaml:8:"), HasSubstr("(YAML): lists or mappings are nested")));
  // The numbers at the edge of a double.
  EXPECT_THAT(ErrorOf(Replace(kGood, "position_m: 0.005", "position_m: 1e400")),
              StartsWith("bad.yaml:9:15: perturb.position_m: placement_radius_m = inf is not a finite number; allowed: [0, 0.05] m"));
  EXPECT_THAT(ErrorOf(Replace(kGood, "seed: 5", "seed: 99999999999999999999999")),
              StartsWith("bad.yaml:4:7: seed: expected an integer in [0, 9007199254740992]"));
}

TEST(ScenarioTest, LongValuesAreQuotedShortAndLongListsAreRefused) {
  const std::string long_value(100000, 'a');
  const std::string error = ErrorOf(Replace(kGood, "trials: 3", "trials: " + long_value));
  EXPECT_THAT(error, AllOf(StartsWith("bad.yaml:3:9: trials: expected an integer"), HasSubstr("...' (100000 bytes)")));
  EXPECT_LT(error.size(), 300u);
  // Cut on a character, not inside one: 41 + 2k bytes never meets 60.
  std::string accents = "trials: " + std::string(41, 'a');
  for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
  const std::string cut = ErrorOf(Replace(kGood, "trials: 3", accents));
  EXPECT_THAT(cut, HasSubstr("...' (241 bytes)"));
  EXPECT_EQ(FindInvalidUtf8(cut), std::string::npos) << cut;
  std::string many = "name: t\nbehavior: flip\nlocations:\n";
  for (int i = 0; i < 1001; ++i) many += "  - [0.75, 0.0, 0.072]\n";
  EXPECT_THAT(ErrorOf(many), StartsWith("bad.yaml:4:3: locations: lists 1001 points; allowed: at most 1000"));
}

TEST(ScenarioTest, ALongBehaviourOrProfileNameIsQuotedShort) {
  const std::string long_name(100000, 'j');
  const std::string behavior = ErrorOf(Replace(kGood, "behavior: flip", "behavior: " + long_name));
  EXPECT_THAT(behavior, AllOf(StartsWith("bad.yaml:2:11: behavior: 'jjj"),
                              HasSubstr("...' (100000 bytes) is not a behaviour; allowed: flip, translate, service")));
  EXPECT_LT(behavior.size(), 300u);
  const std::string realism = ErrorOf(std::string(kGood) + "realism: " + long_name + "\n");
  EXPECT_THAT(realism, HasSubstr("...' (100000 bytes) is not a realism profile; allowed: paper, ideal, industrial"));
  EXPECT_LT(realism.size(), 300u);
}

TEST(ScenarioTest, AModelThatIsNotAFileIsRefusedWithoutThrowing) {
  EXPECT_THAT(ErrorOf(std::string(kGood) + "model: .\n"), HasSubstr("model: . is not a regular file"));
  // A path too long for the system is "no such file", not an exception.
  EXPECT_THAT(ErrorOf(std::string(kGood) + "model: " + std::string(5000, 'm') + "\n"),
              AllOf(StartsWith("bad.yaml:14:8: model: no such file"), HasSubstr("File name too long")));
}

TEST(ScenarioTest, ReadingAFileStopsPastTheLimit) {
  std::string error;
  EXPECT_FALSE(ReadScenarioText(std::filesystem::temp_directory_path().string(), &error).has_value());
  EXPECT_THAT(error, HasSubstr("cannot read the scenario file: it is a folder"));
  EXPECT_FALSE(LoadScenario("no/such/file.yaml", &error).has_value());
  EXPECT_THAT(error, StartsWith("no/such/file.yaml: cannot read the scenario file"));
  // An endless device is read up to one byte past the limit, then refused.
  const std::optional<std::string> zeros = ReadScenarioText("/dev/zero", &error);
  ASSERT_TRUE(zeros.has_value()) << error;
  EXPECT_EQ(zeros->size(), kMaxScenarioBytes + 1);
  EXPECT_FALSE(LoadScenario("/dev/zero", &error).has_value());
  EXPECT_THAT(error, StartsWith("/dev/zero:1:262145: (file): the file is longer than 262144 bytes"));
}

TEST(ScenarioTest, TheShippedScenariosAreValidAndReachable) {
  for (const char* name : {"table1.yaml", "table1_low_flip.yaml", "table1_task_space.yaml", "grid_task_space.yaml", "stress.yaml",
                           "translate.yaml", "smoke.yaml", "service.yaml", "service_small.yaml"}) {
    const std::string path = FindResource(std::string("scenarios/") + name);
    std::string error;
    const std::optional<Scenario> s = LoadScenario(path, &error);
    ASSERT_TRUE(s.has_value()) << error;
    EXPECT_TRUE(CheckReachable(*s, &error)) << error;
  }
  std::string error;
  const std::optional<Scenario> table1 =
      LoadScenario(FindResource("scenarios/table1.yaml"), &error);
  ASSERT_TRUE(table1.has_value());
  EXPECT_EQ(table1->locations.size(), 10u);
  EXPECT_EQ(DrawTrials(*table1).size(), 100u);
  // The draws are part of the results' contract: the same file and seed give
  // the same trials on every machine and in every version (these are trial
  // 0's of a recorded Table I run).
  const TrialSpec first = DrawTrials(*table1).front();
  EXPECT_EQ(first.seed, 11216985466959769550ull);
  EXPECT_DOUBLE_EQ(first.world.blade_friction, 0.4726544161710534);
  EXPECT_DOUBLE_EQ(first.offset_m.x(), -0.004469307221626786);
}

TEST(DrawTrialsTest, DrawsAreSeededWithinTheirRangesAndIndependentOfEachOther) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  const std::vector<TrialSpec> a = DrawTrials(*s), b = DrawTrials(*s);
  ASSERT_EQ(a.size(), 6u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, static_cast<int>(i));
    EXPECT_EQ(a[i].location_index, static_cast<int>(i / 3));
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].offset_m, b[i].offset_m);
    EXPECT_LE(a[i].offset_m.norm(), 0.005);
    EXPECT_LE(std::abs(a[i].world.grill_height_offset_m), 0.001);
    EXPECT_GE(a[i].world.blade_friction, 0.35);
    EXPECT_LE(a[i].world.blade_friction, 0.5);
    EXPECT_DOUBLE_EQ(a[i].world.grill_friction, 0.8);
    EXPECT_TRUE(std::isnan(a[i].world.burger_mass_kg));  // not perturbed: the model's
    for (size_t j = 0; j < i; ++j) EXPECT_NE(a[i].seed, a[j].seed);
  }
  // Another seed, other draws.
  s->seed = 6;
  EXPECT_NE(DrawTrials(*s)[0].offset_m, a[0].offset_m);
  // Adding a perturbation leaves the others' draws as they were.
  s->seed = 5;
  s->perturb.burger_mass_kg = Range{0.09, 0.13};
  const std::vector<TrialSpec> c = DrawTrials(*s);
  EXPECT_EQ(c[2].offset_m, a[2].offset_m);
  EXPECT_EQ(c[2].world.blade_friction, a[2].world.blade_friction);
  EXPECT_GE(c[2].world.burger_mass_kg, 0.09);
}

TEST(ReportTest, CountsEachJudgePerLocationLikeTableI) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(kGood, "good.yaml", &error);
  ASSERT_TRUE(s.has_value()) << error;
  auto record = [](int trial, int loc, bool scoop, bool pickup, bool flip) {
    nlohmann::json j = {{"trial", trial}, {"location_index", loc}, {"status", "ok"}};
    j["scoop"]["success"] = scoop;
    j["pickup"]["success"] = pickup;
    j["flip"] = {{"success", flip}, {"offset_x_m", 0.01}, {"offset_y_m", -0.02}};
    j["flip_paper"]["success"] = flip;
    j["failed_stage"] = flip ? nlohmann::json() : nlohmann::json(scoop ? (pickup ? "flip" : "pickup") : "scoop");
    j["planning"] = {{{"name", "go_to"}, {"solve_time_s", 0.5}}, {{"name", "flip"}, {"solve_time_s", 1.0}}};
    return j;
  };
  const std::vector<nlohmann::json> trials = {record(4, 1, true, true, false), record(0, 0, true, true, true),
                                              record(1, 0, false, false, false), record(3, 1, true, false, false),
                                              nlohmann::json{{"trial", 5}, {"location_index", 1},
                                                             {"status", "plan_failed"}, {"failed_stage", "planning"}}};
  const nlohmann::json r = BuildReport(*s, trials);
  ASSERT_EQ(r["locations"].size(), 2u);
  EXPECT_EQ(r["locations"][0]["trials"], 2);
  EXPECT_EQ(r["locations"][0]["scoop"], 1);
  EXPECT_EQ(r["locations"][0]["flip"], 1);
  EXPECT_EQ(r["locations"][1]["trials"], 3);
  EXPECT_EQ(r["locations"][1]["scoop"], 2);
  EXPECT_EQ(r["locations"][1]["pickup"], 1);
  EXPECT_EQ(r["locations"][1]["flip"], 0);
  EXPECT_EQ(r["locations"][1]["plan_failed"], 1);
  EXPECT_EQ(r["totals"]["trials"], 5);
  EXPECT_EQ(r["totals"]["flip"], 1);
  EXPECT_EQ(r["trials_expected"], 6);
  EXPECT_EQ(r["failures_by_stage"]["pickup"], 1);
  EXPECT_DOUBLE_EQ(r["planning_time_s"]["per_trial"]["median"].get<double>(), 1.5);
  EXPECT_EQ(r["planning_time_s"]["segment_order"][0], "go_to");
  const std::string md = ReportMarkdown(r);
  EXPECT_THAT(md, HasSubstr("| (+0.64, -0.33, 0.073) | 1/2 (9.5-90.5 %) | 1/2 (9.5-90.5 %) | 1/2 (9.5-90.5 %) | "
                            "1/2 (9.5-90.5 %) | scoop 1 |"));
  EXPECT_THAT(md, HasSubstr("| **total** | **3/5 (23.1-88.2 %)** | **2/5 (11.8-76.9 %)** | **1/5 (3.6-62.4 %)** | "
                            "**1/5 (3.6-62.4 %)** | |"));
  EXPECT_THAT(ReportCsv(r), HasSubstr("1,0.75,0,0.072,3,2,1,0,0,1,0.2076"));
}

}  // namespace
}  // namespace spatula::scenarios

namespace spatula::scenarios {
namespace {

std::optional<Scenario> Parse(const std::string& text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "s.yaml", &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s;
}

TEST(ScenarioBeliefTest, TheDefaultBeliefIsTheLowEndOfTheBladeRangeAndTheRowsGrill) {
  const std::optional<Scenario> s = Parse(kGood);
  ASSERT_TRUE(s);
  const trials::Belief b0 = TrialBelief(*s, 0), b1 = TrialBelief(*s, 1);
  EXPECT_DOUBLE_EQ(b0.blade_friction, 0.35);  // perturb.blade_friction: [0.35, 0.5]
  EXPECT_DOUBLE_EQ(b0.grill_height_m, 0.073);
  EXPECT_DOUBLE_EQ(b1.grill_height_m, 0.072);
  // The rest: the model's (NaN until a trial resolves it).
  EXPECT_TRUE(std::isnan(b0.grill_friction));
  EXPECT_TRUE(std::isnan(b0.burger_mass_kg));
  EXPECT_TRUE(std::isnan(b0.burger_thickness_m));
  // A scenario without a blade range believes the model's blade.
  const std::optional<Scenario> none = Parse(Replace(kGood, "  blade_friction: [0.35, 0.5]\n", ""));
  ASSERT_TRUE(none);
  EXPECT_TRUE(std::isnan(TrialBelief(*none, 0).blade_friction));
}

TEST(ScenarioBeliefTest, ABeliefSectionSetsEachValue) {
  const std::optional<Scenario> s =
      Parse(std::string(kGood) + "belief:\n  blade_friction: 0.3\n  grill_friction: 0.6\n  burger_mass_kg: 0.1\n"
                                 "  burger_diameter_m: 0.1\n  burger_thickness_m: 0.014\n  grill_height_m: 0.0725\n");
  ASSERT_TRUE(s);
  const trials::Belief b = TrialBelief(*s, 0);
  EXPECT_DOUBLE_EQ(b.blade_friction, 0.3);
  EXPECT_DOUBLE_EQ(b.grill_friction, 0.6);
  EXPECT_DOUBLE_EQ(b.burger_mass_kg, 0.1);
  EXPECT_DOUBLE_EQ(b.burger_diameter_m, 0.1);
  EXPECT_DOUBLE_EQ(b.burger_thickness_m, 0.014);
  EXPECT_DOUBLE_EQ(b.grill_height_m, 0.0725);  // for every row
  EXPECT_DOUBLE_EQ(TrialBelief(*s, 1).grill_height_m, 0.0725);
  // It is part of what --resume checks.
  EXPECT_NE(ScenarioFingerprint(*s), ScenarioFingerprint(*Parse(kGood)));

  EXPECT_THAT(ErrorOf(std::string(kGood) + "belief:\n  blade_friction: 7\n"),
              StartsWith("bad.yaml:15:19: belief.blade_friction: blade_friction = 7 is out of range [0.05, 2]"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "belief:\n  blade_fricton: 0.3\n"),
              AllOf(HasSubstr("belief.blade_fricton: unknown key (did you mean 'blade_friction'?)"),
                    HasSubstr("allowed: blade_friction, grill_friction")));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "belief: 0.3\n"), HasSubstr("belief: expected a mapping, got '0.3'"));
}

TEST(ScenarioRealismTest, ProfilesByNameAndOverrides) {
  const std::optional<Scenario> by_default = Parse(kGood);
  ASSERT_TRUE(by_default);
  EXPECT_EQ(by_default->realism.name, "paper");
  const std::optional<Scenario> ideal = Parse(std::string(kGood) + "realism: ideal\n");
  ASSERT_TRUE(ideal);
  EXPECT_EQ(ideal->realism.name, "ideal");
  EXPECT_EQ(ideal->realism.pixel_noise_grey, 0);
  EXPECT_NE(ScenarioFingerprint(*ideal), ScenarioFingerprint(*by_default));

  const std::optional<Scenario> mixed = Parse(std::string(kGood) +
                                              "realism:\n  profile: ideal\n  pixel_noise_grey: 4\n"
                                              "  control_delay_steps: [1, 3]\n  burger_thickness_m: [0.013, 0.017]\n"
                                              "  velocity_from_encoder: true\n");
  ASSERT_TRUE(mixed);
  EXPECT_EQ(mixed->realism.name, "ideal+overrides");
  EXPECT_EQ(mixed->realism.pixel_noise_grey, 4);
  EXPECT_EQ(mixed->realism.control_delay_min_steps, 1);
  EXPECT_EQ(mixed->realism.control_delay_max_steps, 3);
  EXPECT_DOUBLE_EQ(mixed->realism.burger_thickness_lo_m, 0.013);
  EXPECT_DOUBLE_EQ(mixed->realism.burger_thickness_hi_m, 0.017);
  EXPECT_TRUE(mixed->realism.velocity_from_encoder);
  EXPECT_EQ(mixed->realism.camera_position_sigma_m, 0);  // the rest is ideal's
  // Without `profile:` the overrides start from paper.
  const std::optional<Scenario> paper = Parse(std::string(kGood) + "realism:\n  pixel_noise_grey: 1\n");
  ASSERT_TRUE(paper);
  EXPECT_EQ(paper->realism.pixel_noise_grey, 1);
  EXPECT_EQ(paper->realism.camera_position_sigma_m, trials::PaperProfile().camera_position_sigma_m);

  EXPECT_THAT(ErrorOf(std::string(kGood) + "realism: perfect\n"),
              HasSubstr("realism: 'perfect' is not a realism profile; allowed: paper, ideal, industrial"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "realism:\n  pixel_noise_grey: 50\n"),
              HasSubstr("realism.pixel_noise_grey: pixel_noise_grey = 50 grey levels is out of range [0, 20]"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "realism:\n  control_delay_steps: [3, 1]\n"),
              HasSubstr("realism.control_delay_steps: [3, 1] is inverted"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "realism:\n  control_delay_steps: 11\n"),
              HasSubstr("realism.control_delay_steps: control_delay_steps = 11 is out of range [0, 10]"));
  EXPECT_THAT(ErrorOf(std::string(kGood) + "realism:\n  pixel_nose_grey: 1\n"),
              HasSubstr("unknown key (did you mean 'pixel_noise_grey'?)"));
}

TEST(ScenarioRealismTest, EachTrialDrawsFromTheProfileIntoItsTruth) {
  const std::optional<Scenario> paper = Parse(kGood);
  const std::optional<Scenario> ideal = Parse(std::string(kGood) + "realism: ideal\n");
  ASSERT_TRUE(paper && ideal);
  const std::vector<TrialSpec> p = DrawTrials(*paper), i = DrawTrials(*ideal);
  ASSERT_EQ(p.size(), i.size());
  // The scenario's own draws are the same whatever the profile...
  EXPECT_EQ(p[0].offset_m, i[0].offset_m);
  EXPECT_EQ(p[0].world.blade_friction, i[0].world.blade_friction);
  // ...and the paper profile's arm, camera and patty are in the truth.
  EXPECT_NE(p[0].world.link_mass_scale[0], 1.0);
  EXPECT_NE(p[0].world.camera_offset_m, Eigen::Vector3d::Zero());
  EXPECT_FALSE(std::isnan(p[0].world.burger_thickness_m));
  EXPECT_GE(p[0].realism.sensing.control_delay_steps, 1);
  EXPECT_EQ(i[0].world.link_mass_scale[0], 1.0);
  EXPECT_EQ(i[0].world.camera_offset_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(i[0].realism.sensing.control_delay_steps, 0);
  // Deterministic: the same scenario draws the same.
  EXPECT_EQ(DrawTrials(*paper)[1].world.link_mass_scale, p[1].world.link_mass_scale);
}

}  // namespace
}  // namespace spatula::scenarios
