// RunService: a service scenario's shifts as the units of a run
// (run_pipeline.h): how a shift runs in its process, the record of one that
// crashed, a line per shift, the reports and the timeline.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/demand.h"
#include "scenarios/html_report.h"
#include "scenarios/run_folder.h"
#include "scenarios/run_log.h"
#include "scenarios/run_pipeline.h"
#include "scenarios/service_runner.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// DIR/frames/shift_NN with --save-frames, else empty.
std::string ShiftFramesDir(const ServiceRunOptions& options, int shift) {
  if (!options.save_frames) return "";
  return (fs::path(options.out_dir) / "frames" / fmt::format("shift_{:02d}", shift)).string();
}

// The record of a shift whose process wrote none (killed past
// shift_timeout_s, crashed, or exited without one): failed, and how.
nlohmann::json CrashedShiftRecord(int shift, uint64_t seed, const JobResult& job, double timeout_s) {
  const std::string why =
      job.status == JobStatus::kTimedOut ? fmt::format("timed out after {:g} s (shift_timeout_s)", timeout_s)
      : job.status == JobStatus::kKilledBySignal
          ? std::string("shift process died: ") + ::strsignal(job.signal)
          : "shift process " + job.Describe() + " and no record";
  nlohmann::json failed = FailedShiftRecord(shift, seed, why);
  failed["crashed"] = true;
  return failed;
}

// A service scenario's shifts as a run's units.
RunUnits ShiftUnits(const Scenario& scenario, const std::vector<trials::ServiceOptions>& shifts,
                    const ServiceRunOptions& options) {
  RunUnits units;
  units.log_name = kShiftLogName;
  units.index_key = "shift";
  for (size_t i = 0; i < shifts.size(); ++i) units.indices.push_back(static_cast<int>(i));
  units.timeout_s = scenario.shift_timeout_s;
  units.run = [&scenario, &shifts, &options](int i) {
    return RunOneShift(scenario, i, shifts[i], ShiftFramesDir(options, i));
  };
  units.threw = [&shifts](int i, const std::string& what) {
    return FailedShiftRecord(i, shifts[i].seed, "the shift threw: " + what);
  };
  units.crashed = [&scenario, &shifts](int i, const JobResult& job) {
    return CrashedShiftRecord(i, shifts[i].seed, job, scenario.shift_timeout_s);
  };
  return units;
}

// One line on stderr per finished shift.
class ShiftProgress : public RunProgress {
 public:
  void Started(const std::vector<nlohmann::json>&, size_t resumed, size_t total,
               const std::string& log_path) override {
    done_ = resumed;
    total_ = total;
    if (resumed > 0) {
      std::fprintf(stderr, "spatula service: resuming: %zu of %zu shifts already in %s\n", resumed, total,
                   log_path.c_str());
    }
  }
  void Finished(const nlohmann::json& rec, double elapsed_s) override {
    ++done_;
    int flipped = 0, transferred = 0;
    for (const nlohmann::json& b : rec["burgers"]) {
      flipped += b.value("flipped", false) ? 1 : 0;
      transferred += b.value("transferred", false) ? 1 : 0;
    }
    std::fprintf(stderr, "[%zu/%zu] %.0f s elapsed; shift %d: %s, %d flipped, %d transferred\n", done_, total_,
                 elapsed_s, rec.value("shift", -1),
                 rec.value("ok", false) ? "ran" : ("failed: " + rec.value("message", std::string("?"))).c_str(),
                 flipped, transferred);
  }
  void Ended() override {}

 private:
  size_t done_ = 0, total_ = 0;
};

}  // namespace

int WriteServiceReports(const Scenario& scenario, const std::string& dir_name, const RunOutcome& outcome,
                        const std::string& note, std::string* error) {
  const fs::path dir(dir_name);
  nlohmann::json report = BuildServiceReport(scenario, outcome.records);
  if (!note.empty()) report["note"] = note;
  const std::string markdown = (note.empty() ? "" : "**" + note + "**\n\n") + ServiceMarkdown(report);
  report["run_wall_s"] = outcome.wall_time_s;
  report["jobs"] = outcome.jobs;
  if (outcome.resumed > 0) report["resumed_shifts"] = outcome.resumed;
  if (!WriteFileAtomically((dir / "service.json").string(), report.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n",
                           error) ||
      !WriteFileAtomically((dir / "service.csv").string(), ServiceCsv(report), error) ||
      !WriteFileAtomically((dir / "service.md").string(), markdown, error) ||
      !WriteTimeline(report, (dir / "timeline.png").string(), error)) {
    return 1;
  }
  SummaryPage page;
  page.title = "Service " + scenario.name;
  page.markdown = markdown;
  page.images = {"timeline.png"};
  page.report = report;
  return WriteSummaryHtmlReport(dir.string(), page, error) ? 0 : 1;
}

int RunService(const Scenario& scenario, const std::string& scenario_text, const ServiceRunOptions& options,
               std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  error->clear();
  if (scenario.behavior != Behavior::kService) {
    *error = scenario.file + ": behavior " + BehaviorName(scenario.behavior) +
             " is not a service scenario (spatula run runs it)";
    return 2;
  }
  std::vector<trials::ServiceOptions> shifts = DrawShifts(scenario);
  for (trials::ServiceOptions& shift : shifts) shift.plan_library = options.plan_library;
  const RunUnits units = ShiftUnits(scenario, shifts, options);
  RunPipelineOptions pipeline = options;
  pipeline.jobs = std::max(1, options.jobs);
  ShiftProgress progress;
  auto reports = [&scenario](const std::string& dir, const RunOutcome& outcome, std::string* report_error) {
    return WriteServiceReports(scenario, dir, outcome, "", report_error);
  };
  return RunPipeline(scenario, scenario_text, pipeline, units, &progress, reports, error);
}

}  // namespace spatula::scenarios
