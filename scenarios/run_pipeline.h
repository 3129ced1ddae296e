#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenarios/process_pool.h"
#include "scenarios/scenario.h"
#include "scenarios/shard.h"

namespace spatula::scenarios {

/// How a run's folder and processes are used: what `spatula run` and
/// `spatula service` have in common.
struct RunPipelineOptions {
  std::string out_dir;   ///< DIR: the log, scenario.json, the reports
  int jobs = 1;          ///< unit processes at once, >= 1
  bool resume = false;   ///< finish the units DIR's log lacks
  bool progress = true;  ///< tell the RunProgress (a line on stderr)
  /// Only this shard's units (scenarios/shard.h); DIR then gets shard.json.
  Shard shard;
  /// The run-wide index of unit 0, which the shard's share is taken by (a
  /// sweep cell's first trial; 0 for a run).
  long long shard_first_global_index = 0;
  bool IsValid(std::string* error) const;
};

/// What a run is made of: its units (trials, shifts), each known by an
/// index, how one runs in a process of its own, and the record of one that
/// did not say how it went.
struct RunUnits {
  /// The log DIR holds (run_folder.h: kTrialLogName, kShiftLogName).
  std::string log_name;
  /// The field of a record holding its unit's index: "trial", "shift".
  std::string index_key;
  /// The units to run, by index, in the order to start them (all of the
  /// run's, or a shard's share); those already in the log are skipped.
  std::vector<int> indices;
  /// A unit's process running longer is killed, s.
  double timeout_s = std::numeric_limits<double>::infinity();
  /// Runs unit `index` (in its own process) and returns its record, which
  /// holds index_key. May throw: `threw` then gives the record.
  std::function<nlohmann::json(int index)> run;
  /// The record of unit `index` whose `run` threw, with the exception's message.
  std::function<nlohmann::json(int index, const std::string& what)> threw;
  /// The record of unit `index` whose process ended without one (`job`
  /// says how: timed out, killed by a signal, exited), so that the run goes on.
  std::function<nlohmann::json(int index, const JobResult& job)> crashed;
};

/// What a run's reports are made from, once every unit has its record.
struct RunOutcome {
  std::vector<nlohmann::json> records;  ///< every record of the log, in its order
  size_t resumed = 0;                   ///< units whose records an earlier run left in the log
  int jobs = 1;                         ///< unit processes at once
  double wall_time_s = 0;               ///< from the start of the units to their end, s
};

/// Told how a run goes (with RunPipelineOptions::progress): the progress line.
class RunProgress {
 public:
  virtual ~RunProgress() = default;
  /// Before the first unit: the log's records an earlier run left
  /// (`resumed_units` of the `total_units` to run have one).
  virtual void Started(const std::vector<nlohmann::json>& log_records, size_t resumed_units, size_t total_units,
                       const std::string& log_path) = 0;
  /// A unit's record, just logged; `elapsed_s` since the units started, s.
  virtual void Finished(const nlohmann::json& record, double elapsed_s) = 0;
  /// After the last unit.
  virtual void Ended() = 0;
};

/// Writes the reports into DIR from the outcome; returns the exit status (0
/// written, 1 not) and sets `*error` when not 0.
using WriteReportsFn = std::function<int(const std::string& dir, const RunOutcome& outcome, std::string* error)>;

/// A run of `units` into options.out_dir, in this order: DIR made ready
/// for `scenario` (run_folder.h PrepareRunFolder: a foreign or finished run
/// refused, the fingerprint checked on resume, scenario.json written); the
/// log read, a torn last line cut away (run_log.h); every unit of
/// units.indices the log lacks run in a process of its own, options.jobs at
/// a time, each record appended to the log as its process ends (one that
/// ended without a record gets units.crashed's, and the run goes on); with
/// options.shard, only its share of units.indices runs, DIR/shard.json says
/// which shard DIR holds, and a resume as another shard is refused;
/// `progress` told; then `write_reports` with every record of the log.
/// Returns the exit status (0 done, 1 could not write, 2 bad use of DIR or
/// bad options) and sets `*error` when not 0.
int RunPipeline(const Scenario& scenario, const std::string& scenario_text, const RunPipelineOptions& options,
                const RunUnits& units, RunProgress* progress, const WriteReportsFn& write_reports,
                std::string* error);

}  // namespace spatula::scenarios
