// spatula sweep (scenarios/sweep.h): the sweep's fields and levels as the
// file and --vary give them, common random numbers across levels, and
// tiny sweeps end to end against plain runs.
#include "scenarios/sweep.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/record_compare.h"
#include "scenarios/run_log.h"
#include "scenarios/runner.h"
#include "trials/realism.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// One location, ideal world, no camera: the point is the sweep, not the cell.
std::string Tiny(int trials = 1, const std::string& realism = "ideal") {
  return "name: tiny\nbehavior: flip\ntrials: " + std::to_string(trials) +
         "\nseed: 3\nlocations:\n  - [0.75, 0.00, 0.072]\n"
         "perturb:\n  position_m: 0.004\n  blade_friction: [0.35, 0.5]\n  grill_friction: [0.7, 0.9]\n"
         "  burger_mass_kg: [0.09, 0.13]\nrealism: " + realism + "\nvision: false\n";
}
const std::string kTiny = Tiny();

Scenario Parse(const std::string& text) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(text, "t.yaml", &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s.value_or(Scenario{});
}

std::string ParseError(const std::string& text) {
  std::string error;
  EXPECT_FALSE(ParseScenario(text, "t.yaml", &error).has_value());
  return error;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("sweep_test_" + name);
  fs::remove_all(dir);
  return dir;
}

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::vector<nlohmann::json> Records(const fs::path& log) {
  std::string error;
  std::vector<nlohmann::json> records = ReadRunLog(log.string(), "trial", &error);
  EXPECT_TRUE(error.empty()) << error;
  std::sort(records.begin(), records.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["trial"] < b["trial"]; });
  return records;
}

// The record without its wall-clock fields (the only ones that differ between runs).
RunOptions Options(const fs::path& dir) {
  RunOptions o;
  o.out_dir = dir.string();
  o.jobs = 2;
  o.progress = false;
  return o;
}

TEST(SweepTest, FileLevelsAreRead) {
  const Scenario s = Parse(kTiny +
                           "sweep:\n  vary:\n    realism.control_delay_steps: [0, 4]\n"
                           "    perturb.blade_friction: [0.3, [0.4, 0.6]]\n");
  ASSERT_EQ(s.sweep.size(), 2u);
  EXPECT_EQ(s.sweep[0].path, "realism.control_delay_steps");
  EXPECT_EQ(s.sweep[1].levels, (std::vector<std::string>{"0.3", "[0.4, 0.6]"}));
  std::vector<SweepCell> cells;
  std::string error;
  ASSERT_TRUE(SweepCells(s, &cells, &error)) << error;
  ASSERT_EQ(cells.size(), 4u);
  // The first field outermost; each cell is the scenario with its levels set.
  EXPECT_EQ(cells[1].levels, (std::vector<std::string>{"0", "[0.4, 0.6]"}));
  EXPECT_EQ(cells[2].scenario.realism.control_delay_min_steps, 4);
  EXPECT_DOUBLE_EQ(cells[1].scenario.perturb.blade_friction->hi, 0.6);
  EXPECT_DOUBLE_EQ(cells[2].scenario.perturb.blade_friction->hi, 0.3);
}

TEST(SweepTest, TheSweepIsNotInTheFingerprint) {
  const Scenario plain = Parse(kTiny);
  const Scenario swept = Parse(kTiny + "sweep:\n  vary:\n    perturb.blade_friction: [0.3]\n");
  EXPECT_EQ(ScenarioFingerprint(plain), ScenarioFingerprint(swept));
}

TEST(SweepTest, ABadLevelIsReportedWhereItIsWritten) {
  const std::string error =
      ParseError(kTiny + "sweep:\n  vary:\n    perturb.blade_friction: [0.3, 9]\n");
  EXPECT_THAT(error, HasSubstr("t.yaml:16:35: sweep.vary.perturb.blade_friction[1]"));
  EXPECT_THAT(error, HasSubstr("out of range [0.05, 2]"));
}

TEST(SweepTest, ABadFieldPathNamesTheAllowedPaths) {
  const std::string error = ParseError(kTiny + "sweep:\n  vary:\n    perturb.blade_frict: [0.3]\n");
  EXPECT_THAT(error, HasSubstr("t.yaml:16:5: sweep.vary: perturb.blade_frict: not a field a sweep may vary"));
  EXPECT_THAT(error, HasSubstr("did you mean 'perturb.blade_friction'?"));
  EXPECT_THAT(error, HasSubstr("allowed: perturb.position_m"));
  EXPECT_THAT(ParseError(kTiny + "sweep:\n  vary:\n    trials: [1, 2]\n"),
              HasSubstr("trials: not a field a sweep may vary"));
}

