// spatula trial: plan pickup-and-flip from the burger's true location, track
// it in MuJoCo and judge scoop, pickup and flip (paper, Section V).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "sim/planner_world.h"
#include "sim/renderer.h"
#include "sim/trial.h"
#include "vision/burger_detector.h"
#include "vision/overlay.h"

namespace spatula::cli {
namespace {

struct TrialArgs {
  std::string model = sim::kDefaultModelPath;
  std::string burger;
  double blade_friction = std::nan("");
  double grill_friction = std::nan("");
  std::string json;
  std::string records;
  bool seat = false;
  bool no_vision = false;
  std::string save_frames;
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula trial: %s\n", message.c_str());
  return code;
}

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json Stats(const sim::TrackingStats& s) {
  return {{"max_joint_error_rad", s.max_joint_error_rad}, {"rms_joint_error_rad", s.rms_joint_error_rad},
          {"max_blade_error_m", s.max_site_error_m},      {"rms_blade_error_m", s.rms_site_error_m},
          {"steps", s.steps},                             {"saturated_steps", s.saturated_steps}};
}

nlohmann::json ToJson(const sim::TrialResult& r) {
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

void PrintVerdict(const char* name, bool judged, bool success, const std::string& message) {
  if (!judged) {
    std::printf("  %-10s not judged\n", name);
    return;
  }
  std::printf("  %-10s %-4s %s\n", name, success ? "PASS" : "FAIL", message.c_str());
}

int RunTrialCommand(const TrialArgs& args) {
  std::vector<double> p;
  // Name the coordinate that is not a finite number (NaN, inf, a typo).
  {
    std::stringstream ss(args.burger);
    std::string item;
    std::vector<double> one;
    for (int i = 0; i < 3 && std::getline(ss, item, ','); ++i) {
      if (!ParseNumberList(item, &one)) {
        return Fail(std::string("--burger ") + "xyz"[i] + " = '" + item + "' is not a finite number, m", 2);
      }
    }
  }
  if (!ParseNumberList(args.burger, &p) || p.size() != 3) {
    return Fail("--burger '" + args.burger + "' must be X,Y,Z in m (the burger's bottom centre), e.g. 0.75,0,0.072",
                2);
  }
  sim::TrialOptions options;
  options.burger_p_W = Eigen::Vector3d(p[0], p[1], p[2]);
  options.blade_friction = args.blade_friction;
  options.grill_friction = args.grill_friction;
  options.judge.seat_burger_before_flip = args.seat;
  // The camera in the loop (default): render the overhead camera with the arm
  // at home, detect the burger, and plan from its detected bottom centre.
  if (!args.no_vision) {
    const std::string frames = args.save_frames;
    options.locate_burger = [frames](const mjModel* m, mjData* d, const sim::KitchenLayout& layout,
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
  const sim::TrialResult r = sim::RunTrial(args.model, options);
  if (r.status == sim::TrialResult::Status::kBadInput) return Fail(r.message, 2);

  std::printf("trial, burger at (%.3f, %.3f, %.3f) m:\n", p[0], p[1], p[2]);
  if (args.no_vision) {
    std::printf("planned from the true location (--no-vision)\n");
  } else {
    const Eigen::Vector3d err = r.burger_planned_W - r.burger_true_W;
    std::printf("vision: %s; planned from (%.4f, %.4f, %.4f) m, %.2f mm from the truth in x-y\n",
                r.locate_message.c_str(), r.burger_planned_W.x(), r.burger_planned_W.y(), r.burger_planned_W.z(),
                1e3 * err.head<2>().norm());
  }
  std::printf("planning:\n");
  for (const sim::PlanningReport& s : r.planning) {
    std::printf("  %-10s %-26s %7.3f s  T %.3f s\n", s.name.c_str(), s.status.c_str(), s.solve_time_s, s.duration_s);
  }
  int code = 0;
  if (r.status == sim::TrialResult::Status::kPlanFailed) {
    std::printf("%s\n", r.message.c_str());
    code = 1;
  } else {
    std::printf("tracking: %s\n", r.tracking.message.c_str());
    for (size_t k = 0; k < r.segments.size(); ++k) {
      const sim::TrackingStats& s = r.tracking.per_segment[k];
      std::printf("  %-10s blade error max %6.2f mm  RMS %6.2f mm  joint max %.4f rad  saturated %d steps\n",
                  r.segments[k].name.c_str(), 1e3 * s.max_site_error_m, 1e3 * s.rms_site_error_m,
                  s.max_joint_error_rad, s.saturated_steps);
    }
    std::printf("verdicts:\n");
    PrintVerdict("scoop", r.judged_scoop, r.scoop.success, r.scoop.message);
    PrintVerdict("pickup", r.judged_pickup, r.pickup.success, r.pickup.message);
    PrintVerdict("flip", r.judged_flip, r.flip.success, r.flip.message);
    PrintVerdict("flip_paper", r.judged_flip, r.flip.paper_success, r.flip.paper_message);
    const sim::FlipEvents& e = r.flip_events;
    if (r.burger_seated) std::printf("  (burger laid centred on the blade when the flip started)\n");
    std::printf("  flip events: last blade contact %.3f s into the flip, landed at %.3f s at (%.3f, %.3f, %.3f) m "
                "with top face z %+.2f; highest centre z %.3f m\n",
                e.last_blade_contact_s, e.landing_s, e.p_WB_landing.x(), e.p_WB_landing.y(), e.p_WB_landing.z(),
                e.top_face_z_landing, e.max_height_m);
    std::printf("bad contacts: %zu\n", r.bad_contacts.size());
    for (const sim::BadContact& c : r.bad_contacts) {
      std::printf("  t = %.3f s: %s touches %s\n", c.t_s, c.robot_geom.c_str(), c.other_geom.c_str());
    }
  }
  if (!args.records.empty() && r.status == sim::TrialResult::Status::kOk) {
    std::ofstream out(args.records);
    if (!out) return Fail("cannot write " + args.records, 1);
    out << "t_s,segment,q_err_max_rad,site_x,site_y,site_z,site_x_des,site_y_des,site_z_des,site_zaxis_z,"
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
      out << line;
    }
    std::printf("wrote %s\n", args.records.c_str());
  }
  if (!args.json.empty()) {
    std::ofstream out(args.json);
    if (!out) return Fail("cannot write " + args.json, 1);
    out << ToJson(r).dump(2) << "\n";
    std::printf("wrote %s\n", args.json.c_str());
  }
  return code;
}

}  // namespace

void AddTrialCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<TrialArgs>();
  CLI::App* cmd = app->add_subcommand(
      "trial", "Plan pickup-and-flip from the true burger location, track it in MuJoCo, judge it (Sec. V)");
  cmd->add_option("--burger", args->burger, "burger bottom centre X,Y,Z, m (Z = grill height)")->required();
  cmd->add_option("--blade-friction", args->blade_friction, "blade friction[0] (and the planner's mu)");
  cmd->add_option("--grill-friction", args->grill_friction, "grill friction[0]");
  cmd->add_option("--json", args->json, "write the verdicts and measurements to this JSON file");
  cmd->add_flag("--seat-burger-before-flip", args->seat,
                "diagnostic: lay the burger centred on the blade when the flip starts, to judge the flip alone");
  cmd->add_option("--records", args->records, "write the recorded run (every 10 ms) to this CSV file");
  cmd->add_option("--model", args->model, "MJCF world")->capture_default_str();
  cmd->add_flag("--no-vision", args->no_vision, "plan from the true burger location instead of the camera's");
  cmd->add_option("--save-frames", args->save_frames,
                  "write the overhead frame and the detection overlay (PNG) to this directory");
  cmd->callback([args, exit_code] { *exit_code = RunTrialCommand(*args); });
}

}  // namespace spatula::cli
