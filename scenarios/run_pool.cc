// RunScenario: DIR and --resume, the trials through the process pool, each
// record appended to trials.jsonl, the progress line, the reports.
#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "scenarios/process_pool.h"
#include "scenarios/runner.h"
#include "trials/plots.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// Text from a scenario file or the command line is serialised with bytes
// that are not UTF-8 replaced, never thrown on.
constexpr auto kReplaceInvalidUtf8 = nlohmann::json::error_handler_t::replace;


// Reads DIR/trials.jsonl: every complete, parseable line. A line cut short by
// a kill is dropped (and truncated away) so that the trial runs again.
std::vector<nlohmann::json> ReadFinished(const std::string& path, std::string* error) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::string line;
  std::streamoff good_end = 0, pos = 0;
  while (std::getline(in, line)) {
    pos += static_cast<std::streamoff>(line.size()) + 1;
    if (in.eof()) break;  // no newline: cut short
    try {
      nlohmann::json j = nlohmann::json::parse(line);
      if (j.contains("trial")) {
        out.push_back(std::move(j));
        good_end = pos;
      }
    } catch (const nlohmann::json::exception&) {
      break;
    }
  }
  in.close();
  std::error_code ec;
  if (fs::file_size(path, ec) != static_cast<uintmax_t>(good_end) && !ec) fs::resize_file(path, good_end, ec);
  if (ec && error) *error = "cannot repair " + path + ": " + ec.message();
  return out;
}

std::string Clock(double s) {
  const int t = static_cast<int>(s + 0.5);
  return fmt::format("{}:{:02d}", t / 60, t % 60);
}


// The files of a run: DIR, its trials.jsonl and its scenario.json.
struct RunPaths {
  explicit RunPaths(const std::string& out_dir)
      : dir(out_dir), jsonl(dir / "trials.jsonl"), meta(dir / "scenario.json") {}
  fs::path dir, jsonl, meta;
};

