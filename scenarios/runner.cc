#include "scenarios/runner.h"

#include <cmath>
#include <filesystem>
#include <optional>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "common/demand.h"
#include "common/cpu_stopwatch.h"
#include "common/stopwatch.h"
#include "scenarios/draws.h"
#include "scenarios/record_json.h"
#include "trials/camera_locator.h"
#include "trials/flip_placement.h"
#include "trials/flip_trial.h"
#include "trials/frame_saver.h"
#include "trials/trial_record.h"
#include "trials/translate_trial.h"
#include "trials/video_recorder.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

nlohmann::json PerturbationJson(const TrialSpec& t) {
  return {{"offset_m", {t.offset_m.x(), t.offset_m.y()}},
          {"grill_height_offset_m", t.world.grill_height_offset_m},
          {"blade_friction", NumberOrNull(t.world.blade_friction)},
          {"grill_friction", NumberOrNull(t.world.grill_friction)},
          {"burger_mass_kg", NumberOrNull(t.world.burger_mass_kg)},
          {"burger_diameter_m", NumberOrNull(t.world.burger_diameter_m)}};
}

// The "video" entry of a record: the files' names (in the trial's video
// folder) and the frame count; or "video_error".
void AddVideoEntry(const trials::VideoResult& v, nlohmann::json* rec) {
  if (!v.mp4_path.empty()) {
    (*rec)["video"] = {{"mp4", fs::path(v.mp4_path).filename().string()},
                       {"flip_strip", v.strip_path.empty() ? "" : fs::path(v.strip_path).filename().string()},
                       {"frames", v.frames},
                       {"fourcc", v.fourcc}};
  }
  if (!v.error.empty()) (*rec)["video_error"] = v.error;
}

nlohmann::json RunFlipTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir,
                            std::shared_ptr<const planner::PlanLibrary> plan_library, const std::string& video_stem) {
  std::string error;
  const Eigen::Vector3d& loc = s.locations[t.location_index];
  trials::FlipTrialOptions options;
  // The location's z is the grill's height there (Table I lists 0.072 and
  // 0.073 m): the true grill is there, moved by the drawn offset, the burger
  // on it moved by the drawn placement offset, and the planner is told z itself.
  options.perturbation = t.world;
  options.belief = TrialBelief(s, t.location_index);
  options.tracker.sensing = t.realism.sensing;
  if (!trials::PlaceBurgerAtLocation(s.model, loc, t.offset_m, &options, &error)) {
    return {{"status", "bad_input"}, {"failed_stage", "input"}, {"failure", error}};
  }
  options.judge.flip.landing_margin_m = s.landing_margin_m;
  options.planner = ScenarioPlannerOptions(s.planner);
  options.planner_kind = ScenarioPlannerKind(s.planner);
  options.plan_library = std::move(plan_library);
  if (s.vision) options.locate_burger = trials::MakeCameraLocator(frames_dir, t.realism.camera, s.camera_markers);
  trials::FrameSaver frames(frames_dir);
  if (!frames_dir.empty()) {
    options.on_segment_end = [&frames](const std::string& seg, const mjModel* m, mjData* d) { frames.Save(seg, m, d); };
  }
  std::optional<trials::VideoRecorder> video;
  if (!video_stem.empty()) {
    std::error_code ec;
    fs::create_directories(fs::path(video_stem).parent_path(), ec);
    video.emplace(video_stem);
    options.on_step_observed = [&video](const mjModel* m, const mjData* d, double t_s, const std::string& seg) {
      video->Observe(m, d, t_s, seg);
    };
  }
  const trials::FlipTrialResult r = trials::RunFlipTrial(s.model, options);
  nlohmann::json rec = trials::TrialResultToJson(r);
  if (video) AddVideoEntry(video->Finish(), &rec);
  if (!frames_dir.empty() && r.status == trials::FlipTrialResult::Status::kOk) {
    trials::WriteTrialPlots(
        frames_dir, r.tracking, r.segments,
        fmt::format("{} trial {}, p_b ({:.3f}, {:.3f}, {:.3f}) m", s.name, t.index, loc.x(), loc.y(), loc.z()),
        &rec);
  }
  if (!frames.error().empty()) rec["frames_error"] = frames.error();
  return rec;
}

