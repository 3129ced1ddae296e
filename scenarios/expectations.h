// A scenario's `expect:` entries judged against its run's report: which
// hold, with the measured rate and its 95 % Wilson interval. What
// `spatula run` and `spatula service` exit 3 on.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/proportion.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// One expectation at one scope, judged.
struct ExpectationVerdict {
  /// "total flip >= 0.95 (lower 95 % bound)", "location 7 (0.73, -0.18, 0.072) flip >= 0.5".
  std::string name;
  std::string stage;  ///< as the report names it (ExpectationStages)
  /// "total", or the location as the report labels it (LocationLabel).
  std::string scope;
  int location_index = -1;  ///< into Scenario::locations; -1 for the total
  double min_rate = 0;      ///< in [0, 1]
  bool on_lower = false;    ///< judged on the interval's lower end, not k/n
  Proportion measured;      ///< k of n with its 95 % Wilson interval
  /// min_rate <= k/n (or <= lo); false when nothing was measured (n = 0).
  bool passed = false;
};

/// "(0.73, -0.18, 0.072)": a point [x, y, z] in m as the reports label it;
/// "(?)" when `point` is not three numbers.
std::string PointLabel(const nlohmann::json& point);

/// "location 7 (0.73, -0.18, 0.072)": a flip location as the reports label
/// it, by its 0-based index (trials.jsonl's location_index) and p_b in m.
std::string LocationLabel(int location_index, const nlohmann::json& location);

/// Every `expect:` entry of `scenario` judged against `report` (report.json's
/// content from BuildReport, or service.json's from BuildServiceReport): a
/// total entry once, a per-location entry at each location, in the order
/// the file lists them. Empty when the scenario expects nothing.
std::vector<ExpectationVerdict> JudgeExpectations(const Scenario& scenario, const nlohmann::json& report);

/// The verdicts as report.json's and service.json's "expectations": a list of
/// {name, stage, scope, location_index, min_rate, on ("point" | "lower"), k,
/// n, rate (null when n = 0), lo, hi, passed}.
nlohmann::json ExpectationsJson(const std::vector<ExpectationVerdict>& verdicts);

/// A failed entry of ExpectationsJson as one line: "total flip 56/100 = 56 %
/// [46 %, 65 %] (95 % Wilson) < 95 %", with "lower bound 46 %" when it was
/// judged on the interval.
std::string ExpectationFailureLine(const nlohmann::json& verdict);

/// The failed entries of `report`'s "expectations" (none when it has none).
std::vector<nlohmann::json> FailedExpectations(const nlohmann::json& report);

/// A Markdown section "## Expectations" listing every verdict, or empty
/// text when `report` has none.
std::string ExpectationsMarkdown(const nlohmann::json& report);

}  // namespace spatula::scenarios
