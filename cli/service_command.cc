// spatula service SCENARIO --out DIR: whole grill shifts of a service
// scenario, each shift in its own process; shifts.jsonl, the service
// reports and timeline.png.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "cli/options.h"
#include "scenarios/scenario.h"
#include "scenarios/service_runner.h"

namespace spatula::cli {
namespace {

struct ServiceArgs {
  std::string scenario;
  std::string out;
  int jobs = 0;
  bool save_frames = false;
  bool resume = false;
  std::string junit;
  bool quiet = false;
  PlanLibraryArgs library;
  scenarios::Shard shard;
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula service: %s\n", message.c_str());
  return code;
}

int RunServiceCommand(const ServiceArgs& args) {
  std::string error;
  // Everything is checked before DIR is touched; the text checked is the
  // text copied into DIR/scenario.json.
  const std::optional<std::string> text = scenarios::ReadScenarioText(args.scenario, &error);
  if (!text) return Fail(error, 2);
  const std::optional<scenarios::Scenario> scenario = scenarios::ParseScenario(*text, args.scenario, &error);
  if (!scenario) return Fail(error, 2);
  if (scenario->behavior != scenarios::Behavior::kService) {
    return Fail(args.scenario + ": behavior " + scenarios::BehaviorName(scenario->behavior) +
                    " is not a service scenario; run it with: spatula run " + args.scenario + " --out DIR",
                2);
  }
  if (!scenarios::CheckReachable(*scenario, &error)) return Fail(error, 2);
  if (const int status = CheckJunitPath("service", args.junit); status != 0) return status;
  if (args.jobs < 0 || args.jobs > 256) {
    return Fail("--jobs = " + std::to_string(args.jobs) + " must be in [1, 256] (0: the number of cores)", 2);
  }
  scenarios::ServiceRunOptions options;
  options.out_dir = args.out;
  // More processes than shifts would sit idle.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.jobs = std::min(args.jobs > 0 ? args.jobs : cores, scenario->shifts);
  options.save_frames = args.save_frames;
  options.resume = args.resume;
  options.shard = args.shard;
  options.progress = !args.quiet;
  std::string note;
  options.plan_library =
      LoadPlanLibrary(args.library, scenario->model, scenarios::ScenarioPlannerOptions(scenario->planner), &note);
  if (!args.quiet) {
    std::fprintf(stderr, "spatula service: %s\n", note.c_str());
    std::fprintf(stderr, "spatula service: %s: %d shifts of %zu patties, %d jobs -> %s\n", scenario->name.c_str(),
                 scenario->shifts, scenario->burgers.size(), options.jobs, args.out.c_str());
  }
  const int code = scenarios::RunService(*scenario, *text, options, &error);
  if (code != 0) return Fail(error, code);
  const std::filesystem::path dir(args.out);
  if (!args.quiet) {
    std::ifstream md(dir / "service.md");
    std::printf("%s", std::string(std::istreambuf_iterator<char>(md), {}).c_str());
  }
  std::printf("wrote %s/{shifts.jsonl, service.json, service.csv, service.md, timeline.png}\n", args.out.c_str());
  if (!args.junit.empty()) {
    if (WriteJunit("service", {{args.out, ""}}, scenario->name, args.junit) != 0) return 1;
    std::printf("wrote %s\n", args.junit.c_str());
  }
  // A shard's report is of its share alone; the merged run's is judged.
  if (!args.shard.whole()) return 0;
  return ExpectationsStatus("service", (dir / "service.json").string());
}

}  // namespace

void AddServiceCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<ServiceArgs>();
  CLI::App* cmd = app->add_subcommand(
      "service", "Run the shifts of a grill service scenario (behavior: service) and write the service reports");
  cmd->add_option("scenario", args->scenario, "service scenario file (YAML)")->required();
  cmd->add_option("--out", args->out, "output folder: shifts.jsonl, service.{json,csv,md}, timeline.png, frames/")
      ->required();
  cmd->add_option("--jobs", args->jobs, "shifts at once, each in its own process (default: the number of cores)");
  cmd->add_flag("--save-frames", args->save_frames, "per shift, a frame of each camera after each task in DIR/frames/");
  cmd->add_flag("--resume", args->resume, "finish a run that was stopped: only the shifts DIR/shifts.jsonl lacks");
  AddShardOption(cmd, &args->shard, "shifts");
  cmd->add_flag("--quiet", args->quiet, "no progress lines and no summary");
  cmd->add_option("--junit", args->junit,
                  "also write FILE, JUnit XML: a test case per patty of each shift and per expectation");
  AddPlanLibraryOptions(cmd, &args->library);
  cmd->callback([args, exit_code] { *exit_code = RunServiceCommand(*args); });
}

}  // namespace spatula::cli
