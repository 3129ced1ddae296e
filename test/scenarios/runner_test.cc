// The runner: the same results whatever --jobs, a killed run resumed to the
// same records, a hung trial recorded as failed while the run goes on, and
// DIR left alone on bad use.
#include "scenarios/runner.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/dense_kkt.h"
#include "scenarios/record_compare.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const char* kTiny = R"(name: tiny
behavior: flip
trials: 2
seed: 3
locations:
  - [0.73, -0.18, 0.072]
perturb:
  position_m: 0.004
  grill_height_m: 0.001
  blade_friction: [0.38, 0.45]
  grill_friction: [0.75, 0.85]
  burger_mass_kg: [0.10, 0.12]
  burger_diameter_m: [0.098, 0.102]
vision: true
)";

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("spatula_runner_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

std::vector<nlohmann::json> Records(const fs::path& dir) {
  std::vector<nlohmann::json> out;
  std::ifstream in(dir / "trials.jsonl");
  std::string line;
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  std::sort(out.begin(), out.end(),
            [](const nlohmann::json& a, const nlohmann::json& b) { return a["trial"] < b["trial"]; });
  return out;
}

// Wall-clock and CPU-time measurements differ between runs; everything
// else must not.
nlohmann::json WithoutTimes(const nlohmann::json& j) { return ComparableRecord(j); }

class RunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    scenario_ = new Scenario(*ParseScenario(kTiny, "tiny.yaml", &error));
    one_job_ = new fs::path(TempDir("jobs1"));
    RunOptions options;
    options.out_dir = one_job_->string();
    options.jobs = 1;
    options.progress = false;
    ASSERT_EQ(RunScenario(*scenario_, kTiny, options, &error), 0) << error;
  }
  static void TearDownTestSuite() {
    fs::remove_all(one_job_->parent_path());
    delete scenario_;
    delete one_job_;
  }
  static Scenario* scenario_;
  static fs::path* one_job_;
};
Scenario* RunnerTest::scenario_ = nullptr;
fs::path* RunnerTest::one_job_ = nullptr;

