// CompareRuns: two run folders read, paired or not, each stage's counts
// tested exactly, the totals Holm-corrected into the regression gate.
#include "scenarios/run_compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "common/exact_tests.h"
#include "scenarios/expectations.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "scenarios/json_file.h"
#include "scenarios/runner.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::json;

// One run: what it is, and each trial's record by index.
struct LoadedRun {
  ComparedRun info;
  std::map<int, Json> records;
  Json locations = Json::array();  ///< report.json's locations' p_b (flip)
};

bool LoadRun(const std::string& dir_text, LoadedRun* run, std::string* error) {
  const fs::path dir(dir_text);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir_text + ": no such run folder";
    return false;
  }
  if (fs::exists(dir / kShiftLogName, ec)) {
    *error = dir_text + " holds a service run (" + kShiftLogName + "); compare reads runs of trials (" +
             kTrialLogName + ", from spatula run or a sweep's cell)";
    return false;
  }
  if (!fs::exists(dir / kTrialLogName, ec)) {
    *error = dir_text + ": no " + kTrialLogName + " (is it a run folder of spatula run?)";
    return false;
  }
  Json report, meta;
  if (!ReadJsonFile(dir / "report.json", &report, error)) {
    *error += " (is it a run folder of spatula run?)";
    return false;
  }
  if (!ReadJsonFile(dir / "scenario.json", &meta, error)) return false;
  std::string log_error;
  const std::vector<Json> records = ReadRunLog((dir / kTrialLogName).string(), "trial", &log_error);
  if (!log_error.empty()) {
    *error = log_error;
    return false;
  }
  run->info = {dir_text, report.value("scenario", ""), report.value("behavior", ""), meta.value("fingerprint", ""),
               report.value("seed", Json()), static_cast<int>(records.size())};
  for (const Json& r : records) run->records[r["trial"].get<int>()] = r;
  for (const Json& row : report.value("locations", Json::array())) run->locations.push_back(row["location"]);
  return true;
}

// The stages a trial is judged on and its verdict at each.
std::vector<std::string> Stages(const std::string& behavior) {
  if (behavior == "flip") return {"scoop", "pickup", "flip", "flip_paper"};
  return {"runs_passed"};
}

bool StagePassed(const std::string& behavior, const Json& rec, const std::string& stage) {
  if (behavior == "flip") return FlipChain(rec).at(stage);
  return rec.value("status", "") == "ok" && rec.value("failed_stage", Json()).is_null();
}

std::string FailedStage(const Json& rec) {
  const Json stage = rec.value("failed_stage", Json());
  if (stage.is_string()) return stage.get<std::string>();
  return rec.value("status", "ok") == "ok" ? "" : rec.value("status", "");
}

// Why the runs pair trial by trial, or why not; true when they do.
bool Pairing(const LoadedRun& a, const LoadedRun& b, std::string* reason) {
  if (a.info.seed != b.info.seed) {
    *reason = "the seeds differ (" + a.info.seed.dump() + " and " + b.info.seed.dump() + "), so trial i of one met "
              "another world than trial i of the other";
    return false;
  }
  if (a.records.size() != b.records.size()) {
    *reason = fmt::format("the runs hold {} and {} trials", a.records.size(), b.records.size());
    return false;
  }
  for (const auto& [index, ra] : a.records) {
    const auto it = b.records.find(index);
    if (it == b.records.end()) {
      *reason = fmt::format("trial {} is in A only", index);
      return false;
    }
    for (const char* key : {"seed", "location", "perturbation", "realism"}) {
      if (ra.value(key, Json()) != it->second.value(key, Json())) {
        *reason = fmt::format("trial {} drew differently ({} differs)", index, key);
        return false;
      }
    }
  }
  *reason = "both runs have seed " + a.info.seed.dump() + " and every trial drew the same world in both (seed, "
            "location, perturbation and realism draw equal trial by trial)" +
            (a.info.fingerprint == b.info.fingerprint
                 ? "; the scenarios' fingerprints are equal"
                 : "; the scenarios differ in what does not change the draws (what the robot is told, the planner)");
  return true;
}

