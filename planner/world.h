#pragma once

#include <limits>
#include <string>

#include <Eigen/Core>

#include "planner/friction_cone.h"
#include "planner/ipopt_solver.h"
#include "planner/robot_model.h"
#include "planner/types.h"

namespace spatula::planner {

/// What the planner knows of the world: the robot (built from the MJCF), its
/// limits, the grill and the blade. trials/planner_world.h fills it from the
/// kitchen model, the one source of these facts: the grill ranges and the
/// workspace box are unset (NaN) until then, and IsValid says so.
struct PlannerWorld {
  RobotModel robot;
  JointVec<double> q_home = JointVec<double>::Zero();  ///< Constraint 15, rad
  JointVec<double> qd_limit_rad_s = JointVec<double>::Constant(1.0);
  JointVec<double> qdd_limit_rad_s2 = JointVec<double>::Constant(200.0);
  JointVec<double> u_limit_nm = JointVec<double>::Constant(1.0);
  double grill_height_m = 0;  ///< h_g
  double blade_length_m = 0;  ///< l_l
  double blade_width_m = 0;   ///< l_w
  double blade_thickness_m = 0;
  /// Where a burger may lie on the grill (its centre): x and y ranges
  /// (lower, upper), m, world; unset (NaN) until filled from the model.
  Eigen::Vector2d grill_x_range_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector2d grill_y_range_m = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Box the spatula centre must stay in (Constraint 1), lower and upper
  /// corners, m, world; unset (NaN) until filled from the model.
  Eigen::Vector3d site_lower_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d site_upper_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double site_speed_limit_m_s = 4.0;      ///< Constraint 1, |v|
  double site_accel_limit_m_s2 = 60.0;    ///< Constraint 1, |a|
  /// False, naming the field, while the grill ranges or the workspace box
  /// are unset, not finite or empty.
  bool IsValid(std::string* error) const;
};

/// The burger as the planner models it (Section II-C).
struct BurgerParams {
  double diameter_m = 0.10;   ///< d
  double thickness_m = 0.015;
  double mass_kg = 0.11;
};

/// The cost each segment's NLP minimises.
enum class CostModel {
  /// sum u^2 (eq. 6) + velocity_weight sum |qd|^2 + time_weight T: the
  /// default, direct and unique (PlannerOptions::velocity_weight).
  kNatural,
  /// The paper's eq. (6) alone: sum u^2; velocity_weight and time_weight are
  /// not used.
  kPaper,
};
const char* CostModelName(CostModel c);
/// "natural" or "paper"; false for anything else.
bool ParseCostModel(const std::string& name, CostModel* out);

/// How each segment's NLP is transcribed for Ipopt.
enum class Transcription {
  /// The paper's (Section III): per-node states, accelerations and torques,
  /// Hermite-Simpson defects, implicit inverse dynamics and output rows.
  kPaper,
  /// q = P(t) with alpha_0, alpha_1 pinned by the start state: 31 variables,
  /// torques by inverse dynamics at the nodes (planner/condensed_nlp.h).
  kCondensed,
  /// The default: the condensed transcription for every segment when its
  /// KKT systems are solved dense (planner/dense_kkt.h: the build has the
  /// dense solver and SolverOptions::linear_solver is not kMumps); with
  /// MUMPS, every segment but the flip, which keeps the paper's: the
  /// condensed flip's reduced Hessian is strongly indefinite where the
  /// landing aim bites, so it takes more iterations than the paper's flip,
  /// which only the dense solver's cheap iterations repay.
  kAuto,
};
const char* TranscriptionName(Transcription t);
/// "paper", "condensed" or "auto"; false for anything else.
bool ParseTranscription(const std::string& name, Transcription* out);

/// How to plan: the paper's choices are the defaults. IsValid checks the
/// ranges of common/quantities.h (kNumNodes, kBladeFriction for mu, ...).
struct PlannerOptions {
  int num_nodes = 21;           ///< N + 1 (Fig. 5: N = 20)
  double epsilon = 10.0;        ///< Constraint 7 output rate, 1/s
  CostModel cost = CostModel::kNatural;
  Transcription transcription = Transcription::kAuto;
  /// With the condensed transcription: Ipopt sees only the rows near their
  /// bounds, every row re-checked after each solve (SolverOptions::screen_rows).
  bool screen_rows = true;
  /// The natural cost's weight on the segment's duration T, (N m)^2 / s:
  /// time_weight * T. Eq. (6) falls as T grows, so without it every segment
  /// runs to its T_max; this sets the cycle time. 0: no time term.
  double time_weight = 30000.0;
  /// The natural cost's weight on joint speed, (N m s / rad)^2:
  /// velocity_weight * sum_i |qd_i|^2. The torque cost alone barely sees
  /// the light wrist, so its optimum is flat there and the wrist wanders;
  /// this term makes the optimum unique and direct.
  double velocity_weight = 50.0;
  double mu = 0.4;              ///< friction coefficient the cone uses (the blade's)
  ConeModel cone = ConeModel::kPhysical;
  double scoop_pitch_rad = 0.314;  ///< o*_y of Constraint 10, rad
  /// Upper bound on the scoop's duration, s (Constraint 6's T_max for the
  /// scoop). A quick scoop meets the patty fast enough to slide under it;
  /// a slow one pushes it along the grill when the grill grips it little
  /// harder than the blade does.
  double scoop_max_duration_s = 0.35;
  /// The scoop-ready tip stops this far short of the burger's edge, m (0:
  /// Constraint 10, tip at the edge), so that the blade meets the patty
  /// already moving. While the tip crosses the gap the pitch may fall from
  /// o*_y to scoop_contact_pitch_rad (NaN keeps o*_y).
  double scoop_approach_m = 0.0;
  /// How far below the grill height it is told (p_b.z) the blade is planned
  /// through the scoop and the pickup, m. The stiff PD arm then presses the
  /// blade's edge onto the grill, as a cook presses a spatula, and still
  /// meets a grill a little lower than believed instead of shoving the
  /// patty's side. 0: the paper's scoop at the told height.
  double scoop_press_m = 0.002;
  /// The scoop's approach direction, rad: the yaw about world z of the
  /// blade's x axis as it goes to, scoops and lifts the patty (0: the
  /// paper's, along world +x). The scoop path, its bounds and the lifted
  /// pose turn with it; the grill service turns it to clear a neighbour.
  double approach_yaw_rad = 0.0;
  /// In go_to's descent (its last quarter of nodes) the blade centre stays
  /// within this distance across the approach line through the scoop-ready
  /// pose, m, and its yaw within 0.02 rad of the approach's; infinity: free.
  /// The grill service sets it, so that the blade comes down on the line
  /// that was checked to clear the other patties.
  double approach_line_band_m = std::numeric_limits<double>::infinity();
  double scoop_contact_pitch_rad = std::numeric_limits<double>::quiet_NaN();  ///< rad; NaN: o*_y
  /// Fraction of the flip's nodes that keep the cone (Constraint 14: 0.6).
  double flip_contact_fraction = 0.6;
  /// Roll of the blade at the end of the flip about its own axis, rad (the
  /// sign picks the side the burger leaves by).
  double flip_roll_rad = 0.85 * 3.14159265358979;
  /// Highest the blade centre may rise above the grill (p_b z) at any flip
  /// node, m; infinity: only the paper's end height, h_g + 0.1 to h_g + 0.4.
  /// Left free, the torque-optimal flip tosses the burger about half a metre
  /// up, which no cook does.
  double flip_max_height_m = 0.27;
  /// Landing aim (Section II-D2: "the take-off angular velocity from the
  /// spatula is crucial for a perfect landing"). The burger rides at
  /// flip_burger_on_blade_S (blade frame, m, on the blade's mid-plane, where
  /// the scoop and pickup seat its centre) and leaves the blade at the last
  /// cone node, the release, with that point's velocity and the blade's
  /// angular velocity, then flies ballistically (planner/burger_flight.h).
  /// At the release node its predicted landing centre lies within
  /// flip_aim_margin_m of p_b + flip_aim_offset_W in x and y, and its top
  /// face lands with world z <= flip_landing_top_face_z (upside down and
  /// flat, so that it neither bounces nor tumbles). The blade presses it by
  /// at most flip_release_push_m_s2 there (almost free fall: it lets go
  /// without a push) and from the next node on falls away from it by at
  /// least flip_fall_away_m_s2 (so that it does not catch the burger again).
  /// A margin <= 0 turns the aim off.
  Eigen::Vector3d flip_burger_on_blade_S = Eigen::Vector3d(0.03, 0.0, 0.0);
  double flip_aim_margin_m = 0.005;
  /// Where the landing is aimed relative to p_b, m, world (x, y): zero, or
  /// the correction of a forward model (trials/landing_aim.h).
  Eigen::Vector2d flip_aim_offset_W = Eigen::Vector2d::Zero();
  double flip_landing_top_face_z = -0.98;
  double flip_release_push_m_s2 = 1.0;
  double flip_fall_away_m_s2 = 1.0;
  /// Impose the friction cone on translate (Constraint 8). Off only to show,
  /// in simulation, that a carry that ignores it makes the burger slip.
  bool translate_cone = true;
  SolverOptions solver;
  int max_attempts = 3;  ///< Ipopt retries with other initial guesses
  bool IsValid(std::string* error) const;
};

/// The transcription `options` give the segment named `segment`: kPaper or
/// kCondensed, with kAuto resolved as Transcription::kAuto says.
Transcription SegmentTranscriptionFor(const PlannerOptions& options, const std::string& segment);

}  // namespace spatula::planner
