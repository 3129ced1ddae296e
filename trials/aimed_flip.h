#pragma once

#include "trials/believed_world.h"
#include "trials/landing_aim.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// A pickup-and-flip planned and its landing aimed: what a flip trial and a
/// service's flip task both run before they track.
struct AimedFlip {
  PlannedMotion motion;          ///< after the landing aim
  double plan_solve_time_s = 0;  ///< of the first plan, s; replans are in landing_aim.solve_time_s
  LandingAimReport landing_aim;
};

/// Plans `request` through `planner`, then closes the landing's aim with
/// the forward model in `world` (AimLandingWithForwardModel, its controller
/// world.forward_tracker) for the burger laid at `aim.p_b_W` and aimed at
/// `aim.aim_offset_W` (for a flip trial, `request` itself; a service lays it
/// where the camera saw it, not under the blade's shifted centre). A failed
/// plan is returned as it failed, unaimed.
AimedFlip PlanAimedFlip(TrialPlanner* planner, const BelievedWorld& world, const FlipRequest& request,
                        const FlipRequest& aim, const LandingAimOptions& options);

}  // namespace spatula::trials
