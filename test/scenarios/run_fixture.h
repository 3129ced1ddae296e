// Run folders written by hand, for the readers of runs (compare, JUnit):
// report.json, scenario.json and trials.jsonl of flip trials whose
// verdicts a test chooses.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spatula::test {

/// One trial: its location and the stage it failed ("" passed; "input",
/// "process" for a trial that could not run).
struct FixtureTrial {
  int location_index = 0;
  std::string failed;
  std::string message = "the judge's message";
};

/// A fresh folder under the temporary directory, unique to this process.
inline std::filesystem::path FixtureDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spatula_fixture_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The locations the fixture's runs use, m, world.
inline nlohmann::json FixtureLocations() { return {{0.75, 0.0, 0.072}, {0.73, -0.18, 0.072}}; }

/// A flip trial's record as RunOneTrial writes one (the fields readers use).
inline nlohmann::json FixtureRecord(int index, const FixtureTrial& t, unsigned seed) {
  const bool ran = t.failed != "input" && t.failed != "process";
  auto passed = [&t, ran](const char* stage) {
    if (!ran) return false;
    const std::vector<std::string> order = {"scoop", "pickup", "flip"};
    for (const std::string& s : order) {
      if (s == t.failed) return false;
      if (s == stage) return true;
    }
    return true;
  };
  nlohmann::json rec = {{"trial", index},
                        {"location_index", t.location_index},
                        {"seed", seed * 1000 + static_cast<unsigned>(index)},
                        {"location", FixtureLocations()[t.location_index]},
                        {"perturbation", {{"blade_friction", 0.35 + 0.001 * index}}},
                        {"realism", {{"profile", "paper"}}},
                        {"status", ran ? "ok" : "crashed"},
                        {"wall_time_s", 1.25},
                        {"failed_stage", t.failed.empty() ? nlohmann::json() : nlohmann::json(t.failed)},
                        {"failure", t.failed.empty() ? nlohmann::json() : nlohmann::json(t.message)}};
  if (ran) {
    for (const char* stage : {"scoop", "pickup", "flip"}) rec[stage] = {{"success", passed(stage)}};
    rec["flip_paper"] = rec["flip"];
  }
  return rec;
}

/// Writes a flip run of `trials` into `dir`: trials.jsonl, scenario.json
/// (fingerprint `fingerprint`) and a report.json with `extra` merged in.
inline void WriteFixtureRun(const std::filesystem::path& dir, unsigned seed, const std::vector<FixtureTrial>& trials,
                            const std::string& fingerprint = "fp", const nlohmann::json& extra = {}) {
  std::ofstream log(dir / "trials.jsonl");
  for (size_t i = 0; i < trials.size(); ++i) log << FixtureRecord(static_cast<int>(i), trials[i], seed).dump() << "\n";
  std::ofstream(dir / "scenario.json") << nlohmann::json{{"scenario", "fixture"}, {"fingerprint", fingerprint}}.dump();
  nlohmann::json report = {{"scenario", "fixture"}, {"file", "fixture.yaml"}, {"behavior", "flip"}, {"seed", seed}};
  report["locations"] = nlohmann::json::array();
  for (const nlohmann::json& p : FixtureLocations()) report["locations"].push_back({{"location", p}});
  if (extra.is_object()) report.update(extra);
  std::ofstream(dir / "report.json") << report.dump(2);
}

}  // namespace spatula::test
