// --junit's XML: a test case per trial and per expectation, failures with
// the failed stage and the judge's message, any message bytes escaped, and
// the file valid against the JUnit schema CI tools check (xmllint).
#include "scenarios/junit.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/resources.h"
#include "common/subprocess.h"
#include "run_fixture.h"

namespace spatula::scenarios {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using test::FixtureTrial;

std::string Schema() { return FindResource("test/junit/junit-10.xsd"); }

// xmllint's verdict on `path` against the schema: its output, and whether it validates.
bool Validates(const std::string& path, std::string* output) {
  const ProcessResult r = RunProcess({"xmllint", "--noout", "--schema", Schema(), path});
  *output = r.output;
  EXPECT_TRUE(r.started) << "xmllint (Debian package libxml2-utils) is needed: " << r.output;
  return r.ok();
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(JunitTest, OneCasePerTrialAndExpectationValidAgainstTheSchema) {
  std::vector<FixtureTrial> trials(4);
  trials[1] = {0, "flip", "landed 7 cm <off> & \"upside\" 'up'\n\x1b[31m"};
  trials[2] = {1, "process", "timed out after 300 s"};
  trials[3].location_index = 1;
  const nlohmann::json expectations = {{{"name", "total flip >= 0.9 (lower 95 % bound)"}, {"stage", "flip"},
                                        {"scope", "total"}, {"min_rate", 0.9}, {"on", "lower"}, {"k", 2},
                                        {"n", 4}, {"rate", 0.5}, {"lo", 0.15}, {"hi", 0.85}, {"passed", false}}};
  const auto dir = test::FixtureDir("junit_run");
  test::WriteFixtureRun(dir, 1, trials, "fp", {{"expectations", expectations}});
  JunitSuite suite;
  std::string error;
  ASSERT_TRUE(RunJunitSuite(dir.string(), "", &suite, &error)) << error;
  EXPECT_EQ(suite.tests, 5);
  EXPECT_EQ(suite.failures, 2);  // the flip and the expectation
  EXPECT_EQ(suite.errors, 1);    // the trial that timed out
  const std::string path = (dir / "junit.xml").string();
  ASSERT_TRUE(WriteJunitFile(path, "fixture", {suite}, &error)) << error;
  const std::string xml = ReadText(path);
  EXPECT_THAT(xml, HasSubstr("name=\"location 0 (0.75, 0.00, 0.072) trial 1\""));
  EXPECT_THAT(xml, HasSubstr("<failure message=\"flip: landed 7 cm &lt;off&gt; &amp; &quot;upside&quot; "
                             "&apos;up&apos;&#10;"));
  EXPECT_THAT(xml, HasSubstr("type=\"flip\""));
  EXPECT_THAT(xml, HasSubstr("<error message=\"process: timed out after 300 s\""));
  EXPECT_THAT(xml, HasSubstr("classname=\"fixture.expectations\" name=\"total flip &gt;= 0.9 (lower 95 % bound)\""));
  EXPECT_THAT(xml, HasSubstr("seed: 1001"));
  EXPECT_THAT(xml, HasSubstr("<property name=\"seed\" value=\"1\"/>"));
  EXPECT_THAT(xml, Not(HasSubstr("\x1b")));
  std::string lint;
  EXPECT_TRUE(Validates(path, &lint)) << lint;
}

TEST(JunitTest, TheSchemaRefusesASuiteWithoutItsCounts) {
  // The check above can fail: a suite lacking its required counts does not validate.
  const auto dir = test::FixtureDir("junit_bad");
  const std::string path = (dir / "bad.xml").string();
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<testsuites><testsuite name=\"x\"><testcase name=\"t\"/>"
                         "</testsuite></testsuites>\n";
  std::string lint;
  EXPECT_FALSE(Validates(path, &lint));
  EXPECT_THAT(lint, HasSubstr("tests"));
}

TEST(JunitTest, AnUnreadableRunIsAnError) {
  const auto dir = test::FixtureDir("junit_empty");
  JunitSuite suite;
  std::string error;
  EXPECT_FALSE(RunJunitSuite(dir.string(), "", &suite, &error));
  EXPECT_THAT(error, HasSubstr("report.json"));
}

}  // namespace
}  // namespace spatula::scenarios
