// spatula run SCENARIO --out DIR: every trial of a scenario file through the
// closed loop, in parallel processes; trials.jsonl and the Table I reports.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "cli/options.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace spatula::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  int jobs = 0;
  std::string save_frames = "none";
  std::string video = "none";
  bool resume = false;
  std::string junit;
  bool quiet = false;
  bool print_report = true;
  PlanLibraryArgs library;
  scenarios::Shard shard;
};

// --save-frames and --video: alone, every trial; with the value "failed",
// only the trials that failed.
void AddKeptTrialsOption(CLI::App* cmd, const std::string& name, std::string* value, const std::string& help) {
  cmd->add_option(name, *value, help)->expected(0, 1)->default_str("all")->check(CLI::IsMember({"all", "failed"}));
}

scenarios::KeptTrials KeptTrialsOf(const std::string& value) {
  if (value == "all") return scenarios::KeptTrials::kAll;
  if (value == "failed") return scenarios::KeptTrials::kFailed;
  return scenarios::KeptTrials::kNone;
}

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula run: %s\n", message.c_str());
  return code;
}

int RunRunCommand(const RunArgs& args) {
  std::string error;
  // Everything is checked before DIR is touched. The file is read once: the
  // text checked is the text copied into DIR/scenario.json (and a pipe such
  // as <(...) can be read only once).
  const std::optional<std::string> text = scenarios::ReadScenarioText(args.scenario, &error);
  if (!text) return Fail(error, 2);
  const std::optional<scenarios::Scenario> scenario = scenarios::ParseScenario(*text, args.scenario, &error);
  if (!scenario) return Fail(error, 2);
  if (scenario->behavior == scenarios::Behavior::kService) {
    return Fail(args.scenario + ": behavior service runs whole shifts, not trials; run it with: spatula service " +
                    args.scenario + " --out DIR",
                2);
  }
  if (!scenarios::CheckReachable(*scenario, &error)) return Fail(error, 2);
  if (const int status = CheckJunitPath("run", args.junit); status != 0) return status;
  if (args.jobs < 0 || args.jobs > 256) {
    return Fail("--jobs = " + std::to_string(args.jobs) + " must be in [1, 256] (0: the number of cores)", 2);
  }
  scenarios::RunOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  options.save_frames = KeptTrialsOf(args.save_frames);
  options.video = KeptTrialsOf(args.video);
  options.resume = args.resume;
  options.shard = args.shard;
  options.progress = !args.quiet;
  std::string note;
  if (scenario->behavior == scenarios::Behavior::kFlip) {
    options.plan_library = LoadPlanLibrary(args.library, scenario->model, scenarios::ScenarioPlannerOptions(scenario->planner), &note);
    if (options.plan_library) options.plan_library_path = args.library.path;
    if (!args.quiet) std::fprintf(stderr, "spatula run: %s\n", note.c_str());
  }
  const size_t trials = scenarios::DrawTrials(*scenario).size();
  if (!args.quiet) {
    const std::string share = args.shard.whole() ? ""
                              : " (shard " + scenarios::ShardText(args.shard) + ": " +
                                    std::to_string((trials + args.shard.count - 1 - args.shard.index) / args.shard.count) +
                                    ")";
    std::fprintf(stderr, "spatula run: %s (%s): %zu trials%s, %d jobs -> %s\n", scenario->name.c_str(),
                 scenarios::BehaviorName(scenario->behavior), trials, share.c_str(), options.jobs, args.out.c_str());
  }
  const int code = scenarios::RunScenario(*scenario, *text, options, &error);
  if (code != 0) return Fail(error, code);
  const std::filesystem::path dir(args.out);
  if (args.print_report) {
    std::ifstream md(dir / "report.md");
    std::printf("%s", std::string(std::istreambuf_iterator<char>(md), {}).c_str());
  }
  std::printf("wrote %s/{trials.jsonl, report.json, report.csv, report.md, report.html, run.json%s}\n", args.out.c_str(),
              scenario->behavior == scenarios::Behavior::kFlip ? ", map.png" : "");
  if (!args.junit.empty()) {
    if (WriteJunit("run", {{args.out, ""}}, scenario->name, args.junit) != 0) return 1;
    std::printf("wrote %s\n", args.junit.c_str());
  }
  // A shard's report is of its share alone; the merged run's is judged.
  if (!args.shard.whole()) return 0;
  return ExpectationsStatus("run", (dir / "report.json").string());
}

}  // namespace

void AddRunCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app->add_subcommand(
      "run", "Run every trial of a scenario file (scenarios/*.yaml) and write Table I-style reports");
  cmd->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "output folder: trials.jsonl, report.{json,csv,md}, map.png, frames/")
      ->required();
  cmd->add_option("--jobs", args->jobs, "trials at once, each in its own process (default: the number of cores)");
  AddKeptTrialsOption(cmd, "--save-frames", &args->save_frames,
                      "per trial, frames at sub-behaviour boundaries, records.csv and a Fig. 7 plot in DIR/frames/ "
                      "(--save-frames: every trial; --save-frames failed: only the failed ones, replayed after the run)");
  AddKeptTrialsOption(cmd, "--video", &args->video,
                      "per flip trial, DIR/videos/trial_NNNN.mp4 (side and overhead cameras, the flip 4x slowed) and "
                      "_flip.png, a strip of the flip (--video: every trial; --video failed: only the failed ones)");
  cmd->add_flag("--resume", args->resume, "finish a run that was stopped: only the trials DIR/trials.jsonl lacks");
  AddShardOption(cmd, &args->shard, "trials");
  cmd->add_flag("--quiet", args->quiet, "no progress line");
  cmd->add_option("--junit", args->junit,
                  "also write FILE, JUnit XML: a test case per trial and per expectation (for CI dashboards)");
  AddPlanLibraryOptions(cmd, &args->library);
  cmd->callback([args, exit_code] { *exit_code = RunRunCommand(*args); });
}

}  // namespace spatula::cli
