#include "sim/judges.h"

#include <cmath>
#include <cstdio>

namespace spatula::sim {

double BurgerOverBladeFraction(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, double burger_diameter_m,
                               const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, double blade_length_m,
                               double blade_width_m, int grid) {
  // Sample the disc on a grid in its own plane (cell centres), project each
  // sample into the blade frame along the blade normal and count those over
  // the rectangle.
  const double r = 0.5 * burger_diameter_m;
  const double half_l = 0.5 * blade_length_m, half_w = 0.5 * blade_width_m;
  int inside_disc = 0, over_blade = 0;
  for (int a = 0; a < grid; ++a) {
    for (int b = 0; b < grid; ++b) {
      const double u = r * (-1 + (2 * a + 1.0) / grid), v = r * (-1 + (2 * b + 1.0) / grid);
      if (u * u + v * v > r * r) continue;
      ++inside_disc;
      const Eigen::Vector3d p_W = p_WB + u * R_WB.col(0) + v * R_WB.col(1);
      const Eigen::Vector3d p_S = R_WS.transpose() * (p_W - p_WS);
      if (std::abs(p_S.x()) <= half_l && std::abs(p_S.y()) <= half_w) ++over_blade;
    }
  }
  return inside_disc > 0 ? static_cast<double>(over_blade) / inside_disc : 0.0;
}

ScoopVerdict JudgeScoop(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, double burger_diameter_m,
                        const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS, double blade_length_m,
                        double blade_width_m) {
  ScoopVerdict v;
  v.overlap_fraction =
      BurgerOverBladeFraction(p_WB, R_WB, burger_diameter_m, p_WS, R_WS, blade_length_m, blade_width_m);
  v.p_SB = BurgerInBlade(p_WB, p_WS, R_WS);
  v.success = v.overlap_fraction >= v.threshold;
  char line[200];
  std::snprintf(line, sizeof line, "%.0f %% of the burger over the blade (needs %.0f %%); centre in blade frame (%.3f, %.3f, %.3f) m",
                100 * v.overlap_fraction, 100 * v.threshold, v.p_SB.x(), v.p_SB.y(), v.p_SB.z());
  v.message = line;
  return v;
}

PickupVerdict JudgePickup(bool touches_blade, bool touches_grill, double burger_centre_z_m, double grill_height_m,
                          double burger_thickness_m) {
  PickupVerdict v;
  v.touches_blade = touches_blade;
  v.touches_grill = touches_grill;
  v.bottom_above_grill_m = burger_centre_z_m - grill_height_m - 0.5 * burger_thickness_m;
  v.success = touches_blade && !touches_grill;
  char line[200];
  std::snprintf(line, sizeof line, "burger %s the blade, %s the grill; centre %.1f mm above resting height",
                touches_blade ? "touches" : "does not touch", touches_grill ? "touches" : "is off",
                1e3 * v.bottom_above_grill_m);
  v.message = line;
  return v;
}

FlipVerdict JudgeFlip(const Eigen::Vector3d& p_WB, const Eigen::Matrix3d& R_WB, const Eigen::Vector2d& target_xy_W,
                      double contact_fraction, double speed_m_s, const FlipCriteria& criteria) {
  FlipVerdict v;
  v.top_face_z = R_WB(2, 2);
  v.offset_x_m = p_WB.x() - target_xy_W.x();
  v.offset_y_m = p_WB.y() - target_xy_W.y();
  v.contact_fraction = contact_fraction;
  v.speed_m_s = speed_m_s;
  const bool upside_down = v.top_face_z < criteria.max_top_face_z;
  const bool in_area = std::abs(v.offset_x_m) <= criteria.landing_margin_m &&
                       std::abs(v.offset_y_m) <= criteria.landing_margin_m;
  v.success = upside_down && in_area;
  v.paper_success = v.success && contact_fraction >= criteria.min_contact_fraction;
  char line[256];
  std::snprintf(line, sizeof line,
                "top face z = %+.2f (%s, needs < %.2f); landed (%+.3f, %+.3f) m from the target (%s, margin %.2f m); "
                "speed %.3f m/s",
                v.top_face_z, upside_down ? "upside down" : "not flipped", criteria.max_top_face_z, v.offset_x_m,
                v.offset_y_m, in_area ? "inside" : "outside", criteria.landing_margin_m, speed_m_s);
  v.message = line;
  std::snprintf(line, sizeof line, "%s; burger touched the blade %.0f %% of the flip (needs %.0f %%)",
                v.success ? "landed upside down in the area" : "flip judge failed", 100 * contact_fraction, 100 * criteria.min_contact_fraction);
  v.paper_message = line;
  return v;
}

Eigen::Vector3d BurgerInBlade(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS) {
  return R_WS.transpose() * (p_WB - p_WS);
}

TranslateVerdict JudgeTranslate(const Eigen::Vector3d& p_SB_start, const Eigen::Vector3d& p_SB_end,
                                const Eigen::Vector3d& p_WB_end, const Eigen::Vector3d& p_WB_target) {
  TranslateVerdict v;
  v.slip_m = (p_SB_end - p_SB_start).norm();
  v.target_error_m = (p_WB_end - p_WB_target).norm();
  v.success = v.slip_m <= v.max_slip_m && v.target_error_m <= v.max_target_error_m;
  char line[200];
  std::snprintf(line, sizeof line, "slipped %.1f mm on the blade (max %.0f mm); ended %.1f mm from the target (max %.0f mm)",
                1e3 * v.slip_m, 1e3 * v.max_slip_m, 1e3 * v.target_error_m, 1e3 * v.max_target_error_m);
  v.message = line;
  return v;
}

}  // namespace spatula::sim
