#include "planner/sequence_planner.h"

#include <cmath>
#include <memory>
#include <sstream>

#include "common/quantities.h"
#include "planner/condensed_nlp.h"
#include "planner/initial_guess.h"

namespace spatula::planner {
SegmentStart EndOf(const NodeTrajectory& traj) {
  SegmentStart s;
  const int last = traj.num_nodes() - 1;
  s.q = traj.q.row(last).transpose();
  s.qd = traj.qd.row(last).transpose();
  return s;
}

bool ValidateBurgerLocation(const PlannerWorld& world, const Eigen::Vector3d& p_b, std::string* error) {
  if (!world.IsValid(error)) {
    *error = "planner world: " + *error;
    return false;
  }
  std::ostringstream msg;
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p_b[i])) {
      msg << "burger location " << axis[i] << " = " << p_b[i] << " is not a finite number";
      *error = msg.str();
      return false;
    }
  }
  auto check = [&](int i, double lo, double hi) {
    if (p_b[i] < lo || p_b[i] > hi) {
      msg << "burger location " << axis[i] << " = " << p_b[i] << " m is outside the grill [" << lo << ", "
          << hi << "] m";
      return false;
    }
    return true;
  };
  // The burger lies on the grill, which may be off the model's height by a
  // trial's grill height offset.
  const bool ok = check(0, world.grill_x_range_m[0], world.grill_x_range_m[1]) &&
                  check(1, world.grill_y_range_m[0], world.grill_y_range_m[1]) &&
                  check(2, world.grill_height_m + kGrillHeightOffsetM.lo, world.grill_height_m + kGrillHeightOffsetM.hi);
  *error = msg.str();
  return ok;
}

PlanSeeds SeedsOf(const Plan& plan) {
  PlanSeeds seeds;
  for (const PlannedSegment& seg : plan.segments) {
    if (!seg.result.success) break;
    seeds.push_back({seg.name, seg.result.trajectory, seg.result.multipliers});
  }
  return seeds;
}

PlannedSegment SolveProblem(const PlannerWorld& world, const PlannerOptions& options, SegmentProblem problem,
                            const SegmentSeed* seed) {
  PlannedSegment out;
  out.name = problem.spec.name;
  // A problem that could not be built, or whose guess could not be made.
  const auto not_solved = [&]() {
    out.message = problem.message;
    out.result.message = problem.message;
    out.result.status_name = "Not_Solved (no initial guess)";
    return out;
  };
  if (!problem.ok) return not_solved();
  const bool condensed = SegmentTranscriptionFor(options, problem.spec.name) == Transcription::kCondensed;
  out.transcription = condensed ? Transcription::kCondensed : Transcription::kPaper;
  std::unique_ptr<SegmentTranscription> transcription;
  if (condensed) {
    transcription = std::make_unique<CondensedNlp>(world.robot, problem.spec);
  } else {
    transcription = std::make_unique<SegmentNlp>(world.robot, problem.spec);
  }
  SegmentTranscription& nlp = *transcription;
  SolverOptions solver = options.solver;
  if (condensed && options.screen_rows) solver.screen_rows = true;
  // Warm from the seed first, when it fits this problem.
  if (seed != nullptr && seed->name == problem.spec.name &&
      seed->trajectory.num_nodes() == problem.spec.num_nodes &&
      seed->multipliers.Fits(nlp.num_vars(), nlp.num_constraints())) {
    out.result = SolveSegment(&nlp, seed->trajectory, solver, &seed->multipliers);
    if (out.result.success) {
      out.attempts = 1;
      out.message = out.result.message + " (warm)";
      return out;
    }
    // A failed warm attempt's time is counted with the cold ones below.
  }
  // Cold: from the problem's own guess.
  if (!EnsureGuess(&problem)) return not_solved();
  NodeTrajectory guess = problem.guess;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt) {
    out.attempts = attempt;
    SolveResult r = SolveSegment(&nlp, guess, solver);
    const double previous_time = out.result.solve_time_s;
    out.result = std::move(r);
    out.result.solve_time_s += previous_time;  // time of every attempt counts
    if (out.result.success) break;
    // Retry: the same path, stretched toward the upper time bound.
    const double T = problem.spec.t_min_s +
                     (problem.spec.t_max_s - problem.spec.t_min_s) * (0.5 + 0.25 * (attempt - 1));
    guess = TrajectoryFromControlPoints(world.robot, problem.spec.num_nodes,
                                        BlendControlPoints(problem.spec.q_start, problem.spec.qd_start,
                                                           problem.q_goal, T),
                                        T);
  }
  out.message = out.result.message;
  if (out.attempts > 1) out.message += " (attempt " + std::to_string(out.attempts) + ")";
  return out;
}

