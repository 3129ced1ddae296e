#include "taskspace/behavior_curves.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "planner/burger_flight.h"
#include "planner/friction_cone.h"

namespace spatula::taskspace {
namespace {

// Samples of the rows along a curve: the collocation's 21 nodes.
constexpr int kSamples = 20;
// Scales of the rows (CurveRow::scale): 1 m/s^2 for forces per mass, 1 cm
// for heights and boxes, the aim's margin for the landing.
constexpr double kForceScale = 1.0, kLengthScale = 0.01;
// go_to keeps the blade this far above the grill until its last quarter, m
// (the grill's lowest side wall and 5 mm: planner/behaviors/go_to.cc).
constexpr double kGrillClearanceM = 0.055;

// Acceleration of the blade point at p_S (blade frame, m), world, m/s^2.
Eigen::Vector3d PointAcceleration(const planner::SiteMotion<double>& m, const Eigen::Vector3d& p_S) {
  const Eigen::Vector3d r = m.R_WS * p_S;
  return m.a_WS + m.alpha_WS.cross(r) + m.w_WS.cross(m.w_WS.cross(r));
}

// The lowest of the blade's four corners (mid-thickness), world z, m.
double LowestCorner(const planner::PlannerWorld& world, const BladePose& pose) {
  const Eigen::Matrix3d& R = pose.R_WS;
  return pose.p_WS.z() - 0.5 * world.blade_length_m * std::abs(R(2, 0)) -
         0.5 * world.blade_width_m * std::abs(R(2, 1));
}

void AddCornersAbove(const planner::PlannerWorld& world, const BladePath& path, double T, double z_min,
                     double t_from, double t_to, std::vector<CurveRow>* rows) {
  for (int k = 0; k <= kSamples; ++k) {
    const double t = t_from + (t_to - t_from) * k / kSamples;
    const BladePose pose = path(MinJerk(t, T).s);
    rows->push_back({"blade corners above the grill", z_min - LowestCorner(world, pose), kLengthScale, t});
  }
}

// The friction cone (Constraint 8, PlannerOptions::cone) on the specific force
// at the blade point p_S, at the times `times_s`.
void AddConeAt(const planner::PlannerWorld& world, const planner::PlannerOptions& options, const BladePath& path,
               double T, const Eigen::Vector3d& p_S, const std::vector<double>& times_s, std::vector<CurveRow>* rows) {
  const int n = planner::ConeRowCount(options.cone);
  std::vector<double> cone(n);
  for (double t : times_s) {
    const planner::SiteMotion<double> m = BladeMotionAt(path, T, t);
    const Eigen::Vector3d a = PointAcceleration(m, p_S);
    planner::FrictionConeRows<double>(options.cone, options.mu, m.R_WS, a, world.robot.gravity_W(), cone.data());
    for (double row : cone) rows->push_back({"friction cone at the patty (Constraint 8)", -row, kForceScale, t});
  }
}

// The same at kSamples + 1 times in [t_from, t_to].
void AddCone(const planner::PlannerWorld& world, const planner::PlannerOptions& options, const BladePath& path,
             double T, const Eigen::Vector3d& p_S, double t_from, double t_to, std::vector<CurveRow>* rows) {
  std::vector<double> times;
  for (int k = 0; k <= kSamples; ++k) times.push_back(t_from + (t_to - t_from) * k / kSamples);
  AddConeAt(world, options, path, T, p_S, times, rows);
}

void AddSiteLimits(const planner::PlannerWorld& world, const BladePath& path, double T, std::vector<CurveRow>* rows) {
  AddSiteLimitRows(path, T, kSamples, world.site_speed_limit_m_s, world.site_accel_limit_m_s2, world.site_lower_m,
                   world.site_upper_m, rows);
}

}  // namespace

BladePose SitePoseAt(const planner::PlannerWorld& world, const JointVec<double>& q) {
  BladePose pose;
  planner::Vec3<double> p;
  planner::Mat3<double> R;
  world.robot.SitePose<double>(q, &p, &R);
  pose.p_WS = p;
  pose.R_WS = R;
  return pose;
}

CurveNlp GoToCurve(const BehaviorContext& c, const BladePose& start) {
  const planner::BurgerTargets targets = planner::ComputeBurgerTargets(*c.world, *c.options, c.burger, c.p_b_W);
  const BladePose goal = targets.scoop_ready;
  const planner::PlannerWorld& world = *c.world;
  const double clear_z = targets.grill_height_m + kGrillClearanceM;
  CurveNlp nlp;
  nlp.name = planner::kGoTo;
  nlp.x0 = {1.0, 0.1};
  nlp.lower = {0.3, 0.0};
  nlp.upper = {1.5, 0.3};
  nlp.make_path = [start, goal](const std::vector<double>& x) { return StraightPath(start, goal, x[1]); };
  nlp.rows = [&world, clear_z](const std::vector<double>&, const BladePath& path, double T,
                               std::vector<CurveRow>* rows) {
    AddSiteLimits(world, path, T, rows);
    // Clear of the grill's edges and walls until the descent (the last quarter).
    AddCornersAbove(world, path, T, clear_z, 0.0, 0.75 * T, rows);
  };
  return nlp;
}

CurveNlp ScoopCurve(const BehaviorContext& c) {
  const planner::PlannerWorld& world = *c.world;
  const planner::PlannerOptions& o = *c.options;
  const planner::BurgerTargets targets = planner::ComputeBurgerTargets(world, o, c.burger, c.p_b_W);
  // The tip's mid-thickness point rides half a blade above the grill while
  // the pitch falls linearly from o*_y to 0 along the approach u.
  const double tip_z = targets.grill_height_m + 0.5 * world.blade_thickness_m;
  const double half_l = 0.5 * world.blade_length_m, yaw = o.approach_yaw_rad, pitch0 = o.scoop_pitch_rad;
  const Eigen::Vector2d xy0 = targets.scoop_ready.p_WS.head<2>(), xy1 = targets.under_burger.p_WS.head<2>();
  const BladePath path = [=](double s) {
    BladePose pose;
    const double pitch = pitch0 * (1 - s);
    const Eigen::Vector2d xy = xy0 + s * (xy1 - xy0);
    pose.p_WS = Eigen::Vector3d(xy.x(), xy.y(), tip_z + half_l * std::sin(pitch));
    pose.R_WS = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                    .toRotationMatrix();
    return pose;
  };
  CurveNlp nlp;
  nlp.name = planner::kScoop;
  nlp.x0 = {o.scoop_max_duration_s};
  nlp.lower = {std::min(0.2, o.scoop_max_duration_s)};
  nlp.upper = {o.scoop_max_duration_s};
  // A slower scoop pushes the patty along the grill: its bound is the task's.
  nlp.max_retimed_T_s = o.scoop_max_duration_s;
  nlp.make_path = [path](const std::vector<double>&) { return path; };
  nlp.rows = [&world](const std::vector<double>&, const BladePath& p, double T, std::vector<CurveRow>* rows) {
    AddSiteLimits(world, p, T, rows);
  };
  return nlp;
}

CurveNlp PickupCurve(const BehaviorContext& c) {
  const planner::PlannerWorld& world = *c.world;
  const planner::PlannerOptions& o = *c.options;
  const planner::BurgerTargets targets = planner::ComputeBurgerTargets(world, o, c.burger, c.p_b_W);
  const BladePath path = StraightPath(targets.under_burger, targets.lifted);
  CurveNlp nlp;
  nlp.name = planner::kPickup;
  nlp.x0 = {0.5};
  nlp.lower = {0.2};
  nlp.upper = {0.8};
  nlp.make_path = [path](const std::vector<double>&) { return path; };
  nlp.rows = [&world, &o](const std::vector<double>&, const BladePath& p, double T, std::vector<CurveRow>* rows) {
    AddSiteLimits(world, p, T, rows);
    AddCone(world, o, p, T, Eigen::Vector3d::Zero(), 0.0, T, rows);
  };
  return nlp;
}

// How many uniformly drawn starts the flip's NLP may try after its
// hand-picked ones, and the seed of their stream (any fixed value).
constexpr int kFlipUniformStarts = 24;
constexpr uint64_t kFlipUniformStartsSeed = 0x5EA7ED5EEDull;

CurveNlp FlipCurve(const BehaviorContext& c, const BladePose& start, const Eigen::Vector2d& aim_offset_W) {
  const planner::PlannerWorld& world = *c.world;
  const planner::PlannerOptions& o = *c.options;
  const double h_g = c.p_b_W.z(), roll = o.flip_roll_rad;
  const Eigen::Vector3d p_SB =
      o.flip_burger_on_blade_S + Eigen::Vector3d(0, 0, 0.5 * world.blade_thickness_m + 0.5 * c.burger.thickness_m);
  const Eigen::Vector2d aim = c.p_b_W.head<2>() + o.flip_aim_offset_W + aim_offset_W;
  const Eigen::Vector3d p_b = c.p_b_W;
  const double z_land = h_g + 0.5 * c.burger.thickness_m;
  CurveNlp nlp;
  nlp.name = planner::kFlip;
  nlp.x0 = {0.5, 0.08, 0.0, 0.0, 0.05, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  nlp.lower = {0.25, 0.0, -0.1, -0.1, -0.05, -0.9, -2.0, -0.1, -1.0, -0.3, -1.0};
  nlp.upper = {1.0, 0.3, 0.1, 0.1, 0.3, 0.9, 2.0, 0.3, 1.0, 0.3, 1.0};
  // Its duration times the release and so the patty's flight: never retimed.
  nlp.max_retimed_T_s = 0;
  nlp.max_evaluations = 1000;  // eleven variables: COBYLA needs more steps
  for (double T : {0.4, 0.7}) {
    for (double h : {0.04, 0.15}) {
      nlp.more_starts.push_back({T, h, 0.0, 0.0, 0.05, 0.3, 0.0, 0.15, -0.3, 0.0, 0.0});
    }
  }
  // Then starts spread over the whole box: the eleven-variable NLP has
  // local minima just short of the task rows (on grid.yaml, 11 of 60 flips
  // stopped 1.0-1.3 % of a row's scale short, 1 % allowed), and each of
  // those solves from one of these. Tried only while no start has met every row.
  AppendUniformStarts(kFlipUniformStarts, kFlipUniformStartsSeed, &nlp);
  // The blade rolls rigidly about the axis through the pivot (h = x[1]
  // above the blade centre along its normal), parallel to its x axis, by
  // roll (s + s (1 - s) (b1 + b2 (s - 1/2))) (b1, b2 = x[5], x[6] lead or
  // lag the roll), while the whole moves by s d (d = x[2..4]), rises by
  // s (1 - s) (e + f (s - 1/2)) (e, f = x[7], x[8]: a toss that lengthens
  // the patty's flight, and the drop that releases it) and swings across
  // the blade (along its start y axis) by s (1 - s) (g1 + g2 (s - 1/2))
  // (g1, g2 = x[9], x[10]: the sideways push that keeps the rolling patty
  // in the cone).
  nlp.make_path = [start, roll](const std::vector<double>& x) -> BladePath {
    const Eigen::Vector3d axis = start.R_WS.col(0), pivot = start.p_WS + x[1] * start.R_WS.col(2);
    const Eigen::Vector3d d(x[2], x[3], x[4]), across = start.R_WS.col(1);
    const double b1 = x[5], b2 = x[6], e = x[7], f = x[8], g1 = x[9], g2 = x[10];
    return [=](double s) {
      const double bump = s * (1 - s);
      const Eigen::Matrix3d Rot =
          Eigen::AngleAxisd(roll * (s + bump * (b1 + b2 * (s - 0.5))), axis).toRotationMatrix();
      BladePose pose;
      pose.R_WS = Rot * start.R_WS;
      pose.p_WS = pivot + Rot * (start.p_WS - pivot) + s * d + bump * (g1 + g2 * (s - 0.5)) * across;
      pose.p_WS.z() += bump * (e + f * (s - 0.5));
      return pose;
    };
  };
  const std::vector<BladeFixedBall> wrist = c.wrist_balls_S;
  const double wrist_z_min = h_g + c.wrist_margin_m;
  nlp.rows = [&world, &o, p_SB, aim, p_b, h_g, z_land, wrist, wrist_z_min](
                 const std::vector<double>&, const BladePath& path, double T, std::vector<CurveRow>* rows) {
    AddSiteLimits(world, path, T, rows);
    // The collocation flip's nodes (PlannerOptions::num_nodes, uniform over
    // T): the cone holds at nodes 0 to the release node, the last of the
    // first flip_contact_fraction of them (Constraint 14), and the blade
    // falls away from the patty at the nodes after it.
    const int intervals = o.num_nodes - 1;
    const int release_node = static_cast<int>(std::floor(o.flip_contact_fraction * intervals + 1e-9));
    const double t_release = T * release_node / intervals;
    const Eigen::Vector3d& g = world.robot.gravity_W();
    std::vector<double> contact_times;
    for (int k = 0; k <= release_node; ++k) contact_times.push_back(T * k / intervals);
    AddConeAt(world, o, path, T, p_SB, contact_times, rows);
    // The release: the blade barely presses; the ballistic landing upside
    // down, flat, at the aim (PlannerOptions' landing aim).
    const planner::SiteMotion<double> release = BladeMotionAt(path, T, t_release);
    const double push = release.R_WS.col(2).dot(PointAcceleration(release, p_SB) - g);
    rows->push_back({"release: the blade barely presses the patty", push - o.flip_release_push_m_s2, kForceScale,
                     t_release});
    if (o.flip_aim_margin_m > 0) {
      const planner::BurgerFlight<double> flight = planner::PredictBurgerFlight<double>(release, p_SB, z_land, g);
      const double margin = o.flip_aim_margin_m;
      for (int i = 0; i < 2; ++i) {
        const double miss = flight.p_land_W[i] - aim[i];
        rows->push_back({"landing aim (Constraint 14)", miss - margin, margin, t_release});
        rows->push_back({"landing aim (Constraint 14)", -miss - margin, margin, t_release});
      }
      rows->push_back({"landing upside down (Constraint 14)", flight.n_land_W.z() - o.flip_landing_top_face_z, 0.01,
                       t_release});
      // After the release the blade falls away from the patty.
      for (int k = release_node + 1; k <= intervals; ++k) {
        const double t = T * k / intervals;
        const planner::SiteMotion<double> m = BladeMotionAt(path, T, t);
        const double n_f = m.R_WS.col(2).dot(PointAcceleration(m, p_SB) - g);
        rows->push_back({"after the release the blade falls away", n_f + o.flip_fall_away_m_s2, kForceScale, t});
      }
    }
    // Over the burger, under the height cap, blade pointing away from the base.
    const double cap = std::isfinite(o.flip_max_height_m) ? h_g + o.flip_max_height_m : INFINITY;
    constexpr double kFlipBoxM = 0.10;
    for (int k = 1; k <= kSamples; ++k) {
      const double t = T * k / kSamples;
      const BladePose pose = path(MinJerk(t, T).s);
      for (int i = 0; i < 2; ++i) {
        rows->push_back({"flip stays over the burger", std::abs(pose.p_WS[i] - p_b[i]) - kFlipBoxM, kLengthScale, t});
      }
      if (std::isfinite(cap)) rows->push_back({"flip height cap", pose.p_WS.z() - cap, kLengthScale, t});
      rows->push_back({"blade direction (Constraint 14)", 0.6 - pose.R_WS(0, 0), 0.01, t});
      // The wrist the roll swings down stays above the grill.
      for (const BladeFixedBall& ball : wrist) {
        const double z = (pose.p_WS + pose.R_WS * ball.p_S).z() - ball.radius_m;
        rows->push_back({"wrist above the grill", wrist_z_min - z, kLengthScale, t});
      }
    }
    const BladePose end = path(1.0);
    rows->push_back({"end height (Constraint 14)", h_g + 0.1 - end.p_WS.z(), kLengthScale, T});
    rows->push_back({"end height (Constraint 14)", end.p_WS.z() - (h_g + 0.4), kLengthScale, T});
    rows->push_back({"end blade normal (Constraint 14)", end.R_WS(2, 2) + 0.8, 0.01, T});
    AddCornersAbove(world, path, T, h_g + 0.01, T / kSamples, T, rows);
  };
  return nlp;
}

CurveNlp TurnBackCurve(const planner::PlannerWorld& world, const planner::PlannerOptions&, const BladePose& start) {
  const BladePose home = SitePoseAt(world, world.q_home);
  const BladePath path = StraightPath(start, home);
  CurveNlp nlp;
  nlp.name = planner::kTurnBack;
  nlp.x0 = {1.0};
  nlp.lower = {0.3};
  nlp.upper = {1.5};
  nlp.make_path = [path](const std::vector<double>&) { return path; };
  const double floor_z = std::min(world.grill_height_m + 0.01, LowestCorner(world, start));
  nlp.rows = [&world, floor_z](const std::vector<double>&, const BladePath& p, double T, std::vector<CurveRow>* rows) {
    AddSiteLimits(world, p, T, rows);
    AddCornersAbove(world, p, T, floor_z, T / kSamples, T, rows);
  };
  return nlp;
}

CurveNlp TranslateCurve(const planner::PlannerWorld& world, const planner::PlannerOptions& options,
                        const BladePose& start, const BladePose& goal) {
  const BladePath path = StraightPath(start, goal);
  CurveNlp nlp;
  nlp.name = planner::kTranslate;
  nlp.x0 = {1.0};
  nlp.lower = {0.3};
  nlp.upper = {2.0};
  nlp.make_path = [path](const std::vector<double>&) { return path; };
  nlp.rows = [&world, &options](const std::vector<double>&, const BladePath& p, double T,
                                std::vector<CurveRow>* rows) {
    AddSiteLimits(world, p, T, rows);
    if (options.translate_cone) AddCone(world, options, p, T, Eigen::Vector3d::Zero(), 0.0, T, rows);
  };
  return nlp;
}

}  // namespace spatula::taskspace
