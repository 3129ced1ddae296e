#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "planner/plan_library.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// A run folder's record of how it ran: which build, which plan library.
inline constexpr const char* kRunInfoName = "run.json";

/// run.json's content: "build" {"version", "executable_digest"}
/// (common/build_info.h) and "plan_library": null when the run planned
/// cold, else {"path" (absolute), "digest" (FNV-1a 64 of the file)}.
nlohmann::json RunInfoJson(const std::string& plan_library_path);

/// A finished run folder, as a replay reads it (nothing in it is changed).
struct FinishedRun {
  Scenario scenario;          ///< DIR/scenario.json's text, parsed as when it ran
  std::string scenario_text;  ///< that text
  std::vector<nlohmann::json> records;  ///< DIR/trials.jsonl, every parseable line with "trial"
  /// DIR/run.json; an empty object when the run (an older spatula) wrote none.
  nlohmann::json run_info = nlohmann::json::object();
};

/// Reads run folder `dir`. False, with what is wrong in `*error`: no such
/// folder, no scenario.json or trials.jsonl (not a `spatula run` folder), a
/// scenario text that no longer parses.
bool ReadFinishedRun(const std::string& dir, FinishedRun* run, std::string* error);

/// The record of trial `trial` among `records`; null when there is none.
const nlohmann::json* FindTrialRecord(const std::vector<nlohmann::json>& records, int trial);

/// Where a replayed trial writes its frames and video (empty: none).
struct ReplayOutputs {
  std::string frames_dir;  ///< as RunOneTrial's frames_dir
  std::string video_stem;  ///< as RunOneTrial's video_stem
};

/// Reruns trials `indices` of `scenario` as `spatula run` ran them: each in
/// a process of its own (`jobs` at a time), the same draw (DrawTrial), the
/// same plan library, the scenario's trial timeout, with the outputs
/// `outputs(index)` says. Returns their records in the order of `indices`
/// (a process that ended without one: the crashed record a run logs).
std::vector<nlohmann::json> ReplayTrials(const Scenario& scenario, const std::vector<int>& indices,
                                         const std::function<ReplayOutputs(int index)>& outputs,
                                         std::shared_ptr<const planner::PlanLibrary> plan_library, int jobs);

/// What differs between how a run ran (its run.json) and this replay, as
/// warnings: another binary (version or executable digest), a plan
/// library file changed since (its digest), or used by one and not the
/// other (`library_path` is the file this replay warm-starts from, empty
/// when cold). None when they agree.
std::vector<std::string> ReplayWarnings(const nlohmann::json& run_info, const std::string& library_path);

}  // namespace spatula::scenarios
