// The run pipeline with units that take no time: every unit recorded once,
// --resume running only what the log lacks (a torn last line included), a
// unit whose process dies recorded with its reason while the run goes on,
// and a folder holding another run refused and left as it was.
#include "scenarios/run_pipeline.h"

#include <unistd.h>

#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/demand.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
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
)";

// Far longer than the timeout below: a unit that sleeps this long can only
// end by being killed.
constexpr int kHangS = 30;
constexpr double kTimeoutS = 0.5;

Scenario Tiny(uint64_t seed = 3) {
  std::string error;
  std::optional<Scenario> s = ParseScenario(kTiny, "tiny.yaml", &error);
  SPATULA_DEMAND(s.has_value());
  s->seed = seed;
  return *s;
}

// This test's folders, under one removed when the test ends (by the
// parent: the pool's children leave through _exit).
fs::path TempRoot() {
  static const fs::path root = fs::temp_directory_path() / ("spatula_run_pipeline_test_" + std::to_string(::getpid()));
  static const struct Remover {
    ~Remover() { fs::remove_all(root); }
  } remover;
  return root;
}

fs::path TempDir(const std::string& name) {
  const fs::path d = TempRoot() / name;
  fs::remove_all(d);
  return d;
}

// Units 0..count-1 whose records say which run (`generation`) wrote them.
RunUnits FakeUnits(int count, int generation) {
  RunUnits units;
  units.log_name = kTrialLogName;
  units.index_key = "trial";
  for (int i = 0; i < count; ++i) units.indices.push_back(i);
  units.timeout_s = kTimeoutS;
  units.run = [generation](int i) -> nlohmann::json { return {{"trial", i}, {"generation", generation}}; };
  units.threw = [](int i, const std::string& what) -> nlohmann::json {
    return {{"trial", i}, {"status", "error"}, {"failure", what}};
  };
  units.crashed = [](int i, const JobResult& job) -> nlohmann::json {
    return {{"trial", i}, {"status", "crashed"}, {"failure", job.Describe()}};
  };
  return units;
}

RunPipelineOptions Options(const fs::path& dir, bool resume = false) {
  RunPipelineOptions options;
  options.out_dir = dir.string();
  options.jobs = 2;
  options.resume = resume;
  options.progress = false;
  return options;
}

// Runs the pipeline; the outcome the reports were given (none: not called).
struct Ran {
  int status = -1;
  std::string error;
  bool reported = false;
  RunOutcome outcome;
};
Ran RunFake(const Scenario& s, const RunPipelineOptions& options, const RunUnits& units) {
  Ran ran;
  auto reports = [&ran](const std::string&, const RunOutcome& outcome, std::string*) {
    ran.reported = true;
    ran.outcome = outcome;
    return 0;
  };
  ran.status = RunPipeline(s, kTiny, options, units, nullptr, reports, &ran.error);
  return ran;
}

// The log's records by their unit's index; every line must be whole JSON.
std::map<int, nlohmann::json> LogByIndex(const fs::path& dir) {
  std::map<int, nlohmann::json> out;
  std::ifstream in(dir / kTrialLogName);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_FALSE(out.count(j["trial"].get<int>())) << "unit " << j["trial"] << " recorded twice";
    out[j["trial"].get<int>()] = j;
  }
  return out;
}

TEST(RunPipelineTest, EveryUnitIsRecordedOnceAndTheReportsGetThemAll) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("all");
  const Ran ran = RunFake(s, Options(dir), FakeUnits(5, 1));
  ASSERT_EQ(ran.status, 0) << ran.error;
  ASSERT_TRUE(ran.reported);
  EXPECT_EQ(ran.outcome.records.size(), 5u);
  EXPECT_EQ(ran.outcome.resumed, 0u);
  EXPECT_EQ(ran.outcome.jobs, 2);
  EXPECT_EQ(LogByIndex(dir).size(), 5u);
  std::ifstream meta(dir / "scenario.json");
  const nlohmann::json m = nlohmann::json::parse(meta);
  EXPECT_EQ(m["fingerprint"], ScenarioFingerprint(s));
  EXPECT_EQ(m["text"], kTiny);
}

