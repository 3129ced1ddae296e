#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planner/plan_library.h"
#include "planner/world.h"
#include "trials/believed_world.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// The planner a trial is to use: a kind registered by name, and the
/// settings it is made with.
struct PlannerChoice {
  /// A registered kind (RegisteredTrialPlanners): "collocation", the
  /// paper's planner (trials/collocation_planner.h), and "task_space", the
  /// task-space baseline (trials/task_space_planner.h), are always there.
  std::string kind = "collocation";
  /// The scenario's planner settings, as the trial resolved them (its mu
  /// from the believed blade friction).
  planner::PlannerOptions options;
  /// Solved plans to warm-start from (planner/plan_library.h); null: cold.
  std::shared_ptr<const planner::PlanLibrary> plan_library;
};

/// Makes a planner of one kind for `world` (the believed world, the only
/// one a planner is shown) with `choice`'s settings; null with a message in
/// `*error` when it cannot.
using TrialPlannerConstructor = std::function<std::unique_ptr<TrialPlanner>(
    const PlannerChoice& choice, const BelievedWorld& world, std::string* error)>;

/// Adds (or replaces) the planner kind `kind`; every trial kind and the
/// service can then be run with it. True when `kind` was new.
bool RegisterTrialPlanner(const std::string& kind, TrialPlannerConstructor make);

/// The registered kinds, sorted.
std::vector<std::string> RegisteredTrialPlanners();

/// The planner `choice` names, made for `world`: null with a message naming
/// the kind and the registered ones when it is not registered, or the
/// constructor's message when it fails.
std::unique_ptr<TrialPlanner> MakeTrialPlanner(const PlannerChoice& choice, const BelievedWorld& world,
                                               std::string* error);

}  // namespace spatula::trials
