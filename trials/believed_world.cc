#include "trials/believed_world.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "trials/planner_world.h"

namespace spatula::trials {

std::optional<BelievedWorld> MakeBelievedWorld(const mjModel* nominal, const std::string& model_path,
                                               const Belief& belief, double told_grill_height_m,
                                               const sim::TrackerOptions& tracker, std::string* error) {
  BelievedWorld out;
  out.model.reset(mj_copyModel(nullptr, nominal));
  Belief told = belief;
  if (std::isnan(told.grill_height_m)) told.grill_height_m = told_grill_height_m;
  if (!MakeBelievedModel(out.model.get(), model_path, told, &out.layout, &out.belief, error)) return std::nullopt;
  if (!MakePlannerWorld(out.model.get(), out.layout, &out.planner_world, error)) return std::nullopt;
  out.burger = BurgerParamsFromModel(out.model.get());
  out.forward_tracker = tracker;
  out.forward_tracker.sensing = sim::JointSensing{};
  out.forward_tracker.sensing.control_delay_steps = out.belief.control_delay_steps;
  out.forward_tracker.compensated_delay_steps = out.belief.control_delay_steps;
  return out;
}

sim::TrackerOptions CellController(const sim::TrackerOptions& tracker, const Belief& belief) {
  sim::TrackerOptions out = tracker;
  out.compensated_delay_steps = std::max(0, belief.control_delay_steps);
  return out;
}

bool LoadTrialWorlds(const std::string& model_path, const sim::WorldPerturbation& perturbation, const Belief& belief,
                     double told_grill_height_m, const sim::TrackerOptions& tracker, sim::ModelPtr* truth,
                     sim::KitchenLayout* truth_layout, std::optional<BelievedWorld>* believed, std::string* error) {
  *truth = sim::LoadModelFromFile(model_path, error);
  if (!*truth) return false;
  if (!sim::ResolveKitchenLayout(truth->get(), model_path, truth_layout, error)) return false;
  // The believed world is copied from the nominal model before anything of
  // the trial's truth is applied.
  *believed = MakeBelievedWorld(truth->get(), model_path, belief, told_grill_height_m, tracker, error);
  if (!*believed) return false;
  // The truth the simulator runs, before anything is planned or simulated.
  if (!sim::ApplyWorldPerturbation(truth->get(), *truth_layout, perturbation, error)) return false;
  return sim::ResolveKitchenLayout(truth->get(), model_path, truth_layout, error);
}

}  // namespace spatula::trials
