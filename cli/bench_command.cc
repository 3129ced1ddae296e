// spatula bench: the planning benchmark (bench/planning_bench.h) on the
// world a --model names, with the command line's planner options.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/planning_bench.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "common/atomic_file.h"
#include "common/stats.h"
#include "planner/plan_library.h"
#include "sim/model_loader.h"
#include "trials/believed_world.h"
#include "trials/planner_factory.h"

namespace spatula::cli {
namespace {

struct BenchArgs {
  bench::PlanningBenchOptions bench;
  std::vector<std::string> ipopt;
  std::string planner_kind = "collocation";  ///< --planner
};

// The benchmark of a planner other than the collocation one (--planner): a
// pickup-and-flip from home at each of the benchmark's locations, made
// through the registry in the kitchen as the robot believes it; per
// location whether it planned, the segment and reason where it did not, and
// its planning time. Figures, never pass/fail: 0, or 1 when the JSON could
// not be written.
int RunRegistryBench(const BenchArgs& args, const PlannerKitchen& w) {
  std::string error;
  const std::optional<trials::BelievedWorld> believed = trials::MakeBelievedWorld(
      w.model.get(), args.bench.model, trials::Belief{}, std::nan(""), sim::TrackerOptions{}, &error);
  std::unique_ptr<trials::TrialPlanner> made;
  if (believed) made = trials::MakeTrialPlanner({args.planner_kind, args.bench.planner, nullptr}, *believed, &error);
  if (!made) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 2;
  }
  nlohmann::json doc = {{"planner", made->name()}, {"model", args.bench.model}, {"locations", nlohmann::json::array()}};
  std::vector<double> times_s;
  int planned = 0;
  std::printf("pickup and flip with the %s planner:\n", made->name().c_str());
  for (const auto& [label, p_b] : bench::BenchFlipLocations(w.world, args.bench.quick, args.bench.random,
                                                            args.bench.seed)) {
    trials::FlipRequest request;
    request.p_b_W = p_b;
    request.q_start = w.world.q_home;
    const trials::PlannedMotion plan = made->PlanPickupAndFlip(request);
    const double t_s = plan.solve_time_s();
    times_s.push_back(t_s);
    planned += plan.success ? 1 : 0;
    const std::string failed = plan.success || plan.segments.empty() ? "" : plan.segments.back().name;
    std::printf("  %-7s (%.3f, %.3f, %.3f)  %-8s %7.3f s  %s\n", label.c_str(), p_b.x(), p_b.y(), p_b.z(),
                plan.success ? "planned" : "FAILED", t_s, plan.success ? "" : plan.message.c_str());
    doc["locations"].push_back({{"set", label}, {"p_b", {p_b.x(), p_b.y(), p_b.z()}}, {"success", plan.success},
                                {"failed_segment", failed}, {"message", plan.message}, {"solve_time_s", t_s}});
  }
  const Summary t = Summarise(times_s);
  std::printf("planned %d of %zu; planning time median %.3f s, max %.3f s\n", planned, times_s.size(), t.median,
              t.max);
  doc["planned"] = planned;
  doc["solve_time_s"] = {{"median", t.median}, {"max", t.max}};
  if (!WriteFileAtomically(args.bench.out, doc.dump(1) + "\n", &error)) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s\n", args.bench.out.c_str());
  return 0;
}

int RunBench(BenchArgs args) {
  std::string error;
  PlannerKitchen w;
  if (!CheckPlannerKind(args.planner_kind, &error) || !LoadPlannerKitchen(args.bench.model, &w, &error) ||
      !ParseIpoptOptions(args.ipopt, &args.bench.planner.solver.ipopt, &error)) {
    std::fprintf(stderr, "spatula bench: %s\n", error.c_str());
    return 2;
  }
  if (args.planner_kind != "collocation") return RunRegistryBench(args, w);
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
  AddPlannerKindOption(cmd, &args->planner_kind);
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
