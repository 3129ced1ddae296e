// spatula merge: the smoke scenario run in 4 shards and merged is the
// unsharded run (its records, report and scenario.json, the clocks aside);
// shards of another scenario, seed, fingerprint or binary are refused;
// missing and duplicated trials are named; --allow-missing says the
// reports are partial.
#include "scenarios/run_merge.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/build_info.h"
#include "common/resources.h"
#include "scenarios/json_file.h"
#include "scenarios/record_compare.h"
#include "scenarios/run_log.h"
#include "scenarios/runner.h"
#include "scenarios/service_runner.h"
#include "scenarios/scenario.h"
#include "scenarios/shard.h"
#include "scenarios/sweep.h"
#include "run_fixture.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("spatula_run_merge_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string FileText(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every record of the log `file`, sorted by its index field `key`.
std::vector<nlohmann::json> SortedLog(const fs::path& file, const std::string& key) {
  std::string error;
  std::vector<nlohmann::json> r = ReadRunLog(file.string(), key, &error);
  std::sort(r.begin(), r.end(), [&key](const auto& a, const auto& b) { return a[key] < b[key]; });
  return r;
}

// Every record of a run folder's log, by trial.
std::vector<nlohmann::json> Records(const fs::path& dir) { return SortedLog(dir / "trials.jsonl", "trial"); }

TEST(RunMergeTest, ShardedSmokeRunMergesIntoTheUnshardedRun) {
  const std::string file = FindResource("scenarios/smoke.yaml");
  std::string error;
  const std::optional<std::string> text = ReadScenarioText(file, &error);
  ASSERT_TRUE(text) << error;
  const std::optional<Scenario> scenario = ParseScenario(*text, file, &error);
  ASSERT_TRUE(scenario) << error;
  const fs::path d = TempDir("smoke");
  RunOptions options;
  options.progress = false;
  options.out_dir = (d / "whole").string();
  ASSERT_EQ(RunScenario(*scenario, *text, options, &error), 0) << error;
  constexpr int kShards = 4;  // more than smoke's trials: some shards are empty
  MergeOptions merge;
  merge.out_dir = (d / "merged").string();
  for (int k = 0; k < kShards; ++k) {
    options.out_dir = (d / ("shard-" + std::to_string(k))).string();
    options.shard = {k, kShards};
    options.resume = true;  // as the Slurm tasks run: a new folder too
    ASSERT_EQ(RunScenario(*scenario, *text, options, &error), 0) << error;
    merge.shard_dirs.push_back(options.out_dir);
  }
  MergeOutcome outcome;
  ASSERT_EQ(MergeShards(merge, &outcome, &error), 0) << error;
  EXPECT_EQ(outcome.log.written, NumTrials(*scenario));
  EXPECT_EQ(outcome.note, "");

  const std::vector<nlohmann::json> whole = Records(d / "whole"), merged = Records(d / "merged");
  ASSERT_EQ(merged.size(), whole.size());
  for (size_t i = 0; i < whole.size(); ++i) {
    EXPECT_TRUE(CompareRecords(whole[i], merged[i]).empty()) << "trial " << i;
  }
  nlohmann::json whole_report, merged_report;
  ASSERT_TRUE(ReadJsonFile(d / "whole" / "report.json", &whole_report, &error)) << error;
  ASSERT_TRUE(ReadJsonFile(d / "merged" / "report.json", &merged_report, &error)) << error;
  EXPECT_TRUE(CompareRecords(whole_report, merged_report).empty());
  EXPECT_EQ(FileText(d / "merged" / "scenario.json"), FileText(d / "whole" / "scenario.json"));
  EXPECT_FALSE(fs::exists(d / "merged" / kShardFileName));
  // The merged folder is a finished run: resuming it runs nothing and keeps its records.
  options.out_dir = merge.out_dir;
  options.shard = Shard();
  ASSERT_EQ(RunScenario(*scenario, *text, options, &error), 0) << error;
  EXPECT_EQ(Records(d / "merged").size(), whole.size());
}

// Every record of a service folder's log, by shift.
std::vector<nlohmann::json> Shifts(const fs::path& dir) { return SortedLog(dir / "shifts.jsonl", "shift"); }

