#include "planner/world.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/quantities.h"
#include "planner/behaviors.h"
#include "planner/condensed_nlp.h"

namespace spatula::planner {

const char* CostModelName(CostModel c) { return c == CostModel::kPaper ? "paper" : "natural"; }

bool ParseCostModel(const std::string& name, CostModel* out) {
  if (name == "natural") {
    *out = CostModel::kNatural;
  } else if (name == "paper") {
    *out = CostModel::kPaper;
  } else {
    return false;
  }
  return true;
}

Transcription SegmentTranscriptionFor(const PlannerOptions& options, const std::string& segment) {
  if (options.transcription != Transcription::kAuto) return options.transcription;
  // The condensed flip only where its KKT systems would be solved dense.
  const bool dense = UsesDenseKkt(options.solver, CondensedNlp::kNumVars);
  return dense || segment != kFlip ? Transcription::kCondensed : Transcription::kPaper;
}

const char* TranscriptionName(Transcription t) {
  switch (t) {
    case Transcription::kPaper: return "paper";
    case Transcription::kCondensed: return "condensed";
    case Transcription::kAuto: return "auto";
  }
  return "unknown";
}

bool ParseTranscription(const std::string& name, Transcription* out) {
  if (name == "paper") {
    *out = Transcription::kPaper;
  } else if (name == "condensed") {
    *out = Transcription::kCondensed;
  } else if (name == "auto") {
    *out = Transcription::kAuto;
  } else {
    return false;
  }
  return true;
}

bool PlannerWorld::IsValid(std::string* error) const {
  std::ostringstream msg;
  auto range = [&](const char* name, double lo, double hi) {
    if (msg.str().empty() && !(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) {
      msg << name << " = [" << lo << ", " << hi
          << "] m is unset or empty (fill the world from the model: trials::MakePlannerWorld)";
    }
  };
  range("grill_x_range_m", grill_x_range_m[0], grill_x_range_m[1]);
  range("grill_y_range_m", grill_y_range_m[0], grill_y_range_m[1]);
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("site box ") + "xyz"[i];
    range(name.c_str(), site_lower_m[i], site_upper_m[i]);
  }
  *error = msg.str();
  return error->empty();
}

bool PlannerOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string range;  // a quantity's own message (common/quantities.h)
  const bool in_ranges =
      CheckInRange(kNumNodes, num_nodes, &range) && CheckInRange(kOutputRate, epsilon, &range) &&
      CheckInRange(kTimeWeight, time_weight, &range) && CheckInRange(kVelocityWeight, velocity_weight, &range) &&
      CheckInRange(kBladeFriction, mu, &range) &&
      CheckInRange(kScoopPitchRad, scoop_pitch_rad, &range) &&
      CheckInRange(kScoopMaxDurationS, scoop_max_duration_s, &range) &&
      CheckInRange(kScoopApproachM, scoop_approach_m, &range) && CheckInRange(kScoopPressM, scoop_press_m, &range) &&
      CheckInRange(kApproachYawRad, approach_yaw_rad, &range) &&
      (approach_line_band_m == std::numeric_limits<double>::infinity() ||
       CheckInRange(kApproachLineBandM, approach_line_band_m, &range)) &&
      CheckInRange(kFlipContactFraction, flip_contact_fraction, &range);
  const bool capped = flip_max_height_m != std::numeric_limits<double>::infinity();
  if (!in_ranges) {
    msg << range;
  } else if (capped && !CheckInRange(kFlipMaxHeightM, flip_max_height_m, &range)) {
    msg << range << " (or infinite: no cap)";
  } else if (!std::isnan(scoop_contact_pitch_rad) &&
             !(scoop_contact_pitch_rad >= 0 && scoop_contact_pitch_rad <= scoop_pitch_rad)) {
    msg << "scoop_contact_pitch_rad = " << scoop_contact_pitch_rad << " must be NaN (o*_y) or in [0, scoop_pitch_rad = "
        << scoop_pitch_rad << "]";
  } else if (!(std::abs(flip_roll_rad) > 1.5 && std::abs(flip_roll_rad) < 3.5)) {
    msg << "flip_roll_rad = " << flip_roll_rad << " must have magnitude in (1.5, 3.5)";
  } else if (!flip_burger_on_blade_S.allFinite() || flip_burger_on_blade_S.norm() > 0.2) {
    msg << "flip_burger_on_blade_S must be finite and within 0.2 m of the blade centre";
  } else if (!std::isfinite(flip_aim_margin_m)) {
    msg << "flip_aim_margin_m = " << flip_aim_margin_m << " must be finite (<= 0 turns the aim off)";
  } else if (!flip_aim_offset_W.allFinite() || flip_aim_offset_W.norm() > 0.2) {
    msg << "flip_aim_offset_W = (" << flip_aim_offset_W.x() << ", " << flip_aim_offset_W.y()
        << ") m must be finite and within 0.2 m of p_b";
  } else if (!(flip_landing_top_face_z >= -1 && flip_landing_top_face_z < 0)) {
    msg << "flip_landing_top_face_z = " << flip_landing_top_face_z << " must be in [-1, 0) (upside down)";
  } else if (!(flip_release_push_m_s2 >= 0 && std::isfinite(flip_release_push_m_s2))) {
    msg << "flip_release_push_m_s2 = " << flip_release_push_m_s2 << " m/s^2 must be >= 0";
  } else if (!(flip_fall_away_m_s2 >= 0 && std::isfinite(flip_fall_away_m_s2))) {
    msg << "flip_fall_away_m_s2 = " << flip_fall_away_m_s2 << " m/s^2 must be >= 0";
  } else if (max_attempts < 1) {
    msg << "max_attempts = " << max_attempts << " must be >= 1";
  } else {
    std::string solver_error;
    if (!solver.IsValid(&solver_error)) msg << "solver: " << solver_error;
  }
  *error = msg.str();
  return error->empty();
}

}  // namespace spatula::planner
