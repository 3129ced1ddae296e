// What a replay warns of: another binary, a plan library changed since the
// run, a library used by one and not the other; nothing when they agree.
#include "scenarios/replay.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/build_info.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

class ReplayWarningsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    library_ = (fs::temp_directory_path() / ("spatula_replay_test_" + std::to_string(::getpid()) + ".cbor")).string();
    std::ofstream(library_) << "plans";
  }
  void TearDown() override { fs::remove(library_); }
  std::string library_;
};

TEST_F(ReplayWarningsTest, TheSameBinaryAndLibraryGiveNone) {
  EXPECT_THAT(ReplayWarnings(RunInfoJson(library_), library_), IsEmpty());
  EXPECT_THAT(ReplayWarnings(RunInfoJson(""), ""), IsEmpty());
}

TEST_F(ReplayWarningsTest, AnotherBinaryIsNamed) {
  nlohmann::json info = RunInfoJson("");
  ASSERT_FALSE(CurrentBuild().executable_digest.empty());
  info["build"]["executable_digest"] = "0123456789abcdef";
  EXPECT_THAT(ReplayWarnings(info, ""), ElementsAre(HasSubstr("another binary ran this run")));
}

TEST_F(ReplayWarningsTest, ALibraryChangedSinceTheRunIsNamed) {
  const nlohmann::json info = RunInfoJson(library_);
  std::ofstream(library_, std::ios::app) << " and more";
  EXPECT_THAT(ReplayWarnings(info, library_), ElementsAre(HasSubstr("changed since the run")));
  EXPECT_THAT(ReplayWarnings(info, ""), ElementsAre(HasSubstr("this replay plans cold")));
  EXPECT_THAT(ReplayWarnings(RunInfoJson(""), library_), ElementsAre(HasSubstr("the run planned cold")));
}

TEST(FileDigestTest, OneByteChangesIt) {
  const std::string path = (fs::temp_directory_path() / ("spatula_digest_" + std::to_string(::getpid()))).string();
  std::ofstream(path) << "abc";
  const std::string a = FileDigest(path);
  std::ofstream(path) << "abd";
  const std::string b = FileDigest(path);
  fs::remove(path);
  EXPECT_EQ(a.size(), 16u);
  EXPECT_NE(a, b);
  // FNV-1a 64 of "abc", as published with the algorithm.
  EXPECT_EQ(a, "e71fa2190541574b");
  EXPECT_EQ(FileDigest(path), "");
}

}  // namespace
}  // namespace spatula::scenarios
