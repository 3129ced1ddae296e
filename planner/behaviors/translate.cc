// Translate burger (Section II-D1, Constraint 9): carry the burger on the
// blade to a pose, starting and ending at rest, without slipping.
#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeTranslateProblem(const PlannerWorld& world, const PlannerOptions& options,
                                    const SegmentStart& start, const SitePoseTarget& goal) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.3, kMaxDurationS = 3.0;
  problem.spec = internal::BaseSpec(world, options, kTranslate, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "Constraint 9", &spec);
  if (options.translate_cone) {
    spec.constraints.push_back(
        FrictionCone(NodeRange(0, last), options.mu, options.cone, world.robot.gravity_W()));
  }
  internal::GuessTowardPose(world, goal, start.q, start, -1, &problem);
  return problem;
}

}  // namespace spatula::planner
