// Translate burger (Section II-D1, Constraint 9): carry the burger on the
// blade to a pose, starting and ending at rest, without slipping.
#include <cmath>
#include <limits>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeTranslateProblem(const PlannerWorld& world, const PlannerOptions& options,
                                    const SegmentStart& start, const SitePoseTarget& goal, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.3, kMaxDurationS = 3.0;
  problem.spec = internal::BaseSpec(world, options, kTranslate, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "Constraint 9", &spec);
  // Keep the blade within 15 degrees of flat. The cone alone allows a tilted
  // blade as long as the acceleration makes up for it, and the torque-optimal
  // carry uses that: it tucks the arm in, tilting the blade 30 degrees, and
  // rides the cone's edge for seconds. A MuJoCo contact at the edge of its
  // cone creeps (soft friction), 15-25 mm per leg in the Fig. 6 scenario.
  // tan(15 deg) = 0.27 leaves the cone room to spare at mu >= 0.3.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  spec.constraints.push_back(BladeAxisBox("blade near flat (Constraint 9)", NodeRange(1, last - 1), 2,
                                          Eigen::Vector3d(-kInf, -kInf, std::cos(15.0 * M_PI / 180.0)),
                                          Eigen::Vector3d(kInf, kInf, kInf)));
  // Carry along the way, not around it (Constraint 1): left free, the
  // torque-optimal carry between two grill points swings the blade back to
  // the robot's base (x ~ 0.15 m, where gravity's lever arm is short) and out
  // again, using all of T_max. The blade centre stays in the box spanned by
  // the start and the goal, grown by kCorridorM (and a little more upward).
  constexpr double kCorridorM = 0.05;
  internal::AddSiteCorridor(world, "carry corridor (Constraint 1)", start.q, goal.p_WS, kCorridorM, 2 * kCorridorM,
                            &spec);
  if (options.translate_cone) {
    spec.constraints.push_back(
        FrictionCone(NodeRange(0, last), options.mu, options.cone, world.robot.gravity_W()));
  }
  internal::SetGuess(&problem, timing, [&world, goal, start](SegmentProblem* p) {
    return internal::GuessTowardPose(world, goal, start.q, start, internal::SlowestDurationOrAuto(p->spec), p);
  });
  return problem;
}

}  // namespace spatula::planner
