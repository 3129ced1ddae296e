// Turn back (Section II-D2, Constraint 15): rotate the blade back and return
// to the home configuration, at rest.
#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeTurnBackProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.3, kMaxDurationS = 1.5;
  problem.spec = internal::BaseSpec(world, options, kTurnBack, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  spec.end_at_rest = true;
  spec.fix_end_q = true;  // q_N = q_home, which has o = 0
  spec.q_end = world.q_home;
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, spec.num_nodes - 1),
                                               world.grill_height_m + 0.01, world.blade_length_m,
                                               world.blade_width_m));
  problem.q_goal = world.q_home;
  const double T = internal::DurationFor(world, spec, world.q_home);
  problem.guess = TrajectoryFromControlPoints(world.robot, spec.num_nodes,
                                              BlendControlPoints(start.q, start.qd, world.q_home, T), T);
  problem.ok = true;
  return problem;
}

}  // namespace spatula::planner