TEST(SweepTest, AtMostTwoFieldsInTheFile) {
  EXPECT_THAT(ParseError(kTiny +
                         "sweep:\n  vary:\n    perturb.blade_friction: [0.3]\n    planner.time_weight: [1]\n"
                         "    realism.control_delay_steps: [0]\n"),
              HasSubstr("sweep.vary: a sweep varies 1 or 2 fields, got 3"));
  EXPECT_THAT(ParseError(kTiny + "sweep:\n  vary:\n    perturb.blade_friction: []\n"),
              HasSubstr("sweep.vary.perturb.blade_friction: expected a list of levels"));
}

TEST(SweepTest, VaryFlagAddsOrReplacesAFieldOfTheFile) {
  Scenario s = Parse(kTiny + "sweep:\n  vary:\n    perturb.blade_friction: [0.3]\n");
  std::string error;
  ASSERT_TRUE(AddVaryFlag("perturb.blade_friction=0.2,[0.4, 0.6],0.8", &s, &error)) << error;
  ASSERT_EQ(s.sweep.size(), 1u);
  EXPECT_EQ(s.sweep[0].levels, (std::vector<std::string>{"0.2", "[0.4, 0.6]", "0.8"}));
  ASSERT_TRUE(AddVaryFlag("realism.control_delay_steps=0,8", &s, &error)) << error;
  ASSERT_EQ(s.sweep.size(), 2u);
  // A third field, from the file and the flags together, is refused and changes nothing.
  EXPECT_FALSE(AddVaryFlag("planner.time_weight=1,2", &s, &error));
  EXPECT_THAT(error, HasSubstr("--vary planner.time_weight: a sweep varies at most 2 fields"));
  EXPECT_THAT(error, HasSubstr("perturb.blade_friction, realism.control_delay_steps, planner.time_weight"));
  EXPECT_EQ(s.sweep.size(), 2u);
}

TEST(SweepTest, VaryFlagRefusesABadFieldOrLevel) {
  Scenario s = Parse(kTiny);
  std::string error;
  EXPECT_FALSE(AddVaryFlag("realism.control_delay_step=0,2", &s, &error));
  EXPECT_THAT(error, HasSubstr("--vary realism.control_delay_step: not a field a sweep may vary"));
  EXPECT_THAT(error, HasSubstr("did you mean 'realism.control_delay_steps'?"));
  EXPECT_FALSE(AddVaryFlag("realism.control_delay_steps=0,20", &s, &error));
  EXPECT_THAT(error, HasSubstr("--vary realism.control_delay_steps"));
  EXPECT_THAT(error, HasSubstr("[0, 10]"));
  EXPECT_FALSE(AddVaryFlag("perturb.blade_friction", &s, &error));
  EXPECT_THAT(error, HasSubstr("expected FIELD=LEVEL,LEVEL,..."));
  EXPECT_TRUE(s.sweep.empty());
}

// Common random numbers: trial i draws the same placement, the same
// perturbations not varied and the same realism draw at every level, when
// a level is a fixed value and another a range.
TEST(SweepTest, ATrialDrawsTheSameAtEveryLevel) {
  Scenario base = Parse(Tiny(4, "paper"));
  std::string error;
  ASSERT_TRUE(AddVaryFlag("perturb.blade_friction=0.3,[0.2, 0.9]", &base, &error)) << error;
  ASSERT_TRUE(AddVaryFlag("realism.control_delay_steps=0,[0, 8]", &base, &error)) << error;
  std::vector<SweepCell> cells;
  ASSERT_TRUE(SweepCells(base, &cells, &error)) << error;
  ASSERT_EQ(cells.size(), 4u);
  auto realism_json = [](const Scenario& s, const TrialSpec& t) {
    nlohmann::json j = trials::RealismToJson(s.realism, t.realism);
    j.erase("profile");
    j.erase("control_delay_steps");
    return j;
  };
  for (int i = 0; i < NumTrials(base); ++i) {
    const TrialSpec a = DrawTrial(cells[0].scenario, i);
    for (size_t c = 1; c < cells.size(); ++c) {
      const TrialSpec b = DrawTrial(cells[c].scenario, i);
      EXPECT_EQ(a.seed, b.seed);
      EXPECT_EQ(a.offset_m, b.offset_m) << "trial " << i << ", cell " << c;
      EXPECT_EQ(a.world.grill_friction, b.world.grill_friction);
      EXPECT_EQ(a.world.burger_mass_kg, b.world.burger_mass_kg);
      EXPECT_EQ(a.world.link_mass_scale, b.world.link_mass_scale);
      EXPECT_EQ(realism_json(cells[0].scenario, a), realism_json(cells[c].scenario, b));
    }
    // The varied fields do change: the sweep is not a no-op.
    EXPECT_EQ(a.world.blade_friction, 0.3);
    EXPECT_EQ(a.realism.sensing.control_delay_steps, 0);
  }
}

