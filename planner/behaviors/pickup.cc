// Pickup (Section II-D2, Constraint 13): lift the burger 5 cm and 2 cm
// forward, blade pitched back by 0.05 rad, keeping it inside the cone.
#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakePickupProblem(const PlannerWorld& world, const PlannerOptions& options,
                                 const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                 const SegmentStart& start, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.2, kMaxDurationS = 0.8;
  problem.spec = internal::BaseSpec(world, options, kPickup, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  const BurgerTargets targets = ComputeBurgerTargets(world, options, burger, p_b);
  const SitePoseTarget& goal = targets.lifted;
  spec.end_at_rest = true;  // the flip starts from a held burger
  internal::AddEndPose(goal, "Constraint 13", &spec);
  spec.constraints.push_back(
      FrictionCone(NodeRange(0, last), options.mu, options.cone, world.robot.gravity_W()));
  // Carry the burger up and forward, not back: left free, the torque-optimal
  // pickup pulls the blade 17 cm back toward the robot (gravity torques are
  // lower with the arm tucked in). Keep the blade within a box over p_b.
  constexpr double kCarryBoxM = 0.04;
  spec.constraints.push_back(SitePositionBox(
      "pickup stays over the burger (Constraint 1)", NodeRange(1, last - 1),
      Eigen::Vector3d(p_b.x() - kCarryBoxM, p_b.y() - kCarryBoxM, -1e3),
      Eigen::Vector3d(p_b.x() + kCarryBoxM, p_b.y() + kCarryBoxM, 1e3)));
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, last),
                                               targets.grill_height_m, world.blade_length_m,
                                               world.blade_width_m));
  internal::SetGuess(&problem, timing, [&world, goal, start](SegmentProblem* p) {
    return internal::GuessTowardPose(world, goal, start.q, start, -1, p);
  });
  return problem;
}

}  // namespace spatula::planner
