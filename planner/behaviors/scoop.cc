// Scoop (Section II-D2, Constraints 11, 12): slide the blade under the burger
// with its front edge on the grill, ending flat under the burger.
#include <cmath>

#include "planner/behaviors/behavior_common.h"
#include "planner/constraints.h"

namespace spatula::planner {
namespace {

// The path a straight, steady scoop follows: the blade centre's progress x
// along the approach direction u (PlannerOptions::approach_yaw_rad; world +x
// by default, where x is the world x) advances along a smoothstep ramp from
// the scoop-ready pose (x0) to under the burger (x1), while its offset
// across u stays the burger's; and the pitch falls with that progress,
// piecewise linear in x: from
// o*_y at the scoop-ready pose to scoop_contact_pitch_rad where the tip
// reaches the burger's edge (after the approach gap), then to 0 under the
// burger. With no gap it is the single line from o*_y to 0.
struct ScoopPath {
  struct Line {
    double a, b;  // pitch = a + b x
  };
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();  // approach direction, world (x, y)
  double yaw = 0;         // its angle, rad
  double across = 0;      // the burger's offset across u, m: n . p_b with n = (-u_y, u_x)
  double x0 = 0, x1 = 0;  // blade centre progress along u, m
  double pitch0 = 0;      // o*_y, rad
  double pitch_c = 0;     // the pitch as the tip meets the burger's edge, rad
  double x_c = 0;         // the blade centre's x there, m
  bool two_pieces = false;

