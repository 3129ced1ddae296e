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
  /// MUMPS, every segment but the flip, which keeps the paper's.
  /// Measured cold over 70 grill locations (2-core machine, one core, same
  /// run): with MUMPS, the condensed flip's reduced Hessian is strongly
  /// indefinite where the landing aim bites, and it took up to 148
  /// iterations (0.72 s) against at most 72 for the paper's flip. Solved
  /// dense, its iterations cost a third of the paper flip's: median 0.168 s
  /// against 0.310 s, p95 0.373 against 0.515, max 0.618 s (176 iterations)
  /// against 0.956 s, every plan at the same cost within 0.5 %.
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
  /// time_weight * T. Eq. (6) sums u^2 over the nodes, which falls as T
  /// grows, so with torque (and speed) alone every segment ran to its T_max:
  /// 5.15 s of motion per pickup-and-flip whatever the location. At 30000
  /// (with velocity_weight 50 and the 0.27 m flip cap) a pickup-and-flip
  /// moves 3.17 s median and 3.51 s at most over 80 bench locations (50 of
  /// them random; go_to 0.89 s median, scoop 0.35, pickup 0.25, flip 0.66,
  /// turn_back 1.01). Under the paper realism profile Table I scored
  /// 100/100/98, grid.yaml 60/60, stress.yaml 49/49/47. At 35000 (3.06 s
  /// median, 3.37 at most): Table I 100/100/100, grid 58/60 (two scoops),
  /// stress 49/48/46; no better on the whole, and the grid is the set no
  /// tuning saw. 0: no time term.
  double time_weight = 30000.0;
  /// The natural cost's term on joint speed, (N m s / rad)^2 per (rad/s)^2 at
  /// each node: velocity_weight sum_i |qd_i|^2. The torque cost alone barely
  /// sees the light wrist, so its optimum is flat there and the wrist
  /// wandered (joints 4-6 travelled 7-14 rad in go_to for a net 0.1-1.7 rad,
  /// and at the grill's far corner (0.91, 0.22) swept the blade into the
  /// right wall). A speed term makes the optimum unique and direct. At 5
  /// (the earlier default) and with the blade corridors of go_to and
  /// turn_back, go_to's wrist joint 5 still dipped and came back (1.2-1.7
  /// rad for a net 0.05-0.4) while the blade cleared the grill's edge:
  /// joints 4-6 travelled up to 0.9 rad beyond 1.5x their net change + 0.5
  /// rad. At 50 they keep within it at all 30 bench locations (worst -0.26
  /// rad, go_to; turn_back -1.6), and the blade's path within 1.5x its
  /// straight line + 0.1 m (worst -0.04 m, turn_back).
  /// A larger speed weight also lengthens the motion: time_weight is tuned
  /// with it.
  double velocity_weight = 50.0;
  double mu = 0.4;              ///< friction coefficient the cone uses (the blade's)
  ConeModel cone = ConeModel::kPhysical;
  double scoop_pitch_rad = 0.314;  ///< o*_y of Constraint 10
  /// Upper bound on the scoop's duration, s (Constraint 6's T_max for the
  /// scoop; the torque cost alone always takes T_max). A quick scoop meets
  /// the patty fast enough that it slides under instead of pushing it along
  /// the grill. On 30 trials with a greasy blade (0.45-0.5) on a slippery
  /// grill (0.7-0.75), the hardest corner of Table I's draws, scoops (with
  /// a 2 cm approach, below) succeeded 21/30 at 0.8 s (the earlier default),
  /// 29/30 at 0.6 s and 30/30 at 0.5 and 0.4 s, and the patty ended 6.3,
  /// 4.9, 4.2 and 3.8 cm ahead of the blade centre (median). Table I:
  /// 100/100 at 0.5 s. Under the paper realism profile, scenarios/stress.yaml
  /// (which draws grills barely stickier than the blade, friction ratio down
  /// to about 1) scooped 44/50 at 0.5 s, the six failures all at a grill /
  /// blade ratio of 1.3 or less, and 49/50 at 0.35 s (flips 42 -> 45/50).
  double scoop_max_duration_s = 0.35;
  /// Scoop approach, m: the scoop-ready tip stops this far short of the
  /// burger's edge (0, the default, is Constraint 10: tip at the edge), so
  /// that the blade meets the patty already moving. It mattered for the slow
  /// scoop: at 0.8 s, 40 Table I trials scooped 20/40 with no gap and 38-39/40
  /// with 1-3 cm; at 0.5 s both give 40/40, and 30/30 on the hard corner
  /// above (the gap leaves the patty 0.5 cm further back on the blade).
  /// While the tip crosses the gap the pitch may fall from o*_y to
  /// scoop_contact_pitch_rad (NaN keeps o*_y, the default); then it falls
  /// to 0 under the burger. Flattening to 0.15 rad in the gap scooped 35/40
  /// at 0.8 s.
  double scoop_approach_m = 0.0;
  /// How far below the grill height it is told (p_b.z) the planner puts the
  /// blade for the scoop, m: from the scoop-ready pose through the scoop to
  /// under the burger, and the pickup from there. The stiff PD arm then
  /// presses the blade's edge on the grill, as a cook presses a spatula, and
  /// still meets a grill that is lower than believed. Planned at the told
  /// height, a grill 1.4-2.8 mm lower let the edge run into the patty's side
  /// and shove it (7 of 50 trials of scenarios/stress.yaml). Measured with
  /// 1.5 mm: stress scoops 42/50 instead of 35/50 and Table I stays 100/100,
  /// but in the hardest friction corner of Table I's draws one flip of 30
  /// missed (the landing aim over-corrected). Under the `paper` realism
  /// profile (the arm's masses and joint friction off the model's, the servo
  /// delayed) the unpressed edge rides a millimetre or two high and shoves
  /// thin patties (12-13 mm) off: 9 of Table I's 100 scoops failed so at 0,
  /// none of location 1's ten at 1.5 mm; the default is therefore 2 mm (0:
  /// the paper's scoop at the told height).
  double scoop_press_m = 0.002;
  /// The scoop's approach direction, rad: the yaw about world z of the
  /// blade's x axis as it goes to, scoops and lifts the patty (0, the
  /// default, is the paper's: the blade comes in along world +x). The scoop
  /// path, its bounds and the lifted pose turn with it. The grill service
  /// turns it so that the blade's footprint clears a neighbouring patty.
  double approach_yaw_rad = 0.0;
  /// In go_to's descent (the last quarter of its nodes, when the blade comes
  /// down onto the grill) the blade centre stays within this distance of the
  /// approach line through the scoop-ready pose, across it, m, and its yaw
  /// within 0.02 rad of the approach's; infinity (the default): free. The
  /// grill service sets it: from home the blade came down along its own
  /// path, 14 mm to the side of the approach line and 0.02 rad short of its
  /// yaw 0.1 s before the end, and touched the neighbour the turned approach
  /// was meant to clear.
  double approach_line_band_m = std::numeric_limits<double>::infinity();
  double scoop_contact_pitch_rad = std::numeric_limits<double>::quiet_NaN();
  /// Fraction of the flip's nodes that keep the cone (Constraint 14: 0.6).
  double flip_contact_fraction = 0.6;
  /// Roll of the blade at the end of the flip about its own axis, rad (the
  /// sign picks the side the burger leaves by).
  double flip_roll_rad = 0.85 * 3.14159265358979;
  /// Highest the blade centre may rise above the grill (p_b z) at any flip
  /// node, m; infinity: only the paper's end height, h_g + 0.1 to h_g + 0.4.
  /// Left free, the torque-optimal flip lifts the blade about 0.5 m and the
  /// burger falls from 0.49-0.62 m above the grill, a toss no cook makes.
  /// Capped at 0.3 m (with the natural cost) the burger's centre still rose
  /// 0.32 m above the grill at most (0.305 median), over Table I under the
  /// paper profile. The default 0.27 m: at most 0.29 m (0.273 median; Table
  /// I 100/100/100 with time_weight 35000, landings median 15 mm from the
  /// target, 40 mm at worst); the flip takes 0.66 s instead of 1.0 s. It
  /// costs Ipopt iterations: the flip's median solve rose from 28 to 38.
  double flip_max_height_m = 0.27;
  /// Landing aim (Section II-D2: "the take-off angular velocity from the
  /// spatula is crucial for a perfect landing"). The burger rides at
  /// flip_burger_on_blade_S (blade frame, m, on the blade's mid-plane: where
  /// the scoop and pickup seat its centre, 3.05 cm ahead of the blade centre
  /// median over Table I under the paper profile, 2.5-4.1 cm; it was 4.5 cm
  /// with the slower scoop and pickup of the paper's cost) and
  /// leaves the blade at the last cone node, the release, with the velocity
  /// of that point and the blade's angular velocity; then it flies
  /// ballistically (planner/burger_flight.h). At the release node its
  /// predicted landing centre is within flip_aim_margin_m of p_b +
  /// flip_aim_offset_W in x and y, its top face lands with world z <=
  /// flip_landing_top_face_z (upside down and flat, so that it does not
  /// bounce or tumble away), the blade presses it by at most
  /// flip_release_push_m_s2 (it is almost in free fall, so that it lets go
  /// right there and adds no velocity), and from the next node to the end the
  /// blade falls away from it by at least flip_fall_away_m_s2 (so that it
  /// leaves, and the blade does not catch up with it while it flies).
  /// Measured at the ten Table I locations: releasing at the cone's end
  /// without the last two, the blade carried the burger on for 0.1-0.2 s or
  /// caught it again later in the roll. A margin <= 0 turns the aim off.
  Eigen::Vector3d flip_burger_on_blade_S = Eigen::Vector3d(0.03, 0.0, 0.0);
  double flip_aim_margin_m = 0.005;
  /// Where the landing is aimed relative to p_b, m, world (x, y): zero, or
  /// the correction of a forward model (sim/landing_aim.h).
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