// DIR must hold no run, or with --resume the same scenario's; then DIR and
// its scenario.json (the text and fingerprint that --resume checks). The
// exit status: 0 when DIR is ready.
int PrepareRunDir(const Scenario& scenario, const std::string& scenario_text, const RunOptions& options,
                  const RunPaths& paths, std::string* error) {
  const fs::path& dir = paths.dir;
  const fs::path &jsonl = paths.jsonl, &meta = paths.meta;
  const std::string fingerprint = ScenarioFingerprint(scenario);
  std::error_code ec;
  if (fs::exists(jsonl, ec) && !options.resume) {
    *error = jsonl.string() + " exists: pass --resume to finish that run, or choose another --out";
    return 2;
  }
  if (options.resume && fs::exists(meta, ec)) {
    std::ifstream in(meta);
    nlohmann::json m;
    try {
      in >> m;
    } catch (const nlohmann::json::exception&) {
    }
    if (m.value("fingerprint", std::string()) != fingerprint) {
      *error = "--resume: " + meta.string() + " is from a different scenario (or another version of " +
               scenario.file + "); choose another --out";
      return 2;
    }
  }
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir.string() + ": " + ec.message();
    return 1;
  }
  nlohmann::json m = {{"scenario", scenario.name}, {"file", scenario.file}, {"fingerprint", fingerprint},
                      {"text", scenario_text}};
  // Bytes that are not UTF-8 (the file's path comes from the command line) are replaced, not thrown on.
  if (!WriteFileAtomically(meta.string(), m.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n", error)) return 1;
  return 0;
}

// The trial indices the finished records name.
std::set<int> DoneTrials(const std::vector<nlohmann::json>& finished) {
  std::set<int> done;
  for (const nlohmann::json& j : finished) done.insert(j["trial"].get<int>());
  return done;
}

// The trials of `all` not `done`, in index order.
std::vector<TrialSpec> PendingTrials(const std::vector<TrialSpec>& all, const std::set<int>& done) {
  std::vector<TrialSpec> pending;
  for (const TrialSpec& t : all) {
    if (!done.count(t.index)) pending.push_back(t);
  }
  return pending;
}

// The job a trial's process runs: the trial, and its record as JSON text. An
// exception becomes an "error" record, so that the run goes on.
PoolJob TrialJob(const Scenario& scenario, const TrialSpec& spec, const RunOptions& options) {
  return [&scenario, spec, &options]() {
    std::string frames;
    if (options.save_frames) {
      char name[32];
      std::snprintf(name, sizeof name, "trial_%04d", spec.index);
      frames = (fs::path(options.out_dir) / "frames" / name).string();
    }
    std::string text;
    try {
      text = RunOneTrial(scenario, spec, frames, options.plan_library).dump(-1, ' ', false, kReplaceInvalidUtf8);
    } catch (const std::exception& e) {
      nlohmann::json j = {{"trial", spec.index}, {"status", "error"}, {"failure", e.what()}};
      text = j.dump();
    }
    return text;
  };
}

// A trial's record from what its process wrote; a process that wrote none
// (killed past trial_timeout_s, crashed, or exited without one) gets a
// "crashed" record saying how it ended.
nlohmann::json TrialRecord(const TrialSpec& spec, const JobResult& job, double trial_timeout_s) {
  nlohmann::json rec;
  try {
    rec = nlohmann::json::parse(job.output);
  } catch (const nlohmann::json::exception&) {
    rec = nlohmann::json();
  }
  if (rec.is_object() && rec.contains("trial")) return rec;
  const std::string why =
      job.status == JobStatus::kTimedOut ? "timed out after " + std::to_string(trial_timeout_s) + " s"
      : job.status == JobStatus::kKilledBySignal
          ? std::string("trial process died: ") + ::strsignal(job.signal)
          : "trial process exited with status " + std::to_string(job.exit_status) + " and no record";
  return {{"trial", spec.index}, {"location_index", spec.location_index}, {"repeat", spec.repeat},
          {"seed", spec.seed},   {"status", "crashed"},                   {"failed_stage", "process"},
          {"failure", why}};
}

// trials.jsonl open for appending: one line per record, each on the disk
// before the next, so that a killed run loses at most the line being written.
class TrialLog {
 public:
  ~TrialLog() { Close(); }
  bool Open(const fs::path& path, std::string* error) {
    path_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) *error = "cannot open " + path.string() + ": " + std::strerror(errno);
    return fd_ >= 0;
  }
  bool Append(const nlohmann::json& rec, std::string* error) {
    if (!WriteAllToFd(fd_, rec.dump(-1, ' ', false, kReplaceInvalidUtf8) + "\n")) {
      *error = "cannot append to " + path_.string();
      return false;
    }
    ::fsync(fd_);
    return true;
  }
  void Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  fs::path path_;
  int fd_ = -1;
};

// The progress line on stderr: trials done, time elapsed and left, flips so
// far, and the last trial's verdict (rewritten in place on a terminal).
class Progress {
 public:
  // `resumed` trials of `total` are done (`finished` their records), `pending` to run.
  Progress(const RunOptions& options, size_t total, size_t resumed, size_t pending,
           const std::vector<nlohmann::json>& finished)
      : enabled_(options.progress),
        tty_(options.progress && ::isatty(STDERR_FILENO)),
        t0_(std::chrono::steady_clock::now()),
        total_(total),
        resumed_(resumed),
        pending_(pending) {
    for (const nlohmann::json& j : finished) CountFlip(j);
  }
  std::chrono::steady_clock::time_point start() const { return t0_; }
  size_t resumed() const { return resumed_; }

