#include "trials/aimed_flip.h"

namespace spatula::trials {

AimedFlip PlanAimedFlip(TrialPlanner* planner, const BelievedWorld& world, const FlipRequest& request,
                        const FlipRequest& aim, const LandingAimOptions& options) {
  AimedFlip out;
  out.motion = planner->PlanPickupAndFlip(request);
  out.plan_solve_time_s = out.motion.solve_time_s();
  out.landing_aim = AimLandingWithForwardModel(world.model.get(), world.layout, planner, aim,
                                               world.belief.burger_thickness_m, world.forward_tracker, options,
                                               &out.motion);
  return out;
}

}  // namespace spatula::trials