TEST(SweepTest, OneFieldSweepWritesACellPerLevel) {
  const fs::path dir = FreshDir("one");
  Scenario s = Parse(kTiny);
  std::string error;
  ASSERT_TRUE(AddVaryFlag("perturb.blade_friction=0.3,0.5", &s, &error)) << error;
  ASSERT_EQ(RunSweep(s, kTiny, Options(dir), &error), 0) << error;
  for (const char* f : {"sweep_spec.json", "sweep.json", "sweep.csv", "sweep.md"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const nlohmann::json r = ReadJson(dir / "sweep.json");
  ASSERT_EQ(r["cells"].size(), 2u);
  for (const nlohmann::json& c : r["cells"]) {
    EXPECT_EQ(c["trials"], 1);
    EXPECT_EQ(Records(dir / c["dir"].get<std::string>() / "trials.jsonl").size(), 1u);
    const nlohmann::json& flip = c["stages"]["flip"];
    EXPECT_LE(flip["lo"].get<double>(), flip["rate"].get<double>());
    EXPECT_GE(flip["hi"].get<double>(), flip["rate"].get<double>());
  }
  // Each cell ran with its own level.
  EXPECT_EQ(Records(dir / "cell_01" / "trials.jsonl")[0]["perturbation"]["blade_friction"], 0.5);
  std::ifstream csv(dir / "sweep.csv");
  const std::string text((std::istreambuf_iterator<char>(csv)), {});
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  std::ifstream md(dir / "sweep.md");
  EXPECT_THAT(std::string((std::istreambuf_iterator<char>(md)), {}),
              HasSubstr("Wilson score 95 % interval"));
}

TEST(SweepTest, TwoFieldSweepWritesEveryCombination) {
  const fs::path dir = FreshDir("two");
  Scenario s = Parse(kTiny);
  std::string error;
  ASSERT_TRUE(AddVaryFlag("perturb.blade_friction=0.3,0.5", &s, &error)) << error;
  ASSERT_TRUE(AddVaryFlag("planner.flip_max_height_m=0.3,0.4", &s, &error)) << error;
  ASSERT_EQ(RunSweep(s, kTiny, Options(dir), &error), 0) << error;
  const nlohmann::json r = ReadJson(dir / "sweep.json");
  ASSERT_EQ(r["fields"].size(), 2u);
  ASSERT_EQ(r["cells"].size(), 4u);
  EXPECT_EQ(r["cells"][3]["levels"], (nlohmann::json{"0.5", "0.4"}));
  for (int c = 0; c < 4; ++c) EXPECT_EQ(Records(dir / r["cells"][c]["dir"].get<std::string>() / "trials.jsonl").size(), 1u);
  // Another sweep in DIR is refused, and so is the same without --resume.
  EXPECT_EQ(RunSweep(s, kTiny, Options(dir), &error), 2);
  EXPECT_THAT(error, HasSubstr("pass --resume"));
  Scenario other = s;
  ASSERT_TRUE(AddVaryFlag("perturb.blade_friction=0.3,0.6", &other, &error)) << error;
  RunOptions resume = Options(dir);
  resume.resume = true;
  EXPECT_EQ(RunSweep(other, kTiny, resume, &error), 2);
  EXPECT_THAT(error, HasSubstr("is from another sweep"));
}

// A sweep of one level is the plain run of the scenario with that level
// written in: the same trials, bit for bit, wall-clock fields aside.
TEST(SweepTest, OneLevelSweepIsThePlainRun) {
  const fs::path sweep_dir = FreshDir("one_level"), run_dir = FreshDir("one_level_run");
  const std::string text = Tiny(2);
  Scenario s = Parse(text + "sweep:\n  vary:\n    perturb.blade_friction: [[0.35, 0.5]]\n");
  std::string error;
  ASSERT_EQ(RunSweep(s, text, Options(sweep_dir), &error), 0) << error;
  ASSERT_EQ(RunScenario(Parse(text), text, Options(run_dir), &error), 0) << error;
  const std::vector<nlohmann::json> swept = Records(sweep_dir / "cell_00" / "trials.jsonl");
  const std::vector<nlohmann::json> plain = Records(run_dir / "trials.jsonl");
  ASSERT_EQ(swept.size(), 2u);
  ASSERT_EQ(plain.size(), 2u);
  for (size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(ComparableRecord(swept[i]), ComparableRecord(plain[i])) << i;
}

}  // namespace
}  // namespace spatula::scenarios
