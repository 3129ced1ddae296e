// Go to burger (Section II-D2, Constraint 10): from the start configuration to
// the scoop-ready pose, blade pitched by o*_y with its tip at the burger's edge.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {
namespace {

// Height above the grill top the blade keeps until it comes down onto the
// patty, m: above the grill's side walls (the lowest, wall_right, stands 5 cm
// above the grill top) with 5 mm to spare.
constexpr double kGrillClearanceM = 0.055;
// Growth of the blade's corridor around its start and goal, m.
constexpr double kCorridorM = 0.05, kCorridorUpM = 0.10;

}  // namespace

BurgerTargets ComputeBurgerTargets(const PlannerWorld& world, const PlannerOptions& options,
                                   const BurgerParams& burger, const Eigen::Vector3d& p_b) {
  BurgerTargets t;
  // The paper's p_b.z is the grill surface under the burger; the site sits at
  // the blade's mid-thickness, half a blade above it. The blade is planned
  // scoop_press_m below that surface (PlannerOptions), so that it presses on
  // the grill.
  t.grill_height_m = p_b.z() - options.scoop_press_m;
  const double z_blade = t.grill_height_m + 0.5 * world.blade_thickness_m;
  const double half_l = 0.5 * world.blade_length_m;
  const double oy = options.scoop_pitch_rad;
  // The approach direction u (the blade's x axis in the grill plane):
  // world +x unless PlannerOptions::approach_yaw_rad turns it.
  const double yaw = options.approach_yaw_rad;
  const Eigen::Vector2d u = internal::ApproachDirection(yaw);
  // Constraint 10 / 11: tip at the burger's edge, d/2 back from p_b along u,
  // less the approach gap (PlannerOptions::scoop_approach_m).
  const Eigen::Vector2d ready_xy = p_b.head<2>() - u * (0.5 * burger.diameter_m) - u * options.scoop_approach_m -
                                   u * (half_l * std::cos(oy));
  t.scoop_ready.p_WS = Eigen::Vector3d(ready_xy.x(), ready_xy.y(), z_blade + half_l * std::sin(oy));
  t.scoop_ready.R_WS = internal::YawPitchRotation(yaw, oy);
  t.under_burger.p_WS = Eigen::Vector3d(p_b.x(), p_b.y(), z_blade);
  t.under_burger.R_WS = internal::YawPitchRotation(yaw, 0.0);
  // Constraint 13: 2 cm forward, 5 cm up, pitched back by 0.05 rad.
  const Eigen::Vector2d lifted_xy = p_b.head<2>() + 0.02 * u;
  t.lifted.p_WS = Eigen::Vector3d(lifted_xy.x(), lifted_xy.y(), z_blade + 0.05);
  t.lifted.R_WS = internal::YawPitchRotation(yaw, -0.05);
  return t;
}

SegmentProblem MakeGoToProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.3, kMaxDurationS = 1.5;
  problem.spec = internal::BaseSpec(world, options, kGoTo, start, kMinDurationS, kMaxDurationS);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  const BurgerTargets targets = ComputeBurgerTargets(world, options, burger, p_b);
  const SitePoseTarget& goal = targets.scoop_ready;
  // pdot = 0 and odot = 0 at the end: the arm stops there (Constraint 10).
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "Constraint 10", &spec);
  // Keep the blade out of the grill on the way (its tip touches it at the end).
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, last),
                                               targets.grill_height_m, world.blade_length_m,
                                               world.blade_width_m));
  // A corridor: from home, in front of the grill, the blade first rises
  // clear of the grill's front edge and side walls and comes down onto the
  // patty only over the last quarter of the motion. Without it the direct
  // path (PlannerOptions::velocity_weight) cut low across the front edge and
  // the blade caught on it at locations near the front (x 0.58-0.69 m).
  const int descent_nodes = std::max(2, spec.num_nodes / 4);
  spec.constraints.push_back(BladeCornersAbove("blade clear of the grill's edges", NodeRange(1, last - descent_nodes),
                                               targets.grill_height_m + kGrillClearanceM, world.blade_length_m,
                                               world.blade_width_m));
  // And along the way: the blade centre stays in the box its start and the
  // scoop-ready pose span, grown by kCorridorM (kCorridorUpM upward, room to
  // clear the grill's edges). Without it the blade swung back toward the
  // robot's base, where gravity's lever arm is short, before going out.
  internal::AddSiteCorridor(world, "go_to corridor (Constraint 1)", start.q, goal.p_WS, kCorridorM, kCorridorUpM,
                            &spec);
  // Down along the approach line (PlannerOptions::approach_line_band_m): in
  // the descent the blade centre keeps to the line through the scoop-ready
  // pose along u, and the blade to the approach's yaw, so that the blade
  // sweeps no wider than the footprint the scoop itself makes.
  if (std::isfinite(options.approach_line_band_m)) {
    const Eigen::Vector2d u = internal::ApproachDirection(options.approach_yaw_rad);
    const Eigen::Vector2d n(-u.y(), u.x());
    const double across = n.dot(goal.p_WS.head<2>());
    const std::vector<int> descent = NodeRange(last - descent_nodes + 1, last - 1);
    spec.constraints.push_back(MakeNodeConstraint(
        "go_to descends along the approach line", descent,
        Eigen::VectorXd::Constant(1, across - options.approach_line_band_m),
        Eigen::VectorXd::Constant(1, across + options.approach_line_band_m),
        [n](const auto& in, auto* out) { out[0] = n.x() * in.site.p_WS[0] + n.y() * in.site.p_WS[1]; }));
    constexpr double kYawBandRad = 0.02, kInf = std::numeric_limits<double>::infinity();
    spec.constraints.push_back(SiteEulerBox("go_to descends at the approach's yaw", descent,
                                            Eigen::Vector3d(-kInf, -kInf, options.approach_yaw_rad - kYawBandRad),
                                            Eigen::Vector3d(kInf, kInf, options.approach_yaw_rad + kYawBandRad)));
  }
  internal::SetGuess(&problem, timing, [&world, goal, start](SegmentProblem* p) {
    return internal::GuessTowardPose(world, goal, start.q, start, internal::SlowestDurationOrAuto(p->spec), p);
  });
  return problem;
}

}  // namespace spatula::planner
