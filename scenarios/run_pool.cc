// RunScenario: a scenario's trials as the units of a run (run_pipeline.h):
// how a trial runs in its process, the record of one that crashed, the
// progress line, and the reports.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "scenarios/html_report.h"
#include "scenarios/json_file.h"
#include "scenarios/record_compare.h"
#include "scenarios/replay.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "scenarios/run_pipeline.h"
#include "scenarios/runner.h"
#include "trials/plots.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

std::string Clock(double s) {
  const int t = static_cast<int>(s + 0.5);
  return fmt::format("{}:{:02d}", t / 60, t % 60);
}

// DIR/frames/trial_NNNN with --save-frames (all), else empty.
std::string FramesDirAsRun(const RunOptions& options, int trial) {
  return options.save_frames == KeptTrials::kAll ? TrialFramesDir(options.out_dir, trial) : "";
}

// DIR/videos/trial_NNNN with --video (all), else empty.
std::string VideoStemAsRun(const RunOptions& options, int trial) {
  return options.video == KeptTrials::kAll ? TrialVideoStem(options.out_dir, trial) : "";
}

// A scenario's trials as a run's units.
RunUnits TrialUnits(const Scenario& scenario, const std::vector<TrialSpec>& all, const RunOptions& options) {
  RunUnits units;
  units.log_name = kTrialLogName;
  units.index_key = "trial";
  for (const TrialSpec& t : all) units.indices.push_back(t.index);
  units.timeout_s = scenario.trial_timeout_s;
  units.run = [&scenario, &all, &options](int i) {
    return RunOneTrial(scenario, all[i], FramesDirAsRun(options, i), options.plan_library, VideoStemAsRun(options, i));
  };
  units.threw = [](int i, const std::string& what) -> nlohmann::json {
    return {{"trial", i}, {"status", "error"}, {"failure", what}};
  };
  units.crashed = [&scenario, &all](int i, const JobResult& job) {
    return CrashedTrialRecord(all[i], job, scenario.trial_timeout_s);
  };
  return units;
}

// The progress line on stderr: trials done, time elapsed and left, flips so
// far, and the last trial's verdict (rewritten in place on a terminal).
class TrialProgress : public RunProgress {
 public:
  TrialProgress() : tty_(::isatty(STDERR_FILENO)) {}
  void Started(const std::vector<nlohmann::json>& log_records, size_t resumed, size_t total,
               const std::string& log_path) override {
    resumed_ = resumed;
    total_ = total;
    for (const nlohmann::json& j : log_records) CountFlip(j);
    if (resumed_ > 0) {
      std::fprintf(stderr, "spatula run: resuming: %zu of %zu trials already in %s\n", resumed_, total_,
                   log_path.c_str());
    }
  }
  void Finished(const nlohmann::json& rec, double elapsed_s) override {
    ++finished_now_;
    CountFlip(rec);
    const size_t left = total_ - resumed_ - finished_now_;
    const double eta_s = elapsed_s / finished_now_ * left;
    std::string verdict = rec.value("failed_stage", nlohmann::json()).is_null()
                              ? "ok"
                              : rec["failed_stage"].get<std::string>() + " failed";
    std::fprintf(stderr, "%s[%zu/%zu] %s elapsed, ~%s left; flips %zu/%zu; trial %d: %s%s", tty_ ? "\r\033[K" : "",
                 resumed_ + finished_now_, total_, Clock(elapsed_s).c_str(), Clock(eta_s).c_str(), flips_ok_,
                 judged_, rec.value("trial", -1), verdict.c_str(), tty_ ? "" : "\n");
  }
  void Ended() override {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  void CountFlip(const nlohmann::json& rec) {
    // Flips as Table I counts them: after a good scoop and pickup.
    if (rec.contains("chain") && rec["chain"].is_object()) {
      ++judged_;
      flips_ok_ += rec["chain"].value("flip", false) ? 1 : 0;
    }
  }
  bool tty_;
  size_t total_ = 0, resumed_ = 0;
  size_t finished_now_ = 0, flips_ok_ = 0, judged_ = 0;
};

// With --save-frames failed or --video failed: each failed trial replayed
// with what it lacks, its record checked against the logged one (a
// difference is told and kept in run.json's "replays"). The replays'
// entries for run.json.
nlohmann::json KeepFailedTrials(const Scenario& scenario, const std::vector<nlohmann::json>& records,
                                const RunOptions& options) {
  std::vector<int> failed;
  for (const nlohmann::json& r : records) {
    if (TrialFailed(r) && r["trial"].is_number_integer()) failed.push_back(r["trial"].get<int>());
  }
  std::sort(failed.begin(), failed.end());
  const auto outputs = [&options](int i) {
    ReplayOutputs out;
    if (options.save_frames == KeptTrials::kFailed) out.frames_dir = TrialFramesDir(options.out_dir, i);
    if (options.video == KeptTrials::kFailed) out.video_stem = TrialVideoStem(options.out_dir, i);
    return out;
  };
  if (options.progress && !failed.empty()) {
    std::fprintf(stderr, "spatula run: replaying %zu failed trials for their frames or videos\n", failed.size());
  }
  const std::vector<nlohmann::json> replayed =
      ReplayTrials(scenario, failed, outputs, options.plan_library, options.jobs);
  nlohmann::json entries = nlohmann::json::array();
  for (size_t k = 0; k < failed.size(); ++k) {
    const std::vector<FieldDifference> diff = CompareRecords(*FindTrialRecord(records, failed[k]), replayed[k]);
    nlohmann::json e = {{"trial", failed[k]}, {"matches", diff.empty()}};
    for (const FieldDifference& d : diff) e["differences"].push_back({d.pointer, d.stored, d.replayed});
    if (!diff.empty()) {
      std::fprintf(stderr, "spatula run: trial %d replayed for its frames differs from its record in %zu fields (first %s: %s, replayed %s)\n",
                   failed[k], diff.size(), diff[0].pointer.c_str(), diff[0].stored.c_str(), diff[0].replayed.c_str());
    }
    entries.push_back(std::move(e));
  }
  return entries;
}

}  // namespace

