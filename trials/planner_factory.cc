#include "trials/planner_factory.h"

#include <map>
#include <mutex>
#include <optional>
#include <utility>

#include "sim/kitchen.h"
#include "trials/collocation_planner.h"
#include "trials/task_space_planner.h"

namespace spatula::trials {
namespace {

// The paper's planner in the believed world, warm-started from the library.
std::unique_ptr<TrialPlanner> MakeCollocationPlanner(const PlannerChoice& choice, const BelievedWorld& world,
                                                     std::string* error) {
  if (!choice.options.IsValid(error)) return nullptr;
  auto planner = std::make_unique<CollocationPlanner>(world.planner_world, choice.options, world.burger);
  planner->set_plan_library(choice.plan_library);
  return planner;
}

// The task-space baseline (taskspace/) in the believed world, its arm's
// links checked against the believed model's grill.
std::unique_ptr<TrialPlanner> MakeTaskSpacePlanner(const PlannerChoice& choice, const BelievedWorld& world,
                                                   std::string* error) {
  if (!choice.options.IsValid(error)) return nullptr;
  std::optional<taskspace::ArmClearance> clearance = taskspace::ArmClearance::FromMjModel(
      world.model.get(), world.planner_world.robot, sim::kGrillGeomName, taskspace::ArmClearanceOptions{}, error);
  if (!clearance) return nullptr;
  auto planner = std::make_unique<TaskSpacePlanner>(world.planner_world, choice.options, world.burger);
  planner->set_arm_clearance(std::move(*clearance));
  return planner;
}

// The registry: trials may run on several threads, so every access locks.
// The built-in planners are listed here, not registered from their own files
// by static initialisers, which a static library's link may drop.
struct Registry {
  std::mutex mutex;
  std::map<std::string, TrialPlannerConstructor> makers = {{"collocation", MakeCollocationPlanner},
                                                           {"task_space", MakeTaskSpacePlanner}};
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

bool RegisterTrialPlanner(const std::string& kind, TrialPlannerConstructor make) {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const bool added = r.makers.find(kind) == r.makers.end();
  r.makers[kind] = std::move(make);
  return added;
}

std::vector<std::string> RegisteredTrialPlanners() {
  Registry& r = TheRegistry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> kinds;
  for (const auto& [kind, make] : r.makers) kinds.push_back(kind);
  return kinds;
}

std::unique_ptr<TrialPlanner> MakeTrialPlanner(const PlannerChoice& choice, const BelievedWorld& world,
                                               std::string* error) {
  TrialPlannerConstructor make;
  {
    Registry& r = TheRegistry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.makers.find(choice.kind);
    if (it != r.makers.end()) make = it->second;
  }
  if (!make) {
    std::string known;
    for (const std::string& k : RegisteredTrialPlanners()) known += (known.empty() ? "" : ", ") + k;
    if (error != nullptr) *error = "planner kind \"" + choice.kind + "\" is not registered (registered: " + known + ")";
    return nullptr;
  }
  std::string why;
  std::unique_ptr<TrialPlanner> planner = make(choice, world, &why);
  if (!planner && error != nullptr) *error = why.empty() ? "the " + choice.kind + " planner could not be made" : why;
  return planner;
}

}  // namespace spatula::trials
