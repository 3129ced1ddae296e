// Flip (Section II-D2, Constraint 14): roll the blade by almost pi so that
// the burger leaves it and lands on its other side; the cone holds for the
// first 60 % of the nodes; the blade ends pointing down, clear of the grill.
#include <cmath>
#include <limits>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeFlipProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.25, kMaxDurationS = 1.0;
  problem.spec = internal::BaseSpec(world, options, kFlip, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  const double h_g = p_b.z();
  spec.end_at_rest = true;
  const int contact_last =
      static_cast<int>(std::floor(options.flip_contact_fraction * (spec.num_nodes - 1) + 1e-9));
  // The cone holds where the burger rides, not at the blade centre: a few
  // centimetres out, the roll's centripetal and angular accelerations add
  // metres per second squared.
  const Eigen::Vector3d p_SB =
      options.flip_burger_on_blade_S +
      Eigen::Vector3d(0, 0, 0.5 * world.blade_thickness_m + 0.5 * burger.thickness_m);
  const Eigen::Vector3d& g_W = world.robot.gravity_W();
  spec.constraints.push_back(FrictionConeAt(NodeRange(0, contact_last), options.mu, options.cone, g_W, p_SB));
  // Eq. (26), rows 2-4. The paper's bounds of -1 and 1 on unit-vector
  // components are vacuous; they are left out (infinite) rather than imposed.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  spec.constraints.push_back(BladeAxisBox("end blade normal (Constraint 14)", {last}, 2,
                                          Eigen::Vector3d(-0.5, -0.5, -kInf), Eigen::Vector3d(0.0, 0.5, -0.8)));
  spec.constraints.push_back(BladeAxisBox("blade direction (Constraint 14)", NodeRange(1, last), 0,
                                          Eigen::Vector3d(0.6, -kInf, -kInf), Eigen::Vector3d(kInf, kInf, kInf)));
  spec.constraints.push_back(SitePositionBox("end height (Constraint 14)", {last},
                                             Eigen::Vector3d(-1e3, -1e3, h_g + 0.1),
                                             Eigen::Vector3d(1e3, 1e3, h_g + 0.4)));
  // Flip over the burger's spot, not behind it: left free, the torque-optimal
  // flip swings the blade back toward the robot (to x ~ 0.2 m), throwing the
  // burger off the grill. The blade centre stays within a box over p_b.
  constexpr double kFlipBoxM = 0.10;
  spec.constraints.push_back(SitePositionBox(
      "flip stays over the burger (Constraint 1)", NodeRange(1, last),
      Eigen::Vector3d(p_b.x() - kFlipBoxM, p_b.y() - kFlipBoxM, -1e3),
      Eigen::Vector3d(p_b.x() + kFlipBoxM, p_b.y() + kFlipBoxM, 1e3)));
  if (std::isfinite(options.flip_max_height_m)) {
    spec.constraints.push_back(SitePositionBox("flip height cap", NodeRange(1, last),
                                               Eigen::Vector3d(-1e3, -1e3, -1e3),
                                               Eigen::Vector3d(1e3, 1e3, h_g + options.flip_max_height_m)));
  }
  // Landing aim (PlannerOptions): a clean release at the last cone node and
  // the ballistic landing from there, upside down and flat, at the target.
  // Before it the torque-optimal flip, only kept over p_b, threw the burger
  // sideways off the roll at 0.5 m/s from 0.5 m above the grill: it came down
  // on its rim 20 cm away, bounced and tumbled, and settled 6-19 cm from p_b.
  // Landing flat it does not bounce: it stops within 2 cm of its touchdown.
  if (options.flip_aim_margin_m > 0) {
    const Eigen::Vector2d aim = p_b.head<2>() + options.flip_aim_offset_W;
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(options.flip_aim_margin_m);
    constexpr double kNoBound = 1e20;
    spec.constraints.push_back(BladeNormalPush("release: the blade barely presses the burger", {contact_last},
                                               p_SB, g_W, -kNoBound, options.flip_release_push_m_s2));
    if (contact_last < last) {
      spec.constraints.push_back(BladeNormalPush("after the release the blade falls away from the burger",
                                                 NodeRange(contact_last + 1, last), p_SB, g_W, -kNoBound,
                                                 -options.flip_fall_away_m_s2));
    }
    spec.constraints.push_back(BurgerLanding("landing aim: upside down, flat, at p_b", {contact_last}, p_SB,
                                             h_g + 0.5 * burger.thickness_m, g_W, aim - margin, aim + margin,
                                             options.flip_landing_top_face_z));
  }
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, last),
                                               h_g + 0.01, world.blade_length_m, world.blade_width_m));
  // Guess: roll joint 6 (about an axis along the blade) by the flip roll, then
  // IK to a pose that meets the end bounds: pitched slightly tip down so that
  // the normal's x component is negative.
  JointVec<double> q_rolled = start.q;
  q_rolled[5] += options.flip_roll_rad;
  Vec3<double> p_WS;
  Mat3<double> R_WS;
  world.robot.SitePose<double>(q_rolled, &p_WS, &R_WS);
  SitePoseTarget goal;
  goal.p_WS = p_WS;
  const double top = std::min(0.35, options.flip_max_height_m - 0.02);
  goal.p_WS.z() = std::clamp(p_WS.z(), h_g + std::min(0.15, top), h_g + top);
  const Vec3<double> o = EulerZYXFromRotation<double>(R_WS);
  // Yawed as the approach was (PlannerOptions::approach_yaw_rad).
  goal.R_WS = RotationFromEulerZYX<double>(Vec3<double>(o.x(), 0.1, options.approach_yaw_rad));
  internal::SetGuess(&problem, timing, [&world, goal, q_rolled, start](SegmentProblem* p) {
    return internal::GuessTowardPose(world, goal, q_rolled, start, -1, p);
  });
  return problem;
}

}  // namespace spatula::planner