  void Resuming(const fs::path& jsonl) const {
    if (resumed_ > 0 && enabled_) {
      std::fprintf(stderr, "spatula run: resuming: %zu of %zu trials already in %s\n", resumed_, total_,
                   jsonl.c_str());
    }
  }
  void Finished(const nlohmann::json& rec, int trial) {
    ++finished_now_;
    CountFlip(rec);
    if (!enabled_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const size_t left = pending_ - finished_now_;
    const double eta = finished_now_ > 0 ? elapsed / finished_now_ * left : 0;
    std::string verdict = rec.value("failed_stage", nlohmann::json()).is_null()
                              ? "ok"
                              : rec["failed_stage"].get<std::string>() + " failed";
    std::fprintf(stderr, "%s[%zu/%zu] %s elapsed, ~%s left; flips %zu/%zu; trial %d: %s%s", tty_ ? "\r\033[K" : "",
                 resumed_ + finished_now_, total_, Clock(elapsed).c_str(), Clock(eta).c_str(), flips_ok_, judged_,
                 trial, verdict.c_str(), tty_ ? "" : "\n");
  }
  void End() const {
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
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point t0_;
  size_t total_, resumed_, pending_;
  size_t finished_now_ = 0, flips_ok_ = 0, judged_ = 0;
};

// Every pending trial in a process of its own, `jobs` at a time, each record
// appended to trials.jsonl as its process ends. The exit status: 0 when
// every trial has its record.
int RunPendingTrials(const Scenario& scenario, const std::vector<TrialSpec>& pending, const RunOptions& options,
                     int jobs, TrialLog* log, Progress* progress, std::string* error) {
  std::vector<PoolJob> work;
  for (const TrialSpec& spec : pending) work.push_back(TrialJob(scenario, spec, options));
  ProcessPoolOptions pool;
  pool.max_jobs = jobs;
  pool.timeout_s = scenario.trial_timeout_s;
  auto on_done = [&](const JobResult& job) {
    const TrialSpec& spec = pending[job.index];
    const nlohmann::json rec = TrialRecord(spec, job, scenario.trial_timeout_s);
    if (!log->Append(rec, error)) return false;
    progress->Finished(rec, spec.index);
    return true;
  };
  const ProcessPoolResult ran = RunProcessPool(work, pool, on_done);
  if (ran.success) return 0;
  if (error->empty()) *error = ran.message;
  return 1;
}

// report.json, report.csv and report.md from everything trials.jsonl holds,
// and the grill map. The exit status.
int WriteReports(const Scenario& scenario, const RunPaths& paths, const Progress& progress, int jobs,
                 std::string* error) {
  const fs::path& dir = paths.dir;
  std::string read_error;
  const std::vector<nlohmann::json> records = ReadFinished(paths.jsonl.string(), &read_error);
  nlohmann::json report = BuildReport(scenario, records);
  report["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - progress.start()).count();
  report["jobs"] = jobs;
  report["resumed_trials"] = progress.resumed();
  if (!WriteFileAtomically((dir / "report.json").string(), report.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n", error) ||
      !WriteFileAtomically((dir / "report.csv").string(), ReportCsv(report), error) ||
      !WriteFileAtomically((dir / "report.md").string(), ReportMarkdown(report), error)) {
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

}  // namespace

int RunScenario(const Scenario& scenario, const std::string& scenario_text, const RunOptions& options,
                std::string* error) {
  error->clear();
  if (scenario.behavior == Behavior::kService) {
    *error = scenario.file + ": behavior service runs whole shifts, not trials (RunService runs it)";
    return 2;
  }
  const RunPaths paths(options.out_dir);
  if (const int status = PrepareRunDir(scenario, scenario_text, options, paths, error); status != 0) return status;

  // What an earlier, stopped run finished (a line cut short is dropped), and
  // the trials still to run.
  const std::vector<nlohmann::json> finished = ReadFinished(paths.jsonl.string(), error);
  if (!error->empty()) return 1;
  const std::vector<TrialSpec> all = DrawTrials(scenario);
  const std::set<int> done = DoneTrials(finished);
  const std::vector<TrialSpec> pending = PendingTrials(all, done);
  TrialLog log;
  if (!log.Open(paths.jsonl, error)) return 1;

  Progress progress(options, all.size(), done.size(), pending.size(), finished);
  progress.Resuming(paths.jsonl);
  const int jobs = std::max(1, options.jobs);
  if (const int status = RunPendingTrials(scenario, pending, options, jobs, &log, &progress, error); status != 0) {
    return status;
  }
  log.Close();
  progress.End();
  return WriteReports(scenario, paths, progress, jobs, error);
}

}  // namespace spatula::scenarios
