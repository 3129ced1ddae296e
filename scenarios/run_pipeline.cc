// RunPipeline: the run folder, the log and --resume, the units through the
// process pool, the records of units that crashed, the progress, the reports.
#include "scenarios/run_pipeline.h"

#include <filesystem>
#include <set>

#include "common/atomic_file.h"
#include "common/demand.h"
#include "common/stopwatch.h"
#include "scenarios/json_file.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "sim/gl_driver_preload.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// The units of `indices` that no record of `log_records` names, in order.
std::vector<int> PendingUnits(const std::vector<int>& indices, const std::vector<nlohmann::json>& log_records,
                              const std::string& index_key) {
  std::set<int> done;
  for (const nlohmann::json& j : log_records) {
    if (j[index_key].is_number_integer()) done.insert(j[index_key].get<int>());
  }
  std::vector<int> pending;
  for (const int i : indices) {
    if (!done.count(i)) pending.push_back(i);
  }
  return pending;
}

// The job a unit's process runs: the unit, and its record as JSON text. An
// exception becomes the unit's `threw` record, so that the run goes on.
PoolJob UnitJob(const RunUnits& units, int index) {
  return [&units, index]() {
    nlohmann::json rec;
    try {
      rec = units.run(index);
    } catch (const std::exception& e) {
      rec = units.threw(index, e.what());
    }
    return rec.dump(-1, ' ', false, kReplaceInvalidUtf8);
  };
}

// A unit's record from what its process wrote; a process that wrote none
// (killed past the timeout, crashed, or exited without one) gets the
// `crashed` record saying how it ended.
nlohmann::json UnitRecord(const RunUnits& units, int index, const JobResult& job) {
  nlohmann::json rec;
  try {
    rec = nlohmann::json::parse(job.output);
  } catch (const nlohmann::json::exception&) {
    rec = nlohmann::json();
  }
  if (rec.is_object() && rec.contains(units.index_key)) return rec;
  return units.crashed(index, job);
}

// Every pending unit in a process of its own, `jobs` at a time, each record
// appended to `log` as its process ends. The exit status: 0 when every unit
// has its record.
int RunPendingUnits(const RunUnits& units, const std::vector<int>& pending, int jobs, const Stopwatch& watch,
                    RunLog* log, RunProgress* progress, std::string* error) {
  std::vector<PoolJob> work;
  for (const int index : pending) work.push_back(UnitJob(units, index));
  // Units render (the camera, frames, videos): the GL driver mapped once
  // here is inherited by every unit's process instead of loaded by each.
  sim::PreloadGlDriver();
  ProcessPoolOptions pool;
  pool.max_jobs = jobs;
  pool.timeout_s = units.timeout_s;
  auto on_done = [&](const JobResult& job) {
    const nlohmann::json rec = UnitRecord(units, pending[job.index], job);
    if (!log->Append(rec, error)) return false;
    if (progress) progress->Finished(rec, watch.ElapsedS());
    return true;
  };
  const ProcessPoolResult ran = RunProcessPool(work, pool, on_done);
  if (ran.success) return 0;
  if (error->empty()) *error = ran.message;
  return 1;
}

// Why DIR, holding a log, cannot resume as options' shard, or empty.
std::string ShardFolderRefusal(const RunFolder& folder, const RunPipelineOptions& options) {
  std::error_code ec;
  if (!fs::exists(folder.log, ec)) return "";
  nlohmann::json recorded;
  const fs::path file = folder.dir / kShardFileName;
  std::string read_error;
  if (fs::exists(file, ec) && !ReadJsonFile(file, &recorded, &read_error)) return read_error;
  const std::string why = ShardRefusal(recorded, options.shard, options.shard_first_global_index);
  return why.empty() ? "" : folder.dir.string() + " " + why;
}

}  // namespace

bool RunPipelineOptions::IsValid(std::string* error) const {
  std::string why;
  if (out_dir.empty()) {
    why = "the output folder is empty; pass --out DIR";
  } else if (jobs < 1) {
    why = "jobs = " + std::to_string(jobs) + " must be at least 1";
  } else {
    shard.IsValid(&why);
  }
  if (error) *error = why;
  return why.empty();
}

int RunPipeline(const Scenario& scenario, const std::string& scenario_text, const RunPipelineOptions& options,
                const RunUnits& units, RunProgress* progress, const WriteReportsFn& write_reports,
                std::string* error) {
  SPATULA_DEMAND(error != nullptr && units.run && units.threw && units.crashed && write_reports);
  error->clear();
  if (!options.IsValid(error)) return 2;
  const RunFolder folder(options.out_dir, units.log_name);
  *error = ShardFolderRefusal(folder, options);
  if (!error->empty()) return 2;
  if (const int status = PrepareRunFolder(folder, scenario, scenario_text, options.resume, error); status != 0) {
    return status;
  }
  if (!options.shard.whole() &&
      !WriteFileAtomically((folder.dir / kShardFileName).string(),
                           ShardJson(options.shard, options.shard_first_global_index).dump(2) + "\n", error)) {
    return 1;
  }
  // What an earlier, stopped run finished (a line cut short is dropped), and
  // the units still to run.
  const std::vector<nlohmann::json> finished = ReadRunLog(folder.log.string(), units.index_key, error);
  if (!error->empty()) return 1;
  const std::vector<int> share = ShardShare(options.shard, units.indices, options.shard_first_global_index);
  const std::vector<int> pending = PendingUnits(share, finished, units.index_key);
  RunLog log;
  if (!log.Open(folder.log.string(), error)) return 1;

  const Stopwatch watch;
  RunProgress* told = options.progress ? progress : nullptr;
  const size_t resumed = share.size() - pending.size();
  if (told) told->Started(finished, resumed, share.size(), folder.log.string());
  if (const int status = RunPendingUnits(units, pending, options.jobs, watch, &log, told, error); status != 0) {
    return status;
  }
  log.Close();
  if (told) told->Ended();

  RunOutcome outcome;
  std::string read_error;
  outcome.records = ReadRunLog(folder.log.string(), units.index_key, &read_error);
  outcome.resumed = resumed;
  outcome.jobs = options.jobs;
  outcome.wall_time_s = watch.ElapsedS();
  return write_reports(folder.dir.string(), outcome, error);
}

}  // namespace spatula::scenarios
