#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include "common/demand.h"
#include "planner/inverse_kinematics.h"
#include "planner/sequence_planner.h"
#include "scenarios/closed_loop.h"
#include "sim/contacts.h"
#include "sim/model_loader.h"
#include "sim/planner_world.h"
#include "sim/renderer.h"
#include "sim/tracker.h"
#include "sim/trial.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// SplitMix64: a small, well-mixed generator whose stream is fixed by its
// seed on every platform (std's distributions are not).
uint64_t Mix(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Draws {
 public:
  explicit Draws(uint64_t seed) : state_(seed) {}
  double Uniform01() {  // [0, 1) with 53 random bits
    state_ = Mix(state_);
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }
  double In(const std::optional<Range>& r) {
    const double u = Uniform01();  // drawn even when absent: the other draws keep their values
    return r ? r->lo + u * (r->hi - r->lo) : std::nan("");
  }

 private:
  uint64_t state_;
};

nlohmann::json Vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json PerturbationJson(const TrialSpec& t) {
  auto num = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  return {{"offset_m", {t.offset_m.x(), t.offset_m.y()}},
          {"grill_height_offset_m", t.world.grill_height_offset_m},
          {"blade_friction", num(t.world.blade_friction)},
          {"grill_friction", num(t.world.grill_friction)},
          {"burger_mass_kg", num(t.world.burger_mass_kg)},
          {"burger_diameter_m", num(t.world.burger_diameter_m)}};
}

void WriteFrameFiles(const std::string& dir, const sim::TrialResult& r, const std::string& title,
                     nlohmann::json* record) {
  std::string error;
  const std::string csv = dir + "/records.csv";
  if (!WriteFileAtomically(csv, TrackRecordsCsv(r), &error)) {
    (*record)["frames_error"] = error;
    return;
  }
  if (!RunPlotScript("plot_trial.py", {csv, dir + "/fig7.png", title}, &error)) (*record)["frames_error"] = error;
}

std::string Fmt(const char* f, double a, double b, double c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

nlohmann::json RunFlipTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir) {
  nlohmann::json rec;
  std::string error;
  // The true placement: the location moved by the drawn offset, on the true grill.
  sim::ModelPtr model = sim::LoadModelFromFile(s.model, &error);
  sim::KitchenLayout layout;
  if (!model || !sim::ResolveKitchenLayout(model.get(), s.model, &layout, &error)) {
    rec["status"] = "bad_input";
    rec["failure"] = error;
    return rec;
  }
  const Eigen::Vector3d& loc = s.locations[t.location_index];
  sim::TrialOptions options;
  // The location's z is the grill's height there (Table I lists 0.072 and
  // 0.073 m): the true grill is there, moved by the drawn offset, and the
  // planner is told z itself.
  options.perturbation = t.world;
  options.perturbation.grill_height_offset_m += loc.z() - layout.grill_height_m;
  options.burger_p_W = Eigen::Vector3d(loc.x() + t.offset_m.x(), loc.y() + t.offset_m.y(),
                                       layout.grill_height_m + options.perturbation.grill_height_offset_m);
  options.planner_grill_height_m = loc.z();
  options.judge.flip.landing_margin_m = s.landing_margin_m;
  for (const PlannerSetting& k : PlannerSettings()) {
    if (s.planner.*k.spec) options.planner.*k.options = *(s.planner.*k.spec);
  }
  if (s.vision) options.locate_burger = MakeCameraLocator(frames_dir);
  FrameSaver frames(frames_dir);
  if (!frames_dir.empty()) {
    options.on_segment_end = [&frames](const std::string& seg, const mjModel* m, mjData* d) { frames.Save(seg, m, d); };
  }
  const sim::TrialResult r = sim::RunTrial(s.model, options);
  rec = TrialResultToJson(r);
  rec["status"] = r.status == sim::TrialResult::Status::kOk
                      ? "ok"
                      : (r.status == sim::TrialResult::Status::kBadInput ? "bad_input" : "plan_failed");
  // The first thing that went wrong, in the order of the behaviour.
  std::string failed, why;
  if (r.status != sim::TrialResult::Status::kOk) {
    failed = r.status == sim::TrialResult::Status::kBadInput ? "input" : "planning";
    why = r.message;
  } else if (!r.scoop.success) {
    failed = "scoop", why = r.scoop.message;
  } else if (!r.pickup.success) {
    failed = "pickup", why = r.pickup.message;
  } else if (!r.flip.success) {
    failed = "flip", why = r.flip.message;
  }
  rec["failed_stage"] = failed.empty() ? nlohmann::json() : nlohmann::json(failed);
  rec["failure"] = why.empty() ? nlohmann::json() : nlohmann::json(why);
  if (!frames_dir.empty() && r.status == sim::TrialResult::Status::kOk) {
    WriteFrameFiles(frames_dir, r,
                    s.name + " trial " + std::to_string(t.index) + Fmt(", p_b (%.3f, %.3f, %.3f) m", loc.x(), loc.y(), loc.z()),
                    &rec);
  }
  if (!frames.error().empty()) rec["frames_error"] = frames.error();
  return rec;
}

// Translate (Fig. 6): the burger starts on the flat blade at the first key
// point and is carried to each next one in turn, one NLP per leg chained by
// end-point continuity, all tracked in one run.
nlohmann::json RunTranslateTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir) {
  nlohmann::json rec;
  std::string error;
  auto fail = [&](const std::string& status, const std::string& why) {
    rec["status"] = status;
    rec["failure"] = why;
    return rec;
  };
  sim::ModelPtr model = sim::LoadModelFromFile(s.model, &error);
  sim::KitchenLayout layout;
  if (!model || !sim::ResolveKitchenLayout(model.get(), s.model, &layout, &error)) return fail("bad_input", error);
  planner::PlannerWorld world;
  if (!sim::MakePlannerWorld(model.get(), layout, &world, &error)) return fail("bad_input", error);
  if (!sim::ApplyWorldPerturbation(model.get(), layout, t.world, &error)) return fail("bad_input", error);
  if (!sim::ResolveKitchenLayout(model.get(), s.model, &layout, &error)) return fail("bad_input", error);
  planner::PlannerOptions options;
  // The cone at the true friction leaves no margin: planned at mu = 0.4 on a
  // 0.4 blade the burger creeps about 17 mm over a carry (test/sim); planned
  // at 85 % of it, it stays within a few mm.
  constexpr double kFrictionSafety = 0.85;
  options.mu = kFrictionSafety * model->geom_friction[3 * layout.blade_geom_id];
  rec["planner_mu"] = options.mu;

  auto flat_at = [](const Eigen::Vector3d& p) {
    planner::SitePoseTarget goal;
    goal.p_WS = p;
    goal.R_WS = Eigen::AngleAxisd(std::atan2(p.y(), p.x()), Eigen::Vector3d::UnitZ()).matrix();
    return goal;
  };
  const planner::IkResult ik = planner::SolveInverseKinematics(world.robot, flat_at(s.waypoints[0]), world.q_home);
  if (!ik.success) return fail("plan_failed", "no inverse kinematics for waypoint 0: " + ik.message);

  // Plan the legs.
  sim::JointTrajectory trajectory;
  planner::SegmentStart start{ik.q, planner::JointVec<double>::Zero()};
  const size_t legs = s.waypoints.size() - 1;
  for (size_t k = 0; k < legs; ++k) {
    const planner::Plan plan = planner::PlanTranslate(world, options, start, flat_at(s.waypoints[k + 1]));
    const planner::PlannedSegment& seg = plan.segments.front();
    rec["planning"].push_back({{"name", "leg" + std::to_string(k + 1)},
                               {"status", seg.result.status_name},
                               {"success", seg.result.success},
                               {"solve_time_s", seg.result.solve_time_s},
                               {"duration_s", seg.result.trajectory.T}});
    if (!plan.success) return fail("plan_failed", "planning leg " + std::to_string(k + 1) + " failed: " + plan.message);
    trajectory.Append("leg" + std::to_string(k + 1), seg.result.trajectory);
    const planner::SolveResult& res = seg.result;
    start.q = res.trajectory.q.row(res.trajectory.num_nodes() - 1).transpose();
    start.qd = res.trajectory.qd.row(res.trajectory.num_nodes() - 1).transpose();
  }

  // The arm at the first key point, the burger on the blade (offset drawn).
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  for (int j = 0; j < sim::kNumArmJoints; ++j) data->qpos[layout.qpos_adr[j]] = ik.q[j];
  mj_forward(model.get(), data.get());
  const planner::BurgerParams burger = sim::BurgerParamsFromModel(model.get());
  sim::SeatBurgerOnBlade(model.get(), data.get(), layout, burger.thickness_m);
  {
    Eigen::Vector3d p_WS;
    Eigen::Matrix3d R_WS;
    sim::ReadSitePose(data.get(), layout, &p_WS, &R_WS);
    const Eigen::Vector3d shift = R_WS * Eigen::Vector3d(t.offset_m.x(), t.offset_m.y(), 0);
    mjtNum* q = data->qpos + model->jnt_qposadr[layout.burger_joint_id];
    for (int i = 0; i < 3; ++i) q[i] += shift[i];
    mj_forward(model.get(), data.get());
  }
  FrameSaver frames(frames_dir);
  frames.Save("start", model.get(), data.get());
  sim::Tracker tracker(model.get(), data.get(), layout, &trajectory, sim::TrackerOptions{});
  auto p_SB_now = [&](Eigen::Vector3d* p_WB, Eigen::Vector3d* p_WS, Eigen::Matrix3d* R_WS) {
    mj_forward(model.get(), data.get());
    sim::ReadSitePose(data.get(), layout, p_WS, R_WS);
    sim::ReadBurgerPose(data.get(), layout, p_WB, nullptr);
    return sim::BurgerInBlade(*p_WB, *p_WS, *R_WS);
  };
  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WS;
  Eigen::Vector3d p_SB_start = p_SB_now(&p_WB, &p_WS, &R_WS);
  int passed = 0;
  for (size_t k = 0; k < legs; ++k) {
    tracker.RunUntil(trajectory.segments()[k].end_s());
    const Eigen::Vector3d p_SB_end = p_SB_now(&p_WB, &p_WS, &R_WS);
    // Where the burger's centre sits when it rides the blade at the key point.
    const Eigen::Vector3d target = s.waypoints[k + 1] + R_WS.col(2) * p_SB_start.z() + R_WS * Eigen::Vector3d(p_SB_start.x(), p_SB_start.y(), 0);
    const sim::TranslateVerdict v = sim::JudgeTranslate(p_SB_start, p_SB_end, p_WB, target);
    frames.Save(trajectory.segments()[k].name, model.get(), data.get());
    rec["legs"].push_back({{"leg", k + 1},
                           {"from", Vec3(s.waypoints[k])},
                           {"to", Vec3(s.waypoints[k + 1])},
                           {"success", v.success},
                           {"slip_m", v.slip_m},
                           {"target_error_m", v.target_error_m},
                           {"message", v.message}});
    passed += v.success ? 1 : 0;
    p_SB_start = p_SB_end;
  }
  const sim::TrackingResult tracking = tracker.Result();
  for (size_t k = 0; k < legs && k < tracking.per_segment.size(); ++k) {
    rec["legs"][k]["max_blade_error_m"] = tracking.per_segment[k].max_site_error_m;
    rec["legs"][k]["rms_blade_error_m"] = tracking.per_segment[k].rms_site_error_m;
  }
  rec["status"] = "ok";
  rec["legs_passed"] = passed;
  rec["failed_stage"] = passed == static_cast<int>(legs) ? nlohmann::json() : nlohmann::json("translate");
  rec["failure"] = nlohmann::json();
  for (const auto& leg : rec["legs"]) {
    if (!leg["success"].get<bool>()) {
      rec["failure"] = "leg " + std::to_string(leg["leg"].get<int>()) + ": " + leg["message"].get<std::string>();
      break;
    }
  }
  if (!frames_dir.empty()) {
    sim::TrialResult r;
    r.tracking = tracking;
    r.segments = trajectory.segments();
    WriteFrameFiles(frames_dir, r, s.name + " trial " + std::to_string(t.index), &rec);
  }
  if (!frames.error().empty()) rec["frames_error"] = frames.error();
  return rec;
}

}  // namespace

