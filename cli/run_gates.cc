// What `spatula run`, `service` and `sweep` do after their reports: the
// expectations' exit status and the JUnit file.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "scenarios/expectations.h"
#include "scenarios/junit.h"

namespace spatula::cli {

int ExpectationsStatus(const std::string& command, const std::string& report_path) {
  std::ifstream in(report_path);
  nlohmann::json report;
  try {
    in >> report;
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "spatula %s: cannot read %s to judge the expectations: %s\n", command.c_str(),
                 report_path.c_str(), e.what());
    return 1;
  }
  const std::vector<nlohmann::json> failed = scenarios::FailedExpectations(report);
  for (const nlohmann::json& v : failed) {
    std::fprintf(stderr, "spatula %s: expectation failed: %s\n", command.c_str(),
                 scenarios::ExpectationFailureLine(v).c_str());
  }
  return failed.empty() ? 0 : 3;
}

int CheckJunitPath(const std::string& command, const std::string& path) {
  if (path.empty()) return 0;
  std::error_code ec;
  const std::filesystem::path file(path);
  const std::filesystem::path parent = file.parent_path().empty() ? "." : file.parent_path();
  if (!std::filesystem::is_directory(parent, ec)) {
    std::fprintf(stderr, "spatula %s: --junit %s: the folder %s does not exist; create it or choose another FILE\n",
                 command.c_str(), path.c_str(), parent.string().c_str());
    return 2;
  }
  if (std::filesystem::is_directory(file, ec)) {
    std::fprintf(stderr, "spatula %s: --junit %s is a folder; give a file name\n", command.c_str(), path.c_str());
    return 2;
  }
  return 0;
}

int WriteJunit(const std::string& command, const std::vector<std::pair<std::string, std::string>>& runs,
               const std::string& name, const std::string& path) {
  std::vector<scenarios::JunitSuite> suites;
  std::string error;
  for (const auto& [dir, suite_name] : runs) {
    scenarios::JunitSuite suite;
    if (!scenarios::RunJunitSuite(dir, suite_name, &suite, &error)) {
      std::fprintf(stderr, "spatula %s: --junit: %s\n", command.c_str(), error.c_str());
      return 1;
    }
    suites.push_back(std::move(suite));
  }
  if (!scenarios::WriteJunitFile(path, name, suites, &error)) {
    std::fprintf(stderr, "spatula %s: --junit: %s\n", command.c_str(), error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace spatula::cli
