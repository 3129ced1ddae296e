// MergeShards: each shard folder read and checked against the first, the
// logs merged, the folder's files copied, the reports written from the
// merged log.
#include "scenarios/run_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "common/atomic_file.h"
#include "scenarios/html_report.h"
#include "scenarios/json_file.h"
#include "scenarios/replay.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scenarios/service_runner.h"
#include "scenarios/shard.h"
#include "scenarios/sweep.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
using Json = nlohmann::json;
namespace {

// One shard folder as the merge reads it.
struct ShardFolder {
  fs::path dir;
  std::string log_name;
  Json meta;        // scenario.json
  Json shard_json;  // shard.json
  Shard shard;
  std::optional<Scenario> scenario;
};

// Reads shard folder `dir`; false with why it is not one.
bool ReadShardFolder(const fs::path& dir, ShardFolder* f, std::string* error) {
  f->dir = dir;
  std::error_code ec;
  for (const char* name : {kTrialLogName, kShiftLogName}) {
    if (fs::exists(dir / name, ec)) f->log_name = name;
  }
  if (f->log_name.empty()) {
    *error = dir.string() + " holds no trials.jsonl or shifts.jsonl: not a run's shard folder";
    return false;
  }
  if (!ReadJsonFile(dir / "scenario.json", &f->meta, error)) return false;
  if (!ReadJsonFile(dir / kShardFileName, &f->shard_json, error)) {
    *error += " (a shard folder is written by spatula run|service --shard I/N)";
    return false;
  }
  std::string why;
  if (!ShardFromJson(f->shard_json, &f->shard, &why)) {
    *error = (dir / kShardFileName).string() + " " + why;
    return false;
  }
  f->scenario = ParseScenario(f->meta.value("text", std::string()), f->meta.value("file", std::string()), &why);
  if (!f->scenario) {
    *error = (dir / "scenario.json").string() + ": the scenario no longer parses: " + why;
    return false;
  }
  return true;
}

// Why shard `b` is not of the same run as shard `a`, or empty.
std::string Mismatch(const ShardFolder& a, const ShardFolder& b) {
  const auto differ = [&](const std::string& what, const std::string& va, const std::string& vb) {
    return b.dir.string() + " is a shard of another " + what + " (" + vb + ") than " + a.dir.string() + " (" + va +
           "); merge only the shards of one run";
  };
  if (a.log_name != b.log_name) return differ("kind of run", a.log_name, b.log_name);
  if (a.scenario->name != b.scenario->name) return differ("scenario", a.scenario->name, b.scenario->name);
  if (a.scenario->seed != b.scenario->seed) {
    return differ("seed", std::to_string(a.scenario->seed), std::to_string(b.scenario->seed));
  }
  const std::string fa = a.meta.value("fingerprint", ""), fb = b.meta.value("fingerprint", "");
  if (fa != fb) return differ("fingerprint (another version of the scenario)", fa, fb);
  const Json ba = a.shard_json.value("build", Json()), bb = b.shard_json.value("build", Json());
  if (ba != bb) return differ("binary (build)", ba.dump(), bb.dump());
  if (a.shard.count != b.shard.count) {
    return differ("shard count", std::to_string(a.shard.count), std::to_string(b.shard.count));
  }
  if (a.shard.index == b.shard.index) {
    return b.dir.string() + " and " + a.dir.string() + " are the same shard " + ShardText(a.shard) +
           ": their trials would be duplicated; give each shard once";
  }
  return "";
}

// Reads and checks every shard folder; the exit status.
int ReadShards(const MergeOptions& options, std::vector<ShardFolder>* shards, std::string* error) {
  if (options.shard_dirs.empty()) {
    *error = "no shard folders given: spatula merge OUT SHARD_DIR...";
    return 2;
  }
  const fs::path out = fs::weakly_canonical(options.out_dir);
  for (const std::string& d : options.shard_dirs) {
    ShardFolder f;
    if (!ReadShardFolder(d, &f, error)) return 2;
    if (fs::weakly_canonical(d) == out) {
      *error = "OUT " + options.out_dir + " is one of the shard folders; merge into a new folder";
      return 2;
    }
    for (const ShardFolder& seen : *shards) {
      if (const std::string why = Mismatch(seen, f); !why.empty()) {
        *error = why;
        return 2;
      }
    }
    shards->push_back(std::move(f));
  }
  return 0;
}

// How many units the run has: its trials or shifts.
long long NumUnits(const Scenario& scenario) {
  return scenario.behavior == Behavior::kService ? scenario.shifts : NumTrials(scenario);
}

// The shards of 0..N-1 that none of `shards` is, as "1, 3".
std::string AbsentShards(const std::vector<ShardFolder>& shards) {
  std::vector<bool> present(shards[0].shard.count, false);
  for (const ShardFolder& f : shards) present[f.shard.index] = true;
  std::string absent;
  for (size_t i = 0; i < present.size(); ++i) {
    if (!present[i]) absent += (absent.empty() ? "" : ", ") + std::to_string(i);
  }
  return absent;
}

// Why the merged log cannot stand as the run's, or empty.
std::string LogRefusal(const MergeOptions& options, const std::vector<ShardFolder>& shards, const MergeOutcome& m) {
  const std::string unit = m.log_name == kTrialLogName ? "trials" : "shifts";
  if (m.log.duplicated.count > 0) {
    return "duplicated " + unit + ": " + m.log.duplicated.Describe() + " are in more than one shard's log";
  }
  if (m.log.out_of_range.count > 0) {
    return unit + " outside the scenario's range: " + m.log.out_of_range.Describe();
  }
  if (m.log.missing.count > 0 && !options.allow_missing) {
    const std::string absent = AbsentShards(shards);
    return "missing " + unit + ": " + m.log.missing.Describe() +
           (absent.empty() ? "" : "; no folder of shard " + absent + " of " + std::to_string(m.shard_count)) +
           "; finish them (spatula run|service --shard I/N --resume) or pass --allow-missing for partial reports";
  }
  return "";
}

// The merged run's reports, from the merged log (read whole: the report
// builders take every record). The exit status.
int WriteMergedReports(const std::vector<ShardFolder>& shards, const fs::path& out, MergeOutcome* m,
                       std::string* error) {
  RunOutcome outcome;
  outcome.records = ReadRunLog((out / m->log_name).string(), m->log_name == kTrialLogName ? "trial" : "shift", error);
  if (!error->empty()) return 1;
  // The shards ran side by side: the run took as long as the longest, with their jobs.
  const char* report_name = m->log_name == kTrialLogName ? "report.json" : "service.json";
  const char* wall_key = m->log_name == kTrialLogName ? "wall_time_s" : "run_wall_s";
  for (const ShardFolder& f : shards) {
    Json r;
    std::string ignored;
    if (!ReadJsonFile(f.dir / report_name, &r, &ignored) || !r.is_object()) continue;
    outcome.wall_time_s = std::max(outcome.wall_time_s, r.value(wall_key, 0.0));
    outcome.jobs = r.value("jobs", 1);
  }
  const Scenario& scenario = *shards[0].scenario;
  m->report_path = (out / report_name).string();
  if (m->log_name == kShiftLogName) return WriteServiceReports(scenario, out.string(), outcome, m->note, error);
  if (const int status = WriteRunReports(scenario, out.string(), outcome, m->note, error); status != 0) return status;
  Json report;
  if (!ReadJsonFile(out / "report.json", &report, error)) return 1;
  return WriteRunHtmlReport(out.string(), report, outcome.records, error) ? 0 : 1;
}

// OUT/scenario.json and run.json as the first shard's (every shard's
// scenario.json is the same run's), and merge.json. False on a write error.
bool WriteFolderFiles(const std::vector<ShardFolder>& shards, const fs::path& out, const MergeOutcome& m,
                      std::string* error) {
  std::error_code ec;
  fs::copy_file(shards[0].dir / "scenario.json", out / "scenario.json", fs::copy_options::overwrite_existing, ec);
  if (!ec && fs::exists(shards[0].dir / kRunInfoName)) {
    fs::copy_file(shards[0].dir / kRunInfoName, out / kRunInfoName, fs::copy_options::overwrite_existing, ec);
  }
  if (ec) {
    *error = "cannot copy the shard's scenario.json or run.json into " + out.string() + ": " + ec.message();
    return false;
  }
  Json merge = {{"shards", m.shard_count}, {"sources", Json::array()}, {"written", m.log.written},
                {"missing", m.log.missing.count}, {"missing_first", m.log.missing.first},
                {"partial", m.log.missing.count > 0}};
  for (const ShardFolder& f : shards) {
    merge["sources"].push_back({{"dir", fs::absolute(f.dir).string()}, {"shard", f.shard.index}});
  }
  return WriteFileAtomically((out / "merge.json").string(), merge.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n",
                             error);
}

}  // namespace

