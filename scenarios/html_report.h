#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::scenarios {

/// The page every run folder gets beside report.md.
inline constexpr const char* kHtmlReportName = "report.html";

/// A run's report.html from its report.json content `report` and its trial
/// records: the table with its 95 % intervals, map.png, the expectations
/// and their verdicts (when `report` has "expectations"), and per failed
/// trial its stage, message, frames, fig7.png, video and flip strip. One
/// page with inline CSS and no script or network resource; every link is
/// relative to `dir` and names a file that is there, so the folder works
/// offline wherever it is copied. False with the reason when it cannot be
/// written.
bool WriteRunHtmlReport(const std::string& dir, const nlohmann::json& report,
                        const std::vector<nlohmann::json>& records, std::string* error);

/// A link of a summary page: its text and its path relative to the page.
struct HtmlLink {
  std::string text;
  std::string href;
};

/// What a sweep's or a service's report.html shows: its title, its
/// Markdown report as text, its images and links (relative to the folder;
/// those naming no file are left out), and the expectations of `report`
/// (its "expectations", when present).
struct SummaryPage {
  std::string title;
  std::string markdown;
  std::vector<std::string> images;
  std::vector<HtmlLink> links;
  nlohmann::json report;
};

/// Writes DIR/report.html for `page` (as WriteRunHtmlReport: inline, offline).
bool WriteSummaryHtmlReport(const std::string& dir, const SummaryPage& page, std::string* error);

}  // namespace spatula::scenarios
