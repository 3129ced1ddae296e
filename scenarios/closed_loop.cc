#include "scenarios/closed_loop.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <unistd.h>

#include <vector>

#include "sim/contacts.h"
#include "sim/planner_world.h"
#include "sim/renderer.h"
#include "vision/burger_detector.h"
#include "vision/overlay.h"

namespace spatula::scenarios {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json Stats(const sim::TrackingStats& s) {
  return {{"max_joint_error_rad", s.max_joint_error_rad}, {"rms_joint_error_rad", s.rms_joint_error_rad},
          {"max_blade_error_m", s.max_site_error_m},      {"rms_blade_error_m", s.rms_site_error_m},
          {"steps", s.steps},                             {"saturated_steps", s.saturated_steps}};
}

}  // namespace

decltype(sim::TrialOptions::locate_burger) MakeCameraLocator(const std::string& frames_dir) {
  const std::string frames = frames_dir;
  return [frames](const mjModel* m, mjData* d, const sim::KitchenLayout& layout,
                                     Eigen::Vector3d* p_b, std::string* message) {
      mj_forward(m, d);
      sim::RendererResult made = sim::Renderer::Create(m);
      if (!made.renderer) {
        *message = made.message;
        return false;
      }
      const sim::RenderResult frame = made.renderer->Render(m, d, sim::kOverheadCameraName);
      if (!frame.ok()) {
        *message = frame.message;
        return false;
      }
      const double thickness = sim::BurgerParamsFromModel(m).thickness_m;
      vision::DetectorOptions detector;
      detector.top_face_height_m = layout.grill_height_m + thickness;
      const vision::DetectionResult found = vision::DetectBurgers(frame.image, frame.camera, detector);
      *message = found.message;
      if (!frames.empty()) {
        std::string error;
        std::filesystem::create_directories(frames);
        sim::WritePng(frame.image, frames + "/overhead.png", &error);
        sim::WritePng(vision::OverlayDetections(frame.image, frame.camera, found, {}), frames + "/detection.png",
                      &error);
      }
      if (found.burgers.size() != 1) {
        if (!found.burgers.empty()) *message = "expected one burger, found " + std::to_string(found.burgers.size());
        return false;
      }
      *p_b = found.burgers[0].p_W - Eigen::Vector3d(0, 0, thickness);
      return true;
    };
}

FrameSaver::FrameSaver(std::string dir) : dir_(std::move(dir)) {}
FrameSaver::~FrameSaver() = default;

void FrameSaver::Save(const std::string& segment, const mjModel* m, mjData* d) {
  if (dir_.empty()) return;
  if (!renderer_) {
    sim::RendererResult made = sim::Renderer::Create(m);
    if (!made.renderer) {
      error_ = made.message;
      dir_.clear();
      return;
    }
    renderer_ = std::move(made.renderer);
  }
  mj_forward(m, d);
  char name[64];
  std::snprintf(name, sizeof name, "%02d_after_%s", count_++, segment.c_str());
  for (const char* camera : {"side", sim::kOverheadCameraName}) {
    if (mj_name2id(m, mjOBJ_CAMERA, camera) < 0) continue;
    const sim::RenderResult frame = renderer_->Render(m, d, camera);
    if (frame.ok()) sim::WritePng(frame.image, dir_ + "/" + name + "_" + camera + ".png", &error_);
  }
}

