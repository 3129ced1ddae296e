#include "trials/trial_record.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/csv.h"
#include "sim/contacts.h"
#include "sim/judges.h"
#include "trials/plots.h"

namespace spatula::trials {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json BadContacts(const std::vector<sim::BadContact>& contacts) {
  nlohmann::json out = nlohmann::json::array();
  for (const sim::BadContact& c : contacts) {
    out.push_back(
        {{"t_s", c.t_s}, {"robot_geom", c.robot_geom}, {"other_geom", c.other_geom}, {"segment", c.segment}});
  }
  return out;
}

const char* StatusName(FlipTrialResult::Status s) {
  switch (s) {
    case FlipTrialResult::Status::kOk: return "ok";
    case FlipTrialResult::Status::kBadInput: return "bad_input";
    case FlipTrialResult::Status::kPlanFailed: return "plan_failed";
  }
  return "?";
}

nlohmann::json Planning(const std::vector<PlanningReport>& planning) {
  nlohmann::json out = nlohmann::json::array();
  for (const PlanningReport& p : planning) {
    nlohmann::json entry = {{"name", p.name},
                            {"status", p.status},
                            {"success", p.success},
                            {"iterations", p.iterations},
                            {"solve_time_s", p.solve_time_s},
                            {"duration_s", p.duration_s},
                            {"warm_started", p.warm_started}};
    if (!p.transcription.empty()) entry["transcription"] = p.transcription;
    if (!p.linear_solver.empty()) entry["linear_solver"] = p.linear_solver;
    out.push_back(entry);
  }
  return out;
}

nlohmann::json Stats(const sim::TrackingStats& s) {
  return {{"max_joint_error_rad", s.max_joint_error_rad}, {"rms_joint_error_rad", s.rms_joint_error_rad},
          {"max_blade_error_m", s.max_site_error_m},      {"rms_blade_error_m", s.rms_site_error_m},
          {"steps", s.steps},                             {"saturated_steps", s.saturated_steps}};
}

nlohmann::json ScoopJson(const sim::ScoopVerdict& v) {
  return {{"success", v.success},
          {"overlap_fraction", v.overlap_fraction},
          {"p_SB_m", Vec(v.p_SB)},
          {"touches_blade", v.touches_blade},
          {"gap_above_blade_m", v.gap_above_blade_m},
          {"collision", v.collision},
          {"message", v.message}};
}

nlohmann::json PickupJson(const sim::PickupVerdict& v) {
  return {{"success", v.success},
          {"touches_blade", v.touches_blade},
          {"touches_grill", v.touches_grill},
          {"bottom_above_grill_m", v.bottom_above_grill_m},
          {"tilt_deg", v.tilt_deg},
          {"collision", v.collision},
          {"message", v.message}};
}

nlohmann::json FlipJson(const sim::FlipVerdict& f, const sim::FlipEvents& e) {
  return {{"success", f.success},
          {"top_face_z", f.top_face_z},
          {"offset_x_m", f.offset_x_m},
          {"offset_y_m", f.offset_y_m},
          {"speed_m_s", f.speed_m_s},
          {"contact_fraction", f.contact_fraction},
          {"touches_grill", f.touches_grill},
          {"height_above_rest_m", f.height_above_rest_m},
          {"resting", f.resting},
          {"still_there_1s", f.still_there_1s},
          {"drift_1s_m", f.drift_1s_m},
          {"top_face_z_1s", f.top_face_z_1s},
          {"touches_grill_1s", f.touches_grill_1s},
          {"collision", f.collision},
          {"message", f.message},
          {"last_blade_contact_s", e.last_blade_contact_s},
          {"landing_s", e.landing_s},
          {"p_WB_landing_m", Vec(e.p_WB_landing)},
          {"top_face_z_landing", e.top_face_z_landing},
          {"max_height_m", e.max_height_m}};
}

TrialFailure StatusFailure(FlipTrialResult::Status status, const std::string& message) {
  return {status == FlipTrialResult::Status::kBadInput ? "input" : "planning", message};
}

}  // namespace

