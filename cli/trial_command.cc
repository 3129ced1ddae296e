// spatula trial: plan pickup-and-flip from the burger's true location, track
// it in MuJoCo and judge scoop, pickup and flip (paper, Section V).
#include <array>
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
#include "cli/options.h"
#include "common/atomic_file.h"
#include "trials/camera_locator.h"
#include "trials/flip_trial.h"
#include "trials/frame_saver.h"
#include "trials/realism.h"
#include "trials/trial_record.h"

namespace spatula::cli {
namespace {

struct TrialArgs {
  std::string model = sim::kDefaultModelPath;
  std::array<double, 3> burger{};  ///< X, Y, Z, m (CLI11 checked each is finite)
  double blade_friction = std::nan("");
  double grill_friction = std::nan("");
  double believed_blade_friction = std::nan("");
  std::string realism = "paper";
  uint64_t seed = 1;
  std::string json;
  std::string records;
  bool seat = false;
  bool no_vision = false;
  std::string save_frames;
  planner::PlannerOptions planner;  ///< the library's defaults, changed by the options
  std::string planner_kind = "collocation";  ///< --planner
  PlanLibraryArgs library;
};

int Fail(const std::string& message, int code) {
  std::fprintf(stderr, "spatula trial: %s\n", message.c_str());
  return code;
}

void PrintVerdict(const char* name, bool judged, bool success, const std::string& message) {
  if (!judged) {
    std::printf("  %-10s not judged\n", name);
    return;
  }
  std::printf("  %-10s %-4s %s\n", name, success ? "PASS" : "FAIL", message.c_str());
}

trials::FlipTrialOptions MakeTrialOptions(const TrialArgs& args, const Eigen::Vector3d& burger_p_W) {
  trials::FlipTrialOptions options;
  options.burger_p_W = burger_p_W;
  // The world as it truly is; the robot is told only the belief.
  options.perturbation.blade_friction = args.blade_friction;
  options.perturbation.grill_friction = args.grill_friction;
  options.belief.blade_friction = args.believed_blade_friction;
  trials::RealismProfile profile;
  trials::ProfileByName(args.realism, &profile);  // the option's check admits only known names
  const trials::RealismDraw draw = trials::DrawRealism(profile, args.seed);
  trials::AddToTruth(draw, &options.perturbation);
  options.tracker.sensing = draw.sensing;
  options.belief.control_delay_steps = trials::NominalControlDelaySteps(profile);  // the cell's nominal
  options.judge.seat_burger_before_flip = args.seat;
  options.planner = args.planner;
  options.planner_kind = args.planner_kind;
  // The camera in the loop (default): render the overhead camera with the arm
  // at home, detect the burger, and plan from its detected bottom centre.
  if (!args.no_vision) options.locate_burger = trials::MakeCameraLocator(args.save_frames, draw.camera);
  return options;
}

void PrintLocatingAndPlanning(const TrialArgs& args, const trials::FlipTrialResult& r) {
  const Eigen::Vector3d& p = r.burger_true_W;
  std::printf("trial, burger at (%.3f, %.3f, %.3f) m:\n", p.x(), p.y(), p.z());
  if (args.no_vision) {
    std::printf("planned from the true location (--no-vision)\n");
  } else if (r.burger_planned_W) {
    const Eigen::Vector3d& p_b = *r.burger_planned_W;
    const Eigen::Vector3d err = p_b - r.burger_true_W;
    std::printf("vision: %s; planned from (%.4f, %.4f, %.4f) m, %.2f mm from the truth in x-y\n",
                r.locate_message.c_str(), p_b.x(), p_b.y(), p_b.z(), 1e3 * err.head<2>().norm());
  } else {
    std::printf("vision: %s\n", r.locate_message.c_str());
  }
  std::printf("planning (%s planner):\n", r.planner.c_str());
  for (const trials::PlanningReport& s : r.planning) {
    std::printf("  %-10s %-26s %7.3f s  %3d iterations  T %.3f s\n", s.name.c_str(), s.status.c_str(),
                s.solve_time_s, s.iterations, s.duration_s);
  }
  if (r.landing_aim.ran) {
    std::printf("  landing aim: %s (replans %.3f s, forward model %.3f s)\n", r.landing_aim.message.c_str(),
                r.landing_aim.solve_time_s, r.landing_aim.forward_model_s);
  }
  std::printf("  planning total %.3f s\n", r.total_solve_time_s());
}

void PrintTracking(const trials::FlipTrialResult& r) {
  std::printf("tracking: %s\n", r.tracking.message.c_str());
  for (size_t k = 0; k < r.segments.size(); ++k) {
    const sim::TrackingStats& s = r.tracking.per_segment[k];
    std::printf("  %-10s blade error max %6.2f mm  RMS %6.2f mm  joint max %.4f rad  saturated %d steps\n",
                r.segments[k].name.c_str(), 1e3 * s.max_site_error_m, 1e3 * s.rms_site_error_m,
                s.max_joint_error_rad, s.saturated_steps);
  }
}

void PrintVerdicts(const trials::FlipTrialResult& r) {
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
  for (const sim::BadContact& c : r.bad_contacts) std::printf("  %s\n", sim::DescribeBadContact(c).c_str());
  const trials::TrialFailure failure = trials::FirstFailure(r);
  if (failure.stage.empty()) {
    std::printf("result: every stage passed\n");
  } else {
    std::printf("result: failed stage %s: %s\n", failure.stage.c_str(), failure.why.c_str());
  }
}

// --save-frames, --records and --json; 0, or 1 when a file could not be written.
int WriteTrialOutputs(const TrialArgs& args, const trials::FrameSaver& frames, const trials::FlipTrialResult& r) {
  if (!args.save_frames.empty()) {
    if (frames.error().empty()) {
      std::printf("frames: %s\n", args.save_frames.c_str());
    } else {
      std::printf("frames: not all saved: %s\n", frames.error().c_str());
    }
  }
  std::string error;
  if (!args.records.empty() && r.status == trials::FlipTrialResult::Status::kOk) {
    if (!WriteFileAtomically(args.records, trials::TrackRecordsCsv(r.tracking, r.segments), &error)) {
      return Fail(error, 1);
    }
    std::printf("wrote %s\n", args.records.c_str());
  }
  if (!args.json.empty()) {
    if (!WriteFileAtomically(args.json, trials::TrialResultToJson(r).dump(2) + "\n", &error)) return Fail(error, 1);
    std::printf("wrote %s\n", args.json.c_str());
  }
  return 0;
}

int RunTrialCommand(const TrialArgs& args) {
  const Eigen::Vector3d burger_p_W(args.burger[0], args.burger[1], args.burger[2]);
  std::string error;
  if (!CheckPlannerKind(args.planner_kind, &error)) return Fail(error, 2);
  trials::FlipTrialOptions options = MakeTrialOptions(args, burger_p_W);
  std::string note;
  options.plan_library = LoadPlanLibrary(args.library, args.model, options.planner, &note);
  std::printf("%s\n", note.c_str());
  // Frames at each sub-behaviour boundary, beside the detection's.
  trials::FrameSaver frames(args.save_frames);
  options.on_segment_end = [&frames](const std::string& segment, const mjModel* m, mjData* d) {
    frames.Save(segment, m, d);
  };
  const trials::FlipTrialResult r = trials::RunFlipTrial(args.model, options);
  if (r.status == trials::FlipTrialResult::Status::kBadInput) return Fail(r.message, 2);

  PrintLocatingAndPlanning(args, r);
  int code = 0;
  if (r.status == trials::FlipTrialResult::Status::kPlanFailed) {
    std::printf("%s\n", r.message.c_str());
    code = 1;
  } else {
    PrintTracking(r);
    PrintVerdicts(r);
  }
  const int written = WriteTrialOutputs(args, frames, r);
  return written != 0 ? written : code;
}

}  // namespace

void AddTrialCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<TrialArgs>();
  CLI::App* cmd = app->add_subcommand(
      "trial", "Plan pickup-and-flip from the true burger location, track it in MuJoCo, judge it (Sec. V)");
  AddPointOption(cmd, "--burger", &args->burger, "burger bottom centre X,Y,Z, m (Z = grill height)")->required();
  cmd->add_option("--blade-friction", args->blade_friction, "the world's blade friction[0] (default: the model's)")
      ->check(InRange(kBladeFriction));
  cmd->add_option("--grill-friction", args->grill_friction, "the world's grill friction[0] (default: the model's)")
      ->check(InRange(kGrillFriction));
  cmd->add_option("--believed-blade-friction", args->believed_blade_friction,
                  "the blade friction the robot is told, which its friction cone uses (default: the model's)")
      ->check(InRange(kBladeFriction));
  cmd->add_option("--realism", args->realism,
                  "realism profile of the cell (sensor noise, delay, the arm and camera as built): " +
                      trials::RealismProfileNameList())
      ->check(CLI::IsMember(trials::RealismProfileNames()))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the realism draw")->capture_default_str();
  AddPlannerKindOption(cmd, &args->planner_kind);
  AddCostOptions(cmd, &args->planner);
  AddFlipMaxHeightOption(cmd, &args->planner);
  cmd->add_option("--flip-contact-fraction", args->planner.flip_contact_fraction,
                  "fraction of the flip's nodes that keep the friction cone (Constraint 14)")
      ->check(InRange(kFlipContactFraction))
      ->capture_default_str();
  cmd->add_option("--scoop-press", args->planner.scoop_press_m,
                  "plan the scoop's blade this far below the grill height it is told, m, so that it presses on "
                  "the grill")
      ->check(InRange(kScoopPressM))
      ->capture_default_str();
  cmd->add_option("--json", args->json, "write the verdicts and measurements to this JSON file");
  cmd->add_flag("--seat-burger-before-flip", args->seat,
                "diagnostic: lay the burger centred on the blade when the flip starts, to judge the flip alone");
  cmd->add_option("--records", args->records, "write the recorded run (every 10 ms) to this CSV file");
  cmd->add_option("--model", args->model, "MJCF world")->capture_default_str();
  AddPlanLibraryOptions(cmd, &args->library);
  cmd->add_flag("--no-vision", args->no_vision, "plan from the true burger location instead of the camera's");
  cmd->add_option("--save-frames", args->save_frames,
                  "write the overhead frame, the detection overlay and the side and overhead frames at each "
                  "sub-behaviour boundary (PNG) to this directory");
  cmd->callback([args, exit_code] { *exit_code = RunTrialCommand(*args); });
}

}  // namespace spatula::cli
