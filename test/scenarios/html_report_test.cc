// report.html: text escaped, the expectations shown with their verdicts,
// and only links to files that are in the folder.
#include "scenarios/html_report.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/xml_text.h"
#include "scenarios/runner.h"

namespace spatula::scenarios {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

class HtmlReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("spatula_html_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ifstream in(std::string(SPATULA_TEST_DATA_DIR) + "/html/report.json");
    report_ = nlohmann::json::parse(in);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Page() {
    std::ifstream in(dir_ / kHtmlReportName);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::path dir_;
  nlohmann::json report_;
};

TEST_F(HtmlReportTest, ShowsTheExpectationsAndTheirVerdicts) {
  std::string error;
  ASSERT_TRUE(WriteRunHtmlReport(dir_.string(), report_, {}, &error)) << error;
  const std::string page = Page();
  EXPECT_THAT(page, HasSubstr("<h2>Expectations</h2>"));
  EXPECT_THAT(page, HasSubstr("scoops &lt;near&gt;"));
  EXPECT_THAT(page, HasSubstr("lower end &gt;= 50.0 %"));
  // One expectation failed, one passed, each in its row.
  EXPECT_THAT(page, HasSubstr("<td>flips</td><td>flip</td><td>total</td><td>1/2"));
  EXPECT_THAT(page, HasSubstr("class=\"fail\">FAIL</td>"));
  EXPECT_THAT(page, HasSubstr("class=\"pass\">pass</td>"));
  // The table's rates with their intervals, as report.md writes them.
  EXPECT_THAT(page, HasSubstr("<td>" + XmlEscape(ReportTableOf(report_).rows[0][3]) + "</td>"));
  EXPECT_THAT(page, HasSubstr("<title>fixture &lt;run&gt;</title>"));
}

TEST_F(HtmlReportTest, WithoutTheKeyThereIsNoExpectationsSection) {
  report_.erase("expectations");
  std::string error;
  ASSERT_TRUE(WriteRunHtmlReport(dir_.string(), report_, {}, &error)) << error;
  EXPECT_THAT(Page(), Not(HasSubstr("Expectations")));
}

TEST_F(HtmlReportTest, AFailedTrialsMessageIsEscapedAndOnlyItsFilesAreLinked) {
  const nlohmann::json failed = {{"trial", 1},
                                 {"status", "ok"},
                                 {"failed_stage", "flip"},
                                 {"failure", "landed 40 mm off <img src=x onerror=alert(1)>"}};
  const nlohmann::json passed = {{"trial", 0}, {"status", "ok"}, {"failed_stage", nullptr}};
  fs::create_directories(dir_ / "frames" / "trial_0001");
  std::ofstream(dir_ / "frames" / "trial_0001" / "00_after_go_to_side.png") << "png";
  std::ofstream(dir_ / "map.png") << "png";
  std::string error;
  ASSERT_TRUE(WriteRunHtmlReport(dir_.string(), report_, {passed, failed}, &error)) << error;
  const std::string page = Page();
  EXPECT_THAT(page, HasSubstr("&lt;img src=x onerror=alert(1)&gt;"));
  EXPECT_THAT(page, Not(HasSubstr("<img src=x")));
  EXPECT_THAT(page, HasSubstr("Failed trials (1 of 2)"));
  EXPECT_THAT(page, Not(HasSubstr("id=\"trial-0\"")));
  // Every src and href names a file in the folder (there is no fig7.png or video to link).
  const std::regex link("(src|href)=\"([^\"]*)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), link); it != std::sregex_iterator(); ++it, ++links) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / (*it)[2].str())) << (*it)[2].str();
  }
  EXPECT_GE(links, 4);  // map.png and the frame, each as img and link
}

}  // namespace
}  // namespace spatula::scenarios
