// MergeLogs: the shards' logs in unit order whatever order each holds them
// in, missing and duplicated units named, torn lines left out, and a
// million-line merge within a memory limit that the records themselves
// would break.
#include "scenarios/log_merge.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/run_log.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("spatula_log_merge_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Line(long long i) { return "{\"trial\":" + std::to_string(i) + ",\"x\":\"r" + std::to_string(i) + "\"}"; }

void WriteLog(const fs::path& path, const std::vector<long long>& indices, const std::string& tail = "") {
  std::ofstream out(path);
  for (const long long i : indices) out << Line(i) << '\n';
  out << tail;
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(LogMergeTest, MergesShardsInIndexOrderWhateverOrderEachLogsIn) {
  const fs::path d = TempDir("order");
  // Shard 0 ascending; shard 1 as --jobs > 1 logs, out of order, with a torn last line.
  WriteLog(d / "a.jsonl", {0, 2, 4, 6});
  WriteLog(d / "b.jsonl", {5, 1, 7, 3}, "{\"trial\":9,\"x\"");
  LogMergeResult r;
  std::string error;
  ASSERT_TRUE(MergeLogs({(d / "b.jsonl").string(), (d / "a.jsonl").string()}, "trial", 8, (d / "out.jsonl").string(),
                        &r, &error))
      << error;
  std::vector<std::string> expected;
  for (int i = 0; i < 8; ++i) expected.push_back(Line(i));
  EXPECT_EQ(Lines(d / "out.jsonl"), expected);
  EXPECT_EQ(r.written, 8);
  EXPECT_EQ(r.missing.count, 0);
  EXPECT_EQ(r.duplicated.count, 0);
}

TEST(LogMergeTest, NamesMissingDuplicatedAndOutOfRangeUnits) {
  const fs::path d = TempDir("gaps");
  WriteLog(d / "a.jsonl", {0, 2, 4, 9});
  WriteLog(d / "b.jsonl", {2, 3});
  LogMergeResult r;
  std::string error;
  ASSERT_TRUE(MergeLogs({(d / "a.jsonl").string(), (d / "b.jsonl").string()}, "trial", 7, (d / "out.jsonl").string(),
                        &r, &error))
      << error;
  EXPECT_EQ(r.written, 4);
  EXPECT_EQ(r.missing.first, (std::vector<long long>{1, 5, 6}));
  EXPECT_EQ(r.missing.Describe(), "3 (1, 5, 6)");
  EXPECT_EQ(r.duplicated.first, (std::vector<long long>{2}));
  EXPECT_EQ(r.out_of_range.first, (std::vector<long long>{9}));
}

TEST(LogMergeTest, CountsBeyondTheNamedOnes) {
  NamedUnits u;
  for (int i = 0; i < 25; ++i) u.Add(i);
  EXPECT_THAT(u.Describe(), ::testing::EndsWith("19, and 5 more)"));
}

// Runs `body` in a child process whose address space may grow by at most
// `extra_bytes` beyond what it has; its exit status (0 the body returned
// true, 1 false, 2 out of memory, 100 + N killed by signal N).
int WithinMemoryLimit(size_t extra_bytes, const std::function<bool()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::ifstream statm("/proc/self/statm");
    size_t pages = 0;
    statm >> pages;
    const rlim_t limit = pages * static_cast<size_t>(::sysconf(_SC_PAGESIZE)) + extra_bytes;
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_AS, &rl);
    int status = 1;
    try {
      status = body() ? 0 : 1;
    } catch (const std::bad_alloc&) {
      status = 2;
    } catch (...) {
      status = 3;
    }
    std::fflush(nullptr);
    ::_exit(status);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(LogMergeTest, MillionLineMergeStreamsWithinBoundedMemory) {
  constexpr long long kUnits = 1000000;
  constexpr int kShards = 4;
  // 64 MiB more than the child has: the merge's buffers fit many times over,
  // a million parsed records (hundreds of MiB) do not (checked below).
  constexpr size_t kExtraBytes = 64u << 20;
  const fs::path d = TempDir("million");
  std::vector<std::string> logs;
  for (int k = 0; k < kShards; ++k) {
    logs.push_back((d / ("shard-" + std::to_string(k) + ".jsonl")).string());
    std::ofstream out(logs.back());
    for (long long i = k; i < kUnits; i += kShards) out << Line(i) << '\n';
  }
  const std::string merged = (d / "trials.jsonl").string();
  const int merge_status = WithinMemoryLimit(kExtraBytes, [&] {
    LogMergeResult r;
    std::string error;
    return MergeLogs(logs, "trial", kUnits, merged, &r, &error) && r.written == kUnits && r.missing.count == 0;
  });
  EXPECT_EQ(merge_status, 0);
  // The merged log is every line in order.
  std::ifstream in(merged);
  long long n = 0;
  bool ordered = true;
  for (std::string l; std::getline(in, l); ++n) ordered = ordered && l == Line(n);
  EXPECT_TRUE(ordered);
  EXPECT_EQ(n, kUnits);
  // The limit binds: holding the records (as the report builders do) breaks
  // it (a bad_alloc, or an abort where one meets a noexcept).
  const int hold_status = WithinMemoryLimit(kExtraBytes, [&] {
    std::string error;
    return ReadRunLog(merged, "trial", &error).size() == static_cast<size_t>(kUnits);
  });
  EXPECT_NE(hold_status, 0);
  fs::remove_all(d);
}

}  // namespace
}  // namespace spatula::scenarios
