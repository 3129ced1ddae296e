#pragma once

#include <string>

#include <Eigen/Core>

namespace spatula::sim {

/// Success definitions of the paper's Section V, made as strict as a person
/// watching the trial would judge it; each a pure function of what the
/// simulator measured. World frame W, blade (spatula site) frame S: x toward
/// the tip, z the blade normal, origin at the blade's mid-thickness; burger
/// body frame B: origin at its centre, z the top face normal.

/// The sizes the judges need, m.
struct JudgeGeometry {
  double burger_diameter_m = 0;
  double burger_thickness_m = 0;
  double blade_length_m = 0;     ///< l_l, along S x
  double blade_width_m = 0;      ///< l_w, along S y
  double blade_thickness_m = 0;  ///< along S z
  double grill_height_m = 0;     ///< world z of the grill's top face
};

/// The burger and the blade at the instant a judge looks, and the burger's
/// contacts over the short window before it (a body resting on another
/// loses and regains its contacts from step to step).
struct BurgerAndBlade {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();      ///< burger centre, m, world
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< burger orientation
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();      ///< blade centre, m, world
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  ///< blade orientation
  bool touches_blade = false;  ///< a burger geom touched the blade in the window
  bool touches_grill = false;  ///< a burger geom touched the grill in the window
};

/// Burger centre in the blade frame, m: R_WS^T (p_WB - p_WS).
Eigen::Vector3d BurgerInBlade(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS);

/// Height of the burger's bottom face above the blade's top face along the
/// blade normal, m: p_SB.z - blade_thickness / 2 - burger_thickness / 2
/// (0 when it lies flat on the blade, negative when it sinks in or is below).
double BurgerGapAboveBlade(const Eigen::Vector3d& p_SB, const JudgeGeometry& geometry);

/// Angle between the burger's top face normal and the blade normal, degrees
/// (0 lying flat on the blade, 180 upside down on it).
double BurgerTiltFromBladeDeg(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WS);

/// Scoop thresholds.
struct ScoopCriteria {
  double min_overlap_fraction = 0.5;  ///< Section V: at least half of the burger over the blade
  /// The burger rests on the blade: its bottom face within this of the blade's
  /// top face along the blade normal, m. A burger lying on the blade sits
  /// within a fraction of a millimetre of it (soft contact); 3 mm allows a
  /// patty slightly cupped over the blade's tip edge, not one hovering above it.
  double max_gap_above_blade_m = 0.003;
};

/// Scoop: after the scoop at least half of the burger is over the blade and
/// it rests on the blade (touching it, its bottom face on the blade's top face).
struct ScoopVerdict {
  bool success = false;
  double overlap_fraction = 0;  ///< share of the burger's area over the blade, 0..1
  double threshold = 0.5;       ///< ScoopCriteria::min_overlap_fraction
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();  ///< burger centre in the blade frame, m
  bool touches_blade = false;   ///< in the window at the end of the scoop
  double gap_above_blade_m = 0;  ///< BurgerGapAboveBlade, m
  bool collision = false;  ///< a bad contact (sim/contacts.h) up to the end of the scoop failed it
  std::string message;
};

/// Fraction of the burger disc's area (diameter `burger_diameter_m`, centre
/// p_WB, normal R_WB.col(2)) that lies over the blade rectangle (length
/// `blade_length_m` along S x, width `blade_width_m` along S y) when
/// projected along the blade normal; `grid` x `grid` samples on the disc.
double BurgerOverBladeFraction(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, double burger_diameter_m,
                               const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, double blade_length_m,
                               double blade_width_m, int grid = 100);

ScoopVerdict JudgeScoop(const BurgerAndBlade& at_end, const JudgeGeometry& geometry,
                        const ScoopCriteria& criteria = {});

/// Pickup thresholds.
struct PickupCriteria {
  /// Seated: the burger's top face normal within this of the blade normal,
  /// degrees. A burger lying on the blade is within a degree or two of it;
  /// one propped on the blade's edge or leaning on the handle is not.
  double max_tilt_deg = 30;
};

/// Pickup: the spatula separated the burger from the grill: over the window
/// at the end of the pickup the burger touched the blade and no grill geom,
/// and it sits on the blade (tilted less than max_tilt_deg from its normal).
struct PickupVerdict {
  bool success = false;
  bool touches_grill = false;
  bool touches_blade = false;
  double bottom_above_grill_m = 0;  ///< burger centre height above the grill minus half its thickness, m
  double tilt_deg = 0;              ///< BurgerTiltFromBladeDeg at the end of the pickup
  bool collision = false;  ///< a bad contact during the pickup failed it
  std::string message;
};

PickupVerdict JudgePickup(const BurgerAndBlade& at_end, const JudgeGeometry& geometry,
                          const PickupCriteria& criteria = {});

/// Flip thresholds (Section V, made strict; the 0.9 is ours: within 26
/// degrees of upside down).
struct FlipCriteria {
  double max_top_face_z = -0.9;       ///< world z of the burger's body z axis must be below this
  double landing_margin_m = 0.05;     ///< |x - x_target| and |y - y_target| at most this, m
  double min_contact_fraction = 0.6;  ///< paper's verdict only: share of the flip touching the blade
  /// Resting on the grill: centre height within this of grill top + half the
  /// thickness, m. A flat patty at rest sits within a fraction of a millimetre
  /// of it (the grill is stiff); one on its rim (42 mm up), on the tray or the
  /// counter, on another body or still in the air is far off.
  double max_height_above_rest_m = 0.005;
  /// ... and slower than this, m/s: at rest, not sliding or rolling.
  double max_speed_m_s = 0.01;
  /// Still there: judged again this long after, s ...
  double still_there_after_s = 1.0;
  /// ... having moved at most this, m (a patty at rest moves well under 1 mm).
  double max_drift_m = 0.003;
};

/// The burger on (or off) the grill at one instant, as the flip judge sees it.
struct BurgerOnGrill {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();      ///< burger centre, m, world
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< burger orientation
  double speed_m_s = 0;        ///< burger centre speed, m/s
  bool touches_grill = false;  ///< a burger geom touched the grill in the window before
};

/// Flip: once settled, the burger lies on its other side, at rest on the
/// grill within the landing margins, and is still there (upside down, on the
/// grill, in the margins, barely moved) `still_there_after_s` later.
/// `paper_success` also needs the contact fraction of Section V.
struct FlipVerdict {
  bool success = false;
  bool paper_success = false;
  double top_face_z = 0;   ///< world z of the burger's body z axis (1 right side up, -1 flipped)
  double offset_x_m = 0;   ///< burger centre minus landing target, m, world
  double offset_y_m = 0;
  double contact_fraction = 0;  ///< of the flip segment's duration, burger touching the blade, 0..1
  double speed_m_s = 0;         ///< burger centre speed when judged, m/s
  bool touches_grill = false;   ///< in the window before the judgement
  double height_above_rest_m = 0;  ///< centre z minus (grill top + half the thickness), m
  bool resting = false;  ///< touches the grill, at resting height, slower than max_speed_m_s
  bool still_there_1s = false;  ///< the re-check still_there_after_s later passed
  double drift_1s_m = 0;        ///< how far the centre moved between the two checks, m
  double top_face_z_1s = 0;     ///< top face z at the re-check
  bool touches_grill_1s = false;
  bool collision = false;  ///< a bad contact from the end of the pickup to the end of the run failed it
  std::string message;
  std::string paper_message;
};

/// `settled` is the burger when the flip is judged, `later` the same
/// `still_there_after_s` later; target_xy_W is where it should land, m, world.
FlipVerdict JudgeFlip(const BurgerOnGrill& settled, const BurgerOnGrill& later, const Eigen::Vector2d& target_xy_W,
                      double contact_fraction, const JudgeGeometry& geometry, const FlipCriteria& criteria = {});

/// Translate: the burger stays on the blade and arrives at the target.
struct TranslateVerdict {
  bool success = false;
  double slip_m = 0;          ///< |p_SB(end) - p_SB(start)|, burger centre in the blade frame, m
  double target_error_m = 0;  ///< |p_WB(end) - target|, m
  double max_slip_m = 0.01;
  double max_target_error_m = 0.02;
  bool collision = false;  ///< a bad contact during the leg failed it
  std::string message;
};

TranslateVerdict JudgeTranslate(const Eigen::Vector3d& p_SB_start, const Eigen::Vector3d& p_SB_end,
                                const Eigen::Vector3d& p_WB_end, const Eigen::Vector3d& p_WB_target);

/// The tray's top face: an axis-aligned rectangle in world x-y at height
/// top_z_m (sim/models/kitchen.xml's tray).
struct TrayTop {
  Eigen::Vector2d centre_xy_W = Eigen::Vector2d::Zero();  ///< m, world
  Eigen::Vector2d half_size_m = Eigen::Vector2d::Zero();  ///< half its x and y extents, m
  double top_z_m = 0;                                     ///< world z of the top face, m
};

/// Transfer thresholds.
struct TransferCriteria {
  /// On the tray: the bottom face within this of the tray's top, m. A patty
  /// lying on it sits within a fraction of a millimetre (soft contact); one
  /// still on the blade pressed into the tray sits about a millimetre off,
  /// which this does not catch (touches_blade does), one on its rim or on the
  /// counter is centimetres off.
  double max_height_above_tray_m = 0.003;
  /// Right side up: its top face normal within this of the one it had on the
  /// grill before the transfer, degrees.
  double max_tilt_deg = 30;
  /// At rest: slower than this, m/s.
  double max_speed_m_s = 0.01;
  /// Its centre within this of the spot in x-y, m.
  double spot_tolerance_m = 0.05;
  bool IsValid(std::string* error) const;
};

/// The patty when the transfer is judged, and its contacts over the short
/// window before.
struct BurgerOnTray {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();      ///< burger centre, m, world
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  ///< burger orientation
  double speed_m_s = 0;        ///< burger centre speed, m/s
  bool touches_tray = false;   ///< a burger geom touched the tray in the window
  bool touches_blade = false;  ///< a burger geom touched the blade in the window
};

/// Transfer: the patty rests on the tray's top (its centre over the top face,
/// its bottom on it, touching the tray and off the blade), right side up, at
/// rest, its centre within spot_tolerance_m of the spot in x-y, and no bad
/// contact during the task.
struct TransferVerdict {
  bool success = false;
  bool over_tray = false;  ///< its centre over the tray's top face
  double height_above_tray_m = 0;  ///< bottom face (centre z - thickness / 2) minus the tray top, m
  bool touches_tray = false, touches_blade = false;  ///< in the window before the judgement
  bool on_tray = false;    ///< over it, at its height, touching it, off the blade
  double tilt_deg = 0;     ///< top face normal against the one before the transfer, degrees
  double speed_m_s = 0;    ///< m/s
  Eigen::Vector2d spot_error_W = Eigen::Vector2d::Zero();  ///< centre minus spot, m, world x-y
  double spot_error_m = 0;  ///< |spot_error_W|, m
  bool collision = false;   ///< a bad contact during the task failed it
  std::string message;
};

/// `z_before_W` is the patty's top face normal on the grill before the
/// transfer (unit, world); `spot_xy_W` where its centre should rest, m, world.
TransferVerdict JudgeTransfer(const BurgerOnTray& at_end, const Eigen::Vector3d& z_before_W, const TrayTop& tray,
                              const Eigen::Vector2d& spot_xy_W, const JudgeGeometry& geometry,
                              const TransferCriteria& criteria = {});

/// Fails a verdict for a bad contact in its stage (sim/contacts.h): success
/// (and the paper's flip) false, `collision` true, and `contact` (what
/// touched what, when) appended to the message.
void FailForCollision(const std::string& contact, ScoopVerdict* verdict);
void FailForCollision(const std::string& contact, PickupVerdict* verdict);
void FailForCollision(const std::string& contact, FlipVerdict* verdict);
void FailForCollision(const std::string& contact, TranslateVerdict* verdict);
void FailForCollision(const std::string& contact, TransferVerdict* verdict);

}  // namespace spatula::sim
