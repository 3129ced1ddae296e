#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "planner/plan_library.h"
#include "scenarios/run_pipeline.h"
#include "scenarios/scenario.h"
#include "sim/perturbation.h"
#include "trials/realism.h"

namespace spatula::scenarios {

/// One trial of a scenario: which location (or waypoint run) and repeat, its
/// seed, and what it drew. A pure function of the scenario and the index.
struct TrialSpec {
  int index = 0;           ///< 0-based over the whole run
  int location_index = 0;  ///< flip: into Scenario::locations; translate: 0
  int repeat = 0;          ///< 0-based within the location
  uint64_t seed = 0;       ///< derived from the scenario's seed, the location and the repeat
  /// Flip: placement offset from the location, m, world (x-y).
  /// Translate: the burger's offset on the blade from its centre, m, blade frame (x-y).
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();
  /// The truth the simulator runs: the scenario's perturbation and the
  /// realism draw's arm, camera and patty thickness.
  sim::WorldPerturbation world;
  /// This trial's draw from the scenario's realism profile.
  trials::RealismDraw realism;
};

/// How many trials `scenario` has: its trials per location times its
/// locations (flip) or its trials (translate); 0 for a service scenario.
int NumTrials(const Scenario& scenario);

/// Trial `index` of `scenario`, 0 <= index < NumTrials: its location and
/// repeat (location-major), seed and draws, a function of the scenario and
/// the index alone (scenarios/draws.h).
TrialSpec DrawTrial(const Scenario& scenario, int index);

/// Every trial of `scenario`, in index order (location-major); none for a
/// service scenario (its shifts are DrawShifts').
std::vector<TrialSpec> DrawTrials(const Scenario& scenario);

/// Runs one trial in this process and returns its trials.jsonl record.
/// Failures (bad plan, lost burger) are fields of the record, never throws.
/// With `frames_dir` non-empty, writes the overhead and detection frames,
/// a frame at each sub-behaviour boundary, records.csv and fig7.png there.
/// With `plan_library`, flip trials warm-start their plans from it
/// (trials::FlipTrialOptions::plan_library). With `video_stem` non-empty, a
/// flip trial is filmed into STEM.mp4 and STEM_flip.png
/// (trials/video_recorder.h) and its record gets "video" (the files' names
/// and the frame count) or "video_error". Frames and videos are rendered
/// from copies of the state: the record is the same without them, the
/// fields record_compare.h ArtifactFields names aside.
nlohmann::json RunOneTrial(const Scenario& scenario, const TrialSpec& spec, const std::string& frames_dir,
                           std::shared_ptr<const planner::PlanLibrary> plan_library = nullptr,
                           const std::string& video_stem = "");

/// Which trials of a run keep their frames, or their video.
enum class KeptTrials {
  kNone,
  kAll,     ///< every trial, as it runs
  kFailed,  ///< after the run, each failed trial replayed (scenarios/replay.h) with them
};

/// Whether the trial with record `record` failed: it did not run ("status"
/// not ok) or a stage failed ("failed_stage" set), as the reports count it.
bool TrialFailed(const nlohmann::json& record);

/// Where trial `trial`'s frames go in run folder `out_dir`: DIR/frames/trial_NNNN.
std::string TrialFramesDir(const std::string& out_dir, int trial);
/// The stem of trial `trial`'s video in run folder `out_dir`:
/// DIR/videos/trial_NNNN (.mp4, _flip.png).
std::string TrialVideoStem(const std::string& out_dir, int trial);

/// The record of trial `spec` whose process wrote none (killed past
/// `trial_timeout_s`, s, crashed, or exited without one): status
/// "crashed", failed_stage "process", and how it ended.
nlohmann::json CrashedTrialRecord(const TrialSpec& spec, const JobResult& job, double trial_timeout_s);

/// `spatula run`'s options: the run folder's and processes' (out_dir, jobs,
/// resume, progress: run_pipeline.h), and the trials'.
struct RunOptions : RunPipelineOptions {
  KeptTrials save_frames = KeptTrials::kNone;  ///< DIR/frames/trial_NNNN/
  KeptTrials video = KeptTrials::kNone;        ///< DIR/videos/trial_NNNN.mp4 (flip trials)
  /// Flip trials warm-start from it; null: cold.
  std::shared_ptr<const planner::PlanLibrary> plan_library;
  /// The file plan_library was read from, recorded in DIR/run.json so that
  /// a replay warm-starts as the run did; empty with no library.
  std::string plan_library_path;
};

/// `spatula run`: the scenario's trials as the units of a run
/// (run_pipeline.h RunPipeline): every trial in its own process, `jobs` at a
/// time, each record appended to DIR/trials.jsonl as it finishes (with
/// `resume`, only the trials it lacks); then report.json, report.csv,
/// report.md and map.png; run.json (scenarios/replay.h); with KeptTrials::kFailed
/// the failed trials' frames or videos; report.html. Returns the exit status (0 done, 1 could not
/// write, 2 bad use of DIR) and sets `*error` when not 0.
int RunScenario(const Scenario& scenario, const std::string& scenario_text, const RunOptions& options,
                std::string* error);

/// Writes report.json, report.csv, report.md and map.png into run folder
/// `dir` from `outcome` (every trial record of the run): what RunScenario
/// writes after its trials, and `spatula merge` after merging shards. A
/// `note` not empty ("partial: ...") is report.json's "note" and the first
/// paragraph of report.md. Returns the exit status (0 written, 1 not).
int WriteRunReports(const Scenario& scenario, const std::string& dir, const RunOutcome& outcome,
                    const std::string& note, std::string* error);

/// The reports of a run from its trial records (any order): report.json's content.
nlohmann::json BuildReport(const Scenario& scenario, const std::vector<nlohmann::json>& trials);
/// The report's main table as text cells: Table I's rows per location (a
/// flip run) or the legs (translate), each rate with its 95 % Wilson
/// interval (RateWithInterval); the last row is the totals. report.md and
/// report.html both write it.
struct ReportTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each as many cells as `header`
};
ReportTable ReportTableOf(const nlohmann::json& report);
/// Table I's chained verdicts of a flip trial's record: "scoop", "pickup",
/// "flip", "flip_paper", each true only if the stage before it was (the
/// flip, either rule, after the pickup), from each judge's own verdict in
/// the record. What report.json counts and `spatula compare` pairs.
std::map<std::string, bool> FlipChain(const nlohmann::json& record);

/// report.md (Table I layout) and report.csv from BuildReport's result.
std::string ReportMarkdown(const nlohmann::json& report);
std::string ReportCsv(const nlohmann::json& report);

}  // namespace spatula::scenarios