nlohmann::json RunTranslateTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir) {
  trials::TranslateTrialOptions options;
  options.waypoints = s.waypoints;
  options.burger_offset_S = t.offset_m;
  options.perturbation = t.world;
  options.belief = TrialBelief(s, t.location_index);
  options.tracker.sensing = t.realism.sensing;
  trials::FrameSaver frames(frames_dir);
  if (!frames_dir.empty()) {
    options.on_leg_end = [&frames](const std::string& leg, const mjModel* m, mjData* d) { frames.Save(leg, m, d); };
  }
  const trials::TranslateTrialResult r = trials::RunTranslateTrial(s.model, options);
  nlohmann::json rec = trials::TranslateTrialResultToJson(r);
  if (!frames_dir.empty() && r.status == trials::FlipTrialResult::Status::kOk) {
    trials::WriteTrialPlots(frames_dir, r.tracking, r.segments, s.name + " trial " + std::to_string(t.index), &rec);
  }
  if (!frames.error().empty()) rec["frames_error"] = frames.error();
  return rec;
}

}  // namespace

TrialSpec DrawTrial(const Scenario& s, int index) {
  SPATULA_DEMAND(s.behavior != Behavior::kService && index >= 0 && index < NumTrials(s));
  TrialSpec t;
  t.index = index;
  t.location_index = index / s.trials;
  t.repeat = index % s.trials;
  t.seed = UnitSeed(s.seed, TrialKey(t.location_index, t.repeat));
  DrawStream draw(t.seed);
  t.offset_m = draw.InDisc(s.perturb.position_m);
  t.world.grill_height_offset_m = draw.Within(s.perturb.grill_height_m);
  t.world.blade_friction = draw.In(s.perturb.blade_friction);
  t.world.grill_friction = draw.In(s.perturb.grill_friction);
  t.world.burger_mass_kg = draw.In(s.perturb.burger_mass_kg);
  t.world.burger_diameter_m = draw.In(s.perturb.burger_diameter_m);
  if (s.behavior == Behavior::kTranslate) t.world.grill_height_offset_m = 0;
  // The realism draw has a stream of its own (trials/realism.cc), so
  // that the scenario's draws above keep their values whatever the profile.
  t.realism = trials::DrawRealism(s.realism, t.seed);
  trials::AddToTruth(t.realism, &t.world);
  return t;
}

bool TrialFailed(const nlohmann::json& record) {
  return record.value("status", "") != "ok" ||
         (record.contains("failed_stage") && !record["failed_stage"].is_null());
}

std::string TrialFramesDir(const std::string& out_dir, int trial) {
  return (fs::path(out_dir) / "frames" / fmt::format("trial_{:04d}", trial)).string();
}

std::string TrialVideoStem(const std::string& out_dir, int trial) {
  return (fs::path(out_dir) / "videos" / fmt::format("trial_{:04d}", trial)).string();
}

int NumTrials(const Scenario& s) {
  // A service runs shifts, not trials (scenarios/service_runner.h DrawShifts).
  if (s.behavior == Behavior::kService) return 0;
  const int places = s.behavior == Behavior::kFlip ? static_cast<int>(s.locations.size()) : 1;
  return places * s.trials;
}

std::vector<TrialSpec> DrawTrials(const Scenario& s) {
  std::vector<TrialSpec> out;
  for (int i = 0; i < NumTrials(s); ++i) out.push_back(DrawTrial(s, i));
  return out;
}

nlohmann::json RunOneTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir,
                           std::shared_ptr<const planner::PlanLibrary> plan_library, const std::string& video_stem) {
  const Stopwatch watch;
  const CpuStopwatch cpu;
  if (!frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(frames_dir, ec);
  }
  nlohmann::json rec = s.behavior == Behavior::kFlip ? RunFlipTrial(s, t, frames_dir, std::move(plan_library), video_stem)
                                                     : RunTranslateTrial(s, t, frames_dir);
  nlohmann::json head;
  head["trial"] = t.index;
  head["location_index"] = t.location_index;
  head["repeat"] = t.repeat;
  head["seed"] = t.seed;
  if (s.behavior == Behavior::kFlip) head["location"] = Vec3Json(s.locations[t.location_index]);
  head["perturbation"] = PerturbationJson(t);
  head["realism"] = trials::RealismToJson(s.realism, t.realism);
  head["wall_time_s"] = watch.ElapsedS();
  head["cpu_time_s"] = cpu.ElapsedS();
  head.update(rec);
  return head;
}

}  // namespace spatula::scenarios
