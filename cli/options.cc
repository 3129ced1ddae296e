#include "cli/options.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "trials/planner_factory.h"

namespace spatula::cli {
namespace {

// CLI11's own number conversion; false if `text` is not a number.
bool ToNumber(const std::string& text, double* value) { return CLI::detail::lexical_cast(text, *value); }

// A check that the value at `index` (-1: every value) is a finite number,
// naming it by `axis` ("x") or, without one, by its text.
CLI::Validator Finite(const char* axis, int index) {
  CLI::Validator finite(
      [axis](std::string& text) -> std::string {
        double v = 0;
        const std::string what = axis ? fmt::format("{} = {}", axis, text) : fmt::format("'{}'", text);
        if (!ToNumber(text, &v)) return what + " is not a number";
        if (!std::isfinite(v)) return what + " is not a finite number";
        return "";
      },
      "", axis ? fmt::format("finite {}", axis) : "finite");
  finite.application_index(index);
  return finite;
}

}  // namespace

CLI::Validator FiniteNumber() { return Finite(nullptr, -1); }

CLI::Validator InRange(const Quantity& quantity, bool allow_infinity) {
  return CLI::Validator(
      [quantity, allow_infinity](std::string& text) -> std::string {
        double v = 0;
        if (!ToNumber(text, &v)) return fmt::format("{} = '{}' is not a number", quantity.name, text);
        if (allow_infinity && v == std::numeric_limits<double>::infinity()) return "";
        std::string error;
        if (CheckInRange(quantity, v, &error)) return "";
        return allow_infinity ? error + " (or infinite: no cap)" : error;
      },
      RangeText(quantity), quantity.name);
}

template <std::size_t N>
CLI::Option* AddPointOption(CLI::App* command, const std::string& name, std::array<double, N>* point,
                            const std::string& help) {
  static_assert(N >= 1 && N <= 3, "a point has x, y and at most z");
  CLI::Option* option = command->add_option(name, *point, help)->delimiter(',');
  for (std::size_t i = 0; i < N; ++i) option->check(Finite(&"x\0y\0z"[2 * i], static_cast<int>(i)));
  return option;
}
template CLI::Option* AddPointOption<2>(CLI::App*, const std::string&, std::array<double, 2>*, const std::string&);
template CLI::Option* AddPointOption<3>(CLI::App*, const std::string&, std::array<double, 3>*, const std::string&);

CLI::Option* AddNumberListOption(CLI::App* command, const std::string& name, std::vector<double>* values,
                                 int min_count, int max_count, const std::string& help) {
  return command->add_option(name, *values, help)
      ->delimiter(',')
      ->expected(min_count, max_count)
      ->check(FiniteNumber());
}

CLI::Option* AddPlannerKindOption(CLI::App* command, std::string* kind) {
  std::string kinds;
  for (const std::string& k : trials::RegisteredTrialPlanners()) kinds += (kinds.empty() ? "" : ", ") + k;
  return command->add_option("--planner", *kind, "the planner kind: " + kinds + " (trials/planner_factory.h)")
      ->capture_default_str();
}

bool CheckPlannerKind(const std::string& kind, std::string* error) {
  const std::vector<std::string> kinds = trials::RegisteredTrialPlanners();
  if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) return true;
  std::string known;
  for (const std::string& k : kinds) known += (known.empty() ? "" : ", ") + k;
  *error = "--planner " + kind + " is not registered (registered: " + known + ")";
  return false;
}

CLI::Option* AddTranscriptionOption(CLI::App* command, planner::Transcription* transcription,
                                    const std::string& help) {
  std::map<std::string, planner::Transcription> names;
  for (const planner::Transcription t :
       {planner::Transcription::kPaper, planner::Transcription::kCondensed, planner::Transcription::kAuto}) {
    names[planner::TranscriptionName(t)] = t;
  }
  return command->add_option("--transcription", *transcription, help)
      ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
      ->default_str(planner::TranscriptionName(*transcription));
}

void AddCostOptions(CLI::App* command, planner::PlannerOptions* options) {
  std::map<std::string, planner::CostModel> costs;
  for (const planner::CostModel c : {planner::CostModel::kNatural, planner::CostModel::kPaper}) {
    costs[planner::CostModelName(c)] = c;
  }
  command
      ->add_option("--cost", options->cost,
                   "natural: sum u^2 + a joint-speed term (direct, unique motions), or paper: eq. (6), sum u^2 alone")
      ->transform(CLI::CheckedTransformer(costs, CLI::ignore_case))
      ->default_str(planner::CostModelName(options->cost));
  AddTranscriptionOption(command, &options->transcription,
                         "paper: the paper's Hermite-Simpson NLP; condensed: q = P(t), 31 variables per segment; auto: "
                         "condensed, but the paper's flip when its KKT systems go to MUMPS");
  std::map<std::string, planner::LinearSolver> solvers;
  for (const planner::LinearSolver l :
       {planner::LinearSolver::kMumps, planner::LinearSolver::kDense, planner::LinearSolver::kAuto}) {
    solvers[planner::LinearSolverName(l)] = l;
  }
  command
      ->add_option("--linear-solver", options->solver.linear_solver,
                   "Ipopt's KKT solves: mumps (sparse), dense (slacks eliminated, LAPACK; NLPs of at most " +
                       std::to_string(planner::kDenseKktMaxVars) +
                       " variables) or auto: dense for the condensed segments, MUMPS for the rest")
      ->transform(CLI::CheckedTransformer(solvers, CLI::ignore_case))
      ->default_str(planner::LinearSolverName(options->solver.linear_solver));
  command->add_flag(
      "!--no-screening", options->screen_rows,
      "condensed: give Ipopt every row, not only those near their bounds (each screened solve re-checks every row)");
  command
      ->add_option("--screen-distance", options->solver.screen_distance,
                   "condensed: rows within this first-order distance of a bound enter the first solve, in the "
                   "variables' units (rad, s)")
      ->check(CLI::Range(0.0, 100.0));
  command
      ->add_option("--velocity-weight", options->velocity_weight,
                   "weight of the joint-speed term of the natural cost, (N m s/rad)^2")
      ->check(InRange(kVelocityWeight))
      ->capture_default_str();
  command
      ->add_option("--time-weight", options->time_weight, "natural cost: weight on T besides sum u^2, (N m)^2/s")
      ->check(InRange(kTimeWeight))
      ->capture_default_str();
}

void AddFlipMaxHeightOption(CLI::App* command, planner::PlannerOptions* options) {
  command
      ->add_option("--flip-max-height", options->flip_max_height_m,
                   "flip: cap on the blade centre's height above the grill at every node, m (inf: none)")
      ->check(InRange(kFlipMaxHeightM, /*allow_infinity=*/true))
      ->capture_default_str();
}

CLI::Option* AddShardOption(CLI::App* command, scenarios::Shard* shard, const std::string& units) {
  return command
      ->add_option_function<std::string>(
          "--shard",
          [shard](const std::string& text) {
            std::string error;
            if (!scenarios::ParseShard(text, shard, &error)) throw CLI::ValidationError(error);
          },
          "run only shard I of N: the " + units +
              " whose index is I mod N, with the unsharded run's draws, into a folder of its own (spatula merge "
              "joins the shards)")
      ->type_name("I/N");
}

}  // namespace spatula::cli
