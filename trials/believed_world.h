#pragma once

#include <limits>
#include <optional>
#include <string>

#include <mujoco/mujoco.h>

#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/perturbation.h"
#include "sim/tracker.h"
#include "trials/belief.h"

namespace spatula::trials {

/// The world as the robot believes it to be: the nominal kitchen (as
/// designed) changed by the belief alone, and everything the robot derives
/// from it. It is the only world the planner, the landing aim's forward
/// model, the controller's feed-forward and the detector's camera are given;
/// the simulated truth is built apart from it and never shown to them.
struct BelievedWorld {
  sim::ModelPtr model;        ///< the believed model (one patty, the nominal's)
  sim::KitchenLayout layout;  ///< resolved from `model`
  Belief belief;              ///< every value resolved, none NaN
  planner::PlannerWorld planner_world;  ///< the planner's view of `model` (trials/planner_world.h)
  planner::BurgerParams burger;         ///< the believed burger's size and mass
  /// The forward model's controller: the trial's, sensing exactly (no
  /// noise) behind the servo latency the robot is told, which it
  /// compensates (belief.control_delay_steps): the robot's model of itself,
  /// not the servo it runs, so that the aim predicts what its controller does.
  sim::TrackerOptions forward_tracker;
};

/// The controller a trial runs in the cell: `tracker` (its sensing the
/// servo's truth: noise, resolution, true delay) compensating the latency
/// the robot is told, belief.control_delay_steps (unset: 0), and no other.
sim::TrackerOptions CellController(const sim::TrackerOptions& tracker, const Belief& belief);

/// The believed world of a trial: a copy of `nominal` (not modified; a
/// kitchen with one patty, before anything of the truth is applied) changed
/// by `belief` (trials/belief.h MakeBelievedModel). A NaN grill height in
/// `belief` is `told_grill_height_m` (the z of the location the robot is
/// told; NaN: the model's). `tracker` is the trial's controller, of which
/// the forward model keeps all but the sensing. `model_path` names the file
/// in messages. Nothing with `*error` on failure.
std::optional<BelievedWorld> MakeBelievedWorld(const mjModel* nominal, const std::string& model_path,
                                               const Belief& belief, double told_grill_height_m,
                                               const sim::TrackerOptions& tracker, std::string* error);

/// The two worlds of a trial on the model at `model_path`: the believed one
/// (MakeBelievedWorld of the nominal model, its grill height NaN:
/// `told_grill_height_m`) into `*believed`, and the truth (the nominal
/// model changed by `perturbation`) into `*truth` and `*truth_layout`.
/// False with a message.
bool LoadTrialWorlds(const std::string& model_path, const sim::WorldPerturbation& perturbation, const Belief& belief,
                     double told_grill_height_m, const sim::TrackerOptions& tracker, sim::ModelPtr* truth,
                     sim::KitchenLayout* truth_layout, std::optional<BelievedWorld>* believed, std::string* error);

}  // namespace spatula::trials
