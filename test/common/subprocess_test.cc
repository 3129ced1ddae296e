// RunProcess hands every argument to the program as it is: no shell sees
// them, so quotes, semicolons, $(...), spaces and newlines stay text.
#include "common/subprocess.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace spatula {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

TEST(RunProcessTest, ArgumentsArriveVerbatim) {
  const fs::path scratch = fs::temp_directory_path() / ("spatula_subprocess_test_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::string marker = (scratch / "pwned").string();
  const std::vector<std::string> nasty = {
      "x'; touch " + marker + "; echo '", "Bob's grill", "$(touch " + marker + ")", "`touch " + marker + "`",
      "a b  c", "two\nlines", "\"quoted\"", "*", "semi;colon && echo no | cat", "", "-n", "--help"};
  // printf repeats its format for every argument: one "<ARG>" each.
  std::vector<std::string> argv = {"/usr/bin/printf", "<%s>"};
  argv.insert(argv.end(), nasty.begin(), nasty.end());
  const ProcessResult r = RunProcess(argv);
  ASSERT_TRUE(r.started) << r.output;
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(r.ok());
  std::string want;
  for (const std::string& a : nasty) want += "<" + a + ">";
  EXPECT_EQ(r.output, want);
  EXPECT_FALSE(fs::exists(marker)) << "an argument reached a shell";
  fs::remove_all(scratch);
}

TEST(RunProcessTest, EchoPrintsItsArgumentsSeparatedBySpaces) {
  const ProcessResult r = RunProcess({"/bin/echo", "it's", "$HOME", ";", "ls"});
  ASSERT_TRUE(r.ok()) << r.output;
  EXPECT_EQ(r.output, "it's $HOME ; ls\n");
}

TEST(RunProcessTest, AMissingProgramIsNotStartedAndSaysWhy) {
  const ProcessResult r = RunProcess({"/no/such/program", "x"});
  EXPECT_FALSE(r.started);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.exit_code, -1);
  EXPECT_THAT(r.output, HasSubstr("cannot run /no/such/program: No such file or directory"));
  const ProcessResult none = RunProcess({});
  EXPECT_FALSE(none.started);
  EXPECT_THAT(none.output, HasSubstr("no program to run"));
}

TEST(RunProcessTest, ANonZeroExitIsReportedWithTheOutput) {
  // ls of a missing path writes to standard error and exits 2.
  const ProcessResult r = RunProcess({"ls", "/no/such/path"});
  ASSERT_TRUE(r.started) << r.output;
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(r.ok());
  EXPECT_THAT(r.output, HasSubstr("/no/such/path"));
  const ProcessResult f = RunProcess({"false"});
  EXPECT_TRUE(f.started);
  EXPECT_EQ(f.exit_code, 1);
}

TEST(RunProcessTest, StandardInputIsEmpty) {
  // cat copies standard input: /dev/null, so nothing, and it does not wait.
  const ProcessResult r = RunProcess({"cat"});
  ASSERT_TRUE(r.ok()) << r.output;
  EXPECT_EQ(r.output, "");
}

}  // namespace
}  // namespace spatula