int MergeShards(const MergeOptions& options, MergeOutcome* m, std::string* error) {
  *m = MergeOutcome();
  error->clear();
  std::error_code sweep_ec;
  if (!options.shard_dirs.empty() && fs::exists(fs::path(options.shard_dirs[0]) / kSweepSpecName, sweep_ec)) {
    return MergeSweepShards(options, m, error);
  }
  std::vector<ShardFolder> shards;
  if (const int status = ReadShards(options, &shards, error); status != 0) return status;
  const fs::path out(options.out_dir);
  std::error_code ec;
  if (fs::exists(out, ec) && (!fs::is_directory(out, ec) || !fs::is_empty(out, ec))) {
    *error = "OUT " + options.out_dir + " exists and is not an empty folder; merge into a new folder";
    return 2;
  }
  fs::create_directories(out, ec);
  if (ec) {
    *error = "cannot create " + options.out_dir + ": " + ec.message();
    return 1;
  }
  m->log_name = shards[0].log_name;
  m->shard_count = shards[0].shard.count;
  std::vector<std::string> logs;
  for (const ShardFolder& f : shards) logs.push_back((f.dir / f.log_name).string());
  const std::string key = m->log_name == kTrialLogName ? "trial" : "shift";
  const long long units = NumUnits(*shards[0].scenario);
  if (!MergeLogs(logs, key, units, (out / m->log_name).string(), &m->log, error)) {
    fs::remove_all(out, ec);
    return 1;
  }
  *error = LogRefusal(options, shards, *m);
  if (!error->empty()) {
    fs::remove_all(out, ec);
    return 2;
  }
  if (m->log.missing.count > 0) {
    m->note = "Partial (merged with --allow-missing): " + m->log.missing.Describe() + " of " +
              std::to_string(units) + " " + (key == "trial" ? "trials" : "shifts") + " missing.";
  }
  if (!WriteFolderFiles(shards, out, *m, error)) return 1;
  return WriteMergedReports(shards, out, m, error);
}

}  // namespace spatula::scenarios