TEST(RunMergeTest, ShardedServiceMergesIntoTheUnshardedService) {
  const std::string file = FindResource("scenarios/service_small.yaml");
  std::string error;
  std::optional<std::string> text = ReadScenarioText(file, &error);
  ASSERT_TRUE(text) << error;
  ASSERT_NE(text->find("shifts: 1\n"), std::string::npos);
  text->replace(text->find("shifts: 1\n"), 10, "shifts: 2\n");
  const std::optional<Scenario> scenario = ParseScenario(*text, file, &error);
  ASSERT_TRUE(scenario) << error;
  const fs::path d = TempDir("service");
  ServiceRunOptions options;
  options.progress = false;
  options.out_dir = (d / "whole").string();
  ASSERT_EQ(RunService(*scenario, *text, options, &error), 0) << error;
  MergeOptions merge;
  merge.out_dir = (d / "merged").string();
  for (int k = 0; k < 2; ++k) {
    options.out_dir = (d / ("shard-" + std::to_string(k))).string();
    options.shard = {k, 2};
    ASSERT_EQ(RunService(*scenario, *text, options, &error), 0) << error;
    merge.shard_dirs.push_back(options.out_dir);
  }
  MergeOutcome outcome;
  ASSERT_EQ(MergeShards(merge, &outcome, &error), 0) << error;
  EXPECT_EQ(outcome.log_name, "shifts.jsonl");
  const std::vector<nlohmann::json> whole = Shifts(d / "whole"), merged = Shifts(d / "merged");
  ASSERT_EQ(merged.size(), 2u);
  ASSERT_EQ(whole.size(), 2u);
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_TRUE(CompareRecords(whole[i], merged[i]).empty()) << "shift " << i;
  nlohmann::json whole_report, merged_report;
  ASSERT_TRUE(ReadJsonFile(d / "whole" / "service.json", &whole_report, &error)) << error;
  ASSERT_TRUE(ReadJsonFile(d / "merged" / "service.json", &merged_report, &error)) << error;
  EXPECT_TRUE(CompareRecords(whole_report, merged_report).empty());
}

const char* kTinySweep = R"(name: tiny-sweep
behavior: flip
trials: 2
seed: 7
locations:
  - [0.73, -0.18, 0.072]
perturb:
  position_m: 0.005
vision: false
sweep:
  vary:
    perturb.blade_friction: [0.35, 0.5]
)";

TEST(RunMergeTest, ShardedSweepMergesIntoTheUnshardedSweep) {
  std::string error;
  const std::optional<Scenario> base = ParseScenario(kTinySweep, "tiny_sweep.yaml", &error);
  ASSERT_TRUE(base) << error;
  const fs::path d = TempDir("sweep");
  RunOptions options;
  options.progress = false;
  options.out_dir = (d / "whole").string();
  ASSERT_EQ(RunSweep(*base, kTinySweep, options, &error), 0) << error;
  // 2 shards of 2 cells x 2 trials (run-wide 0..3): each cell's trials lie in both shards.
  constexpr int kShards = 2;
  MergeOptions merge;
  merge.out_dir = (d / "merged").string();
  for (int k = 0; k < kShards; ++k) {
    options.out_dir = (d / ("shard-" + std::to_string(k))).string();
    options.shard = {k, kShards};
    ASSERT_EQ(RunSweep(*base, kTinySweep, options, &error), 0) << error;
    merge.shard_dirs.push_back(options.out_dir);
  }
  ASSERT_EQ(Records(d / "shard-1" / "cell_01").size(), 1u);
  EXPECT_EQ(Records(d / "shard-1" / "cell_01")[0]["trial"], 1);  // run-wide 3
  MergeOutcome outcome;
  ASSERT_EQ(MergeShards(merge, &outcome, &error), 0) << error;
  EXPECT_TRUE(outcome.sweep);
  EXPECT_EQ(outcome.log.written, 4);
  for (const char* cell : {"cell_00", "cell_01"}) {
    const std::vector<nlohmann::json> whole = Records(d / "whole" / cell), merged = Records(d / "merged" / cell);
    ASSERT_EQ(merged.size(), whole.size()) << cell;
    for (size_t i = 0; i < whole.size(); ++i) EXPECT_TRUE(CompareRecords(whole[i], merged[i]).empty()) << cell;
  }
  EXPECT_EQ(FileText(d / "merged" / "sweep.md"), FileText(d / "whole" / "sweep.md"));
  EXPECT_EQ(FileText(d / "merged" / kSweepSpecName), FileText(d / "whole" / kSweepSpecName));
  // A shard missing: its trials are named, per cell.
  merge.shard_dirs.pop_back();
  merge.out_dir = (d / "merged_short").string();
  EXPECT_EQ(MergeShards(merge, &outcome, &error), 2);
  EXPECT_THAT(error, HasSubstr("cell_00: missing trials: 1 (1)"));
}

// A hand-written shard folder of a 4-trial scenario.
struct FixtureShard {
  std::string name = "tiny";
  uint64_t seed = 3;
  std::string fingerprint;  // empty: the scenario's
  std::string digest;       // empty: this build's
};

const char* kTinyText = R"(name: NAME
behavior: flip
trials: 4
seed: SEED
locations:
  - [0.73, -0.18, 0.072]
)";

void WriteShard(const fs::path& dir, Shard shard, const FixtureShard& f = {}) {
  fs::create_directories(dir);
  std::string text = kTinyText;
  text.replace(text.find("NAME"), 4, f.name);
  text.replace(text.find("SEED"), 4, std::to_string(f.seed));
  std::string error;
  const std::optional<Scenario> s = ParseScenario(text, "tiny.yaml", &error);
  ASSERT_TRUE(s) << error;
  const nlohmann::json meta = {{"scenario", s->name}, {"file", "tiny.yaml"},
                               {"fingerprint", f.fingerprint.empty() ? ScenarioFingerprint(*s) : f.fingerprint},
                               {"text", text}};
  std::ofstream(dir / "scenario.json") << meta.dump(2);
  nlohmann::json sj = ShardJson(shard, 0);
  if (!f.digest.empty()) sj["build"]["executable_digest"] = f.digest;
  std::ofstream(dir / kShardFileName) << sj.dump(2);
  std::ofstream log(dir / "trials.jsonl");
  for (int i = shard.index; i < NumTrials(*s); i += shard.count) {
    log << test::FixtureRecord(i, {0, ""}, 3).dump() << "\n";
  }
}

