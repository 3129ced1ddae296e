#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <vector>

#include "trials/flip_trial.h"
#include "trials/translate_trial.h"

namespace spatula::trials {

/// The first thing that went wrong in a trial, as `failed_stage` and
/// `failure` record it; `stage` empty when nothing did.
struct TrialFailure {
  std::string stage;  ///< input, planning, collision, scoop, pickup, flip (translate: collision, translate)
  std::string why;    ///< the failing verdict's message
};

/// In the order of the behaviour: bad input, a failed plan, then stage by
/// stage (scoop, pickup, flip) a bad contact in that stage ("collision"),
/// which precedes its own verdict, then the verdict. A collision therefore
/// wins over its own stage's and every later stage's verdict, and an earlier
/// stage's failed verdict wins over it. A bad contact outside every judged
/// stage is a "collision" after them.
TrialFailure FirstFailure(const FlipTrialResult& r);

/// The same for a translate trial: leg by leg, a bad contact in the leg
/// ("collision"), then its verdict ("translate").
TrialFailure FirstFailure(const TranslateTrialResult& r);

/// Everything a flip trial measured, as JSON (the fields of `spatula trial
/// --json` and of a trials.jsonl line). Each judge's verdict is its own;
/// `chain` counts them as Table I does (a stage counts only if the one
/// before it did).
nlohmann::json TrialResultToJson(const FlipTrialResult& r);

/// Everything a translate trial measured, as JSON (a trials.jsonl line).
nlohmann::json TranslateTrialResultToJson(const TranslateTrialResult& r);

/// The recorded run (every 10 ms) as CSV: header and one line per record.
std::string TrackRecordsCsv(const sim::TrackingResult& tracking, const std::vector<sim::TrajectorySegment>& segments);

/// Writes DIR/records.csv and DIR/fig7.png (desired against actual blade
/// path, by scenarios/plots/plot_trial.py); a failure is recorded as
/// `frames_error` in `*record` and costs only the files.
void WriteTrialPlots(const std::string& dir, const sim::TrackingResult& tracking,
                     const std::vector<sim::TrajectorySegment>& segments, const std::string& title,
                     nlohmann::json* record);

}  // namespace spatula::trials
