#pragma once

#include <filesystem>
#include <string>

#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// The log file of each kind of run a folder may hold.
inline constexpr const char* kTrialLogName = "trials.jsonl";
inline constexpr const char* kShiftLogName = "shifts.jsonl";

/// The files of a run folder DIR: its JSONL log and its scenario.json (the
/// scenario's name, file, fingerprint and text, which --resume checks).
struct RunFolder {
  /// DIR = `dir`; the log is DIR/`log_name` (kTrialLogName, kShiftLogName).
  RunFolder(const std::string& dir, const std::string& log_name);
  std::filesystem::path dir, log, meta;
};

/// Makes `folder` ready for a run of `scenario` and writes its scenario.json
/// (`scenario_text` as the text). Refused, with nothing written: DIR is a
/// file; DIR holds another kind of run's log; DIR holds this kind's log and
/// not `resume`; with `resume`, DIR's scenario.json names another scenario
/// or another version of it (its fingerprint differs). Returns the exit
/// status: 0 ready, 1 could not write, 2 bad use of DIR; `*error` says why
/// when not 0.
int PrepareRunFolder(const RunFolder& folder, const Scenario& scenario, const std::string& scenario_text, bool resume,
                     std::string* error);

}  // namespace spatula::scenarios