// Merges `dirs` into a new folder; the exit status and the error.
int Merge(const fs::path& d, const std::vector<fs::path>& dirs, std::string* error, bool allow_missing = false,
          MergeOutcome* outcome = nullptr) {
  MergeOptions m;
  m.out_dir = (d / "out").string();
  fs::remove_all(m.out_dir);
  for (const fs::path& p : dirs) m.shard_dirs.push_back(p.string());
  m.allow_missing = allow_missing;
  MergeOutcome ignored;
  return MergeShards(m, outcome ? outcome : &ignored, error);
}

TEST(RunMergeTest, RefusesShardsOfAnotherScenarioSeedFingerprintOrBinary) {
  const fs::path d = TempDir("foreign");
  WriteShard(d / "s0", {0, 2});
  const std::vector<std::pair<FixtureShard, std::string>> cases = {
      {{"other", 3, "", ""}, "another scenario (other)"},
      {{"tiny", 4, "", ""}, "another seed (4)"},
      {{"tiny", 3, "edited", ""}, "another fingerprint"},
      {{"tiny", 3, "", "0123456789abcdef"}, "another binary"},
  };
  for (const auto& [foreign, message] : cases) {
    WriteShard(d / "s1", {1, 2}, foreign);
    std::string error;
    EXPECT_EQ(Merge(d, {d / "s0", d / "s1"}, &error), 2) << message;
    EXPECT_THAT(error, HasSubstr(message));
    EXPECT_FALSE(fs::exists(d / "out"));
    fs::remove_all(d / "s1");
  }
}

TEST(RunMergeTest, NamesMissingAndDuplicatedTrials) {
  const fs::path d = TempDir("missing");
  WriteShard(d / "s0", {0, 3});
  WriteShard(d / "s2", {2, 3});
  std::string error;
  EXPECT_EQ(Merge(d, {d / "s0", d / "s2"}, &error), 2);
  EXPECT_THAT(error, HasSubstr("missing trials: 1 (1); no folder of shard 1 of 3"));
  EXPECT_THAT(error, HasSubstr("--allow-missing"));
  EXPECT_FALSE(fs::exists(d / "out"));
  // The same shard twice.
  EXPECT_EQ(Merge(d, {d / "s0", d / "s2", d / "s0"}, &error), 2);
  EXPECT_THAT(error, HasSubstr("are the same shard 0/3"));
  // Another shard's records in a log: trial 3 twice.
  WriteShard(d / "s1", {1, 3});
  std::ofstream(d / "s1" / "trials.jsonl", std::ios::app) << test::FixtureRecord(3, {0, ""}, 3).dump() << "\n";
  EXPECT_EQ(Merge(d, {d / "s0", d / "s1", d / "s2"}, &error), 2);
  EXPECT_THAT(error, HasSubstr("duplicated trials: 1 (3)"));
}

TEST(RunMergeTest, AllowMissingWritesPartialReportsThatSaySo) {
  const fs::path d = TempDir("partial");
  WriteShard(d / "s0", {0, 2});
  std::string error;
  MergeOutcome outcome;
  ASSERT_EQ(Merge(d, {d / "s0"}, &error, /*allow_missing=*/true, &outcome), 0) << error;
  EXPECT_EQ(outcome.log.written, 2);
  EXPECT_EQ(outcome.log.missing.first, (std::vector<long long>{1, 3}));
  EXPECT_THAT(FileText(d / "out" / "report.md"), ::testing::StartsWith("**Partial (merged with --allow-missing): 2 (1, 3) of 4 trials missing.**"));
  nlohmann::json report, merge;
  ASSERT_TRUE(ReadJsonFile(d / "out" / "report.json", &report, &error)) << error;
  EXPECT_THAT(report.value("note", ""), HasSubstr("Partial"));
  ASSERT_TRUE(ReadJsonFile(d / "out" / "merge.json", &merge, &error)) << error;
  EXPECT_EQ(merge["partial"], true);
  EXPECT_EQ(merge["missing"], 2);
}

TEST(RunMergeTest, RefusesAFolderThatIsNoShard) {
  const fs::path d = TempDir("noshard");
  WriteShard(d / "s0", {0, 2});
  fs::remove(d / "s0" / kShardFileName);
  std::string error;
  EXPECT_EQ(Merge(d, {d / "s0"}, &error), 2);
  EXPECT_THAT(error, HasSubstr("shard.json"));
  EXPECT_EQ(Merge(d, {d / "nothing"}, &error), 2);
  EXPECT_THAT(error, HasSubstr("not a run's shard folder"));
}

}  // namespace
}  // namespace spatula::scenarios