TEST(RunPipelineTest, AResumedRunRunsOnlyTheUnitsTheLogLacks) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("resume");
  // A first run of units 0 and 2 only (as a shard would).
  RunUnits some = FakeUnits(4, 1);
  some.indices = {0, 2};
  ASSERT_EQ(RunFake(s, Options(dir), some).status, 0);
  // Again without --resume: refused, the log as it was.
  const Ran refused = RunFake(s, Options(dir), FakeUnits(4, 2));
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.error, HasSubstr("trials.jsonl exists: pass --resume"));
  EXPECT_FALSE(refused.reported);
  EXPECT_EQ(LogByIndex(dir).size(), 2u);
  // Resumed: units 1 and 3 run now, 0 and 2 keep their first records.
  const Ran ran = RunFake(s, Options(dir, /*resume=*/true), FakeUnits(4, 2));
  ASSERT_EQ(ran.status, 0) << ran.error;
  EXPECT_EQ(ran.outcome.resumed, 2u);
  EXPECT_EQ(ran.outcome.records.size(), 4u);
  const std::map<int, nlohmann::json> log = LogByIndex(dir);
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log.at(0)["generation"], 1);
  EXPECT_EQ(log.at(1)["generation"], 2);
  EXPECT_EQ(log.at(2)["generation"], 1);
  EXPECT_EQ(log.at(3)["generation"], 2);
}

TEST(RunPipelineTest, ATornLastLineIsCutAwayAndItsUnitRunsAgain) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("torn");
  ASSERT_EQ(RunFake(s, Options(dir), FakeUnits(3, 1)).status, 0);
  // A run killed while writing its second record: one whole line, half a line.
  std::string first, second;
  {
    std::ifstream in(dir / kTrialLogName);
    std::getline(in, first);
    std::getline(in, second);
  }
  std::ofstream(dir / kTrialLogName, std::ios::trunc) << first << "\n" << second.substr(0, second.size() / 2);
  const int first_unit = nlohmann::json::parse(first)["trial"].get<int>();
  const Ran ran = RunFake(s, Options(dir, /*resume=*/true), FakeUnits(3, 2));
  ASSERT_EQ(ran.status, 0) << ran.error;
  EXPECT_EQ(ran.outcome.resumed, 1u);
  const std::map<int, nlohmann::json> log = LogByIndex(dir);  // every line whole
  ASSERT_EQ(log.size(), 3u);
  for (const auto& [index, rec] : log) EXPECT_EQ(rec["generation"], index == first_unit ? 1 : 2) << index;
}

TEST(RunPipelineTest, AUnitWhoseProcessDiesIsRecordedWithItsReasonAndTheRunGoesOn) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("crash");
  RunUnits units = FakeUnits(5, 1);
  units.run = [](int i) -> nlohmann::json {
    if (i == 1) ::kill(::getpid(), SIGKILL);
    if (i == 2) throw std::runtime_error("no burger");
    if (i == 3) std::this_thread::sleep_for(std::chrono::seconds(kHangS));
    if (i == 4) return {{"no index", true}};  // a record without its index
    return {{"trial", i}, {"status", "ok"}};
  };
  const Ran ran = RunFake(s, Options(dir), units);
  ASSERT_EQ(ran.status, 0) << ran.error;
  ASSERT_TRUE(ran.reported);
  EXPECT_EQ(ran.outcome.records.size(), 5u);
  const std::map<int, nlohmann::json> log = LogByIndex(dir);
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log.at(0)["status"], "ok");
  EXPECT_EQ(log.at(1)["status"], "crashed");
  EXPECT_THAT(log.at(1)["failure"].get<std::string>(), HasSubstr("killed by signal: Killed"));
  EXPECT_EQ(log.at(2)["status"], "error");
  EXPECT_EQ(log.at(2)["failure"], "no burger");
  EXPECT_EQ(log.at(3)["status"], "crashed");
  EXPECT_THAT(log.at(3)["failure"].get<std::string>(), HasSubstr("timed out"));
  EXPECT_EQ(log.at(4)["status"], "crashed");
}

TEST(RunPipelineTest, AFolderHoldingAnotherRunIsRefusedAndLeftAlone) {
  const Scenario s = Tiny();
  // A service run's folder.
  const fs::path service = TempDir("service");
  fs::create_directories(service);
  std::ofstream(service / kShiftLogName) << "{\"shift\": 0}\n";
  Ran ran = RunFake(s, Options(service), FakeUnits(2, 1));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("shifts.jsonl exists (another kind of run is there)"));
  EXPECT_FALSE(fs::exists(service / "scenario.json"));
  EXPECT_FALSE(fs::exists(service / kTrialLogName));
  // Another scenario's run, resumed: refused, its log untouched.
  const fs::path other = TempDir("other");
  ASSERT_EQ(RunFake(Tiny(/*seed=*/4), Options(other), FakeUnits(1, 1)).status, 0);
  ran = RunFake(s, Options(other, /*resume=*/true), FakeUnits(2, 2));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("is from a different scenario"));
  EXPECT_EQ(LogByIndex(other).size(), 1u);
  // A file where the folder should be.
  ran = RunFake(s, Options(service / kShiftLogName), FakeUnits(2, 1));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("exists and is not a folder"));
}

