// spatula bench-vision: the detector on rendered images drawn across the
// envelope (trials/vision_bench.h), with seeds it was never tuned on.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/proportion.h"
#include "sim/kitchen.h"
#include "trials/realism.h"
#include "trials/vision_bench.h"

namespace spatula::cli {
namespace {

struct BenchVisionArgs {
  trials::VisionBenchOptions bench;
  std::string profile = "industrial";
  std::string out;
};

void PrintTable(const trials::VisionBenchOptions& o, const trials::VisionBenchResult& r) {
  std::printf("vision benchmark: %d images (seeds %llu-%llu, profile %s, read noise 0-%.0f grey levels), %.0f s\n",
              r.images, static_cast<unsigned long long>(o.first_seed),
              static_cast<unsigned long long>(o.first_seed + o.images - 1), o.profile.name.c_str(), o.max_noise_grey,
              r.seconds);
  std::printf("| %-38s | %-30s |\n", "figure", "value");
  std::printf("|%s|%s|\n", std::string(40, '-').c_str(), std::string(32, '-').c_str());
  auto row = [](const std::string& what, const std::string& value) {
    std::printf("| %-38s | %-30s |\n", what.c_str(), value.c_str());
  };
  char within[64];
  std::snprintf(within, sizeof(within), "patties found within %.0f mm", 1e3 * o.found_within_m);
  row(within, RateWithInterval(r.detected.successes, r.detected.trials));
  row("  in the open", RateWithInterval(r.detected_open.successes, r.detected_open.trials));
  row("  partly under the blade", RateWithInterval(r.detected_occluded.successes, r.detected_occluded.trials));
  row("  with the true camera pose", RateWithInterval(r.detected_true_camera.successes, r.detected_true_camera.trials));
  row("  with the camera as installed",
      RateWithInterval(r.detected_installed_camera.successes, r.detected_installed_camera.trials));
  row("self-calibrated against the markers", std::to_string(r.self_calibrated) + " of " + std::to_string(r.images) +
                                                 " images");
  row("face up told right (of those found)", RateWithInterval(r.face_right.successes, r.face_right.trials));
  row("false detections on empty grills", std::to_string(r.false_on_empty) + " on " + std::to_string(r.empty_images) +
                                             " images");
  row("false detections, all images", std::to_string(r.false_detections));
  auto errors_mm = [](double p50_m, double p90_m, double p99_m, double max_m) {
    char e[96];
    std::snprintf(e, sizeof(e), "%.2f / %.2f / %.2f / %.2f", 1e3 * p50_m, 1e3 * p90_m, 1e3 * p99_m, 1e3 * max_m);
    return std::string(e);
  };
  row("error p50/p90/p99/max, mm", errors_mm(r.error_p50_m, r.error_p90_m, r.error_p99_m, r.error_max_m));
  row("  with the true camera pose, mm",
      errors_mm(r.true_camera_p50_m, r.true_camera_p90_m, r.true_camera_p99_m, r.true_camera_max_m));
  row("  with the camera as installed, mm", errors_mm(r.installed_camera_p50_m, r.installed_camera_p90_m,
                                                      r.installed_camera_p99_m, r.installed_camera_max_m));
}

int RunBenchVision(BenchVisionArgs args) {
  trials::ProfileByName(args.profile, &args.bench.profile);  // the option's check admits only known names
  std::string error;
  if (!args.bench.IsValid(&error)) {
    std::fprintf(stderr, "spatula bench-vision: %s\n", error.c_str());
    return 2;
  }
  const trials::VisionBenchResult r = trials::RunVisionBench(args.bench);
  if (!r.ok) {
    std::fprintf(stderr, "spatula bench-vision: %s\n", r.message.c_str());
    return 1;
  }
  PrintTable(args.bench, r);
  if (!args.out.empty()) {
    if (!WriteFileAtomically(args.out, trials::VisionBenchToJson(args.bench, r).dump(2) + "\n", &error)) {
      std::fprintf(stderr, "spatula bench-vision: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", args.out.c_str());
  }
  return 0;
}

}  // namespace

void AddBenchVisionCommand(CLI::App* app, int* exit_code) {
  auto args = std::make_shared<BenchVisionArgs>();
  args->bench.model_path = sim::kDefaultModelPath;
  trials::VisionBenchOptions& b = args->bench;
  CLI::App* cmd = app->add_subcommand(
      "bench-vision",
      "The burger detector on rendered overhead images drawn across the realism envelope (figures, not pass/fail)");
  cmd->add_option("--images", b.images, "images to render")->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd->add_option("--seed", b.first_seed,
                  "first seed (image k uses seed + k); seeds " + std::to_string(trials::kVisionTuningSeedLo) + "-" +
                      std::to_string(trials::kVisionTuningSeedHi) + " tuned the detector and are refused")
      ->capture_default_str();
  cmd->add_option("--profile", args->profile,
                  "realism profile the scenes are drawn from: " + trials::RealismProfileNameList())
      ->check(CLI::IsMember(trials::RealismProfileNames()))
      ->capture_default_str();
  cmd->add_option("--max-noise", b.max_noise_grey, "read noise drawn uniform in [0, this], grey levels")
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--model", b.model_path, "MJCF world")->capture_default_str();
  cmd->add_option("--out", args->out, "JSON summary to write");
  cmd->add_flag("--records", b.keep_records, "also write one record per image into the JSON");
  cmd->callback([args, exit_code] { *exit_code = RunBenchVision(*args); });
}

}  // namespace spatula::cli