std::vector<TrialSpec> DrawTrials(const Scenario& s) {
  std::vector<TrialSpec> out;
  const int places = s.behavior == Behavior::kFlip ? static_cast<int>(s.locations.size()) : 1;
  for (int l = 0; l < places; ++l) {
    for (int r = 0; r < s.trials; ++r) {
      TrialSpec t;
      t.index = static_cast<int>(out.size());
      t.location_index = l;
      t.repeat = r;
      t.seed = Mix(Mix(s.seed) ^ Mix(0x100000000ull * (l + 1) + static_cast<uint64_t>(r)));
      Draws draw(t.seed);
      // Uniform over the disc: radius sqrt(u) R.
      const double radius = s.perturb.position_m * std::sqrt(draw.Uniform01());
      const double angle = 2 * M_PI * draw.Uniform01();
      t.offset_m = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      t.world.grill_height_offset_m = s.perturb.grill_height_m * (2 * draw.Uniform01() - 1);
      t.world.blade_friction = draw.In(s.perturb.blade_friction);
      t.world.grill_friction = draw.In(s.perturb.grill_friction);
      t.world.burger_mass_kg = draw.In(s.perturb.burger_mass_kg);
      t.world.burger_diameter_m = draw.In(s.perturb.burger_diameter_m);
      if (s.behavior == Behavior::kTranslate) t.world.grill_height_offset_m = 0;
      out.push_back(t);
    }
  }
  return out;
}

nlohmann::json RunOneTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(frames_dir, ec);
  }
  nlohmann::json rec = s.behavior == Behavior::kFlip ? RunFlipTrial(s, t, frames_dir) : RunTranslateTrial(s, t, frames_dir);
  nlohmann::json head;
  head["trial"] = t.index;
  head["location_index"] = t.location_index;
  head["repeat"] = t.repeat;
  head["seed"] = t.seed;
  if (s.behavior == Behavior::kFlip) head["location"] = Vec3(s.locations[t.location_index]);
  head["perturbation"] = PerturbationJson(t);
  head["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  head.update(rec);
  return head;
}

}  // namespace spatula::scenarios
