#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "planner/world.h"
#include "sim/kitchen.h"

namespace spatula::trials {

/// The planner's view of a kitchen world: robot model from the mjModel, limits
/// (speeds from the custom numeric, torques from the motors' ctrlrange), the
/// home keyframe, grill height and blade size; where a burger may lie (the
/// grill geom's top face shrunk by the burger's radius and the model's
/// grill_edge_margin, within its grill_reach_x and grill_reach_y) and
/// Constraint 1's box (its workspace_lower and workspace_upper). False with
/// `*error` on failure.
bool MakePlannerWorld(const mjModel* model, const sim::KitchenLayout& layout, planner::PlannerWorld* world,
                      std::string* error);

/// The burger's size and mass from the model's custom numerics (defaults if absent).
planner::BurgerParams BurgerParamsFromModel(const mjModel* model);

}  // namespace spatula::trials
