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
#include <fmt/format.h>

#include "common/demand.h"
#include "common/random.h"
#include "trials/camera_locator.h"
#include "trials/flip_placement.h"
#include "trials/flip_trial.h"
#include "trials/frame_saver.h"
#include "trials/trial_record.h"
#include "trials/translate_trial.h"

namespace spatula::scenarios {
namespace fs = std::filesystem;
namespace {

// A drawn value in `r`, or NaN when the scenario leaves it to the model. The
// number is drawn even when absent, so that the other draws keep their values.
double DrawIn(RandomStream* draw, const std::optional<Range>& r) {
  const double u = draw->Uniform01();
  return r ? r->lo + u * (r->hi - r->lo) : std::nan("");
}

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

nlohmann::json RunFlipTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir,
                            std::shared_ptr<const planner::PlanLibrary> plan_library) {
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
  options.plan_library = std::move(plan_library);
  if (s.vision) options.locate_burger = trials::MakeCameraLocator(frames_dir, t.realism.camera);
  trials::FrameSaver frames(frames_dir);
  if (!frames_dir.empty()) {
    options.on_segment_end = [&frames](const std::string& seg, const mjModel* m, mjData* d) { frames.Save(seg, m, d); };
  }
  const trials::FlipTrialResult r = trials::RunFlipTrial(s.model, options);
  nlohmann::json rec = trials::TrialResultToJson(r);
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

std::vector<TrialSpec> DrawTrials(const Scenario& s) {
  std::vector<TrialSpec> out;
  // A service runs shifts, not trials (scenarios/service_runner.h DrawShifts).
  if (s.behavior == Behavior::kService) return out;
  const int places = s.behavior == Behavior::kFlip ? static_cast<int>(s.locations.size()) : 1;
  for (int l = 0; l < places; ++l) {
    for (int r = 0; r < s.trials; ++r) {
      TrialSpec t;
      t.index = static_cast<int>(out.size());
      t.location_index = l;
      t.repeat = r;
      t.seed = MixSeed(MixSeed(s.seed) ^ MixSeed(0x100000000ull * (l + 1) + static_cast<uint64_t>(r)));
      RandomStream draw(t.seed);
      // Uniform over the disc: radius sqrt(u) R.
      const double radius = s.perturb.position_m * std::sqrt(draw.Uniform01());
      const double angle = 2 * M_PI * draw.Uniform01();
      t.offset_m = radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      t.world.grill_height_offset_m = s.perturb.grill_height_m * (2 * draw.Uniform01() - 1);
      t.world.blade_friction = DrawIn(&draw, s.perturb.blade_friction);
      t.world.grill_friction = DrawIn(&draw, s.perturb.grill_friction);
      t.world.burger_mass_kg = DrawIn(&draw, s.perturb.burger_mass_kg);
      t.world.burger_diameter_m = DrawIn(&draw, s.perturb.burger_diameter_m);
      if (s.behavior == Behavior::kTranslate) t.world.grill_height_offset_m = 0;
      // The realism draw has a stream of its own (trials/realism.cc), so
      // that the scenario's draws above keep their values whatever the profile.
      t.realism = trials::DrawRealism(s.realism, t.seed);
      trials::AddToTruth(t.realism, &t.world);
      out.push_back(t);
    }
  }
  return out;
}

nlohmann::json RunOneTrial(const Scenario& s, const TrialSpec& t, const std::string& frames_dir,
                           std::shared_ptr<const planner::PlanLibrary> plan_library) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(frames_dir, ec);
  }
  nlohmann::json rec = s.behavior == Behavior::kFlip ? RunFlipTrial(s, t, frames_dir, std::move(plan_library))
                                                     : RunTranslateTrial(s, t, frames_dir);
  nlohmann::json head;
  head["trial"] = t.index;
  head["location_index"] = t.location_index;
  head["repeat"] = t.repeat;
  head["seed"] = t.seed;
  if (s.behavior == Behavior::kFlip) head["location"] = Vec3(s.locations[t.location_index]);
  head["perturbation"] = PerturbationJson(t);
  head["realism"] = trials::RealismToJson(s.realism, t.realism);
  head["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  head.update(rec);
  return head;
}

}  // namespace spatula::scenarios
