// spatula detect: render a camera, find the burgers, compare with the truth.
#include <array>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/options.h"
#include "sim/renderer.h"
#include "trials/camera_locator.h"
#include "vision/burger_detector.h"
#include "vision/overlay.h"

namespace spatula::cli {
namespace {

int RunDetect(const std::string& model_path, const std::string& camera,
              const std::array<double, 2>* burger_xy, bool park, const std::string& overlay,
              const std::string& realism, uint64_t seed) {
  KitchenScene scene;
  if (const int code = LoadKitchenScene("detect", model_path, burger_xy, park, &scene);
      code != 0) {
    return code;
  }
  ApplyRealismLook(realism, seed, &scene);
  const mjModel* m = scene.model.get();
  if (mj_name2id(m, mjOBJ_CAMERA, camera.c_str()) < 0) {
    std::fprintf(stderr, "spatula detect: --camera %s: the world has no such camera\n",
                 camera.c_str());
    return 2;
  }
  sim::RendererResult made = sim::Renderer::Create(m);
  if (!made.renderer) {
    std::fprintf(stderr, "spatula detect: %s\n", made.message.c_str());
    return made.status == sim::RendererStatus::kInvalidOptions ? 2 : 1;
  }
  std::printf("%s\n", made.message.c_str());
  sim::RenderResult frame = made.renderer->Render(m, scene.data.get(), camera);
  if (!frame.ok()) {
    std::fprintf(stderr, "spatula detect: %s\n", frame.message.c_str());
    return 1;
  }
  vision::ApplySensorNoise(scene.noise, &frame.image);

  // The patty lies on the grill: its top face is one thickness above it.
  const vision::DetectorOptions options = trials::GrillDetectorOptions(scene.layout, scene.burger_thickness_m);
  const vision::DetectionResult result = vision::DetectBurgers(frame.image, frame.camera, options);
  const Eigen::Vector3d truth_W = BurgerTopCentre(scene);

  std::printf("%s\n", result.message.c_str());
  // The camera here is where it truly is: its self-calibration against the
  // markers should move it by a fraction of a millimetre.
  std::printf("camera: %s\n", trials::CalibrateOverhead(frame.image, frame.camera, m).message.c_str());
  std::printf("top-face plane z = %.4f m (grill %.4f m + burger %.4f m)\n",
              options.top_face_height_m, scene.layout.grill_height_m, scene.burger_thickness_m);
  for (std::size_t i = 0; i < result.burgers.size(); ++i) {
    const vision::BurgerDetection& b = result.burgers[i];
    std::printf("burger %zu: %.4f %.4f %.4f m (radius %.1f mm, %s face up, %.0f px)\n", i,
                b.p_W.x(), b.p_W.y(), b.p_W.z(), 1e3 * b.radius_m, b.colour.c_str(), b.area_px);
  }
  std::printf("true:     %.4f %.4f %.4f m (top-face centre of body '%s')\n", truth_W.x(),
              truth_W.y(), truth_W.z(), sim::kBurgerBodyName);
  if (!result.burgers.empty()) {
    double best = INFINITY;
    for (const vision::BurgerDetection& b : result.burgers) {
      best = std::min(best, (b.p_W - truth_W).norm());
    }
    std::printf("error:    %.2f mm (nearest detection)\n", 1e3 * best);
  }

  if (!overlay.empty()) {
    const vision::Image drawn =
        vision::OverlayDetections(frame.image, frame.camera, result, {truth_W});
    std::string error;
    if (!sim::WritePng(drawn, overlay, &error)) {
      std::fprintf(stderr, "spatula detect: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", overlay.c_str());
  }
  return result.burgers.empty() ? 1 : 0;
}

}  // namespace

void AddDetectCommand(CLI::App* app, int* exit_code) {
  CLI::App* cmd = app->add_subcommand(
      "detect", "Render the overhead camera, detect burgers, print them with the true position");
  struct Args {
    std::string model = sim::kDefaultModelPath;
    std::string camera = sim::kOverheadCameraName;
    std::array<double, 2> burger{};
    bool park = false;
    std::string overlay;
    std::string realism = "ideal";
    uint64_t seed = 1;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("--model", args->model, "MJCF world file")->capture_default_str();
  cmd->add_option("--camera", args->camera, "model camera to render")->capture_default_str();
  CLI::Option* burger =
      AddPointOption(cmd, "--burger", &args->burger, "lay the burger flat on the grill at X,Y (m, world)");
  cmd->add_flag("--park", args->park,
                "turn the arm (joint1) behind its base, out of the overhead camera's view");
  cmd->add_option("--overlay", args->overlay, "also write the image with the detections (PNG)");
  AddRealismLookOptions(cmd, &args->realism, &args->seed);
  cmd->callback([args, burger, exit_code] {
    *exit_code = RunDetect(args->model, args->camera, burger->count() > 0 ? &args->burger : nullptr, args->park,
                           args->overlay, args->realism, args->seed);
  });
}

}  // namespace spatula::cli
