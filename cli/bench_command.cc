// spatula bench: the planning benchmark (bench/planning_bench.h) on the
// world a --model names, with the command line's planner options.
#include <memory>
#include <string>
#include <vector>

#include "bench/planning_bench.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "planner/plan_library.h"
#include "sim/model_loader.h"

namespace spatula::cli {
namespace {

struct BenchArgs {
  bench::PlanningBenchOptions bench;
  std::vector<std::string> ipopt;
};

int RunBench(BenchArgs args) {
  std::string error;
  PlannerKitchen w;
  if (!LoadPlannerKitchen(args.bench.model, &w, &error) ||
      !ParseIpoptOptions(args.ipopt, &args.bench.planner.solver.ipopt, &error)) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 2;
  }
  return bench::RunPlanningBench({w.world, w.burger}, args.bench);
}

}  // namespace

void AddBenchCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<BenchArgs>();
  args->bench.model = sim::kDefaultModelPath;
  bench::PlanningBenchOptions& b = args->bench;
  CLI::App* cmd = app->add_subcommand(
      "bench", "Planning time and convergence: Table I, a grill grid, Fig. 6 translates (figures, not pass/fail)");
  cmd->add_option("--out", b.out, "JSON summary to write")->capture_default_str();
  cmd->add_option("--model", b.model, "MJCF world")->capture_default_str();
  cmd->add_flag("--quick", b.quick, "two locations and one translate leg (a smoke run)");
  cmd->add_option("--random", b.random,
                  "also plan pickup-and-flip at this many locations drawn uniformly over the grill region")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", b.seed, "seed of the --random draw")->capture_default_str();
  AddCostOptions(cmd, &b.planner);
  AddFlipMaxHeightOption(cmd, &b.planner);
  cmd->add_option("--ipopt", args->ipopt, "NAME=VALUE: an Ipopt option set after ours (repeatable)");
  cmd->add_option("--library", b.library, "plan library: warm plans from it too, when present and current")
      ->capture_default_str();
  cmd->add_flag("--no-library", b.no_library, "cold plans only");
  cmd->add_option("--baseline", b.baseline,
                  "plan every location cold with this transcription too (paper, condensed, auto), or with MUMPS for "
                  "every KKT system (mumps), and print the ratio; or none")
      ->capture_default_str();
  cmd->callback([args, exit_code] { *exit_code = RunBench(*args); });
}

}  // namespace spatula::cli
