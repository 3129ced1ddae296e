// `spatula sweep`: a scenario run at every combination of the levels of one
// or two fields, each combination (a cell) an ordinary run folder, and the
// stages' success rates against the levels.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace spatula::scenarios {

/// The sweep's record of itself in DIR, which --resume checks.
inline constexpr const char* kSweepSpecName = "sweep_spec.json";

/// Adds (or replaces, by path) the field `--vary FIELD=V1,V2,...` names in
/// `scenario->sweep`, each level checked with SetScenarioField. Levels are
/// split at the commas outside brackets ("perturb.blade_friction=0.3,[0.4,
/// 0.6]"). False with "--vary FIELD: what; allowed: ..." and the scenario
/// unchanged on a bad field, level or count of fields.
bool AddVaryFlag(const std::string& flag, Scenario* scenario, std::string* error);

/// One combination of the sweep's levels: the base scenario with them set.
struct SweepCell {
  int index = 0;
  std::string dir_name;             ///< "cell_00", ... under DIR
  std::vector<std::string> levels;  ///< one per axis, as YAML text
  Scenario scenario;
};

/// Every cell of `base`'s sweep, the first field's levels outermost; false
/// with a message when the sweep is empty or a level does not set.
bool SweepCells(const Scenario& base, std::vector<SweepCell>* cells, std::string* error);

/// Runs every cell of `base`'s sweep into options.out_dir/cell_NN (RunScenario,
/// with options' jobs, resume, plan library and shard: a shard runs, in
/// every cell, the trials whose run-wide index SweepCellFirstIndex + trial
/// is its, and DIR gets shard.json), after writing
/// DIR/sweep_spec.json (the fields, levels and base fingerprint; with
/// `resume` it must match, and without it DIR must be new or empty); then
/// sweep.json, sweep.csv, sweep.md and sweep.png. Every trial index draws
/// the same at every level (common random numbers: DrawTrial). Returns
/// the exit status (0 done, 1 could not write or run, 2 bad use of DIR).
int RunSweep(const Scenario& base, const std::string& scenario_text, const RunOptions& options,
             std::string* error);

/// The run-wide index of `cell`'s first trial, cell * trials per cell: a
/// shard's share of a sweep is taken by it (scenarios/shard.h).
long long SweepCellFirstIndex(const SweepCell& cell);

/// sweep.json, sweep.csv, sweep.md, sweep.png and report.html in sweep
/// folder `dir` from its cells' report.json: what RunSweep writes after
/// the cells, and `spatula merge` after merging a sweep's shards. The exit
/// status (0 written, 1 not).
int WriteSweepFolderReports(const Scenario& base, const std::vector<SweepCell>& cells, const std::string& dir,
                            std::string* error);

/// The base scenario (with its sweep) of the sweep folder `dir` as it ran:
/// its first cell's scenario text with sweep_spec.json's fields and
/// levels. False with why when they do not make the sweep the spec names.
bool ReadSweepBase(const std::string& dir, Scenario* base, std::string* error);

/// sweep.json's content from the cells' report.json files under `dir`.
nlohmann::json BuildSweepReport(const Scenario& base, const std::vector<SweepCell>& cells,
                                const std::vector<nlohmann::json>& cell_reports);
/// sweep.md and sweep.csv from BuildSweepReport's result.
std::string SweepMarkdown(const nlohmann::json& report);
std::string SweepCsv(const nlohmann::json& report);

}  // namespace spatula::scenarios
