// spatula replay RUN_DIR --trial N: one trial of a finished run rerun as it
// ran (its scenario, draw, plan library) and its record compared with the
// logged one, field by field, the wall-clock fields aside.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "planner/plan_library.h"
#include "scenarios/record_compare.h"
#include "scenarios/replay.h"
#include "scenarios/run_log.h"
#include "scenarios/runner.h"

namespace spatula::cli {
namespace {
namespace fs = std::filesystem;

/// Exit status when the replayed record differs from the stored one.
constexpr int kMismatchExitStatus = 3;

struct ReplayArgs {
  std::string run_dir;
  int trial = -1;
  bool save_frames = false;
  bool video = false;
  std::string out;  // frames, video and the replayed record; empty: RUN_DIR
  std::string library;  // overrides run.json's plan library file
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula replay: %s\n", message.c_str());
  return code;
}

// The plan library the run warm-started from (run.json; --library names
// another file), read as the run had it: the run already judged it current,
// so it is not judged again. Null when the run planned cold or the file
// cannot be read (then `*path` is empty, and ReplayWarnings says so).
std::shared_ptr<const planner::PlanLibrary> RunLibrary(const ReplayArgs& args, const scenarios::FinishedRun& run,
                                                      std::string* path) {
  const nlohmann::json lib = run.run_info.value("plan_library", nlohmann::json());
  path->clear();
  if (!lib.is_object() && args.library.empty()) return nullptr;
  const std::string file = args.library.empty() ? lib.value("path", "") : args.library;
  auto library = std::make_shared<planner::PlanLibrary>();
  std::string error;
  if (!planner::ReadPlanLibrary(file, library.get(), &error)) {
    std::fprintf(stderr, "spatula replay: plan library: %s; replaying cold\n", error.c_str());
    return nullptr;
  }
  *path = file;
  return library;
}

int RunReplayCommand(const ReplayArgs& args) {
  std::string error;
  scenarios::FinishedRun run;
  if (!scenarios::ReadFinishedRun(args.run_dir, &run, &error)) return Fail(error, 2);
  const int n = scenarios::NumTrials(run.scenario);
  if (args.trial < 0 || args.trial >= n) {
    return Fail("--trial = " + std::to_string(args.trial) + " is out of range [0, " + std::to_string(n - 1) + "] (" +
                    args.run_dir + " has " + std::to_string(n) + " trials)",
                2);
  }
  const nlohmann::json* stored = scenarios::FindTrialRecord(run.records, args.trial);
  if (!stored) return Fail(args.run_dir + "/trials.jsonl has no record of trial " + std::to_string(args.trial), 2);

  std::string library_path;
  std::shared_ptr<const planner::PlanLibrary> library;
  if (run.scenario.behavior == scenarios::Behavior::kFlip) library = RunLibrary(args, run, &library_path);
  for (const std::string& w : scenarios::ReplayWarnings(run.run_info, library_path)) {
    std::fprintf(stderr, "spatula replay: warning: %s\n", w.c_str());
  }
  const std::string out = args.out.empty() ? args.run_dir : args.out;
  scenarios::ReplayOutputs outputs;
  if (args.save_frames) outputs.frames_dir = scenarios::TrialFramesDir(out, args.trial);
  if (args.video) outputs.video_stem = scenarios::TrialVideoStem(out, args.trial);
  const nlohmann::json replayed =
      scenarios::ReplayTrials(run.scenario, {args.trial}, [&outputs](int) { return outputs; }, library, 1)[0];
  if (!args.out.empty()) {
    std::error_code ec;
    fs::create_directories(out, ec);
    const std::string path = (fs::path(out) / ("replay_" + std::to_string(args.trial) + ".json")).string();
    if (!WriteFileAtomically(path, replayed.dump(2, ' ', false, scenarios::kReplaceInvalidUtf8) + "\n", &error)) {
      return Fail(error, 1);
    }
  }
  const std::vector<scenarios::FieldDifference> diff = scenarios::CompareRecords(*stored, replayed);
  if (diff.empty()) {
    std::printf("replay: trial %d matches its record\n", args.trial);
    return 0;
  }
  std::printf("replay: trial %d differs from its record in %zu fields (wall-clock fields aside):\n", args.trial,
              diff.size());
  for (const scenarios::FieldDifference& d : diff) {
    std::printf("  %s: stored %s, replayed %s\n", d.pointer.c_str(), d.stored.c_str(), d.replayed.c_str());
  }
  return kMismatchExitStatus;
}

}  // namespace

void AddReplayCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app->add_subcommand(
      "replay",
      "Rerun one trial of a finished run exactly as it ran and check its record against the stored one (exit 0: "
      "it matches; 3: it differs; 2: no such run folder or trial)");
  cmd->add_option("run_dir", args->run_dir, "the run's folder (spatula run --out DIR)")->required();
  cmd->add_option("--trial", args->trial, "the trial's index (\"trial\" in trials.jsonl)")->required();
  cmd->add_flag("--save-frames", args->save_frames, "write the trial's frames as run --save-frames does");
  cmd->add_flag("--video", args->video, "film the trial as run --video does");
  cmd->add_option("--out", args->out,
                  "folder for the frames, the video and replay_N.json (the replayed record); default: RUN_DIR");
  cmd->add_option("--library", args->library, "plan library file, instead of the one run.json names");
  cmd->callback([args, exit_code] { *exit_code = RunReplayCommand(*args); });
}

}  // namespace spatula::cli
