// A run folder as JUnit XML, for CI dashboards: one test case per trial
// (per patty of a shift for a service run), one per expectation.
#pragma once

#include <string>
#include <vector>

namespace spatula::scenarios {

/// One <testsuite> of JUnit XML with its counts.
struct JunitSuite {
  std::string xml;  ///< the element, indented by two spaces
  int tests = 0, failures = 0, errors = 0;
};

/// The <testsuite> of the finished run in `run_dir` (a flip or translate
/// run's report.json and trials.jsonl, or a service run's service.json and
/// shifts.jsonl), named `suite_name` (empty: the scenario's name). Test
/// cases: classname the scenario's name; per trial "location 7 (0.73,
/// -0.18, 0.072) trial 73" (translate: "trial 3"), failed with its failed
/// stage and the judge's message (`<failure message="flip: ...">`), or an
/// error when it could not run (crashed, bad input, planning threw); its
/// seed and draw in its system-out (the schema CI tools accept allows
/// properties on a suite only). A service run: per patty of each shift
/// "shift 2 patty 3 (0.70, -0.15, 0.072)", failed when it was not flipped
/// or not put on the tray; a shift that did not run is one error. Then one
/// test case per expectation, classname SCENARIO.expectations. The suite's
/// properties: scenario, file, seed, behavior. False with `*error` when
/// the folder's report or log cannot be read.
bool RunJunitSuite(const std::string& run_dir, const std::string& suite_name, JunitSuite* suite, std::string* error);

/// A JUnit XML document: `<testsuites>` named `name` around `suites`, with
/// their total counts.
std::string JunitDocument(const std::string& name, const std::vector<JunitSuite>& suites);

/// Writes JunitDocument(name, suites) to `path` atomically (a killed run
/// leaves the old file or none, never half of one). False with `*error`.
bool WriteJunitFile(const std::string& path, const std::string& name, const std::vector<JunitSuite>& suites,
                    std::string* error);

}  // namespace spatula::scenarios
