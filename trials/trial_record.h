#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <vector>

#include "trials/flip_trial.h"
#include "trials/translate_trial.h"

namespace spatula::trials {

/// Everything a flip trial measured, as JSON (the fields of `spatula trial
/// --json` and of a trials.jsonl line).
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
