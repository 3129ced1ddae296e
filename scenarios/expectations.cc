// Judging a scenario's `expect:` entries against its report.
#include "scenarios/expectations.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "common/markdown_table.h"

namespace spatula::scenarios {
namespace {

using Json = nlohmann::json;

// "94.5", "56": a rate in percent, one decimal at most.
std::string Percent(double rate) {
  std::string s = fmt::format("{:.1f}", 100 * rate);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
  return s + " %";
}

// The count of `stage` and of what it is out of in a report row.
Proportion Measure(Behavior behavior, const Json& row, const std::string& stage) {
  std::string of = "trials";
  if (behavior == Behavior::kTranslate && stage == "legs_passed") of = "legs";
  if (behavior == Behavior::kService) of = "burgers";
  const int n = row.value(of, 0), k = row.value(stage, 0);
  return WilsonInterval(std::min(std::max(k, 0), std::max(n, 0)), std::max(n, 0));
}

ExpectationVerdict Judge(const StageExpectation& x, const Proportion& p, const std::string& scope, int location) {
  ExpectationVerdict v;
  v.stage = x.stage;
  v.scope = scope;
  v.location_index = location;
  v.min_rate = x.min_rate;
  v.on_lower = x.on_lower;
  v.measured = p;
  const double judged = x.on_lower ? p.lo : p.rate;
  v.passed = p.trials > 0 && judged >= x.min_rate;
  v.name = fmt::format("{} {} >= {:g}{}", scope, x.stage, x.min_rate, x.on_lower ? " (lower 95 % bound)" : "");
  return v;
}

}  // namespace

std::string PointLabel(const Json& p) {
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) return "(?)";
  return fmt::format("({:.2f}, {:.2f}, {:.3f})", p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

std::string LocationLabel(int location_index, const Json& p) {
  return fmt::format("location {} {}", location_index, PointLabel(p));
}

std::vector<ExpectationVerdict> JudgeExpectations(const Scenario& s, const Json& report) {
  std::vector<ExpectationVerdict> out;
  const Json totals = report.value("totals", Json::object());
  for (const StageExpectation& x : s.expect) {
    if (!x.per_location) {
      out.push_back(Judge(x, Measure(s.behavior, totals, x.stage), "total", -1));
      continue;
    }
    const Json rows = report.value("locations", Json::array());
    for (size_t l = 0; l < rows.size(); ++l) {
      const int index = static_cast<int>(l);
      out.push_back(Judge(x, Measure(s.behavior, rows[l], x.stage), LocationLabel(index, rows[l]["location"]), index));
    }
  }
  return out;
}

Json ExpectationsJson(const std::vector<ExpectationVerdict>& verdicts) {
  Json out = Json::array();
  for (const ExpectationVerdict& v : verdicts) {
    const Proportion& p = v.measured;
    out.push_back({{"name", v.name},
                   {"stage", v.stage},
                   {"scope", v.scope},
                   {"location_index", v.location_index >= 0 ? Json(v.location_index) : Json()},
                   {"min_rate", v.min_rate},
                   {"on", v.on_lower ? "lower" : "point"},
                   {"k", p.successes},
                   {"n", p.trials},
                   {"rate", p.trials > 0 ? Json(p.rate) : Json()},
                   {"lo", p.lo},
                   {"hi", p.hi},
                   {"passed", v.passed}});
  }
  return out;
}

std::string ExpectationFailureLine(const Json& v) {
  const int k = v.value("k", 0), n = v.value("n", 0);
  const double min_rate = v.value("min_rate", 0.0);
  if (n == 0) {
    return fmt::format("{} {}: nothing measured (0 of 0), expected at least {}", v.value("scope", ""),
                       v.value("stage", ""), Percent(min_rate));
  }
  const std::string measured = fmt::format("{} {} {}/{} = {} [{}, {}] (95 % Wilson)", v.value("scope", ""),
                                           v.value("stage", ""), k, n, Percent(v.value("rate", 0.0)),
                                           Percent(v.value("lo", 0.0)), Percent(v.value("hi", 1.0)));
  if (v.value("on", "point") == "lower") {
    return measured + ": lower bound " + Percent(v.value("lo", 0.0)) + " < " + Percent(min_rate);
  }
  return measured + " < " + Percent(min_rate);
}

std::vector<Json> FailedExpectations(const Json& report) {
  std::vector<Json> failed;
  if (!report.is_object() || !report.contains("expectations") || !report["expectations"].is_array()) return failed;
  for (const Json& v : report["expectations"]) {
    if (!v.value("passed", false)) failed.push_back(v);
  }
  return failed;
}

std::string ExpectationsMarkdown(const Json& report) {
  if (!report.contains("expectations") || report["expectations"].empty()) return "";
  MarkdownTable table({"expectation", "measured", "95 % interval", "verdict"});
  int failed = 0;
  for (const Json& v : report["expectations"]) {
    const bool passed = v.value("passed", false);
    failed += passed ? 0 : 1;
    const int n = v.value("n", 0);
    table.Row({v.value("name", ""), fmt::format("{}/{}", v.value("k", 0), n),
               n > 0 ? "[" + Percent(v.value("lo", 0.0)) + ", " + Percent(v.value("hi", 1.0)) + "]" : "-",
               passed ? "holds" : "**fails**"});
  }
  std::ostringstream md;
  md << "## Expectations\n\n" << table.text() << "\n"
     << (failed == 0 ? std::string("Every expectation of the scenario's `expect:` holds.")
                     : fmt::format("{} of {} expectations fail: `spatula` exits 3.", failed,
                                   report["expectations"].size()))
     << " An expectation `on: lower` holds when the lower end of the 95 % Wilson interval reaches the rate.\n";
  return md.str();
}

}  // namespace spatula::scenarios
