// The process pool: every job's output or how its child ended, once each,
// whatever the number of children at a time; timeouts kill; no child is left
// unreaped.
#include "scenarios/process_pool.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Far longer than the pool's timeout below: a job that sleeps this long
// can only end by being killed.
constexpr int kHangS = 30;
// Short enough to keep the test fast, long enough for a child that returns
// text at once to finish first.
constexpr double kTimeoutS = 0.5;
constexpr double kPollPeriodS = 0.02;

// A crashing job's child must not write a core file.
void NoCoreDump() {
  const rlimit none = {0, 0};
  ::setrlimit(RLIMIT_CORE, &none);
}

// True when this process has no child left, running or zombie.
bool NoChildLeft() {
  int status = 0;
  return ::waitpid(-1, &status, WNOHANG) < 0 && errno == ECHILD;
}

// Runs `jobs` and returns each one's result by index; every job must be
// reported exactly once.
std::map<size_t, JobResult> RunAll(const std::vector<PoolJob>& jobs, int max_jobs) {
  ProcessPoolOptions options;
  options.max_jobs = max_jobs;
  options.timeout_s = kTimeoutS;
  options.poll_period_s = kPollPeriodS;
  std::map<size_t, JobResult> results;
  std::map<size_t, int> calls;
  const ProcessPoolResult ran = RunProcessPool(jobs, options, [&](const JobResult& r) {
    ++calls[r.index];
    results[r.index] = r;
    return true;
  });
  EXPECT_TRUE(ran.success) << ran.message;
  EXPECT_FALSE(ran.stopped);
  EXPECT_EQ(ran.started, jobs.size());
  EXPECT_EQ(ran.finished, jobs.size());
  EXPECT_EQ(calls.size(), jobs.size());
  for (const auto& [index, n] : calls) EXPECT_EQ(n, 1) << "job " << index << " reported " << n << " times";
  return results;
}

// One of each way a child can end, and some plain ones between them.
std::vector<PoolJob> MixedJobs() {
  return {
      [] { return std::string("first"); },
      [] {
        std::this_thread::sleep_for(std::chrono::seconds(kHangS));
        return std::string("too late");
      },
      []() -> std::string { ::_exit(3); },
      []() -> std::string {
        NoCoreDump();
        // Die by the signal itself, as an unhandled crash does, even where a
        // runtime (a sanitizer's) has installed a handler for it.
        std::signal(SIGSEGV, SIG_DFL);
        std::raise(SIGSEGV);
        return "survived SIGSEGV";
      },
      []() -> std::string {
        NoCoreDump();
        std::abort();
      },
      [] { return std::string(); },
      []() -> std::string { throw std::runtime_error("no burger"); },
      [] { return std::string(1 << 20, 'x'); },  // more than a pipe holds
      [] { return std::string("last"); },
  };
}

TEST(ProcessPoolTest, EveryWayAJobEndsIsReported) {
  const std::map<size_t, JobResult> r = RunAll(MixedJobs(), 3);
  ASSERT_EQ(r.size(), 9u);
  EXPECT_EQ(r.at(0).status, JobStatus::kOk);
  EXPECT_EQ(r.at(0).output, "first");
  EXPECT_EQ(r.at(0).Describe(), "ok");

  EXPECT_EQ(r.at(1).status, JobStatus::kTimedOut);
  EXPECT_EQ(r.at(1).signal, SIGKILL);
  EXPECT_EQ(r.at(1).output, "");
  EXPECT_GE(r.at(1).wall_time_s, kTimeoutS);
  EXPECT_LT(r.at(1).wall_time_s, kHangS);
  EXPECT_THAT(r.at(1).Describe(), HasSubstr("timed out"));

  EXPECT_EQ(r.at(2).status, JobStatus::kExitStatus);
  EXPECT_EQ(r.at(2).exit_status, 3);
  EXPECT_EQ(r.at(2).Describe(), "exited with status 3");

  EXPECT_EQ(r.at(3).status, JobStatus::kKilledBySignal);
  EXPECT_EQ(r.at(3).signal, SIGSEGV);
  EXPECT_THAT(r.at(3).Describe(), HasSubstr("killed by signal: Segmentation fault"));

  EXPECT_EQ(r.at(4).status, JobStatus::kKilledBySignal);
  EXPECT_EQ(r.at(4).signal, SIGABRT);

  EXPECT_EQ(r.at(5).status, JobStatus::kNoOutput);
  EXPECT_EQ(r.at(5).exit_status, 0);
  EXPECT_THAT(r.at(5).Describe(), HasSubstr("no output"));

  EXPECT_EQ(r.at(6).status, JobStatus::kExitStatus);
  EXPECT_EQ(r.at(6).exit_status, kJobThrewExitStatus);
  EXPECT_EQ(r.at(6).output, "");

  EXPECT_EQ(r.at(7).status, JobStatus::kOk);
  EXPECT_EQ(r.at(7).output, std::string(1 << 20, 'x'));
  EXPECT_EQ(r.at(8).output, "last");
  EXPECT_TRUE(NoChildLeft());
}

