// RunService: DIR, the shifts through the process pool, each record appended
// to shifts.jsonl, a line per shift, the reports and the timeline.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/demand.h"
#include "scenarios/process_pool.h"
#include "scenarios/service_runner.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// Text from a scenario file or the command line is serialised with bytes
// that are not UTF-8 replaced, never thrown on.
constexpr auto kReplaceInvalidUtf8 = nlohmann::json::error_handler_t::replace;

struct ServicePaths {
  explicit ServicePaths(const std::string& out_dir)
      : dir(out_dir), jsonl(dir / "shifts.jsonl"), meta(dir / "scenario.json") {}
  fs::path dir, jsonl, meta;
};

// DIR must not be a file nor hold a service run; then DIR and its
// scenario.json. The exit status: 0 when DIR is ready.
int PrepareServiceDir(const Scenario& scenario, const std::string& scenario_text, const ServicePaths& paths,
                      std::string* error) {
  std::error_code ec;
  if (fs::exists(paths.dir, ec) && !fs::is_directory(paths.dir, ec)) {
    *error = paths.dir.string() + " exists and is not a folder; choose another --out";
    return 2;
  }
  if (fs::exists(paths.jsonl, ec)) {
    *error = paths.jsonl.string() + " exists (a service run is there); choose another --out";
    return 2;
  }
  fs::create_directories(paths.dir, ec);
  if (ec) {
    *error = "cannot create " + paths.dir.string() + ": " + ec.message();
    return 1;
  }
  const nlohmann::json m = {{"scenario", scenario.name}, {"file", scenario.file},
                            {"fingerprint", ScenarioFingerprint(scenario)}, {"text", scenario_text}};
  return WriteFileAtomically(paths.meta.string(), m.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n", error) ? 0 : 1;
}

// The job a shift's process runs: the shift, and its record as JSON text. An
// exception becomes a failed record, so that the run goes on.
PoolJob ShiftJob(const Scenario& scenario, int shift, const trials::ServiceOptions& options,
                 const ServiceRunOptions& run) {
  return [&scenario, shift, &options, &run]() {
    std::string frames;
    if (run.save_frames) frames = (fs::path(run.out_dir) / "frames" / fmt::format("shift_{:02d}", shift)).string();
    try {
      return RunOneShift(scenario, shift, options, frames).dump(-1, ' ', false, kReplaceInvalidUtf8);
    } catch (const std::exception& e) {
      return FailedShiftRecord(shift, options.seed, std::string("the shift threw: ") + e.what()).dump();
    }
  };
}

// A shift's record from what its process wrote; a process that wrote none
// (killed past shift_timeout_s, crashed, or exited without one) gets a
// failed record saying how it ended.
nlohmann::json ShiftRecordOf(int shift, uint64_t seed, const JobResult& job, double timeout_s) {
  nlohmann::json rec;
  try {
    rec = nlohmann::json::parse(job.output);
  } catch (const nlohmann::json::exception&) {
    rec = nlohmann::json();
  }
  if (rec.is_object() && rec.contains("shift")) return rec;
  const std::string why =
      job.status == JobStatus::kTimedOut ? fmt::format("timed out after {:g} s (shift_timeout_s)", timeout_s)
      : job.status == JobStatus::kKilledBySignal
          ? std::string("shift process died: ") + ::strsignal(job.signal)
          : "shift process " + job.Describe() + " and no record";
  nlohmann::json failed = FailedShiftRecord(shift, seed, why);
  failed["crashed"] = true;
  return failed;
}

// One line on stderr per finished shift.
void ReportProgress(const ServiceRunOptions& options, const nlohmann::json& rec, size_t done, size_t total,
                    std::chrono::steady_clock::time_point t0) {
  if (!options.progress) return;
  int flipped = 0, transferred = 0;
  for (const nlohmann::json& b : rec["burgers"]) {
    flipped += b.value("flipped", false) ? 1 : 0;
    transferred += b.value("transferred", false) ? 1 : 0;
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "[%zu/%zu] %.0f s elapsed; shift %d: %s, %d flipped, %d transferred\n", done, total,
               elapsed_s, rec.value("shift", -1),
               rec.value("ok", false) ? "ran" : ("failed: " + rec.value("message", std::string("?"))).c_str(),
               flipped, transferred);
}

}  // namespace

int RunService(const Scenario& scenario, const std::string& scenario_text, const ServiceRunOptions& options,
               std::string* error) {
  SPATULA_DEMAND(error != nullptr);
  error->clear();
  if (scenario.behavior != Behavior::kService) {
    *error = scenario.file + ": behavior " + BehaviorName(scenario.behavior) +
             " is not a service scenario (spatula run runs it)";
    return 2;
  }
  const ServicePaths paths(options.out_dir);
  if (const int status = PrepareServiceDir(scenario, scenario_text, paths, error); status != 0) return status;

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<trials::ServiceOptions> shifts = DrawShifts(scenario);
  for (trials::ServiceOptions& shift : shifts) shift.plan_library = options.plan_library;
  std::vector<PoolJob> work;
  for (size_t i = 0; i < shifts.size(); ++i) work.push_back(ShiftJob(scenario, static_cast<int>(i), shifts[i], options));
  const int fd = ::open(paths.jsonl.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot open " + paths.jsonl.string() + ": " + std::strerror(errno);
    return 1;
  }
  // Each record on the disk as its shift ends, so that a killed run keeps the shifts it finished.
  std::vector<nlohmann::json> records;
  ProcessPoolOptions pool;
  pool.max_jobs = std::max(1, options.jobs);
  pool.timeout_s = scenario.shift_timeout_s;
  auto on_done = [&](const JobResult& job) {
    nlohmann::json rec = ShiftRecordOf(static_cast<int>(job.index), shifts[job.index].seed, job,
                                       scenario.shift_timeout_s);
    if (!WriteAllToFd(fd, rec.dump(-1, ' ', false, kReplaceInvalidUtf8) + "\n")) {
      *error = "cannot append to " + paths.jsonl.string();
      return false;
    }
    ::fsync(fd);
    records.push_back(std::move(rec));
    ReportProgress(options, records.back(), records.size(), shifts.size(), t0);
    return true;
  };
  const ProcessPoolResult ran = RunProcessPool(work, pool, on_done);
  ::close(fd);
  if (!ran.success) {
    if (error->empty()) *error = ran.message;
    return 1;
  }

  nlohmann::json report = BuildServiceReport(scenario, records);
  report["run_wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report["jobs"] = pool.max_jobs;
  const fs::path& dir = paths.dir;
  if (!WriteFileAtomically((dir / "service.json").string(), report.dump(2, ' ', false, kReplaceInvalidUtf8) + "\n",
                           error) ||
      !WriteFileAtomically((dir / "service.csv").string(), ServiceCsv(report), error) ||
      !WriteFileAtomically((dir / "service.md").string(), ServiceMarkdown(report), error) ||
      !WriteTimeline(report, (dir / "timeline.png").string(), error)) {
    return 1;
  }
  return 0;
}

}  // namespace spatula::scenarios