// The row of `stage` over the trials of `a` and `b` that `in_scope` takes.
template <typename InScope>
StageComparison CompareStage(const LoadedRun& a, const LoadedRun& b, bool paired, const std::string& stage,
                             const InScope& in_scope) {
  StageComparison row;
  row.stage = stage;
  const std::string& behavior = a.info.behavior;
  int ka = 0, na = 0, kb = 0, nb = 0;
  for (const auto& [index, rec] : a.records) {
    if (!in_scope(rec)) continue;
    ++na;
    const bool pa = StagePassed(behavior, rec, stage);
    ka += pa ? 1 : 0;
    if (paired) {
      const bool pb = StagePassed(behavior, b.records.at(index), stage);
      row.only_a += pa && !pb ? 1 : 0;
      row.only_b += pb && !pa ? 1 : 0;
    }
  }
  for (const auto& [index, rec] : b.records) {
    if (!in_scope(rec)) continue;
    ++nb;
    kb += StagePassed(behavior, rec, stage) ? 1 : 0;
  }
  row.a = WilsonInterval(ka, na);
  row.b = WilsonInterval(kb, nb);
  row.difference = na > 0 && nb > 0 ? row.b.rate - row.a.rate : NAN;
  row.p = paired ? McNemarExactP(row.only_a, row.only_b) : FisherExactP(ka, na - ka, kb, nb - kb);
  row.p_holm = row.p;
  return row;
}

std::string Verdict(const StageComparison& row, double p, double alpha) {
  if (!(p < alpha) || !std::isfinite(row.difference) || row.difference == 0) return "no significant change";
  return row.difference < 0 ? "regression" : "improvement";
}

// Holm's step-down adjustment of the rows' p-values (Holm 1979): the i-th
// smallest of m times (m - i + 1), made monotone, at most 1.
void HolmAdjust(std::vector<StageComparison>* rows) {
  std::vector<size_t> order(rows->size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [rows](size_t x, size_t y) { return (*rows)[x].p < (*rows)[y].p; });
  double running = 0;
  const size_t m = order.size();
  for (size_t i = 0; i < m; ++i) {
    StageComparison& row = (*rows)[order[i]];
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * row.p));
    row.p_holm = running;
  }
}

std::vector<ChangedTrial> ChangedTrials(const LoadedRun& a, const LoadedRun& b) {
  std::vector<ChangedTrial> out;
  for (const auto& [index, ra] : a.records) {
    const Json& rb = b.records.at(index);
    std::vector<std::string> stages;
    for (const std::string& stage : Stages(a.info.behavior)) {
      if (StagePassed(a.info.behavior, ra, stage) != StagePassed(a.info.behavior, rb, stage)) stages.push_back(stage);
    }
    const std::string fa = FailedStage(ra), fb = FailedStage(rb);
    if (stages.empty() && fa == fb) continue;
    const std::string where =
        ra.contains("location_index") ? LocationLabel(ra["location_index"].get<int>(), ra.value("location", Json())) : "";
    out.push_back({index, stages, where, fa, fb});
  }
  return out;
}

}  // namespace

bool CompareOptions::IsValid(std::string* error) const {
  if (alpha > 0 && alpha <= 0.5) return true;
  *error = fmt::format("--alpha = {:g} must be in (0, 0.5]", alpha);
  return false;
}

bool CompareRuns(const std::string& dir_a, const std::string& dir_b, const CompareOptions& options,
                 RunComparison* out, std::string* error) {
  if (!options.IsValid(error)) return false;
  LoadedRun a, b;
  if (!LoadRun(dir_a, &a, error) || !LoadRun(dir_b, &b, error)) return false;
  if (a.info.behavior != b.info.behavior) {
    *error = "the runs are of different behaviours (" + dir_a + ": " + a.info.behavior + ", " + dir_b + ": " +
             b.info.behavior + "); compare two runs of one behaviour";
    return false;
  }
  RunComparison c;
  c.a = a.info;
  c.b = b.info;
  c.alpha = options.alpha;
  c.paired = Pairing(a, b, &c.reason);
  c.test = c.paired ? "McNemar's exact test (paired)" : "Fisher's exact test (unpaired)";
  for (const std::string& stage : Stages(a.info.behavior)) {
    c.totals.push_back(CompareStage(a, b, c.paired, stage, [](const Json&) { return true; }));
    c.totals.back().scope = "total";
    c.totals.back().gating = true;
  }
  HolmAdjust(&c.totals);
  for (StageComparison& row : c.totals) {
    row.verdict = Verdict(row, row.p_holm, c.alpha);
    c.regression = c.regression || row.verdict == "regression";
  }
  // Per location when both runs list the same locations.
  if (a.info.behavior == "flip" && a.locations == b.locations) {
    for (size_t l = 0; l < a.locations.size(); ++l) {
      const int index = static_cast<int>(l);
      for (const std::string& stage : Stages(a.info.behavior)) {
        StageComparison row = CompareStage(a, b, c.paired, stage, [index](const Json& rec) {
          return rec.value("location_index", -1) == index;
        });
        row.scope = LocationLabel(index, a.locations[l]);
        row.location_index = index;
        row.verdict = Verdict(row, row.p, c.alpha);
        c.locations.push_back(row);
      }
    }
  }
  if (c.paired) c.changed = ChangedTrials(a, b);
  *out = std::move(c);
  return true;
}

}  // namespace spatula::scenarios
