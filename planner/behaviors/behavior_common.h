#pragma once

// Pieces every behaviour builder uses (internal to planner/behaviors/).

#include <functional>
#include <string>

#include "planner/behaviors.h"
#include "planner/initial_guess.h"

namespace spatula::planner::internal {

/// The spec every segment shares: start state, limits, time bounds, the
/// workspace box and speed/acceleration bounds of Constraint 1.
SegmentSpec BaseSpec(const PlannerWorld& world, const PlannerOptions& options, std::string name,
                     const SegmentStart& start, double t_min_s, double t_max_s);

/// Solves IK for `goal` seeded at `seed`, then builds the blend guess from
/// `start` to it. Fills problem->q_goal and guess, or ok = false.
bool GuessTowardPose(const PlannerWorld& world, const SitePoseTarget& goal,
                     const JointVec<double>& seed, const SegmentStart& start, double T,
                     SegmentProblem* problem);

/// Sets problem->make_guess and ok = true (the spec is built), then makes
/// the guess at once if `timing` is kNow. `make_guess` may refer to the
/// world, which must outlive it.
void SetGuess(SegmentProblem* problem, GuessTiming timing, std::function<bool(SegmentProblem*)> make_guess);

/// The guess's duration for go_to and translate: T_max when the cost weighs
/// torque alone (a slower motion is then always cheaper, and every segment's
/// optimum sits at T_max: starting there cut their median iterations from 27
/// and 30 to 22 and 21 over the bench), else -1, which lets GuessTowardPose
/// pick DurationFor. The other segments keep DurationFor. From T_max the turn
/// back took more iterations (16 to 21); the pickup took far fewer (30 to 16)
/// but its optima flipped worse under scenarios/stress.yaml (over two seeds, 6
/// flips lost and 1 won of 100 paired trials); and a flip guessed at T_max
/// let one Table I burger in 100 leave the blade too early.
double SlowestDurationOrAuto(const SegmentSpec& spec);

/// Duration guess inside the spec's bounds for a move to q_goal.
double DurationFor(const PlannerWorld& world, const SegmentSpec& spec, const JointVec<double>& q_goal);

/// p(q_N) = goal.p_WS and R(q_N) = goal.R_WS, labelled with the paper's
/// constraint (e.g. "Constraint 10") for reports.
void AddEndPose(const SitePoseTarget& goal, const std::string& constraint, SegmentSpec* spec);

/// A corridor for the blade centre (Constraint 1, narrowed): nodes 1 to
/// N - 1 stay in the box spanned by the site at `q_start` and `p_goal_W`,
/// grown by `grow_m` on every side and by `grow_up_m` upward. Without it the
/// torque-optimal move swings the blade back toward the robot's base (where
/// gravity's lever arm is short) and out again.
void AddSiteCorridor(const PlannerWorld& world, const std::string& name, const JointVec<double>& q_start,
                     const Eigen::Vector3d& p_goal_W, double grow_m, double grow_up_m, SegmentSpec* spec);

/// Rotation about world y (the paper's pitch o_y).
Eigen::Matrix3d PitchRotation(double o_y);
/// The blade yawed by `yaw_rad` about world z, then pitched by o_y about its
/// own y axis: Rz(yaw) Ry(o_y). At yaw 0 it is PitchRotation(o_y), exactly.
Eigen::Matrix3d YawPitchRotation(double yaw_rad, double o_y);
/// The scoop's approach direction in the grill plane (world x, y) for
/// PlannerOptions::approach_yaw_rad: (cos, sin); exactly (1, 0) at 0.
Eigen::Vector2d ApproachDirection(double yaw_rad);

}  // namespace spatula::planner::internal