TrialFailure FirstFailure(const FlipTrialResult& r) {
  if (r.status != FlipTrialResult::Status::kOk) return StatusFailure(r.status, r.message);
  struct StageVerdict {
    const char* name;
    bool success, collision;
    const std::string& message;
  };
  const StageVerdict stages[] = {{"scoop", r.scoop.success, r.scoop.collision, r.scoop.message},
                                 {"pickup", r.pickup.success, r.pickup.collision, r.pickup.message},
                                 {"flip", r.flip.success, r.flip.collision, r.flip.message}};
  // No earlier stage had a bad contact, so the log's first (it is in time
  // order) is the one that failed this stage.
  for (const StageVerdict& s : stages) {
    if (s.collision && !r.bad_contacts.empty()) {
      return {"collision", std::string("in the ") + s.name + ": " + sim::DescribeBadContact(r.bad_contacts[0])};
    }
    if (!s.success) return {s.name, s.message};
  }
  if (!r.bad_contacts.empty()) return {"collision", sim::DescribeBadContact(r.bad_contacts[0])};
  return {};
}

TrialFailure FirstFailure(const TranslateTrialResult& r) {
  if (r.status != FlipTrialResult::Status::kOk) return StatusFailure(r.status, r.message);
  for (size_t k = 0; k < r.legs.size(); ++k) {
    const sim::TranslateVerdict& v = r.legs[k].verdict;
    const std::string leg = "leg " + std::to_string(k + 1);
    if (v.collision && !r.bad_contacts.empty()) {
      return {"collision", "in " + leg + ": " + sim::DescribeBadContact(r.bad_contacts[0])};
    }
    if (!v.success) return {"translate", leg + ": " + v.message};
  }
  if (!r.bad_contacts.empty()) return {"collision", sim::DescribeBadContact(r.bad_contacts[0])};
  return {};
}

nlohmann::json TrialResultToJson(const FlipTrialResult& r) {
  nlohmann::json j;
  j["planner"] = r.planner;
  j["true"] = Vec(r.burger_true_W);
  // What the planner got: the camera's detection (the truth with
  // --no-vision); null when the camera found no burger.
  j["detected"] = r.burger_planned_W ? Vec(*r.burger_planned_W) : nlohmann::json();
  j["located_by_camera"] = r.located_by_camera;
  j["belief"] = BeliefToJson(r.belief);
  j["vision"] = r.locate_message;
  j["status"] = StatusName(r.status);
  j["message"] = r.message;
  j["burger_seated_before_flip"] = r.burger_seated;
  j["planning"] = Planning(r.planning);
  // Every solve the trial made, and the forward model's simulations, apart.
  j["planning_time_s"] = {{"plan_s", r.plan_solve_time_s},
                          {"landing_aim_replans_s", r.landing_aim.solve_time_s},
                          {"total_s", r.total_solve_time_s()},
                          {"forward_model_s", r.landing_aim.forward_model_s}};
  {
    const LandingAimReport& a = r.landing_aim;
    nlohmann::json aim = {{"ran", a.ran}, {"replans", a.replans}, {"aim_offset_m", {a.aim_offset_W.x(), a.aim_offset_W.y()}},
                          {"p_SB_after_pickup_m", Vec(a.p_SB_after_pickup)}, {"wall_time_s", a.wall_time_s},
                          {"solve_time_s", a.solve_time_s}, {"forward_model_s", a.forward_model_s},
                          {"message", a.message}};
    aim["predicted_miss_m"] = nlohmann::json::array();
    for (size_t k = 0; k < a.predicted_miss_W.size(); ++k) {
      aim["predicted_miss_m"].push_back({{"x", a.predicted_miss_W[k].x()}, {"y", a.predicted_miss_W[k].y()},
                                         {"flipped", static_cast<bool>(a.predicted_flipped[k])}});
    }
    j["landing_aim"] = aim;
  }
  if (r.judged_scoop) j["scoop"] = ScoopJson(r.scoop);
  if (r.judged_pickup) j["pickup"] = PickupJson(r.pickup);
  if (r.judged_flip) {
    j["flip"] = FlipJson(r.flip, r.flip_events);
    j["flip_paper"] = {{"success", r.flip.paper_success}, {"contact_fraction", r.flip.contact_fraction},
                       {"message", r.flip.paper_message}};
  }
  if (r.status == FlipTrialResult::Status::kOk) {
    nlohmann::json t = Stats(r.tracking.overall);
    t["message"] = r.tracking.message;
    for (size_t k = 0; k < r.segments.size() && k < r.tracking.per_segment.size(); ++k) {
      nlohmann::json s = Stats(r.tracking.per_segment[k]);
      s["name"] = r.segments[k].name;
      s["start_s"] = r.segments[k].start_s;
      s["duration_s"] = r.segments[k].duration_s;
      t["segments"].push_back(s);
    }
    t["saturated_steps_per_joint"] = r.tracking.saturated_steps_per_joint;
    j["tracking"] = t;
  }
  j["bad_contacts"] = BadContacts(r.bad_contacts);
  if (r.status == FlipTrialResult::Status::kOk) {
    // Table I's count: each stage only after the one before it succeeded.
    const bool scoop = r.judged_scoop && r.scoop.success;
    const bool pickup = scoop && r.judged_pickup && r.pickup.success;
    const bool flip = pickup && r.judged_flip && r.flip.success;
    j["chain"] = {{"scoop", scoop}, {"pickup", pickup}, {"flip", flip},
                  {"flip_paper", flip && r.flip.paper_success}};
  }
  const TrialFailure failure = FirstFailure(r);
  j["failed_stage"] = failure.stage.empty() ? nlohmann::json() : nlohmann::json(failure.stage);
  j["failure"] = failure.why.empty() ? nlohmann::json() : nlohmann::json(failure.why);
  return j;
}

