#include "planner/behaviors/behavior_common.h"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "planner/constraints.h"

namespace spatula::planner {

bool EnsureGuess(SegmentProblem* problem) {
  if (!problem->ok || problem->has_guess) return problem->ok;
  if (!problem->make_guess) {
    problem->ok = false;
    problem->message = problem->spec.name + ": no initial guess was given";
    return false;
  }
  problem->ok = problem->make_guess(problem);
  problem->has_guess = problem->ok;
  return problem->ok;
}

}  // namespace spatula::planner

namespace spatula::planner::internal {

SegmentSpec BaseSpec(const PlannerWorld& world, const PlannerOptions& options, std::string name,
                     const SegmentStart& start, double t_min_s, double t_max_s) {
  SegmentSpec spec;
  spec.name = std::move(name);
  spec.num_nodes = options.num_nodes;
  spec.q_start = start.q;
  spec.qd_start = start.qd;
  spec.t_min_s = t_min_s;
  spec.t_max_s = t_max_s;
  spec.epsilon = options.epsilon;
  const bool natural = options.cost == CostModel::kNatural;
  spec.time_weight = natural ? options.time_weight : 0.0;
  spec.velocity_weight = natural ? options.velocity_weight : 0.0;
  spec.q_lower = world.robot.q_min();
  spec.q_upper = world.robot.q_max();
  spec.qd_limit = world.qd_limit_rad_s;
  spec.qdd_limit = world.qdd_limit_rad_s2;
  spec.u_limit = world.u_limit_nm;
  // Node 0 is the given start state: configuration-only rows there would be
  // constants, so Constraint 1 starts at node 1 (the speed row at node 0 too).
  const std::vector<int> all = NodeRange(1, options.num_nodes - 1);
  spec.constraints.push_back(SitePositionBox("spatula workspace (Constraint 1)", all,
                                             world.site_lower_m, world.site_upper_m));
  spec.constraints.push_back(
      SiteSpeedAndAcceleration(all, world.site_speed_limit_m_s, world.site_accel_limit_m_s2));
  return spec;
}

void AddSiteCorridor(const PlannerWorld& world, const std::string& name, const JointVec<double>& q_start,
                     const Eigen::Vector3d& p_goal_W, double grow_m, double grow_up_m, SegmentSpec* spec) {
  Vec3<double> p_start;
  Mat3<double> R_start;
  world.robot.SitePose<double>(q_start, &p_start, &R_start);
  const Eigen::Vector3d lo = p_start.cwiseMin(p_goal_W) - Eigen::Vector3d::Constant(grow_m);
  const Eigen::Vector3d hi = p_start.cwiseMax(p_goal_W) + Eigen::Vector3d(grow_m, grow_m, grow_up_m);
  spec->constraints.push_back(SitePositionBox(name, NodeRange(1, spec->num_nodes - 2), lo, hi));
}

double DurationFor(const PlannerWorld& world, const SegmentSpec& spec, const JointVec<double>& q_goal) {
  return GuessDuration(spec.q_start, q_goal, world.qd_limit_rad_s, 0.3, spec.t_min_s, spec.t_max_s);
}

double SlowestDurationOrAuto(const SegmentSpec& spec) { return spec.time_weight == 0 ? spec.t_max_s : -1; }

void SetGuess(SegmentProblem* problem, GuessTiming timing, std::function<bool(SegmentProblem*)> make_guess) {
  problem->make_guess = std::move(make_guess);
  problem->has_guess = false;
  problem->ok = true;
  if (timing == GuessTiming::kNow) EnsureGuess(problem);
}

bool GuessTowardPose(const PlannerWorld& world, const SitePoseTarget& goal,
                     const JointVec<double>& seed, const SegmentStart& start, double T,
                     SegmentProblem* problem) {
  const IkResult ik = SolveInverseKinematics(world.robot, goal, seed);
  if (!ik.success) {
    problem->ok = false;
    problem->message = problem->spec.name + ": end pose " + ik.message;
    return false;
  }
  problem->q_goal = ik.q;
  if (T <= 0) T = DurationFor(world, problem->spec, ik.q);
  problem->guess = TrajectoryFromControlPoints(world.robot, problem->spec.num_nodes,
                                               BlendControlPoints(start.q, start.qd, ik.q, T), T);
  problem->ok = true;
  return true;
}

void AddEndPose(const SitePoseTarget& goal, const std::string& constraint, SegmentSpec* spec) {
  const int last = spec->num_nodes - 1;
  spec->constraints.push_back(
      SitePositionBox("end position (" + constraint + ")", {last}, goal.p_WS, goal.p_WS));
  spec->constraints.push_back(SiteOrientationEquals("end orientation (" + constraint + ")", {last}, goal.R_WS));
}

Eigen::Matrix3d PitchRotation(double o_y) {
  return Eigen::AngleAxisd(o_y, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Matrix3d YawPitchRotation(double yaw_rad, double o_y) {
  if (yaw_rad == 0) return PitchRotation(o_y);
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * PitchRotation(o_y);
}

Eigen::Vector2d ApproachDirection(double yaw_rad) { return Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad)); }

}  // namespace spatula::planner::internal