nlohmann::json TrialResultToJson(const sim::TrialResult& r) {
  nlohmann::json j;
  j["true"] = Vec(r.burger_true_W);
  j["detected"] = Vec(r.burger_planned_W);  // what the planner got (the truth with --no-vision)
  j["vision"] = r.locate_message;
  j["status"] = r.status == sim::TrialResult::Status::kOk ? "ok" : "plan_failed";
  j["message"] = r.message;
  j["burger_seated_before_flip"] = r.burger_seated;
  for (const sim::PlanningReport& p : r.planning) {
    j["planning"].push_back({{"name", p.name}, {"status", p.status}, {"success", p.success},
                             {"solve_time_s", p.solve_time_s}, {"duration_s", p.duration_s}});
  }
  {
    const sim::LandingAimReport& a = r.landing_aim;
    nlohmann::json aim = {{"ran", a.ran}, {"replans", a.replans}, {"aim_offset_m", {a.aim_offset_W.x(), a.aim_offset_W.y()}},
                          {"p_SB_after_pickup_m", Vec(a.p_SB_after_pickup)}, {"wall_time_s", a.wall_time_s},
                          {"message", a.message}};
    aim["predicted_miss_m"] = nlohmann::json::array();
    for (size_t k = 0; k < a.predicted_miss_W.size(); ++k) {
      aim["predicted_miss_m"].push_back({{"x", a.predicted_miss_W[k].x()}, {"y", a.predicted_miss_W[k].y()},
                                         {"flipped", static_cast<bool>(a.predicted_flipped[k])}});
    }
    j["landing_aim"] = aim;
  }
  if (r.judged_scoop) {
    j["scoop"] = {{"success", r.scoop.success}, {"overlap_fraction", r.scoop.overlap_fraction},
                  {"p_SB_m", Vec(r.scoop.p_SB)}, {"message", r.scoop.message}};
  }
  if (r.judged_pickup) {
    j["pickup"] = {{"success", r.pickup.success}, {"touches_blade", r.pickup.touches_blade},
                   {"touches_grill", r.pickup.touches_grill},
                   {"bottom_above_grill_m", r.pickup.bottom_above_grill_m}, {"message", r.pickup.message}};
  }
  if (r.judged_flip) {
    const sim::FlipVerdict& f = r.flip;
    const sim::FlipEvents& e = r.flip_events;
    j["flip"] = {{"success", f.success}, {"top_face_z", f.top_face_z}, {"offset_x_m", f.offset_x_m},
                 {"offset_y_m", f.offset_y_m}, {"speed_m_s", f.speed_m_s},
                 {"contact_fraction", f.contact_fraction}, {"message", f.message},
                 {"last_blade_contact_s", e.last_blade_contact_s}, {"landing_s", e.landing_s},
                 {"p_WB_landing_m", Vec(e.p_WB_landing)}, {"top_face_z_landing", e.top_face_z_landing},
                 {"max_height_m", e.max_height_m}};
    j["flip_paper"] = {{"success", f.paper_success}, {"contact_fraction", f.contact_fraction},
                       {"message", f.paper_message}};
  }
  if (r.status == sim::TrialResult::Status::kOk) {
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
  j["bad_contacts"] = nlohmann::json::array();
  for (const sim::BadContact& c : r.bad_contacts) {
    j["bad_contacts"].push_back({{"t_s", c.t_s}, {"robot_geom", c.robot_geom}, {"other_geom", c.other_geom}});
  }
  return j;
}

std::string TrackRecordsCsv(const sim::TrialResult& r) {
  std::ostringstream csv;
    csv << "t_s,segment,q_err_max_rad,site_x,site_y,site_z,site_x_des,site_y_des,site_z_des,site_zaxis_z,"
           "burger_x,burger_y,burger_z,burger_zaxis_z,burger_vx,burger_vy,burger_vz,p_SB_x,p_SB_y,p_SB_z\n";
    for (const sim::TrackRecord& rec : r.tracking.records) {
      const Eigen::Vector3d p_SB = sim::BurgerInBlade(rec.p_WB, rec.p_WS, rec.R_WS);
      char line[512];
      std::snprintf(line, sizeof line,
                    "%.3f,%s,%.5f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f\n",
                    rec.t_s, r.segments[rec.segment].name.c_str(), (rec.q_desired - rec.q).cwiseAbs().maxCoeff(),
                    rec.p_WS.x(), rec.p_WS.y(), rec.p_WS.z(), rec.p_WS_desired.x(), rec.p_WS_desired.y(),
                    rec.p_WS_desired.z(), rec.R_WS(2, 2), rec.p_WB.x(), rec.p_WB.y(), rec.p_WB.z(), rec.R_WB(2, 2),
                    rec.v_WB.x(), rec.v_WB.y(), rec.v_WB.z(), p_SB.x(), p_SB.y(), p_SB.z());
      csv << line;
    }
  return csv.str();
}

bool RunPlotScript(const std::string& script, const std::vector<std::string>& args, std::string* error) {
  // Debian's interpreter, which python3-matplotlib is installed for (a
  // python3 earlier on PATH may lack it).
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = std::string(python) + " '" + (std::filesystem::path(SPATULA_SOURCE_DIR) / "scenarios" / "plots" / script).string() + "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) {
    *error = "cannot run python3";
    return false;
  }
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = ::pclose(pipe);
  if (status != 0) {
    *error = script + " failed: " + output;
    return false;
  }
  return true;
}

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      if (error) *error = "cannot write " + tmp;
      std::remove(tmp.c_str());
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    if (error) *error = "cannot rename " + tmp + " to " + path + ": " + ec.message();
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace spatula::scenarios
