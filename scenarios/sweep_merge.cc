// MergeSweepShards: a sweep's shard folders checked against each other,
// each cell merged as a run folder, then the sweep's spec and reports.
#include <filesystem>
#include <set>

#include "common/atomic_file.h"
#include "scenarios/json_file.h"
#include "scenarios/run_log.h"
#include "scenarios/run_merge.h"
#include "scenarios/shard.h"
#include "scenarios/sweep.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
using Json = nlohmann::json;
namespace {

// Why the sweep shard folders cannot be merged, or empty: a folder that is
// no sweep shard, another sweep, another shard count or binary, a shard twice.
std::string SweepShardsRefusal(const std::vector<std::string>& dirs, Json* spec) {
  Json first_shard;
  std::set<int> seen;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const fs::path dir(dirs[k]);
    Json s, sj;
    std::string error;
    if (!ReadJsonFile(dir / kSweepSpecName, &s, &error)) return error + " (the first shard folder is a sweep's)";
    if (!ReadJsonFile(dir / kShardFileName, &sj, &error)) return error + " (written by sweep --shard I/N)";
    Shard shard;
    if (!ShardFromJson(sj, &shard, &error)) return (dir / kShardFileName).string() + " " + error;
    if (k == 0) {
      *spec = s;
      first_shard = sj;
    } else if (s != *spec) {
      return dir.string() + " is a shard of another sweep (its " + kSweepSpecName + " differs from " + dirs[0] + "'s)";
    } else if (sj.value("shards", 0) != first_shard.value("shards", 0)) {
      return dir.string() + " is a shard of another shard count than " + dirs[0];
    } else if (sj.value("build", Json()) != first_shard.value("build", Json())) {
      return dir.string() + " is a shard of another binary (build) than " + dirs[0];
    }
    if (!seen.insert(shard.index).second) {
      return dir.string() + " is shard " + ShardText(shard) + " again: its trials would be duplicated";
    }
  }
  return "";
}

// Adds cell `cell`'s merge to the sweep's outcome.
void AddCell(const std::string& cell, const MergeOutcome& c, MergeOutcome* m) {
  m->log_name = c.log_name;
  m->shard_count = c.shard_count;
  m->log.written += c.log.written;
  m->log.missing.count += c.log.missing.count;
  for (const long long i : c.log.missing.first) {
    if (m->log.missing.first.size() < kMaxNamedUnits) m->log.missing.first.push_back(i);
  }
  if (!c.note.empty()) m->note += (m->note.empty() ? "" : " ") + cell + ": " + c.note;
}

}  // namespace

int MergeSweepShards(const MergeOptions& options, MergeOutcome* m, std::string* error) {
  *m = MergeOutcome();
  m->sweep = true;
  Json spec;
  *error = SweepShardsRefusal(options.shard_dirs, &spec);
  if (!error->empty()) return 2;
  const fs::path out(options.out_dir);
  std::error_code ec;
  if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec))) {
    *error = "OUT " + options.out_dir + " exists and is not an empty folder; merge into a new folder";
    return 2;
  }
  // Each cell as a run folder, from the shards that reached it.
  for (const Json& c : spec.value("cells", Json::array())) {
    const std::string cell = c.value("dir", std::string());
    MergeOptions cell_options = options;
    cell_options.out_dir = (out / cell).string();
    cell_options.shard_dirs.clear();
    for (const std::string& d : options.shard_dirs) {
      if (fs::exists(fs::path(d) / cell / "scenario.json", ec)) cell_options.shard_dirs.push_back((fs::path(d) / cell).string());
    }
    MergeOutcome cell_outcome;
    const int status = cell_options.shard_dirs.empty() ? 2 : MergeShards(cell_options, &cell_outcome, error);
    if (status != 0) {
      if (cell_options.shard_dirs.empty()) *error = "no shard folder holds " + cell + " (no shard reached it)";
      *error = cell + ": " + *error;
      fs::remove_all(out, ec);
      return status;
    }
    AddCell(cell, cell_outcome, m);
  }
  fs::copy_file(fs::path(options.shard_dirs[0]) / kSweepSpecName, out / kSweepSpecName,
                fs::copy_options::overwrite_existing, ec);
  if (ec) {
    *error = "cannot write " + (out / kSweepSpecName).string() + ": " + ec.message();
    return 1;
  }
  Scenario base;
  std::vector<SweepCell> cells;
  if (!ReadSweepBase(out.string(), &base, error) || !SweepCells(base, &cells, error)) return 1;
  m->report_path = (out / "sweep.json").string();
  return WriteSweepFolderReports(base, cells, out.string(), error);
}

}  // namespace spatula::scenarios
