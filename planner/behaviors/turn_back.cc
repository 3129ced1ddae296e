// Turn back (Section II-D2, Constraint 15): rotate the blade back and return
// to the home configuration, at rest.
#include <algorithm>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeTurnBackProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.3, kMaxDurationS = 1.5;
  problem.spec = internal::BaseSpec(world, options, kTurnBack, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  spec.end_at_rest = true;
  spec.fix_end_q = true;  // q_N = q_home, which has o = 0
  spec.q_end = world.q_home;
  // 1 cm above the grill; or, from a start lower than that (the transfer's
  // blade withdrawn along the tray, which is below the grill), not below the
  // start's lowest corner.
  Vec3<double> p_start;
  Mat3<double> R_start;
  world.robot.SitePose<double>(start.q, &p_start, &R_start);
  double lowest_m = p_start.z();
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      lowest_m = std::min(lowest_m, p_start.z() + R_start(2, 0) * sx * world.blade_length_m +
                                        R_start(2, 1) * sy * world.blade_width_m);
    }
  }
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, spec.num_nodes - 1),
                                               std::min(world.grill_height_m + 0.01, lowest_m),
                                               world.blade_length_m, world.blade_width_m));
  // Straight home, not round by the robot's base: the blade centre stays in
  // the box its start and home span, grown by kCorridorM (the wrist unrolls
  // the blade on the way, which moves its centre off the joint-6 axis).
  constexpr double kCorridorM = 0.05, kCorridorUpM = 0.10;
  Vec3<double> p_home;
  Mat3<double> R_home;
  world.robot.SitePose<double>(world.q_home, &p_home, &R_home);
  internal::AddSiteCorridor(world, "turn_back corridor (Constraint 1)", start.q, p_home, kCorridorM, kCorridorUpM,
                            &spec);
  internal::SetGuess(&problem, timing, [&world, start](SegmentProblem* p) {
    p->q_goal = world.q_home;
    const double T = internal::DurationFor(world, p->spec, world.q_home);
    p->guess = TrajectoryFromControlPoints(world.robot, p->spec.num_nodes,
                                           BlendControlPoints(start.q, start.qd, world.q_home, T), T);
    return true;
  });
  return problem;
}

}  // namespace spatula::planner