std::vector<SegmentBuilder> PickupBuilders(const PlannerWorld& world, const PlannerOptions& options,
                                           const BurgerParams& burger, const Eigen::Vector3d& p_b) {
  // Pointers, not the references themselves: the builders outlive this call.
  const PlannerWorld* w = &world;
  const PlannerOptions* o = &options;
  const BurgerParams* b = &burger;
  const Eigen::Vector3d* p = &p_b;
  return {
      [=](const SegmentStart& s, GuessTiming t) { return MakeGoToProblem(*w, *o, *b, *p, s, t); },
      [=](const SegmentStart& s, GuessTiming t) { return MakeScoopProblem(*w, *o, *b, *p, s, t); },
      [=](const SegmentStart& s, GuessTiming t) { return MakePickupProblem(*w, *o, *b, *p, s, t); },
  };
}

bool SolveChain(const PlannerWorld& world, const PlannerOptions& options, const std::vector<SegmentBuilder>& builders,
                SegmentStart* start, Plan* plan, const PlanSeeds* seeds) {
  plan->success = true;
  for (size_t k = 0; k < builders.size(); ++k) {
    const SegmentSeed* seed = seeds != nullptr && k < seeds->size() ? &(*seeds)[k] : nullptr;
    PlannedSegment seg = SolveProblem(
        world, options, builders[k](*start, seed != nullptr ? GuessTiming::kOnDemand : GuessTiming::kNow), seed);
    plan->total_solve_time_s += seg.result.solve_time_s;
    const bool ok = seg.result.success;
    if (ok) *start = EndOf(seg.result.trajectory);
    plan->segments.push_back(std::move(seg));
    if (!ok) {
      plan->success = false;
      plan->message = "failed at " + plan->segments.back().name + ": " + plan->segments.back().message;
      return false;
    }
  }
  return true;
}

Plan PlanPickupAndFlip(const PlannerWorld& world, const PlannerOptions& options,
                       const BurgerParams& burger, const Eigen::Vector3d& p_b,
                       const SegmentStart& start, const PlanSeeds* seeds) {
  Plan plan;
  std::string error;
  if (!options.IsValid(&error)) {
    plan.message = "planner options: " + error;
    return plan;
  }
  if (!ValidateBurgerLocation(world, p_b, &error)) {
    plan.message = error;
    return plan;
  }
  std::vector<SegmentBuilder> builders = PickupBuilders(world, options, burger, p_b);
  builders.push_back(
      [&](const SegmentStart& s, GuessTiming t) { return MakeFlipProblem(world, options, burger, p_b, s, t); });
  builders.push_back([&](const SegmentStart& s, GuessTiming t) { return MakeTurnBackProblem(world, options, s, t); });
  SegmentStart s = start;
  if (!SolveChain(world, options, builders, &s, &plan, seeds)) return plan;
  plan.message = "pickup and flip planned in " + std::to_string(plan.total_solve_time_s) + " s";
  return plan;
}

Plan PlanTranslate(const PlannerWorld& world, const PlannerOptions& options, const SegmentStart& start,
                   const SitePoseTarget& goal) {
  Plan plan;
  std::string error;
  if (!options.IsValid(&error)) {
    plan.message = "planner options: " + error;
    return plan;
  }
  if (!world.IsValid(&error)) {
    plan.message = "planner world: " + error;
    return plan;
  }
  PlannedSegment seg = SolveProblem(world, options, MakeTranslateProblem(world, options, start, goal));
  plan.total_solve_time_s = seg.result.solve_time_s;
  plan.success = seg.result.success;
  plan.message = seg.message;
  plan.segments.push_back(std::move(seg));
  return plan;
}

}  // namespace spatula::planner
