// spatula sweep SCENARIO --out DIR [--vary FIELD=LEVEL,...]: the scenario at
// every combination of the levels of one or two fields, each an ordinary
// run folder; sweep.{json,csv,md,png}.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/options.h"
#include "scenarios/scenario.h"
#include "scenarios/sweep.h"

namespace spatula::cli {
namespace {

struct SweepArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> vary;
  int jobs = 0;
  bool resume = false;
  scenarios::Shard shard;
  bool gate = false;
  std::string junit;
  bool quiet = false;
  PlanLibraryArgs library;
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula sweep: %s\n", message.c_str());
  return code;
}

int RunSweepCommand(const SweepArgs& args) {
  std::string error;
  // Everything, every level of every cell among it, is checked before DIR
  // is touched.
  const std::optional<std::string> text = scenarios::ReadScenarioText(args.scenario, &error);
  if (!text) return Fail(error, 2);
  std::optional<scenarios::Scenario> scenario = scenarios::ParseScenario(*text, args.scenario, &error);
  if (!scenario) return Fail(error, 2);
  if (scenario->behavior == scenarios::Behavior::kService) {
    return Fail(args.scenario + ": behavior service runs whole shifts; a sweep runs flip or translate trials", 2);
  }
  for (const std::string& flag : args.vary) {
    if (!scenarios::AddVaryFlag(flag, &*scenario, &error)) return Fail(error, 2);
  }
  std::vector<scenarios::SweepCell> cells;
  if (!scenarios::SweepCells(*scenario, &cells, &error)) return Fail(error, 2);
  for (const scenarios::SweepCell& cell : cells) {
    if (!scenarios::CheckReachable(cell.scenario, &error)) return Fail(cell.dir_name + ": " + error, 2);
  }
  if (const int status = CheckJunitPath("sweep", args.junit); status != 0) return status;
  if (args.jobs < 0 || args.jobs > 256) {
    return Fail("--jobs = " + std::to_string(args.jobs) + " must be in [1, 256] (0: the number of cores)", 2);
  }
  scenarios::RunOptions options;
  options.out_dir = args.out;
  options.jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  options.resume = args.resume;
  options.shard = args.shard;
  options.progress = !args.quiet;
  if (scenario->behavior == scenarios::Behavior::kFlip) {
    std::string note;
    options.plan_library =
        LoadPlanLibrary(args.library, scenario->model, scenarios::ScenarioPlannerOptions(scenario->planner), &note);
    if (options.plan_library) options.plan_library_path = args.library.path;
    if (!args.quiet) std::fprintf(stderr, "spatula sweep: %s\n", note.c_str());
  }
  if (!args.quiet) {
    std::fprintf(stderr, "spatula sweep: %s: %zu cells of %d trials, %d jobs -> %s\n", scenario->name.c_str(),
                 cells.size(), scenarios::NumTrials(*scenario), options.jobs, args.out.c_str());
  }
  const int code = scenarios::RunSweep(*scenario, *text, options, &error);
  if (code != 0) return Fail(error, code);
  std::ifstream md(args.out + "/sweep.md");
  std::printf("%s", std::string(std::istreambuf_iterator<char>(md), {}).c_str());
  std::printf("wrote %s/{sweep_spec.json, sweep.json, sweep.csv, sweep.md, sweep.png, cell_NN/}\n", args.out.c_str());
  // Each cell's expectations are in its report; a sweep gates on them only when asked.
  std::vector<std::pair<std::string, std::string>> runs;
  int failed_cells = 0;
  for (const scenarios::SweepCell& cell : cells) {
    std::string what = cell.dir_name + ":";
    for (size_t a = 0; a < cell.levels.size(); ++a) {
      what += (a ? ", " : " ") + scenario->sweep[a].path + " = " + cell.levels[a];
    }
    runs.emplace_back(args.out + "/" + cell.dir_name, scenario->name + " " + what);
    const std::string report = args.out + "/" + cell.dir_name + "/report.json";
    if (!args.gate) continue;
    const int status = ExpectationsStatus("sweep", report);
    if (status == 1) return 1;
    failed_cells += status == 3 ? 1 : 0;
  }
  if (!args.junit.empty()) {
    if (WriteJunit("sweep", runs, scenario->name, args.junit) != 0) return 1;
    std::printf("wrote %s\n", args.junit.c_str());
  }
  return failed_cells > 0 ? 3 : 0;
}

}  // namespace

void AddSweepCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app->add_subcommand(
      "sweep", "Run a scenario at every combination of the levels of one or two fields (its sweep: section or "
               "--vary) and write success against the levels with 95 % intervals");
  cmd->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
  cmd->add_option("--out", args->out,
                  "output folder: sweep_spec.json, sweep.{json,csv,md,png}, and a run folder per cell (cell_NN/)")
      ->required();
  cmd->add_option("--vary", args->vary,
                  "FIELD=LEVEL,LEVEL,...: vary a perturb, belief, realism or planner field by its path "
                  "(spatula scenario-fields); adds to or replaces the file's sweep: fields, at most 2 in all. "
                  "A level is a value of the field: a number, a name, or for a range field a number (fixed) "
                  "or [lo, hi] (e.g. perturb.blade_friction=0.3,[0.4,0.6])")
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--jobs", args->jobs, "trials at once, each in its own process (default: the number of cores)");
  cmd->add_flag("--resume", args->resume, "finish a sweep that was stopped: the cells and trials DIR lacks");
  AddShardOption(cmd, &args->shard, "cells x trials (index cell * trials + trial)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->add_flag("--gate", args->gate,
                "exit 3 when an expectation (the scenario's expect:) fails in any cell; without it a sweep reports "
                "each cell's verdicts and exits 0");
  cmd->add_option("--junit", args->junit,
                  "also write FILE, JUnit XML: a test suite per cell, a test case per trial and per expectation");
  AddPlanLibraryOptions(cmd, &args->library);
  cmd->callback([args, exit_code] { *exit_code = RunSweepCommand(*args); });
}

}  // namespace spatula::cli
