#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/behaviors.h"
#include "planner/ipopt_solver.h"
#include "planner/world.h"

namespace spatula::planner {

/// One solved (or failed) sub-behaviour of a plan.
struct PlannedSegment {
  std::string name;
  SolveResult result;   ///< status, iterations, time, trajectory
  int attempts = 0;     ///< initial guesses tried
  std::string message;
  Transcription transcription = Transcription::kPaper;  ///< the one it was solved in (kPaper or kCondensed)
};

/// A chain of segments, each starting at the previous one's end state
/// (Constraint 16). Planning stops at the first segment that fails.
struct Plan {
  bool success = false;
  std::vector<PlannedSegment> segments;
  double total_solve_time_s = 0;  ///< sum over segments and attempts
  std::string message;
};

/// A solved segment kept to warm-start the same segment of a neighbouring
/// problem (a patty a few centimetres away): its trajectory and Ipopt's
/// multipliers there.
struct SegmentSeed {
  std::string name;
  NodeTrajectory trajectory;
  Multipliers multipliers;
};
/// The seeds of a plan's segments, in its order (SeedsOf).
using PlanSeeds = std::vector<SegmentSeed>;
/// The seeds of every solved segment of `plan`, up to its first failure.
PlanSeeds SeedsOf(const Plan& plan);

/// Checks that a burger at p_b (m, world; bottom centre) can be planned for:
/// finite, on the grill region of `world`. Returns false with a message
/// naming the value and the bound.
bool ValidateBurgerLocation(const PlannerWorld& world, const Eigen::Vector3d& p_b, std::string* error);

/// Builds one sub-behaviour's problem from the state it starts in, its guess
/// made when `timing` says (SolveChain asks for kOnDemand where it has a
/// seed).
using SegmentBuilder = std::function<SegmentProblem(const SegmentStart&, GuessTiming timing)>;

/// The first three sub-behaviours of every behaviour that takes a burger off
/// the grill: go_to, scoop, pickup for the burger at p_b (m, world; bottom
/// centre). The builders refer to `world`, `options`, `burger` and `p_b`,
/// which must outlive them.
std::vector<SegmentBuilder> PickupBuilders(const PlannerWorld& world, const PlannerOptions& options,
                                           const BurgerParams& burger, const Eigen::Vector3d& p_b);

/// Solves `builders` in order (SolveProblem), the first from `*start`, each
/// next one from the previous one's end (Constraint 16), appending every
/// segment tried to plan->segments and its time to total_solve_time_s. Stops
/// at the first failure: false, with plan->message naming the segment. On
/// return `*start` is the last solved segment's end state. With `seeds`,
/// segment k whose name is seed k's starts warm from it (SolveProblem).
bool SolveChain(const PlannerWorld& world, const PlannerOptions& options, const std::vector<SegmentBuilder>& builders,
                SegmentStart* start, Plan* plan, const PlanSeeds* seeds = nullptr);

/// Pickup and flip: go_to, scoop, pickup, flip, turn_back; warm from `seeds`
/// when given (a neighbouring plan's, SeedsOf).
Plan PlanPickupAndFlip(const PlannerWorld& world, const PlannerOptions& options,
                       const BurgerParams& burger, const Eigen::Vector3d& p_b,
                       const SegmentStart& start, const PlanSeeds* seeds = nullptr);

/// Translate from `start` to `goal`.
Plan PlanTranslate(const PlannerWorld& world, const PlannerOptions& options,
                   const SegmentStart& start, const SitePoseTarget& goal);

/// The state at a trajectory's last node: where the next segment starts
/// (Constraint 16).
SegmentStart EndOf(const NodeTrajectory& traj);

/// Solves one built problem, retrying from other guesses (longer durations)
/// when Ipopt fails. With a `seed` of the problem's sizes the first attempt
/// starts warm from it; if that fails, the problem's own guess follows cold,
/// so that a seed can cost time but never a plan.
PlannedSegment SolveProblem(const PlannerWorld& world, const PlannerOptions& options,
                            SegmentProblem problem, const SegmentSeed* seed = nullptr);

}  // namespace spatula::planner
