// Replaying a finished run's trials: the folder read without changing it,
// the trials rerun in processes as the run ran them, and what differs
// between the build and library of the run and those of the replay.
#include "scenarios/replay.h"

#include <filesystem>
#include <fstream>

#include "common/build_info.h"
#include "scenarios/process_pool.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "scenarios/json_file.h"
#include "scenarios/runner.h"
#include "sim/gl_driver_preload.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// Every line of the log that parses and holds "trial" (read only: a torn
// last line is skipped, not cut away as a resume would).
std::vector<nlohmann::json> ReadRecords(const fs::path& log) {
  std::vector<nlohmann::json> out;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("trial") && j["trial"].is_number_integer()) out.push_back(j);
  }
  return out;
}

}  // namespace

nlohmann::json RunInfoJson(const std::string& plan_library_path) {
  const BuildInfo& build = CurrentBuild();
  nlohmann::json info;
  info["build"] = {{"version", build.version}, {"executable_digest", build.executable_digest}};
  if (plan_library_path.empty()) {
    info["plan_library"] = nullptr;
  } else {
    std::error_code ec;
    const fs::path abs = fs::absolute(plan_library_path, ec);
    info["plan_library"] = {{"path", (ec ? fs::path(plan_library_path) : abs).string()},
                            {"digest", FileDigest(plan_library_path)}};
  }
  return info;
}

bool ReadFinishedRun(const std::string& dir, FinishedRun* run, std::string* error) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir + ": no such run folder";
    return false;
  }
  const RunFolder folder(dir, kTrialLogName);
  if (!fs::exists(folder.meta, ec) || !fs::exists(folder.log, ec)) {
    *error = dir + " is not the folder of a spatula run (it lacks scenario.json or " + kTrialLogName + ")";
    return false;
  }
  nlohmann::json meta;
  if (!ReadJsonFile(folder.meta, &meta, error)) return false;
  if (!meta.is_object() || !meta.contains("text") || !meta["text"].is_string()) {
    *error = folder.meta.string() + ": no scenario text (field \"text\")";
    return false;
  }
  run->scenario_text = meta["text"].get<std::string>();
  const std::string file = meta.value("file", std::string("scenario.json"));
  std::optional<Scenario> scenario = ParseScenario(run->scenario_text, file, error);
  if (!scenario) {
    *error = folder.meta.string() + ": the scenario no longer parses: " + *error;
    return false;
  }
  if (scenario->behavior == Behavior::kService) {
    *error = dir + " holds a service run; replay reruns trials of spatula run";
    return false;
  }
  run->scenario = std::move(*scenario);
  run->records = ReadRecords(folder.log);
  run->run_info = nlohmann::json::object();
  const fs::path info = fs::path(dir) / kRunInfoName;
  if (fs::exists(info, ec) && !ReadJsonFile(info, &run->run_info, error)) return false;
  return true;
}

const nlohmann::json* FindTrialRecord(const std::vector<nlohmann::json>& records, int trial) {
  for (const nlohmann::json& r : records) {
    if (r["trial"].get<int>() == trial) return &r;
  }
  return nullptr;
}

std::vector<nlohmann::json> ReplayTrials(const Scenario& scenario, const std::vector<int>& indices,
                                         const std::function<ReplayOutputs(int index)>& outputs,
                                         std::shared_ptr<const planner::PlanLibrary> plan_library, int jobs) {
  std::vector<PoolJob> work;
  std::vector<TrialSpec> specs;
  for (const int i : indices) specs.push_back(DrawTrial(scenario, i));
  for (size_t k = 0; k < indices.size(); ++k) {
    work.push_back([&, k]() {
      const ReplayOutputs out = outputs(indices[k]);
      return RunOneTrial(scenario, specs[k], out.frames_dir, plan_library, out.video_stem)
          .dump(-1, ' ', false, kReplaceInvalidUtf8);
    });
  }
  std::vector<nlohmann::json> records(indices.size());
  sim::PreloadGlDriver();  // each replayed trial's process inherits it (sim/gl_driver_preload.h)
  ProcessPoolOptions pool;
  pool.max_jobs = std::max(1, jobs);
  pool.timeout_s = scenario.trial_timeout_s;
  RunProcessPool(work, pool, [&](const JobResult& job) {
    nlohmann::json rec = nlohmann::json::parse(job.output, nullptr, /*allow_exceptions=*/false);
    records[job.index] = rec.is_object() && rec.contains("trial")
                             ? rec
                             : CrashedTrialRecord(specs[job.index], job, scenario.trial_timeout_s);
    return true;
  });
  return records;
}

std::vector<std::string> ReplayWarnings(const nlohmann::json& run_info, const std::string& library_path) {
  std::vector<std::string> out;
  if (!run_info.contains("build")) {
    out.push_back("the run folder records no build (no run.json): whether the same binary ran it is unknown");
    return out;
  }
  const BuildInfo& now = CurrentBuild();
  const nlohmann::json& then = run_info["build"];
  const std::string version = then.value("version", ""), digest = then.value("executable_digest", "");
  if (digest != now.executable_digest) {
    out.push_back("another binary ran this run (" + version + ", executable " + digest + "; this is " + now.version +
                  ", executable " + now.executable_digest + "): the replay may differ for that reason alone");
  }
  const nlohmann::json lib = run_info.value("plan_library", nlohmann::json());
  if (lib.is_object() && library_path.empty()) {
    out.push_back("the run warm-started from the plan library " + lib.value("path", "") +
                  ", this replay plans cold");
  } else if (!lib.is_object() && !library_path.empty()) {
    out.push_back("the run planned cold, this replay warm-starts from " + library_path);
  } else if (lib.is_object() && FileDigest(library_path) != lib.value("digest", "")) {
    out.push_back("the plan library " + library_path + " changed since the run (digest " + lib.value("digest", "") +
                  ", now " + FileDigest(library_path) + ")");
  }
  return out;
}

}  // namespace spatula::scenarios
