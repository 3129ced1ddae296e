#include "sim/judges.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace spatula::sim {
namespace {

// Millimetres for a "%.1f" in a message, without a "-0.0" for a tiny negative.
double Mm(double m) {
  const double mm = 1e3 * m;
  return std::abs(mm) < 0.05 ? 0.0 : mm;
}

bool InMargin(const Eigen::Vector3d& p_WB, const Eigen::Vector2d& target_xy_W, double margin_m) {
  return std::abs(p_WB.x() - target_xy_W.x()) <= margin_m && std::abs(p_WB.y() - target_xy_W.y()) <= margin_m;
}

}  // namespace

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

Eigen::Vector3d BurgerInBlade(const Eigen::Vector3d& p_WB, const Eigen::Vector3d& p_WS, const Eigen::Matrix3d& R_WS) {
  return R_WS.transpose() * (p_WB - p_WS);
}

double BurgerGapAboveBlade(const Eigen::Vector3d& p_SB, const JudgeGeometry& geometry) {
  return p_SB.z() - 0.5 * geometry.blade_thickness_m - 0.5 * geometry.burger_thickness_m;
}

double BurgerTiltFromBladeDeg(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WS) {
  const double c = std::clamp(R_WB.col(2).dot(R_WS.col(2)), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

ScoopVerdict JudgeScoop(const BurgerAndBlade& m, const JudgeGeometry& g, const ScoopCriteria& criteria) {
  ScoopVerdict v;
  v.threshold = criteria.min_overlap_fraction;
  v.overlap_fraction = BurgerOverBladeFraction(m.p_WB, m.R_WB, g.burger_diameter_m, m.p_WS, m.R_WS, g.blade_length_m,
                                               g.blade_width_m);
  v.p_SB = BurgerInBlade(m.p_WB, m.p_WS, m.R_WS);
  v.touches_blade = m.touches_blade;
  v.gap_above_blade_m = BurgerGapAboveBlade(v.p_SB, g);
  // Over the blade is not enough: a patty shoved along above the blade's
  // plane, or lying on the grill under a blade lifted over it, has not been
  // scooped. It must lie on the blade.
  const bool over = v.overlap_fraction >= v.threshold;
  const bool on_blade = v.touches_blade && std::abs(v.gap_above_blade_m) <= criteria.max_gap_above_blade_m;
  v.success = over && on_blade;
  char line[320];
  std::snprintf(line, sizeof line,
                "%.0f %% of the burger over the blade (needs %.0f %%); %s the blade, bottom %.1f mm above its top "
                "face (needs within %.1f mm): %s; centre in blade frame (%.3f, %.3f, %.3f) m",
                100 * v.overlap_fraction, 100 * v.threshold, v.touches_blade ? "touches" : "does not touch",
                Mm(v.gap_above_blade_m), 1e3 * criteria.max_gap_above_blade_m,
                on_blade ? "resting on the blade" : "not resting on the blade", v.p_SB.x(), v.p_SB.y(), v.p_SB.z());
  v.message = line;
  return v;
}

PickupVerdict JudgePickup(const BurgerAndBlade& m, const JudgeGeometry& g, const PickupCriteria& criteria) {
  PickupVerdict v;
  v.touches_blade = m.touches_blade;
  v.touches_grill = m.touches_grill;
  v.bottom_above_grill_m = m.p_WB.z() - g.grill_height_m - 0.5 * g.burger_thickness_m;
  v.tilt_deg = BurgerTiltFromBladeDeg(m.R_WB, m.R_WS);
  const bool seated = v.tilt_deg < criteria.max_tilt_deg;
  v.success = v.touches_blade && !v.touches_grill && seated;
  char line[256];
  std::snprintf(line, sizeof line,
                "burger %s the blade, %s the grill, tilted %.1f deg from the blade normal (%s, needs < %.0f deg); "
                "centre %.1f mm above resting height",
                v.touches_blade ? "touches" : "does not touch", v.touches_grill ? "touches" : "is off", v.tilt_deg,
                seated ? "seated" : "not seated", criteria.max_tilt_deg, 1e3 * v.bottom_above_grill_m);
  v.message = line;
  return v;
}

FlipVerdict JudgeFlip(const BurgerOnGrill& settled, const BurgerOnGrill& later, const Eigen::Vector2d& target_xy_W,
                      double contact_fraction, const JudgeGeometry& g, const FlipCriteria& criteria) {
  FlipVerdict v;
  v.top_face_z = settled.R_WB(2, 2);
  v.offset_x_m = settled.p_WB.x() - target_xy_W.x();
  v.offset_y_m = settled.p_WB.y() - target_xy_W.y();
  v.contact_fraction = contact_fraction;
  v.speed_m_s = settled.speed_m_s;
  v.touches_grill = settled.touches_grill;
  const double rest_z = g.grill_height_m + 0.5 * g.burger_thickness_m;
  v.height_above_rest_m = settled.p_WB.z() - rest_z;
  const bool upside_down = v.top_face_z < criteria.max_top_face_z;
  const bool in_area = InMargin(settled.p_WB, target_xy_W, criteria.landing_margin_m);
  // At rest on the grill: touching it, flat at its resting height (not on
  // its rim, on the tray or counter, or on top of something), not sliding.
  v.resting = v.touches_grill && std::abs(v.height_above_rest_m) <= criteria.max_height_above_rest_m &&
              v.speed_m_s < criteria.max_speed_m_s;
  // Still there a moment later: a person would not call a patty that then
  // slides off or tips over flipped.
  v.top_face_z_1s = later.R_WB(2, 2);
  v.touches_grill_1s = later.touches_grill;
  v.drift_1s_m = (later.p_WB - settled.p_WB).norm();
  const bool later_in_area = InMargin(later.p_WB, target_xy_W, criteria.landing_margin_m);
  v.still_there_1s = v.top_face_z_1s < criteria.max_top_face_z && v.touches_grill_1s && later_in_area &&
                     v.drift_1s_m <= criteria.max_drift_m;
  v.success = upside_down && in_area && v.resting && v.still_there_1s;
  v.paper_success = v.success && contact_fraction >= criteria.min_contact_fraction;
  char line[640];
  std::snprintf(line, sizeof line,
                "top face z = %+.2f (%s, needs < %.2f); landed (%+.3f, %+.3f) m from the target (%s, margin %.2f m); "
                "%s the grill, centre %+.1f mm from its resting height (needs within %.1f mm), speed %.3f m/s "
                "(needs < %.3f): %s; %.1f s later %s (top face z %+.2f, %s the grill, %s the margin, moved %.1f mm, "
                "needs <= %.1f mm)",
                v.top_face_z, upside_down ? "upside down" : "not flipped", criteria.max_top_face_z, v.offset_x_m,
                v.offset_y_m, in_area ? "inside" : "outside", criteria.landing_margin_m,
                v.touches_grill ? "on" : "off", Mm(v.height_above_rest_m), 1e3 * criteria.max_height_above_rest_m,
                v.speed_m_s, criteria.max_speed_m_s, v.resting ? "at rest" : "not at rest",
                criteria.still_there_after_s, v.still_there_1s ? "still there" : "not still there", v.top_face_z_1s,
                v.touches_grill_1s ? "on" : "off", later_in_area ? "inside" : "outside", 1e3 * v.drift_1s_m,
                1e3 * criteria.max_drift_m);
  v.message = line;
  std::snprintf(line, sizeof line, "%s; burger touched the blade %.0f %% of the flip (needs %.0f %%)",
                v.success ? "landed upside down at rest in the area" : "flip judge failed", 100 * contact_fraction,
                100 * criteria.min_contact_fraction);
  v.paper_message = line;
  return v;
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

bool TransferCriteria::IsValid(std::string* error) const {
  char line[160] = "";
  if (!(max_height_above_tray_m > 0 && max_height_above_tray_m <= 0.05)) {
    std::snprintf(line, sizeof line, "transfer max_height_above_tray_m = %g m must be in (0, 0.05]",
                  max_height_above_tray_m);
  } else if (!(max_tilt_deg > 0 && max_tilt_deg < 180)) {
    std::snprintf(line, sizeof line, "transfer max_tilt_deg = %g must be in (0, 180)", max_tilt_deg);
  } else if (!(max_speed_m_s > 0 && std::isfinite(max_speed_m_s))) {
    std::snprintf(line, sizeof line, "transfer max_speed_m_s = %g m/s must be > 0", max_speed_m_s);
  } else if (!(spot_tolerance_m > 0 && std::isfinite(spot_tolerance_m))) {
    std::snprintf(line, sizeof line, "transfer spot_tolerance_m = %g m must be > 0", spot_tolerance_m);
  }
  if (error) *error = line;
  return line[0] == '\0';
}

TransferVerdict JudgeTransfer(const BurgerOnTray& m, const Eigen::Vector3d& z_before_W, const TrayTop& tray,
                              const Eigen::Vector2d& spot_xy_W, const JudgeGeometry& g,
                              const TransferCriteria& criteria) {
  TransferVerdict v;
  const Eigen::Vector2d from_centre = m.p_WB.head<2>() - tray.centre_xy_W;
  v.over_tray = std::abs(from_centre.x()) <= tray.half_size_m.x() && std::abs(from_centre.y()) <= tray.half_size_m.y();
  v.height_above_tray_m = m.p_WB.z() - 0.5 * g.burger_thickness_m - tray.top_z_m;
  v.touches_tray = m.touches_tray;
  v.touches_blade = m.touches_blade;
  // Resting on the tray: over its top face, at its height, touching it and
  // no longer on the blade (a patty on a blade pressed onto the tray is over
  // it and at its height too).
  v.on_tray = v.over_tray && std::abs(v.height_above_tray_m) <= criteria.max_height_above_tray_m &&
              v.touches_tray && !v.touches_blade;
  v.tilt_deg = std::acos(std::clamp(m.R_WB.col(2).dot(z_before_W.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
  const bool upright = v.tilt_deg <= criteria.max_tilt_deg;
  v.speed_m_s = m.speed_m_s;
  const bool at_rest = v.speed_m_s < criteria.max_speed_m_s;
  v.spot_error_W = m.p_WB.head<2>() - spot_xy_W;
  v.spot_error_m = v.spot_error_W.norm();
  const bool at_spot = v.spot_error_m <= criteria.spot_tolerance_m;
  v.success = v.on_tray && upright && at_rest && at_spot;
  char line[640];
  std::snprintf(line, sizeof line,
                "%s: centre (%.3f, %.3f) m %s the tray's top face, bottom %+.1f mm from its top (needs within "
                "%.1f mm), %s the tray, %s the blade; tilted %.1f deg from its pose on the grill (%s, needs <= "
                "%.0f deg); speed %.3f m/s (%s, needs < %.3f); %.1f mm from the spot (%+.3f, %+.3f) (%s, needs "
                "<= %.0f mm)",
                v.success ? "set down" : "not set down", m.p_WB.x(), m.p_WB.y(), v.over_tray ? "over" : "not over",
                Mm(v.height_above_tray_m), 1e3 * criteria.max_height_above_tray_m,
                v.touches_tray ? "touches" : "does not touch", v.touches_blade ? "still on" : "off", v.tilt_deg,
                upright ? "right side up" : "not right side up", criteria.max_tilt_deg, v.speed_m_s,
                at_rest ? "at rest" : "moving", criteria.max_speed_m_s, 1e3 * v.spot_error_m, v.spot_error_W.x(),
                v.spot_error_W.y(), at_spot ? "at the spot" : "off the spot", 1e3 * criteria.spot_tolerance_m);
  v.message = line;
  return v;
}

void FailForCollision(const std::string& contact, ScoopVerdict* v) {
  v->success = false;
  v->collision = true;
  v->message += "; collision: " + contact;
}

void FailForCollision(const std::string& contact, PickupVerdict* v) {
  v->success = false;
  v->collision = true;
  v->message += "; collision: " + contact;
}

void FailForCollision(const std::string& contact, FlipVerdict* v) {
  v->success = false;
  v->paper_success = false;
  v->collision = true;
  v->message += "; collision: " + contact;
  v->paper_message += "; collision: " + contact;
}

void FailForCollision(const std::string& contact, TranslateVerdict* v) {
  v->success = false;
  v->collision = true;
  v->message += "; collision: " + contact;
}

void FailForCollision(const std::string& contact, TransferVerdict* v) {
  v->success = false;
  v->collision = true;
  v->message += "; collision: " + contact;
}

}  // namespace spatula::sim
