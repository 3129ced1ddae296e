// Withdraw (the transfer's last move under the patty): a free move of the
// blade, with no burger on it and so no cone, to a site pose, ending at rest,
// its corners kept above a floor (the tray it slides out along).
#include <cmath>
#include <limits>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeWithdrawProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start, const SitePoseTarget& goal, double floor_height_m,
                                   GuessTiming timing) {
  SegmentProblem problem;
  // Short bounds: the blade is pulled from under the patty fast enough that
  // it slips on the blade (its acceleration well above mu g), so that the
  // surface under the patty, not the blade, decides where it stays. With an
  // upper bound of 1 s the cost chose 0.29 s, and the blade's 0.4 dragged the
  // patty 85 mm back across the tray (0.8); at 0.15 s, 14-16 mm.
  constexpr double kMinDurationS = 0.08, kMaxDurationS = 0.15;
  problem.spec = internal::BaseSpec(world, options, kWithdraw, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "withdraw", &spec);
  // The blade slides along the floor (pressed into it at the start, as the
  // scoop presses into the grill): its corners may not dig deeper.
  spec.constraints.push_back(BladeCornersAbove("blade above the floor", NodeRange(1, last), floor_height_m,
                                               world.blade_length_m, world.blade_width_m));
  // Flat on the way, within 5 degrees: a blade that tips while still under the
  // patty lifts or shoves it.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  spec.constraints.push_back(BladeAxisBox("blade flat (withdraw)", NodeRange(1, last - 1), 2,
                                          Eigen::Vector3d(-kInf, -kInf, std::cos(5.0 * M_PI / 180.0)),
                                          Eigen::Vector3d(kInf, kInf, kInf)));
  // Straight out, not lifting: the blade centre stays within 5 mm of the
  // vertical plane through its start and goal, and in the box they span,
  // grown by 1 cm (5 mm upward). A blade that swerves sideways under the
  // patty turns it; one that rises carries it along.
  Vec3<double> p_start;
  Mat3<double> R_start;
  world.robot.SitePose<double>(start.q, &p_start, &R_start);
  constexpr double kOffLineM = 0.005;
  if ((goal.p_WS - p_start).head<2>().norm() > 10 * kOffLineM) {
    spec.constraints.push_back(SiteNearVerticalPlane("withdraw along a line", NodeRange(1, last - 1), p_start,
                                                     goal.p_WS, kOffLineM));
  }
  constexpr double kCorridorM = 0.01, kCorridorUpM = 0.005;
  internal::AddSiteCorridor(world, "withdraw corridor (Constraint 1)", start.q, goal.p_WS, kCorridorM, kCorridorUpM,
                            &spec);
  internal::SetGuess(&problem, timing, [&world, goal, start](SegmentProblem* p) {
    return internal::GuessTowardPose(world, goal, start.q, start, internal::SlowestDurationOrAuto(p->spec), p);
  });
  return problem;
}

}  // namespace spatula::planner
