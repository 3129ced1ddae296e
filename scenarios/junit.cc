// JUnit XML from a run folder's report and log.
#include "scenarios/junit.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"
#include "common/xml_text.h"
#include "scenarios/expectations.h"
#include "scenarios/run_folder.h"
#include "scenarios/json_file.h"
#include "scenarios/run_log.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::json;

std::string X(const std::string& text) { return XmlEscape(text); }

std::string Dump(const Json& j) { return j.dump(-1, ' ', false, kReplaceInvalidUtf8); }

// A number of seconds as the schema's time pattern takes it (no exponent).
std::string Seconds(const Json& v) { return fmt::format("{:.3f}", v.is_number() ? std::max(0.0, v.get<double>()) : 0.0); }

// Adds one test case to `suite`: `kind` "failure", "error" or "" (passed).
void AddCase(JunitSuite* suite, const std::string& classname, const std::string& name, const std::string& time,
             const std::string& kind, const std::string& message, const std::string& detail,
             const std::string& out) {
  std::ostringstream x;
  x << "    <testcase classname=\"" << X(classname) << "\" name=\"" << X(name) << "\" time=\"" << time << "\"";
  if (kind.empty() && out.empty()) {
    x << "/>\n";
  } else {
    x << ">\n";
    if (!kind.empty()) {
      x << "      <" << kind << " message=\"" << X(message) << "\" type=\"" << X(message.substr(0, message.find(':')))
        << "\">" << X(detail) << "</" << kind << ">\n";
    }
    if (!out.empty()) x << "      <system-out>" << X(out) << "</system-out>\n";
    x << "    </testcase>\n";
  }
  suite->xml += x.str();
  ++suite->tests;
  suite->failures += kind == "failure" ? 1 : 0;
  suite->errors += kind == "error" ? 1 : 0;
}

// A trial's test case: its failed stage and the judge's message.
void AddTrialCase(const Json& rec, const std::string& classname, JunitSuite* suite) {
  const int trial = rec.value("trial", -1);
  std::string name = fmt::format("trial {}", trial);
  if (rec.contains("location_index")) {
    name = LocationLabel(rec.value("location_index", 0), rec.value("location", Json())) + " " + name;
  }
  const Json stage = rec.value("failed_stage", Json());
  const std::string status = rec.value("status", "ok");
  std::string kind, message;
  if (!stage.is_null() || status != "ok") {
    const std::string stage_name = stage.is_string() ? stage.get<std::string>() : status;
    const Json failure = rec.value("failure", Json());
    message = stage_name + ": " + (failure.is_string() ? failure.get<std::string>() : rec.value("message", ""));
    // A trial that could not run is an error; one the judges failed, a failure.
    const bool ran = status == "ok" && stage_name != "input" && stage_name != "process";
    kind = ran ? "failure" : "error";
  }
  std::string out = "seed: " + Dump(rec.value("seed", Json())) + "\n";
  if (rec.contains("perturbation")) out += "draw: " + Dump(rec["perturbation"]) + "\n";
  if (rec.contains("realism")) out += "realism draw: " + Dump(rec["realism"]) + "\n";
  AddCase(suite, classname, name, Seconds(rec.value("wall_time_s", Json())), kind, message, message, out);
}

// A service shift's test cases: one per patty, or one error when it did not run.
void AddShiftCases(const Json& shift, const std::string& classname, JunitSuite* suite) {
  const int index = shift.value("shift", -1);
  const std::string out = "seed: " + Dump(shift.value("seed", Json())) + "\n" +
                          (shift.contains("draws") ? "draws: " + Dump(shift["draws"]) + "\n" : "");
  const Json burgers = shift.value("burgers", Json::array());
  if (burgers.empty()) {
    const std::string message = "shift: " + shift.value("message", std::string("did not run"));
    AddCase(suite, classname, fmt::format("shift {}", index), Seconds(shift.value("wall_s", Json())), "error",
            message, message, out);
    return;
  }
  for (const Json& b : burgers) {
    const std::string name =
        fmt::format("shift {} patty {} {}", index, b.value("burger", 0), PointLabel(b.value("true_location", Json())));
    std::string message;
    if (!b.value("flipped", false)) {
      message = "flipped: " + b.value("flip_message", std::string("not flipped"));
    } else if (!b.value("transferred", false)) {
      message = "transferred: " + b.value("transfer_message", std::string("not on the tray"));
    }
    AddCase(suite, classname, name, Seconds(Json()), message.empty() ? "" : "failure", message, message, out);
  }
}

std::string Properties(const Json& report, bool service) {
  const Json& head = service ? report["scenario"] : report;
  const std::string name = service ? head.value("name", "") : head.value("scenario", "");
  std::ostringstream x;
  x << "    <properties>\n";
  auto prop = [&x](const std::string& key, const std::string& value) {
    x << "      <property name=\"" << X(key) << "\" value=\"" << X(value) << "\"/>\n";
  };
  prop("scenario", name);
  prop("file", head.value("file", ""));
  prop("behavior", head.value("behavior", ""));
  prop("seed", Dump(head.value("seed", Json())));
  x << "    </properties>\n";
  return x.str();
}

}  // namespace

bool RunJunitSuite(const std::string& run_dir, const std::string& suite_name, JunitSuite* suite, std::string* error) {
  const fs::path dir(run_dir);
  const bool service = fs::exists(dir / kShiftLogName);
  Json report;
  if (!ReadJsonFile(dir / (service ? "service.json" : "report.json"), &report, error)) return false;
  const std::vector<Json> records =
      ReadRunLog((dir / (service ? kShiftLogName : kTrialLogName)).string(), service ? "shift" : "trial", error);
  if (!error->empty()) return false;
  const std::string scenario = service ? report["scenario"].value("name", "") : report.value("scenario", "");
  JunitSuite cases;
  for (const Json& rec : records) {
    if (service) {
      AddShiftCases(rec, scenario, &cases);
    } else {
      AddTrialCase(rec, scenario, &cases);
    }
  }
  for (const Json& v : report.value("expectations", Json::array())) {
    const std::string message = v.value("passed", false) ? "" : "expectation failed: " + ExpectationFailureLine(v);
    AddCase(&cases, scenario + ".expectations", v.value("name", ""), Seconds(Json()),
            message.empty() ? "" : "failure", message, message, "");
  }
  const std::string name = suite_name.empty() ? scenario : suite_name;
  suite->tests = cases.tests;
  suite->failures = cases.failures;
  suite->errors = cases.errors;
  suite->xml = fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\">\n", X(name),
                           cases.tests, cases.failures, cases.errors) +
               Properties(report, service) + cases.xml + "  </testsuite>\n";
  return true;
}

std::string JunitDocument(const std::string& name, const std::vector<JunitSuite>& suites) {
  int tests = 0, failures = 0, errors = 0;
  std::string body;
  for (const JunitSuite& s : suites) {
    tests += s.tests;
    failures += s.failures;
    errors += s.errors;
    body += s.xml;
  }
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"{}\" tests=\"{}\" failures=\"{}\" "
                     "errors=\"{}\">\n",
                     X(name), tests, failures, errors) +
         body + "</testsuites>\n";
}

bool WriteJunitFile(const std::string& path, const std::string& name, const std::vector<JunitSuite>& suites,
                    std::string* error) {
  return WriteFileAtomically(path, JunitDocument(name, suites), error);
}

}  // namespace spatula::scenarios