std::string TrackRecordsCsv(const sim::TrackingResult& tracking, const std::vector<sim::TrajectorySegment>& segments) {
  std::ostringstream csv;
    csv << "t_s,segment,q_err_max_rad,site_x,site_y,site_z,site_x_des,site_y_des,site_z_des,site_zaxis_z,"
           "burger_x,burger_y,burger_z,burger_zaxis_z,burger_vx,burger_vy,burger_vz,p_SB_x,p_SB_y,p_SB_z\n";
    for (const sim::TrackRecord& rec : tracking.records) {
      const Eigen::Vector3d p_SB = sim::BurgerInBlade(rec.p_WB, rec.p_WS, rec.R_WS);
      csv << fmt::format(
          "{:.3f},{},{:.5f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},"
          "{:.3f},{:.4f},{:.4f},{:.4f}\n",
          rec.t_s, CsvField(segments[rec.segment].name), (rec.q_desired - rec.q).cwiseAbs().maxCoeff(), rec.p_WS.x(),
          rec.p_WS.y(), rec.p_WS.z(), rec.p_WS_desired.x(), rec.p_WS_desired.y(), rec.p_WS_desired.z(),
          rec.R_WS(2, 2), rec.p_WB.x(), rec.p_WB.y(), rec.p_WB.z(), rec.R_WB(2, 2), rec.v_WB.x(), rec.v_WB.y(),
          rec.v_WB.z(), p_SB.x(), p_SB.y(), p_SB.z());
    }
  return csv.str();
}

nlohmann::json TranslateTrialResultToJson(const TranslateTrialResult& r) {
  nlohmann::json j;
  j["status"] = StatusName(r.status);
  j["message"] = r.message;
  j["planner_mu"] = r.planner_mu;
  j["belief"] = BeliefToJson(r.belief);
  j["planning"] = Planning(r.planning);
  j["planning_time_s"] = {{"plan_s", r.total_solve_time_s()}, {"total_s", r.total_solve_time_s()}};
  j["legs"] = nlohmann::json::array();
  for (size_t k = 0; k < r.legs.size(); ++k) {
    const TranslateLeg& leg = r.legs[k];
    j["legs"].push_back({{"leg", k + 1},
                         {"from", Vec(leg.from_W)},
                         {"to", Vec(leg.to_W)},
                         {"success", leg.verdict.success},
                         {"collision", leg.verdict.collision},
                         {"slip_m", leg.verdict.slip_m},
                         {"target_error_m", leg.verdict.target_error_m},
                         {"message", leg.verdict.message},
                         {"max_blade_error_m", leg.max_blade_error_m},
                         {"rms_blade_error_m", leg.rms_blade_error_m}});
  }
  j["legs_passed"] = r.legs_passed;
  j["bad_contacts"] = BadContacts(r.bad_contacts);
  const TrialFailure failure = FirstFailure(r);
  j["failed_stage"] = failure.stage.empty() ? nlohmann::json() : nlohmann::json(failure.stage);
  j["failure"] = failure.why.empty() ? nlohmann::json() : nlohmann::json(failure.why);
  return j;
}

void WriteTrialPlots(const std::string& dir, const sim::TrackingResult& tracking,
                     const std::vector<sim::TrajectorySegment>& segments, const std::string& title,
                     nlohmann::json* record) {
  std::string error;
  const std::string csv = dir + "/records.csv";
  if (!WriteFileAtomically(csv, TrackRecordsCsv(tracking, segments), &error)) {
    (*record)["frames_error"] = error;
    return;
  }
  if (!RunPlotScript("plot_trial.py", {csv, dir + "/fig7.png", title}, &error)) (*record)["frames_error"] = error;
}

}  // namespace spatula::trials
