// Scoop (Section II-D2, Constraints 11, 12): slide the blade under the burger
// with its front edge on the grill, ending flat under the burger.
#include <cmath>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {

SegmentProblem MakeScoopProblem(const PlannerWorld& world, const PlannerOptions& options,
                                const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                const SegmentStart& start) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.2;
  const double max_duration_s = options.scoop_max_duration_s;
  problem.spec = internal::BaseSpec(world, options, kScoop, start, kMinDurationS, max_duration_s);
  SegmentSpec& spec = problem.spec;
  const int last = spec.num_nodes - 1;
  const BurgerTargets targets = ComputeBurgerTargets(world, options, burger, p_b);
  const SitePoseTarget& goal = targets.under_burger;
  // Decision: the scoop ends at rest under the burger; the pickup starts from rest.
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "Constraint 11", &spec);
  // Constraint 12 at every node. The front edge's mid-thickness point rides
  // half a blade thickness above the grill.
  const double tip_height = targets.grill_height_m + 0.5 * world.blade_thickness_m;
  // Node 0 is the fixed start and node N is pinned by the end pose: imposing
  // the tip there too would add rows that are constant or redundant.
  constexpr double kTipBelowM = 1.0e-3, kTipAboveM = 0.5e-3;
  spec.constraints.push_back(
      TipHeightBand(NodeRange(1, last - 1), tip_height, kTipBelowM, kTipAboveM, world.blade_length_m));
  spec.constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, last - 1),
                                               targets.grill_height_m - kTipBelowM, world.blade_length_m,
                                               world.blade_width_m));
  // A straight, steady scoop that leads with the tip (Constraint 1 bounds,
  // our choice): no roll, no yaw, no sideways drift; the blade centre
  // advances along a smoothstep ramp from the scoop-ready pose to under the
  // burger (within 1 cm), and the pitch falls with the progress (the
  // schedule below).
  // Left free, the torque-optimal scoop winds up 26 cm behind the burger, or
  // flattens first and then rushes in, and meets the burger flat at 0.5-1.3
  // m/s, which shoves it along the grill instead of sliding under it (seen in
  // simulation).
  constexpr double kRollYawTolRad = 0.02, kSidewaysTolM = 0.003, kProgressTolM = 0.01;
  constexpr double kPitchTolRad = 0.03;
  const double x0 = targets.scoop_ready.p_WS.x(), x1 = goal.p_WS.x();
  const double pitch0 = options.scoop_pitch_rad;
  auto x_ramp = [x0, x1](double f) { return x0 + (x1 - x0) * f * f * (3 - 2 * f); };
  // The pitch schedule over the blade centre's x, piecewise linear: from o*_y
  // at the scoop-ready pose to scoop_contact_pitch_rad where the tip reaches
  // the burger's edge (after the approach gap), then to 0 under the burger.
  // With no gap it is the single line from o*_y to 0.
  const double half_l = 0.5 * world.blade_length_m;
  const double pitch_c =
      std::isnan(options.scoop_contact_pitch_rad) ? pitch0 : options.scoop_contact_pitch_rad;
  const double x_c = p_b.x() - 0.5 * burger.diameter_m - half_l * std::cos(pitch_c);
  constexpr double kMinApproachM = 1e-3;
  const bool two_pieces = x_c - x0 > kMinApproachM && x1 - x_c > kMinApproachM;
  struct Line {
    double a, b;  // pitch = a + b x
  };
  auto line_at = [&](double x) {
    if (!two_pieces) return Line{pitch0 * x1 / (x1 - x0), -pitch0 / (x1 - x0)};
    if (x < x_c) {
      const double b = (pitch_c - pitch0) / (x_c - x0);
      return Line{pitch0 - b * x0, b};
    }
    const double b = -pitch_c / (x1 - x_c);
    return Line{-b * x1, b};
  };
  auto pitch_at = [&](double x) {
    const Line l = line_at(x);
    return l.a + l.b * x;
  };
  for (int i = 1; i < last; ++i) {
    const double f = static_cast<double>(i) / last;
    const double x = x_ramp(f);
    spec.constraints.push_back(SitePositionBox(
        "scoop progress (Constraint 1)", {i},
        Eigen::Vector3d(x - kProgressTolM, p_b.y() - kSidewaysTolM, -1e3),
        Eigen::Vector3d(x + kProgressTolM, p_b.y() + kSidewaysTolM, 1e3)));
    // o_y - (a + b p_x) in a band, the line of the piece this node's ramp
    // point lies on: the tip leads all the way in, and the pitch follows
    // the blade's actual progress.
    const Line l = line_at(x);
    spec.constraints.push_back(MakeNodeConstraint(
        "scoop pitch follows progress (Constraint 1)", {i}, Eigen::VectorXd::Constant(1, -kPitchTolRad),
        Eigen::VectorXd::Constant(1, kPitchTolRad), [l](const auto& in, auto* out) {
          using T = std::decay_t<decltype(out[0])>;
          const Vec3<T> o = EulerZYXFromRotation<T>(in.site.R_WS);
          out[0] = o[1] - (l.a + l.b * in.site.p_WS[0]);
        }));
  }
  spec.constraints.push_back(SiteEulerBox("scoop orientation (Constraint 1)", NodeRange(1, last - 1),
                                          Eigen::Vector3d(-kRollYawTolRad, -0.05, -kRollYawTolRad),
                                          Eigen::Vector3d(kRollYawTolRad, pitch0 + 0.05, kRollYawTolRad)));

  // Guess: IK along the straight tip-on-grill path, then a Bezier through it.
  const IkResult end = SolveInverseKinematics(world.robot, goal, start.q);
  if (!end.success) {
    problem.message = std::string(kScoop) + ": end pose " + end.message;
    return problem;
  }
  problem.q_goal = end.q;
  constexpr int kWaypoints = 6;
  std::vector<double> s;
  std::vector<JointVec<double>> waypoints;
  JointVec<double> seed = start.q;
  for (int k = 1; k <= kWaypoints; ++k) {
    const double f = static_cast<double>(k) / kWaypoints;
    const double x = x_ramp(f);
    const double pitch = pitch_at(x);
    SitePoseTarget w;
    w.R_WS = internal::PitchRotation(pitch);
    w.p_WS = Eigen::Vector3d(x, p_b.y(), tip_height + half_l * std::sin(pitch));
    const IkResult ik = SolveInverseKinematics(world.robot, w, seed);
    if (!ik.success) {
      problem.message = std::string(kScoop) + ": scoop path " + ik.message;
      return problem;
    }
    seed = ik.q;
    s.push_back(f);
    waypoints.push_back(ik.q);
  }
  const double T = 0.5 * (kMinDurationS + max_duration_s);
  problem.guess = TrajectoryFromControlPoints(
      world.robot, spec.num_nodes, FitControlPoints(start.q, start.qd, s, waypoints, T, true), T);
  problem.ok = true;
  return problem;
}

}  // namespace spatula::planner