  // The blade centre's x at progress f in [0, 1].
  double XAt(double f) const { return x0 + (x1 - x0) * f * f * (3 - 2 * f); }
  // The line of the piece that x lies on.
  Line LineAt(double x) const {
    if (!two_pieces) return Line{pitch0 * x1 / (x1 - x0), -pitch0 / (x1 - x0)};
    if (x < x_c) {
      const double b = (pitch_c - pitch0) / (x_c - x0);
      return Line{pitch0 - b * x0, b};
    }
    const double b = -pitch_c / (x1 - x_c);
    return Line{-b * x1, b};
  }
  double PitchAt(double x) const {
    const Line l = LineAt(x);
    return l.a + l.b * x;
  }
  // The world (x, y) at progress x along u, on the burger's line.
  Eigen::Vector2d PointAt(double x) const { return x * u + across * Eigen::Vector2d(-u.y(), u.x()); }
};

ScoopPath MakeScoopPath(const PlannerWorld& world, const PlannerOptions& options, const BurgerParams& burger,
                        const Eigen::Vector3d& p_b, const BurgerTargets& targets) {
  ScoopPath path;
  path.yaw = options.approach_yaw_rad;
  path.u = internal::ApproachDirection(path.yaw);
  const Eigen::Vector2d n(-path.u.y(), path.u.x());
  path.across = n.dot(p_b.head<2>());
  path.x0 = path.u.dot(targets.scoop_ready.p_WS.head<2>());
  path.x1 = path.u.dot(targets.under_burger.p_WS.head<2>());
  path.pitch0 = options.scoop_pitch_rad;
  const double half_l = 0.5 * world.blade_length_m;
  path.pitch_c = std::isnan(options.scoop_contact_pitch_rad) ? path.pitch0 : options.scoop_contact_pitch_rad;
  path.x_c = path.u.dot(p_b.head<2>()) - 0.5 * burger.diameter_m - half_l * std::cos(path.pitch_c);
  constexpr double kMinApproachM = 1e-3;
  path.two_pieces = path.x_c - path.x0 > kMinApproachM && path.x1 - path.x_c > kMinApproachM;
  return path;
}

// Constraint 12 at every node. The front edge's mid-thickness point rides
// half a blade thickness (`tip_height`) above the grill.
void AddTipOnGrill(const PlannerWorld& world, double grill_height_m, double tip_height, SegmentSpec* spec) {
  const int last = spec->num_nodes - 1;
  // Node 0 is the fixed start and node N is pinned by the end pose: imposing
  // the tip there too would add rows that are constant or redundant.
  constexpr double kTipBelowM = 1.0e-3, kTipAboveM = 0.5e-3;
  spec->constraints.push_back(
      TipHeightBand(NodeRange(1, last - 1), tip_height, kTipBelowM, kTipAboveM, world.blade_length_m));
  spec->constraints.push_back(BladeCornersAbove("blade above the grill", NodeRange(1, last - 1),
                                                grill_height_m - kTipBelowM, world.blade_length_m,
                                                world.blade_width_m));
}

// A straight, steady scoop that leads with the tip (Constraint 1 bounds,
// our choice): no roll, no yaw off the approach, no sideways drift; the blade centre
// advances along the path's ramp (within 1 cm), and the pitch follows the
// path's schedule.
// Left free, the torque-optimal scoop winds up 26 cm behind the burger, or
// flattens first and then rushes in, and meets the burger flat at 0.5-1.3
// m/s, which shoves it along the grill instead of sliding under it (seen in
// simulation).
void AddStraightSteadyScoop(const ScoopPath& path, SegmentSpec* spec) {
  const int last = spec->num_nodes - 1;
  constexpr double kRollYawTolRad = 0.02, kSidewaysTolM = 0.003, kProgressTolM = 0.01;
  constexpr double kPitchTolRad = 0.03;
  for (int i = 1; i < last; ++i) {
    const double f = static_cast<double>(i) / last;
    const double x = path.XAt(f);
    // The blade centre's progress along u, its offset across u, and its
    // height (left free): at yaw 0 the world x, y and z.
    const Eigen::Vector2d u = path.u;
    spec->constraints.push_back(MakeNodeConstraint(
        "scoop progress (Constraint 1)", {i}, Eigen::Vector3d(x - kProgressTolM, path.across - kSidewaysTolM, -1e3),
        Eigen::Vector3d(x + kProgressTolM, path.across + kSidewaysTolM, 1e3), [u](const auto& in, auto* out) {
          out[0] = u.x() * in.site.p_WS[0] + u.y() * in.site.p_WS[1];
          out[1] = -u.y() * in.site.p_WS[0] + u.x() * in.site.p_WS[1];
          out[2] = in.site.p_WS[2];
        }));
    // o_y - (a + b p_x) in a band, the line of the piece this node's ramp
    // point lies on: the tip leads all the way in, and the pitch follows
    // the blade's actual progress.
    const ScoopPath::Line l = path.LineAt(x);
    spec->constraints.push_back(MakeNodeConstraint(
        "scoop pitch follows progress (Constraint 1)", {i}, Eigen::VectorXd::Constant(1, -kPitchTolRad),
        Eigen::VectorXd::Constant(1, kPitchTolRad), [l, u](const auto& in, auto* out) {
          using T = std::decay_t<decltype(out[0])>;
          const Vec3<T> o = EulerZYXFromRotation<T>(in.site.R_WS);
          out[0] = o[1] - (l.a + l.b * (u.x() * in.site.p_WS[0] + u.y() * in.site.p_WS[1]));
        }));
  }
  spec->constraints.push_back(SiteEulerBox("scoop orientation (Constraint 1)", NodeRange(1, last - 1),
                                           Eigen::Vector3d(-kRollYawTolRad, -0.05, path.yaw - kRollYawTolRad),
                                           Eigen::Vector3d(kRollYawTolRad, path.pitch0 + 0.05, path.yaw + kRollYawTolRad)));
}

// Guess: IK along the straight tip-on-grill path (the tip at `tip_height`),
// then a Bezier through it of duration T. Fills problem->q_goal and guess,
// or the message.
bool GuessAlongPath(const PlannerWorld& world, const ScoopPath& path, double tip_height,
                    const SitePoseTarget& goal, const SegmentStart& start, double T, SegmentProblem* problem) {
  const IkResult end = SolveInverseKinematics(world.robot, goal, start.q);
  if (!end.success) {
    problem->message = std::string(kScoop) + ": end pose " + end.message;
    return false;
  }
  problem->q_goal = end.q;
  const double half_l = 0.5 * world.blade_length_m;
  constexpr int kWaypoints = 6;
  std::vector<double> s;
  std::vector<JointVec<double>> waypoints;
  JointVec<double> seed = start.q;
  for (int k = 1; k <= kWaypoints; ++k) {
    const double f = static_cast<double>(k) / kWaypoints;
    const double x = path.XAt(f);
    const double pitch = path.PitchAt(x);
    SitePoseTarget w;
    w.R_WS = internal::YawPitchRotation(path.yaw, pitch);
    const Eigen::Vector2d xy = path.PointAt(x);
    w.p_WS = Eigen::Vector3d(xy.x(), xy.y(), tip_height + half_l * std::sin(pitch));
    const IkResult ik = SolveInverseKinematics(world.robot, w, seed);
    if (!ik.success) {
      problem->message = std::string(kScoop) + ": scoop path " + ik.message;
      return false;
    }
    seed = ik.q;
    s.push_back(f);
    waypoints.push_back(ik.q);
  }
  problem->guess = TrajectoryFromControlPoints(
      world.robot, problem->spec.num_nodes, FitControlPoints(start.q, start.qd, s, waypoints, T, true), T);
  return true;
}

}  // namespace

SegmentProblem MakeScoopProblem(const PlannerWorld& world, const PlannerOptions& options,
                                const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                const SegmentStart& start, GuessTiming timing) {
  SegmentProblem problem;
  constexpr double kMinDurationS = 0.2;
  const double max_duration_s = options.scoop_max_duration_s;
  problem.spec = internal::BaseSpec(world, options, kScoop, start, kMinDurationS, max_duration_s);
  SegmentSpec& spec = problem.spec;
  const BurgerTargets targets = ComputeBurgerTargets(world, options, burger, p_b);
  const SitePoseTarget& goal = targets.under_burger;
  // Decision: the scoop ends at rest under the burger; the pickup starts from rest.
  spec.end_at_rest = true;
  internal::AddEndPose(goal, "Constraint 11", &spec);
  // The tip slides along the grill (Constraint 12).
  const double tip_height = targets.grill_height_m + 0.5 * world.blade_thickness_m;
  AddTipOnGrill(world, targets.grill_height_m, tip_height, &spec);
  // The blade goes straight in, tip first, at a steady pace.
  const ScoopPath path = MakeScoopPath(world, options, burger, p_b, targets);
  AddStraightSteadyScoop(path, &spec);
  // The guess follows that path.
  const double T = 0.5 * (kMinDurationS + max_duration_s);
  internal::SetGuess(&problem, timing, [&world, path, tip_height, goal, start, T](SegmentProblem* p) {
    return GuessAlongPath(world, path, tip_height, goal, start, T, p);
  });
  return problem;
}

}  // namespace spatula::planner