nlohmann::json CrashedTrialRecord(const TrialSpec& spec, const JobResult& job, double trial_timeout_s) {
  const std::string why =
      job.status == JobStatus::kTimedOut ? "timed out after " + std::to_string(trial_timeout_s) + " s"
      : job.status == JobStatus::kKilledBySignal
          ? std::string("trial process died: ") + ::strsignal(job.signal)
          : "trial process exited with status " + std::to_string(job.exit_status) + " and no record";
  return {{"trial", spec.index}, {"location_index", spec.location_index}, {"repeat", spec.repeat},
          {"seed", spec.seed},   {"status", "crashed"},                   {"failed_stage", "process"},
          {"failure", why}};
}

int WriteRunReports(const Scenario& scenario, const std::string& dir_name, const RunOutcome& outcome,
                    const std::string& note, std::string* error) {
  const fs::path dir(dir_name);
  nlohmann::json report = BuildReport(scenario, outcome.records);
  report["wall_time_s"] = outcome.wall_time_s;
  report["jobs"] = outcome.jobs;
  report["resumed_trials"] = outcome.resumed;
  if (!note.empty()) report["note"] = note;
  if (!WriteFileAtomically((dir / "report.json").string(), report.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n", error) ||
      !WriteFileAtomically((dir / "report.csv").string(), ReportCsv(report), error) ||
      !WriteFileAtomically((dir / "report.md").string(), (note.empty() ? "" : "**" + note + "**\n\n") + ReportMarkdown(report), error)) {
    return 1;
  }
  // The map of the grill (matplotlib); a missing plotter costs the picture only.
  if (scenario.behavior == Behavior::kFlip) {
    std::string plot_error;
    if (!trials::RunPlotScript("plot_map.py", {(dir / "report.json").string(), (dir / "map.png").string()}, &plot_error)) {
      std::fprintf(stderr, "spatula run: no map.png: %s\n", plot_error.c_str());
    }
  }
  return 0;
}

int RunScenario(const Scenario& scenario, const std::string& scenario_text, const RunOptions& options,
                std::string* error) {
  error->clear();
  if (scenario.behavior == Behavior::kService) {
    *error = scenario.file + ": behavior service runs whole shifts, not trials (RunService runs it)";
    return 2;
  }
  const std::vector<TrialSpec> all = DrawTrials(scenario);
  const RunUnits units = TrialUnits(scenario, all, options);
  RunPipelineOptions pipeline = options;
  pipeline.jobs = std::max(1, options.jobs);
  TrialProgress progress;
  std::vector<nlohmann::json> records;
  auto reports = [&scenario, &records](const std::string& dir, const RunOutcome& outcome, std::string* report_error) {
    records = outcome.records;
    return WriteRunReports(scenario, dir, outcome, "", report_error);
  };
  if (const int status = RunPipeline(scenario, scenario_text, pipeline, units, &progress, reports, error);
      status != 0) {
    return status;
  }
  // How it ran (for replay), the failed trials' frames and videos, then
  // the page that shows them all.
  const fs::path dir(options.out_dir);
  nlohmann::json info = RunInfoJson(options.plan_library_path);
  if (options.save_frames == KeptTrials::kFailed || options.video == KeptTrials::kFailed) {
    info["replays"] = KeepFailedTrials(scenario, records, options);
  }
  if (!WriteFileAtomically((dir / kRunInfoName).string(), info.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n",
                           error)) {
    return 1;
  }
  nlohmann::json report;
  if (!ReadJsonFile(dir / "report.json", &report, error)) return 1;
  return WriteRunHtmlReport(dir.string(), report, records, error) ? 0 : 1;
}

}  // namespace spatula::scenarios