TEST_F(RunnerTest, WritesEveryTrialAndTheReports) {
  const std::vector<nlohmann::json> records = Records(*one_job_);
  ASSERT_EQ(records.size(), 2u);
  for (const nlohmann::json& r : records) {
    // A failed trial's record lacks the verdicts read below (and operator[]
    // on a missing key of a const json is undefined behaviour).
    ASSERT_EQ(r.value("status", std::string()), "ok") << r.dump(2);
    EXPECT_TRUE(r.contains("perturbation"));
    EXPECT_TRUE(r["scoop"].contains("success"));
    EXPECT_TRUE(r["flip"].contains("offset_x_m"));
    EXPECT_EQ(r["planning"].size(), 5u);
    // Each planned segment names the NLP that solved it: the default plans
    // every segment condensed with the dense KKT solver, and the flip in the
    // paper's transcription without it.
    for (const nlohmann::json& p : r["planning"]) {
      EXPECT_EQ(p.value("transcription", std::string()),
                p["name"] == "flip" && !planner::DenseKktAvailable() ? "paper" : "condensed")
          << p.dump();
      EXPECT_EQ(p.value("linear_solver", std::string()), planner::DenseKktAvailable() ? "dense" : "mumps")
          << p.dump();
    }
    // The forward model's aim is recorded: one predicted miss per simulated
    // flip, or none when the nominal world's pickup did not hold the burger.
    ASSERT_TRUE(r.contains("landing_aim")) << r.dump(2);
    const nlohmann::json& aim = r["landing_aim"];
    EXPECT_TRUE(aim["ran"].get<bool>()) << aim.dump();
    if (aim["predicted_miss_m"].empty()) {
      EXPECT_EQ(aim["replans"], 0) << aim.dump();
      EXPECT_THAT(aim["message"].get<std::string>(), HasSubstr("does not hold the burger")) << aim.dump();
    } else {
      EXPECT_EQ(aim["predicted_miss_m"].size(), aim["replans"].get<size_t>() + 1) << aim.dump();
    }
    // The planner was given the camera's estimate, close to the truth but not
    // it: under the paper profile the camera's calibration is off by about
    // 2 mm and 0.2 degrees (one sigma), a few millimetres on the grill.
    const double dx = r["detected"][0].get<double>() - r["true"][0].get<double>();
    EXPECT_LT(std::abs(dx), 0.012);
    EXPECT_NE(dx, 0.0);
    // Truth and belief apart: the record carries both, and the realism draw.
    ASSERT_TRUE(r.contains("belief") && r.contains("realism")) << r.dump(2);
    EXPECT_EQ(r["realism"]["profile"], "paper");
    EXPECT_EQ(r["belief"]["blade_friction"], 0.38);  // the low end of the range
    EXPECT_NE(r["belief"]["blade_friction"], r["perturbation"]["blade_friction"]);
  }
  EXPECT_NE(records[0]["perturbation"], records[1]["perturbation"]);
  for (const char* f : {"report.json", "report.csv", "report.md", "map.png", "scenario.json"}) {
    EXPECT_TRUE(fs::exists(*one_job_ / f)) << f;
  }
  std::ifstream in(*one_job_ / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  EXPECT_EQ(report["scenario"], "tiny");
  ASSERT_EQ(report["locations"].size(), 1u);
  EXPECT_EQ(report["locations"][0]["trials"], 2);
  EXPECT_EQ(report["totals"]["trials"], 2);
  // What each trial cost a core: measured in its own process, and summarised.
  for (const nlohmann::json& r : records) {
    EXPECT_GT(r["cpu_time_s"].get<double>(), 0.01) << "a trial plans and simulates for more than 10 ms";
    EXPECT_LT(r["cpu_time_s"].get<double>(), 60.0);
  }
  EXPECT_EQ(report["trial_cpu_time_s"]["count"], 2);
  int scoops = 0;
  for (const nlohmann::json& r : records) scoops += r["scoop"]["success"].get<bool>() ? 1 : 0;
  EXPECT_EQ(report["locations"][0]["scoop"], scoops);
}

TEST_F(RunnerTest, TwoJobsGiveTheSameResultsAsOne) {
  const fs::path dir = TempDir("jobs2");
  RunOptions options;
  options.out_dir = dir.string();
  options.jobs = 2;
  options.progress = false;
  std::string error;
  ASSERT_EQ(RunScenario(*scenario_, kTiny, options, &error), 0) << error;
  const std::vector<nlohmann::json> a = Records(*one_job_), b = Records(dir);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(WithoutTimes(a[i]), WithoutTimes(b[i])) << "trial " << i;
}

TEST_F(RunnerTest, AKilledRunResumesToTheSameRecords) {
  // A run killed while writing its second record: one whole line, half a line.
  const fs::path dir = TempDir("resume");
  fs::create_directories(dir);
  fs::copy_file(*one_job_ / "scenario.json", dir / "scenario.json");
  std::string first, second;
  {
    std::ifstream in(*one_job_ / "trials.jsonl");
    std::getline(in, first);
    std::getline(in, second);
  }
  {
    std::ofstream out(dir / "trials.jsonl");
    out << first << "\n" << second.substr(0, second.size() / 2);
  }
  RunOptions options;
  options.out_dir = dir.string();
  options.jobs = 2;
  options.progress = false;
  std::string error;
  EXPECT_EQ(RunScenario(*scenario_, kTiny, options, &error), 2) << "an existing run needs --resume";
  EXPECT_THAT(error, HasSubstr("--resume"));
  options.resume = true;
  ASSERT_EQ(RunScenario(*scenario_, kTiny, options, &error), 0) << error;
  const std::vector<nlohmann::json> a = Records(*one_job_), b = Records(dir);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(WithoutTimes(a[i]), WithoutTimes(b[i])) << "trial " << i;
  std::ifstream in(dir / "report.json");
  EXPECT_EQ(nlohmann::json::parse(in)["resumed_trials"], 1);

  // Resuming with another scenario is refused, and nothing changes.
  Scenario other = *scenario_;
  other.seed = 4;
  EXPECT_EQ(RunScenario(other, kTiny, options, &error), 2);
  EXPECT_THAT(error, HasSubstr("different scenario"));
  EXPECT_EQ(Records(dir).size(), 2u);
}

TEST_F(RunnerTest, AHungTrialIsRecordedAsFailedAndTheRunGoesOn) {
  Scenario hung = *scenario_;
  hung.trial_timeout_s = 0.3;  // far less than a trial takes
  const fs::path dir = TempDir("timeout");
  RunOptions options;
  options.out_dir = dir.string();
  options.jobs = 2;
  options.progress = false;
  std::string error;
  ASSERT_EQ(RunScenario(hung, kTiny, options, &error), 0) << error;
  const std::vector<nlohmann::json> records = Records(dir);
  ASSERT_EQ(records.size(), 2u);
  for (const nlohmann::json& r : records) {
    EXPECT_EQ(r["status"], "crashed");
    EXPECT_THAT(r["failure"].get<std::string>(), HasSubstr("timed out"));
  }
  std::ifstream in(dir / "report.json");
  EXPECT_EQ(nlohmann::json::parse(in)["totals"]["flip"], 0);
}

}  // namespace
}  // namespace spatula::scenarios