TEST(ProcessPoolTest, OneOrThreeAtATimeGiveTheSameResults) {
  const std::map<size_t, JobResult> one = RunAll(MixedJobs(), 1), three = RunAll(MixedJobs(), 3);
  ASSERT_EQ(one.size(), three.size());
  for (const auto& [index, a] : one) {
    const JobResult& b = three.at(index);
    EXPECT_EQ(a.status, b.status) << "job " << index;
    EXPECT_EQ(a.output, b.output) << "job " << index;
    EXPECT_EQ(a.exit_status, b.exit_status) << "job " << index;
    EXPECT_EQ(a.signal, b.signal) << "job " << index;
  }
  EXPECT_TRUE(NoChildLeft());
}

TEST(ProcessPoolTest, NeverMoreChildrenAtOnceThanAllowed) {
  // Each job leaves a marker in a folder while it runs and reports how many
  // markers it saw: never more than max_jobs.
  const fs::path dir = fs::temp_directory_path() / ("spatula_pool_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  constexpr int kJobs = 8;
  std::vector<PoolJob> jobs;
  for (int i = 0; i < kJobs; ++i) {
    jobs.push_back([dir, i] {
      const fs::path mine = dir / std::to_string(i);
      std::ofstream(mine) << i;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const auto seen = std::distance(fs::directory_iterator(dir), fs::directory_iterator());
      fs::remove(mine);
      return std::to_string(seen);
    });
  }
  for (int max_jobs : {1, 3}) {
    int most = 0;
    for (const auto& [index, r] : RunAll(jobs, max_jobs)) {
      ASSERT_EQ(r.status, JobStatus::kOk) << r.Describe();
      most = std::max(most, std::stoi(r.output));
    }
    EXPECT_GE(most, 1);
    EXPECT_LE(most, max_jobs);
  }
  fs::remove_all(dir);
  EXPECT_TRUE(NoChildLeft());
}

TEST(ProcessPoolTest, AtOneAtATimeJobsFinishInTheirOrder) {
  std::vector<PoolJob> jobs;
  for (int i = 0; i < 5; ++i) jobs.push_back([i] { return std::to_string(i); });
  ProcessPoolOptions options;
  options.poll_period_s = kPollPeriodS;
  std::vector<size_t> order;
  const ProcessPoolResult ran = RunProcessPool(jobs, options, [&](const JobResult& r) {
    EXPECT_EQ(r.output, std::to_string(r.index));
    order.push_back(r.index);
    return true;
  });
  EXPECT_TRUE(ran.success) << ran.message;
  EXPECT_EQ(order, (std::vector<size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(NoChildLeft());
}

TEST(ProcessPoolTest, ACallbackThatStopsThePoolLeavesNoChildBehind) {
  std::vector<PoolJob> jobs = {[] { return std::string("quick"); }};
  for (int i = 0; i < 4; ++i) {
    jobs.push_back([] {
      std::this_thread::sleep_for(std::chrono::seconds(kHangS));
      return std::string("too late");
    });
  }
  ProcessPoolOptions options;
  options.max_jobs = 3;
  options.poll_period_s = kPollPeriodS;
  int calls = 0;
  const ProcessPoolResult ran = RunProcessPool(jobs, options, [&](const JobResult& r) {
    ++calls;
    EXPECT_EQ(r.output, "quick");
    return false;
  });
  EXPECT_FALSE(ran.success);
  EXPECT_TRUE(ran.stopped);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(ran.finished, 1u);
  EXPECT_EQ(ran.started, 3u) << "no job starts after the stop";
  EXPECT_THAT(ran.message, HasSubstr("stopped after 1 of 5 jobs"));
  EXPECT_TRUE(NoChildLeft());
}

TEST(ProcessPoolTest, NoJobsIsSuccessWithoutACall) {
  int calls = 0;
  const ProcessPoolResult ran = RunProcessPool({}, ProcessPoolOptions(), [&](const JobResult&) {
    ++calls;
    return true;
  });
  EXPECT_TRUE(ran.success) << ran.message;
  EXPECT_EQ(calls, 0);
}

TEST(ProcessPoolTest, BadOptionsAreRefusedWithTheValue) {
  ProcessPoolOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.max_jobs = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("max_jobs = 0 must be at least 1"));
  options.max_jobs = 2;
  options.timeout_s = std::nan("");
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("timeout_s = nan s must be > 0"));
  options.timeout_s = 1;
  options.poll_period_s = 0;
  const ProcessPoolResult ran = RunProcessPool({[] { return std::string("never"); }}, options,
                                               [](const JobResult&) { return true; });
  EXPECT_FALSE(ran.success);
  EXPECT_EQ(ran.started, 0u);
  EXPECT_THAT(ran.message, HasSubstr("poll_period_s = 0 s must be in [0.001, 10]"));
}

}  // namespace
}  // namespace spatula::scenarios
