// report.html: a run's report as one offline page, a function per section.
#include "scenarios/html_report.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/proportion.h"
#include "common/xml_text.h"
#include "scenarios/runner.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStyle = R"(body{font-family:system-ui,sans-serif;margin:1.5em;color:#222;max-width:1400px}
table{border-collapse:collapse;margin:.5em 0 1em}th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left}
th{background:#eee}tr.total td{font-weight:bold}.pass{color:#176317;font-weight:bold}.fail{color:#a51d1d;font-weight:bold}
.trial{border:1px solid #ccc;border-radius:6px;padding:.5em 1em;margin:1em 0}.frames img{height:120px;margin:2px}
pre{background:#f6f6f6;padding:.5em;white-space:pre-wrap}img.wide{max-width:100%}img.map{max-width:760px;width:100%}code{background:#f0f0f0}
)";

// Whether `rel` names a file under `dir` (only those are linked).
bool Exists(const fs::path& dir, const std::string& rel) {
  std::error_code ec;
  return !rel.empty() && fs::is_regular_file(dir / rel, ec);
}

std::string Head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + XmlEscape(title) +
         "</title>\n<style>" + kStyle + "</style></head><body>\n<h1>" + XmlEscape(title) + "</h1>\n";
}

std::string Summary(const nlohmann::json& r) {
  std::ostringstream h;
  if (!r.value("description", std::string()).empty()) h << "<p>" << XmlEscape(r["description"].get<std::string>()) << "</p>\n";
  h << "<p>Scenario <code>" << XmlEscape(r.value("file", "")) << "</code>, seed " << r.value("seed", 0) << ", "
    << r.value("trials_finished", 0) << " of " << r.value("trials_expected", 0) << " trials finished"
    << (r.value("vision", true) ? ", planned from the overhead camera's detection" : ", planned from the true pose")
    << ".</p>\n";
  return h.str();
}

std::string Table(const ReportTable& t) {
  std::ostringstream h;
  h << "<table><thead><tr>";
  for (const std::string& c : t.header) h << "<th>" << XmlEscape(c) << "</th>";
  h << "</tr></thead><tbody>\n";
  for (size_t i = 0; i < t.rows.size(); ++i) {
    h << (i + 1 == t.rows.size() ? "<tr class=\"total\">" : "<tr>");
    for (const std::string& c : t.rows[i]) h << "<td>" << XmlEscape(c) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n<p>Each rate is a count of trials with its 95 % Wilson score interval in brackets.</p>\n";
  return h.str();
}

std::string Image(const fs::path& dir, const std::string& rel, const std::string& alt, const char* cls = "wide") {
  if (!Exists(dir, rel)) return "";
  return fmt::format("<a href=\"{0}\"><img class=\"{2}\" src=\"{0}\" alt=\"{1}\"></a>\n", XmlEscape(rel),
                     XmlEscape(alt), cls);
}

std::string Map(const fs::path& dir) {
  const std::string img = Image(dir, "map.png", "the grill and where each trial went", "map");
  return img.empty() ? "" : "<h2>Map</h2>\n" + img;
}

// The expectations (another part of spatula computes them): a row each,
// with its verdict.
std::string Expectations(const nlohmann::json& r) {
  if (!r.contains("expectations") || !r["expectations"].is_array()) return "";
  std::ostringstream h;
  h << "<h2>Expectations</h2>\n<table><thead><tr><th>name</th><th>stage</th><th>scope</th><th>rate</th>"
       "<th>required</th><th>verdict</th></tr></thead><tbody>\n";
  for (const nlohmann::json& e : r["expectations"]) {
    const bool passed = e.value("passed", false);
    const std::string on = e.value("on", "point");
    h << "<tr><td>" << XmlEscape(e.value("name", "")) << "</td><td>" << XmlEscape(e.value("stage", ""))
      << "</td><td>" << XmlEscape(e.value("scope", "")) << "</td><td>"
      << XmlEscape(RateWithInterval(e.value("k", 0), e.value("n", 0))) << "</td><td>"
      << XmlEscape(fmt::format("{} >= {:.1f} %", on == "lower" ? "lower end" : "rate",
                                100 * e.value("min_rate", 0.0)))
      << "</td><td class=\"" << (passed ? "pass\">pass" : "fail\">FAIL") << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

// A failed trial's frames (the PNGs of its frames folder, as thumbnails),
// Fig. 7, its video and its flip strip, those that are there.
std::string TrialMedia(const fs::path& dir, int trial) {
  std::ostringstream h;
  const std::string frames = fs::relative(TrialFramesDir(dir.string(), trial), dir).string();
  std::vector<std::string> pngs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / frames, ec)) {
    if (e.path().extension() == ".png" && e.path().filename() != "fig7.png") {
      pngs.push_back(frames + "/" + e.path().filename().string());
    }
  }
  std::sort(pngs.begin(), pngs.end());
  if (!pngs.empty()) {
    h << "<div class=\"frames\">";
    for (const std::string& p : pngs) h << Image(dir, p, fs::path(p).stem().string(), "thumb");
    h << "</div>\n";
  }
  h << Image(dir, frames + "/fig7.png", "Fig. 7: the trial's joint and contact records");
  const std::string video = fs::relative(TrialVideoStem(dir.string(), trial), dir).string();
  if (Exists(dir, video + ".mp4")) {
    h << "<p><video controls preload=\"metadata\" src=\"" << XmlEscape(video + ".mp4")
      << "\"></video><br><a href=\"" << XmlEscape(video + ".mp4") << "\">" << XmlEscape(video + ".mp4")
      << "</a></p>\n";
  }
  h << Image(dir, video + "_flip.png", "the flip, frame by frame");
  return h.str();
}

std::string FailedTrials(const fs::path& dir, const std::vector<nlohmann::json>& records) {
  std::vector<const nlohmann::json*> failed;
  for (const nlohmann::json& r : records) {
    if (TrialFailed(r) && r.contains("trial") && r["trial"].is_number_integer()) failed.push_back(&r);
  }
  std::sort(failed.begin(), failed.end(),
            [](const nlohmann::json* a, const nlohmann::json* b) { return (*a)["trial"] < (*b)["trial"]; });
  std::ostringstream h;
  h << "<h2>Failed trials (" << failed.size() << " of " << records.size() << ")</h2>\n";
  if (failed.empty()) return h.str() + "<p>None.</p>\n";
  for (const nlohmann::json* r : failed) {
    const int trial = (*r)["trial"].get<int>();
    const nlohmann::json stage = r->value("failed_stage", nlohmann::json());
    h << "<div class=\"trial\" id=\"trial-" << trial << "\"><h3>Trial " << trial;
    if (r->contains("location") && (*r)["location"].is_array()) h << " at " << XmlEscape((*r)["location"].dump());
    h << "</h3>\n<p>Status <code>" << XmlEscape(r->value("status", "?")) << "</code>, failed stage <b>"
      << XmlEscape(stage.is_string() ? stage.get<std::string>() : "-") << "</b></p>\n";
    const nlohmann::json failure = r->value("failure", nlohmann::json());
    if (failure.is_string()) h << "<pre>" << XmlEscape(failure.get<std::string>()) << "</pre>\n";
    h << TrialMedia(dir, trial) << "</div>\n";
  }
  return h.str();
}

std::string Foot() { return "</body></html>\n"; }

}  // namespace

bool WriteRunHtmlReport(const std::string& dir, const nlohmann::json& report,
                        const std::vector<nlohmann::json>& records, std::string* error) {
  const fs::path d(dir);
  std::string page = Head(report.value("scenario", std::string("spatula run")));
  if (report.is_object() && report.contains("totals")) {
    page += Summary(report) + "<h2>Results</h2>\n" + Table(ReportTableOf(report));
  }
  page += Expectations(report) + Map(d) + FailedTrials(d, records) + Foot();
  return WriteFileAtomically((d / kHtmlReportName).string(), page, error);
}

bool WriteSummaryHtmlReport(const std::string& dir, const SummaryPage& p, std::string* error) {
  const fs::path d(dir);
  std::string page = Head(p.title) + Expectations(p.report);
  for (const std::string& img : p.images) page += Image(d, img, img);
  std::string links;
  for (const HtmlLink& l : p.links) {
    if (Exists(d, l.href)) links += "<li><a href=\"" + XmlEscape(l.href) + "\">" + XmlEscape(l.text) + "</a></li>\n";
  }
  if (!links.empty()) page += "<ul>\n" + links + "</ul>\n";
  page += "<h2>Report</h2>\n<pre>" + XmlEscape(p.markdown) + "</pre>\n" + Foot();
  return WriteFileAtomically((d / kHtmlReportName).string(), page, error);
}

}  // namespace spatula::scenarios
