#pragma once

#include <string>

#include <Eigen/Core>

namespace spatula::sim {

/// Success definitions of the paper's Section V, each a pure function of
/// what the simulator measured. World frame W, blade (spatula site) frame S:
/// x toward the tip, z the blade normal; burger body frame B: z the top face normal.

/// Scoop: at least half of the burger is over the spatula after the scoop.
struct ScoopVerdict {
  bool success = false;
  double overlap_fraction = 0;  ///< share of the burger's area over the blade, 0..1
  double threshold = 0.5;
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();  ///< burger centre in the blade frame, m
  std::string message;
};

/// Fraction of the burger disc's area (diameter `burger_diameter_m`, centre
/// p_WB, normal R_WB.col(2)) that lies over the blade rectangle (length
/// `blade_length_m` along S x, width `blade_width_m` along S y) when
/// projected along the blade normal; `grid` x `grid` samples on the disc.
double BurgerOverBladeFraction(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, double burger_diameter_m,
                               const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, double blade_length_m,
                               double blade_width_m, int grid = 100);

ScoopVerdict JudgeScoop(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, double burger_diameter_m,
                        const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, double blade_length_m,
                        double blade_width_m);

/// Pickup: the spatula separated the burger from the grill: over the last
/// 0.1 s of the pickup (sim/trial.cc) the burger touched the blade and no
/// grill geom.
struct PickupVerdict {
  bool success = false;
  bool touches_grill = false;
  bool touches_blade = false;
  double bottom_above_grill_m = 0;  ///< burger centre height above the grill minus half its thickness, m
  std::string message;
};

PickupVerdict JudgePickup(bool touches_blade, bool touches_grill, double burger_centre_z_m, double grill_height_m,
                          double burger_thickness_m);

/// Flip thresholds (Section V; the 0.9 is ours: within 26 degrees of upside down).
struct FlipCriteria {
  double max_top_face_z = -0.9;       ///< world z of the burger's body z axis must be below this
  double landing_margin_m = 0.05;     ///< |x - x_target| and |y - y_target| at most this, m
  double min_contact_fraction = 0.6;  ///< paper's verdict only: share of the flip touching the blade
};

/// Flip: once settled, the burger lies on its other side within the landing
/// margins. `paper_success` also needs the contact fraction of Section V.
struct FlipVerdict {
  bool success = false;
  bool paper_success = false;
  double top_face_z = 0;   ///< world z of the burger's body z axis (1 right side up, -1 flipped)
  double offset_x_m = 0;   ///< burger centre minus landing target, m, world
  double offset_y_m = 0;
  double contact_fraction = 0;  ///< of the flip segment's duration, burger touching the blade, 0..1
  double speed_m_s = 0;         ///< burger centre speed when judged, m/s
  std::string message;
  std::string paper_message;
};

FlipVerdict JudgeFlip(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, const Eigen::Vector2d& target_xy_W,
                      double contact_fraction, double speed_m_s, const FlipCriteria& criteria = {});

/// Translate: the burger stays on the blade and arrives at the target.
struct TranslateVerdict {
  bool success = false;
  double slip_m = 0;          ///< |p_SB(end) - p_SB(start)|, burger centre in the blade frame, m
  double target_error_m = 0;  ///< |p_WB(end) - target|, m
  double max_slip_m = 0.01;
  double max_target_error_m = 0.02;
  std::string message;
};

/// Burger centre in the blade frame, m: R_WS^T (p_WB - p_WS).
Eigen::Vector3d BurgerInBlade(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS);

TranslateVerdict JudgeTranslate(const Eigen::Vector3d& p_SB_start, const Eigen::Vector3d& p_SB_end,
                                const Eigen::Vector3d& p_WB_end, const Eigen::Vector3d& p_WB_target);

}  // namespace spatula::sim