TEST(RunPipelineTest, BadOptionsAreRefusedBeforeTheFolderIsTouched) {
  const fs::path dir = TempDir("bad_options");
  RunPipelineOptions options = Options(dir);
  options.jobs = 0;
  Ran ran = RunFake(Tiny(), options, FakeUnits(1, 1));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("jobs = 0 must be at least 1"));
  EXPECT_FALSE(fs::exists(dir));
  options = Options("");
  ran = RunFake(Tiny(), options, FakeUnits(1, 1));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("pass --out DIR"));
}

TEST(ReadRunLogTest, KeepsWholeLinesNamingAUnitAndCutsWhatFollowsABadOne) {
  const fs::path dir = TempDir("log");
  fs::create_directories(dir);
  const fs::path path = dir / "shifts.jsonl";
  const std::string good = "{\"shift\":0}\n{\"note\":\"no index\"}\n{\"shift\":1}\n";
  std::ofstream(path) << good << "{\"shift\":2, \"cut";
  std::string error;
  std::vector<nlohmann::json> records = ReadRunLog(path.string(), "shift", &error);
  EXPECT_TRUE(error.empty()) << error;
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1]["shift"], 1);
  EXPECT_EQ(fs::file_size(path), good.size());
  // A line that is not JSON ends the log there, even with a newline.
  std::ofstream(path, std::ios::trunc) << "{\"shift\":0}\nnot json\n{\"shift\":1}\n";
  records = ReadRunLog(path.string(), "shift", &error);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(fs::file_size(path), std::string("{\"shift\":0}\n").size());
  // No log: no records, no file made.
  EXPECT_TRUE(ReadRunLog((dir / "none.jsonl").string(), "shift", &error).empty());
  EXPECT_FALSE(fs::exists(dir / "none.jsonl"));
}

TEST(RunPipelineShardTest, AShardRunsItsShareRecordsItselfAndResumesOnlyAsItself) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("shard");
  RunPipelineOptions options = Options(dir);
  options.shard = {1, 3};
  const Ran ran = RunFake(s, options, FakeUnits(8, 1));
  ASSERT_EQ(ran.status, 0) << ran.error;
  std::vector<int> logged;
  for (const auto& [i, rec] : LogByIndex(dir)) logged.push_back(i);
  EXPECT_EQ(logged, (std::vector<int>{1, 4, 7}));
  std::ifstream in(dir / kShardFileName);
  const nlohmann::json recorded = nlohmann::json::parse(in);
  EXPECT_EQ(recorded["shard"], 1);
  EXPECT_EQ(recorded["shards"], 3);
  // Resumed as another shard, or as the whole run: refused, the log as it was.
  options.resume = true;
  options.shard = {2, 3};
  Ran other = RunFake(s, options, FakeUnits(8, 2));
  EXPECT_EQ(other.status, 2);
  EXPECT_THAT(other.error, HasSubstr("holds shard 1/3, not 2/3"));
  options.shard = Shard();
  other = RunFake(s, options, FakeUnits(8, 2));
  EXPECT_EQ(other.status, 2);
  EXPECT_THAT(other.error, HasSubstr("spatula merge"));
  EXPECT_EQ(LogByIndex(dir).size(), 3u);
  // Resumed as itself: nothing left to run.
  options.shard = {1, 3};
  const Ran again = RunFake(s, options, FakeUnits(8, 2));
  ASSERT_EQ(again.status, 0) << again.error;
  EXPECT_EQ(again.outcome.resumed, 3u);
}

TEST(RunPipelineShardTest, AWholeRunsFolderIsNoShardsToResume) {
  const Scenario s = Tiny();
  const fs::path dir = TempDir("whole_then_shard");
  ASSERT_EQ(RunFake(s, Options(dir), FakeUnits(4, 1)).status, 0);
  RunPipelineOptions options = Options(dir, /*resume=*/true);
  options.shard = {0, 2};
  const Ran ran = RunFake(s, options, FakeUnits(4, 2));
  EXPECT_EQ(ran.status, 2);
  EXPECT_THAT(ran.error, HasSubstr("holds a whole run, not shard 0/2"));
}

}  // namespace
}  // namespace spatula::scenarios
